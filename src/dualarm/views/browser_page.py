"""What a browser-driven explorer's page needs: the ES modules of ``js/`` as one classic script,
and the switch that shows the explorer in the static book and leaves JupyterLab to its widget.

* :func:`inline_modules` turns ES modules (``import``/``export`` of named functions and
  constants, as ``js/*.mjs`` are written) into one classic ``<script>`` body that works from
  ``file://`` as over http, offline: each module becomes a function whose result, its exports,
  is kept once per page in ``window.dualarmModules[file name]`` (a second copy on the page
  reuses the first).
* :func:`script_text` makes a script's text or a JSON payload safe inside ``<script>``.
* :data:`TWIN_SCRIPT` defines ``dualarmBrowserTwin(root, widgetClass)``: inside a running
  notebook's output area (JupyterLab, where a Python kernel serves the ipywidget of the same
  explorer beside it) it does nothing and returns false, so ``root`` stays hidden; elsewhere
  (the static book) it shows ``root``, hides every widget of class ``widgetClass`` on the page
  (so that no two sets of working controls are shown) and returns true.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from dualarm.base import validate as _validate

__all__ = ["inline_modules", "script_text", "TWIN_SCRIPT"]

_NAMES = r"\{([^}]*)\}"
_FROM = r"""\s*from\s*["']\./([\w.-]+)["'];?"""
_IMPORT_ALL = re.compile(r"^import\s+\*\s+as\s+(\w+)" + _FROM, re.M)
_IMPORT_SOME = re.compile(r"^import\s*" + _NAMES + _FROM, re.M)
_IMPORT_ANY = re.compile(r"^import\b[^;]*?" + _FROM, re.M)
_REEXPORT = re.compile(r"^export\s*" + _NAMES + _FROM, re.M)
_EXPORT_LIST = re.compile(r"^export\s*" + _NAMES + r";?", re.M)
_EXPORT_DECL = re.compile(r"^export\s+(?:async\s+)?(const|let|var|function\*?|class)\s+(\w+)", re.M)
_LEFT = re.compile(r"^\s*(import|export)\b", re.M)
# A line holding only a // comment (the modules hold no multi-line template literal).
_COMMENT_LINE = re.compile(r"^[ \t]*//.*\n", re.M)


def _pairs(names: str) -> list[tuple[str, str]]:
    """``a, b as c`` -> [("a", "a"), ("b", "c")] (the name in the module, the local name)."""
    out = []
    for part in names.split(","):
        words = part.split()
        if not words:
            continue
        if len(words) == 3 and words[1] == "as":
            out.append((words[0], words[2]))
        elif len(words) == 1:
            out.append((words[0], words[0]))
        else:
            raise ValueError(f"cannot read the import/export list {names!r}")
    return out


def _module(path: Path) -> str:
    """The module at ``path`` as a function body that returns its exports, its imports read
    from ``M`` (file name -> exports) and its comment lines left out."""
    src = path.read_text(encoding="utf-8")
    ref = lambda name: f"M[{json.dumps(name)}]"  # noqa: E731
    tail: list[str] = []
    src = _IMPORT_ALL.sub(lambda m: f"const {m[1]} = {ref(m[2])};", src)
    src = _IMPORT_SOME.sub(
        lambda m: (
            "const { "
            + ", ".join(a if a == b else f"{a}: {b}" for a, b in _pairs(m[1]))
            + f" }} = {ref(m[2])};"
        ),
        src,
    )

    def reexport(m) -> str:
        tail.extend(f"{b}: {ref(m[2])}.{a}," for a, b in _pairs(m[1]))
        return ""

    def export_list(m) -> str:
        tail.extend(f"{b}: {a}," for a, b in _pairs(m[1]))
        return ""

    def declaration(m) -> str:
        tail.append(f"{m[2]},")
        return m[0].removeprefix("export").lstrip()

    src = _EXPORT_DECL.sub(declaration, _EXPORT_LIST.sub(export_list, _REEXPORT.sub(reexport, src)))
    left = _LEFT.search(src)
    if left:
        line = src[left.start() : src.find("\n", left.start())]
        raise ValueError(f"{path.name}: a module statement inline_modules cannot rewrite: {line!r}")
    body = _COMMENT_LINE.sub("", src)
    return "\n".join(["(function () {", '"use strict";', body, "return {", *tail, "};", "})()"])


def inline_modules(paths, into: str = "window.dualarmModules") -> str:
    """The ES modules ``paths`` (each after the ones it imports) as one classic script body.

    Parameters
    ----------
    paths : sequence of path-like
        ``.mjs`` files that import only from each other, by ``"./name.mjs"`` (``import * as``,
        ``import {...}``, ``export {...} from``, ``export {...}`` and exported declarations).
    into : str
        The global object that keeps the modules' exports by file name, created when absent:
        ``window.dualarmModules`` on a page, ``self.dualarmModules`` in a worker.

    Returns
    -------
    str
        JavaScript that fills ``into`` (file name -> the module's exports); a module already
        there (a second copy of the script on a page) is reused.

    Raises
    ------
    ValueError
        A module imports one not listed before it, or holds a module statement it cannot
        rewrite (e.g. ``export default``).
    """
    paths = [Path(p) for p in paths]
    if not paths:
        raise ValueError("paths must name at least one module")
    _validate.instance(into, "into", str)
    seen = set()
    parts = ["(function () {", f"const M = ({into} = {into} || {{}});"]
    for p in paths:
        _validate.instance(p, "paths[i]", Path)
        for m in _IMPORT_ANY.finditer(p.read_text(encoding="utf-8")):
            if m[1] not in seen:
                raise ValueError(f"{p.name} imports {m[1]}, which is not listed before it")
        name = json.dumps(p.name)
        parts.append(f"if (!M[{name}]) M[{name}] = {_module(p)};")
        seen.add(p.name)
    parts.append("})();")
    return "\n".join(parts)


def script_text(text: str) -> str:
    """``text`` safe inside a ``<script>`` element, which decodes no entity and ends at the
    first ``</script``: every ``</`` written ``<\\/`` (the same string in JavaScript and JSON)."""
    _validate.instance(text, "text", str)
    return text.replace("</", "<\\/")


#: ``dualarmBrowserTwin(root, widgetClass)``: see the module's docstring.
TWIN_SCRIPT = """
function dualarmBrowserTwin(root, widgetClass) {
  "use strict";
  if (root.closest(".jp-OutputArea, .output_area, .jp-Cell")) return false;
  root.hidden = false;
  const id = "dualarm-twin-" + widgetClass;
  if (!document.getElementById(id)) {
    const css = document.createElement("style");
    css.id = id;
    css.textContent = "." + widgetClass + " { display: none !important; }";
    document.head.appendChild(css);
  }
  return true;
}
"""
