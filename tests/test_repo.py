"""Repository hygiene: the README's quick start, .ci/run, .gitignore, and no registry names."""

from __future__ import annotations

import re
import subprocess
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def _quick_start_commands() -> list[str]:
    section = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return [b.strip() for b in re.findall(r"```bash\n(.*?)```", section, re.S)]


def test_quick_start_is_exactly_two_commands():
    cmds = _quick_start_commands()
    assert len(cmds) == 3, cmds  # build, test, and the JupyterLab command after them
    build, test, lab = cmds
    assert "\n" not in build and "\n" not in test
    assert "jupyter-book build ." in build and "pytest" in test
    assert lab == "JUPYTER_CONFIG_PATH=.jupyter jupyter lab"
    assert "_build/html" in README


def test_ci_runs_the_readme_test_command_verbatim():
    ci = (ROOT / ".ci" / "run").read_text()
    (line,) = [ln for ln in ci.splitlines() if ln.startswith("TEST_COMMAND=")]
    assert line == f"TEST_COMMAND='{_quick_start_commands()[1]}'"
    assert (ROOT / ".ci" / "run").stat().st_mode & 0o111, ".ci/run must be executable"


def test_pyproject_declares_what_the_book_and_tests_need():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    deps = " ".join(meta["dependencies"])
    for name in (
        "numpy",
        "scipy",
        "sympy",
        "matplotlib",
        "ipywidgets",
        "viser",
        "jupyterlab",
        "jupytext",
        "jupyter-book>=1.0.4,<2",
        "sphinxcontrib-bibtex",
    ):
        assert name in deps, name
    test = " ".join(meta["optional-dependencies"]["test"])
    for name in ("pytest", "hypothesis", "nbclient", "playwright", "ruff"):
        assert name in test, name
    assert meta["requires-python"] == ">=3.11"


def test_gitignore_covers_build_output_and_caches():
    ignored = (ROOT / ".gitignore").read_text().split()
    for entry in ("_build/", "_vendor/", ".ipynb_checkpoints/", "__pycache__/", ".venv/"):
        assert entry in ignored, entry


def test_no_package_registry_hostnames_in_tracked_files():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True).stdout
    pattern = re.compile(r"pypi\.org|pythonhosted\.org|registry\.npmjs|npmjs\.(com|org)")
    hits = []
    for rel in files.split():
        path = ROOT / rel
        if path.suffix in {".png", ".svg"} or not path.is_file():
            continue
        if pattern.search(path.read_text(errors="ignore")):
            hits.append(rel)
    assert not hits, f"files naming a package registry host: {hits}"
