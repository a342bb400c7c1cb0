"""A rebuild executes exactly the chapters whose inputs changed (tools/chapter_cache.py).

A copy of the book with three of its chapters (the one-degree-of-freedom warm-up, the equation
map, and the further reading, which has no code) starts from the jupyter-cache of the session's
book build, as a clone would start from a colleague's cache. It is edited and built three times:
a prose line of the equation map, then its code cell, then the library function that writes the
equation map's table (``dualarm.teaching.eqmap.as_markdown``, which the warm-up does not
import, directly or through the modules it imports). The first build also shows that the
session's cache serves the copy: the warm-up, unchanged, is not executed either. What each build
executed is read from the build's own records: the entries jupyter-cache added (one per executed
chapter) and the build log's "Executed notebook" lines, which must agree.

The library edit is the equation map's, not one of the warm-up's figures: the equation map
executes in about 2 s, the warm-up in about 25 s, and what the test shows (the chapter that
imports the edited module is executed, with the new output, and the chapter that does not is
not) is the same.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests import ROOT, load_tool

pytestmark = [pytest.mark.book, pytest.mark.timeout(2400)]

WARMUP, EQMAP, READING = "02_sliding_mode_1d", "17_equation_map", "16_further_reading"
#: The first line of the hidden cell that carries a chapter's inputs' digest.
INPUTS_MARK = load_tool("chapter_cache").MARK
#: The library edit: a column heading of the equation map's table (teaching.eqmap).
LIBRARY_FILE = "src/dualarm/teaching/eqmap.py"
HEADING = "Implemented by the functions"
LIBRARY_EDIT = ('"  - Implemented by",', f'"  - {HEADING}",')


def _tracked_files() -> list[str]:
    out = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return [f for f in out.splitlines() if (ROOT / f).is_file()]


def _copy_book(dst: Path, cache: Path) -> Path:
    """The working tree's files, with a table of contents of three chapters and ``cache`` as
    its jupyter-cache."""
    for rel in _tracked_files():
        (dst / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / rel, dst / rel)
    if (ROOT / "_vendor").is_dir():  # vendored already: no npm needed
        shutil.copytree(ROOT / "_vendor", dst / "_vendor")
    chapters = "".join(f"  - file: book/{c}\n" for c in (WARMUP, EQMAP, READING))
    (dst / "_toc.yml").write_text(f"format: jb-book\nroot: book/intro\nchapters:\n{chapters}")
    shutil.copytree(cache, dst / "_build" / ".jupyter_cache")
    return dst


def cached_outputs(cache, chapter: str) -> dict[str, str]:
    """{code cell source: its outputs} of the latest executed ``chapter`` in ``cache``, but the
    hidden cell of the chapter's inputs (tools/chapter_cache.py), whose digest a library edit
    changes by design."""
    record = max(
        (r for r in cache.list_cache_records() if Path(r.uri).stem == chapter),
        key=lambda r: r.created,
    )
    return {
        cell.source: json.dumps(cell.get("outputs", []), sort_keys=True)
        for cell in cache.get_cache_bundle(record.pk).nb.cells
        if cell.cell_type == "code" and not cell.source.startswith(INPUTS_MARK)
    }


class Build:
    """One ``jupyter-book build`` of the copy: what it executed, by its records."""

    def __init__(self, book: Path) -> None:
        from jupyter_cache import get_cache

        cache = get_cache(book / "_build" / ".jupyter_cache")
        before = {r.pk for r in cache.list_cache_records()}
        exe = Path(sys.executable).with_name("jupyter-book")
        env = dict(os.environ, PYTHONPATH=str(book / "src"))  # the copy's library
        t0 = time.monotonic()
        proc = subprocess.run(
            [str(exe), "build", str(book)], cwd=book, env=env, capture_output=True, text=True
        )
        self.seconds = time.monotonic() - t0
        self.log = re.sub(r"\x1b\[[0-9;]*m", "", proc.stdout + proc.stderr)
        assert proc.returncode == 0, self.log[-4000:]
        self.records = {
            Path(r.uri).stem: r for r in cache.list_cache_records() if r.pk not in before
        }
        #: {chapter: {code cell source: its outputs}}, as the cache now holds them.
        self.outputs = {c: cached_outputs(cache, c) for c in (WARMUP, EQMAP)}
        self.logged = set(re.findall(r"/book/(\w+)\.md: Executed notebook in", self.log))
        self.html = book / "_build" / "html"

    @property
    def executed(self) -> set[str]:
        """The chapters this build executed; the cache and the log agree on them."""
        executed = set(self.records) - {READING}  # no code: cached as it is, without a kernel
        assert executed == self.logged, (self.records, self.logged)
        return executed


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert text.count(old) >= 1, old
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


@pytest.fixture(scope="module")
def builds(built_html, tmp_path_factory):
    """One build of the copy after each edit (see the module docstring)."""
    book = _copy_book(tmp_path_factory.mktemp("rebuild"), built_html.parent / ".jupyter_cache")
    out = {}
    eqmap = book / "book" / f"{EQMAP}.md"
    _edit(
        eqmap,
        "\nFunction paths are",
        "\nA prose line added by the rebuild test.\n\nFunction paths are",
    )
    out["prose"] = Build(book)
    _edit(
        eqmap,
        "from IPython.display import Markdown",
        "# edited\nfrom IPython.display import Markdown",
    )
    out["code cell"] = Build(book)
    _edit(book / LIBRARY_FILE, *LIBRARY_EDIT)
    out["library"] = Build(book)
    for name, build in out.items():
        print(f"{name}: executed {sorted(build.executed)} in a {build.seconds:.0f} s build")
    return out


def test_the_session_builds_cache_serves_the_copy(builds):
    """The copy's code and inputs are those the session's build executed: in the first build
    of the copy, the unchanged warm-up and the equation map (its prose edited) come from it."""
    for chapter in (WARMUP, EQMAP):
        assert re.search(rf"/book/{chapter}\.md: Using cached notebook", builds["prose"].log)


def test_a_prose_edit_executes_nothing(builds):
    assert builds["prose"].executed == set()
    assert "A prose line added by the rebuild test." in (
        builds["prose"].html / "book" / f"{EQMAP}.html"
    ).read_text(encoding="utf-8")


def test_a_code_cell_edit_executes_its_chapter_only(builds):
    assert builds["code cell"].executed == {EQMAP}


def test_a_library_edit_executes_the_chapters_that_import_it_with_new_output(builds):
    assert builds["library"].executed == {EQMAP}
    # the table has the new heading; the warm-up's outputs are the cached ones
    before, after = builds["code cell"].outputs[EQMAP], builds["library"].outputs[EQMAP]
    assert before.keys() == after.keys()
    table = next(src for src in before if "as_markdown()" in src)
    assert HEADING not in before[table] and HEADING in after[table]
    assert builds["library"].outputs[WARMUP] == builds["prose"].outputs[WARMUP]
