"""The student edition of the book: every exercise, no solution.

``DUALARM_EDITION=student jupyter-book build . --path-output _student`` builds it. The
extension then

* sets sphinx-exercise's ``hide_solutions`` (every ``{solution}`` directive is left out), and
* removes every code cell tagged ``solution`` (the hidden cells that run an exercise's
  self-check on the worked answer, whose output would give the answer away).

Any other value of ``DUALARM_EDITION`` (or none) builds the normal edition, with the solutions in
collapsed dropdowns. The variable is read when the build starts.
"""

from __future__ import annotations

import os

from docutils import nodes

ENV_VAR = "DUALARM_EDITION"
SOLUTION_CELL_CLASS = "tag_solution"  # myst-nb gives a cell tagged "solution" this class


def is_student_edition() -> bool:
    """True when ``DUALARM_EDITION=student`` (case-insensitive) is set."""
    return os.environ.get(ENV_VAR, "").strip().lower() == "student"


def _hide_solutions(app, config) -> None:
    if is_student_edition():
        config.hide_solutions = True


def _remove_solution_cells(app, doctree) -> None:
    if not is_student_edition():
        return
    for node in list(doctree.findall(nodes.container)):
        if SOLUTION_CELL_CLASS in node.get("classes", []) and node.parent is not None:
            node.parent.remove(node)


def setup(app):
    # After sphinx_exercise has registered hide_solutions (it is listed before this extension).
    app.connect("config-inited", _hide_solutions)
    app.connect("doctree-read", _remove_solution_cells)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
