"""Fixtures of the book tests: the student edition and the PDF sample, each made in the
background once the session's book build is done (tests/schedule.py)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from tests import ROOT, load_tool
from tests.schedule import background, build_command


@background(needs_build=False)
def student_html(html: None, tmp: Path) -> Path:
    """The student edition (``DUALARM_EDITION=student``), built without execution and without
    the API reference (see tests/book/test_student_edition.py)."""
    return build_unexecuted(tmp, "student", api=False)


@background()
def pdf_sample(html: Path, tmp: Path):
    """(path, page reports) of tools/build_pdf.py's sample printed from the built book."""
    build_pdf = load_tool("build_pdf")
    out = tmp / "sample.pdf"
    return out, build_pdf.print_book(html, out, build_pdf.SAMPLE)


#: The pages of the API reference, generated from the library's docstrings.
API_PAGES = "book/api/"


def build_unexecuted(out: Path, edition: str, api: bool = True) -> Path:
    """``jupyter-book build`` of this tree into ``out`` with execution off (through a copy of
    ``_config.yml``) and ``DUALARM_EDITION=edition``; returns the HTML folder. Without ``api``,
    the table of contents leaves out the API reference (:data:`API_PAGES`) and the build its
    source pages (``sphinx.ext.viewcode``)."""
    import yaml

    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    cfg["execute"]["execute_notebooks"] = "off"
    toc_args = []
    if not api:
        extensions = cfg["sphinx"]["config"]["extensions"]
        extensions.remove("sphinx.ext.viewcode")
        toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
        toc["chapters"] = [
            c for c in toc["chapters"] if not c.get("file", "").startswith(API_PAGES)
        ]
        (out / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False))
        toc_args = ["--toc", str(out / "_toc.yml")]
    # local extensions are found relative to the configuration file: point them at the tree
    local = cfg["sphinx"]["local_extensions"]
    cfg["sphinx"]["local_extensions"] = {k: str(ROOT / v) for k, v in local.items()}
    config = out / "_config.yml"
    config.write_text(yaml.safe_dump(cfg, sort_keys=False))
    env = dict(os.environ, DUALARM_EDITION=edition)
    cmd = [c for c in build_command(out) if c not in ("-W", "-n")] + ["--config", str(config)]
    cmd += toc_args
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=1100)
    html = out / "_build" / "html"
    if proc.returncode != 0 or not (html / "index.html").exists():
        pytest.fail(f"{edition} build failed ({proc.returncode}):\n{proc.stdout[-4000:]}")
    return html
