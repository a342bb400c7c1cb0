"""The package's layers: core <- views <- teaching (and core <- checks), imports one way.

The core (the modules directly under ``src/dualarm/``) computes the model, the controller and the
simulation with numpy, scipy and numba only; ``dualarm.views`` draws; ``dualarm.teaching`` holds
the book's scaffolding; ``dualarm.checks`` holds independent derivations (sympy) that the tests
and the book compare the core against. See CONTRIBUTING.md, "The tree".
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "src" / "dualarm"

#: what each layer may import from dualarm (the first part after "dualarm.")
ALLOWED = {
    "core": {"core"},
    "checks": {"core", "checks"},
    "views": {"core", "views"},
    "teaching": {"core", "checks", "views", "teaching"},
}
#: third-party packages the core must never load
VIEW_PACKAGES = ("matplotlib", "ipywidgets", "viser", "sympy", "IPython", "ipykernel", "jupyter")
SUBPACKAGES = ("checks", "views", "teaching")


def _layer(module: str) -> str:
    """'core', or the subpackage of ``dualarm.<module>``."""
    head = module.split(".")[0]
    return head if head in SUBPACKAGES else "core"


def _dualarm_imports(path: Path) -> list[tuple[int, str]]:
    """(line, module under dualarm) for every import of dualarm in a file, nested ones too."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module == "dualarm":
                found += [(node.lineno, a.name) for a in node.names]
            elif node.module.startswith("dualarm."):
                found.append((node.lineno, node.module[len("dualarm.") :]))
        elif isinstance(node, ast.ImportFrom) and node.level > 0:
            found.append((node.lineno, "<relative>"))
        elif isinstance(node, ast.Import):
            found += [
                (node.lineno, a.name[8:]) for a in node.names if a.name.startswith("dualarm.")
            ]
    return found


def _third_party_imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


MODULES = sorted(p for p in PKG.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_imports_run_one_way(path):
    rel = path.relative_to(PKG)
    own = rel.parts[0] if len(rel.parts) > 1 else "core"
    bad = []
    for line, target in _dualarm_imports(path):
        if target == "<relative>":
            bad.append(f"line {line}: relative import (the package uses absolute imports)")
        elif _layer(target) not in ALLOWED[own]:
            bad.append(f"line {line}: {own} imports dualarm.{target} ({_layer(target)})")
    assert not bad, f"{rel}: " + "; ".join(bad)


@pytest.mark.parametrize("path", [p for p in MODULES if p.parent == PKG], ids=lambda p: p.name)
def test_core_modules_import_no_view_or_notebook_package(path):
    used = _third_party_imports(path) & set(VIEW_PACKAGES)
    assert not used, f"{path.name} imports {sorted(used)}"


def test_importing_and_simulating_loads_no_view_package():
    code = (
        "import sys, dualarm\n"
        "r = dualarm.simulate(dualarm.paper_scenario(), 0.05)\n"
        "assert r.success, r.message\n"
        f"bad = sorted(m for m in sys.modules if m.split('.')[0] in {VIEW_PACKAGES!r}\n"
        "             or m.startswith('jupyter'))\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"the core loaded: {out.stdout.strip()}"


def test_the_layer_check_sees_a_violation(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import matplotlib.pyplot\n\n\ndef f():\n    from dualarm.views import plots\n")
    assert _dualarm_imports(bad) == [(5, "views")]
    assert _layer("views.plots") not in ALLOWED["core"]
    assert "matplotlib" in _third_party_imports(bad)
