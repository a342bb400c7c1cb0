"""Tests of dualarm.checks.codegen: the generated plant modules are the symbolic model's text,
and the JavaScript printing of the same kernels computes the same numbers."""

import json
import re
import shutil
import subprocess

import numpy as np
import pytest

from dualarm.checks import codegen
from dualarm.checks.kernel_model import javascript_kernels, kernels
from dualarm.model.generated import arm_terms, joint_terms, manifold_terms

GENERATED = {"arm_terms": arm_terms, "manifold_terms": manifold_terms, "joint_terms": joint_terms}


@pytest.mark.parametrize("name", sorted(codegen.MODULES))
def test_regenerating_gives_the_committed_text(name):
    """``python -m dualarm.checks.codegen`` would write exactly the committed files."""
    assert codegen.generated_path(name).read_text() == codegen.python_module(name), (
        f"src/dualarm/model/generated/{name}.py is stale: run python -m dualarm.checks.codegen"
    )


def test_every_kernel_sits_in_one_generated_module():
    """The modules partition the symbolic model's kernels, and no other module is generated."""
    held = [k for _, names in codegen.MODULES.values() for k in names]
    assert sorted(held) == sorted(k.name for k in kernels())
    assert len(held) == len(set(held))
    assert set(GENERATED) == set(codegen.MODULES)
    on_disk = {p.stem for p in codegen.generated_path("arm_terms").parent.glob("*.py")}
    assert on_disk - {"__init__"} == set(codegen.MODULES)
    with pytest.raises(ValueError, match="name must be one of"):
        codegen.python_module("plant_terms")


def test_operation_counts_are_printed_in_the_docstrings():
    counts = codegen.operation_counts()
    kernels_in = {  # the functions each generated module defines (it names none public)
        n: m
        for m in GENERATED.values()
        for n, f in vars(m).items()
        if getattr(getattr(f, "py_func", f), "__module__", None) == m.__name__
        and callable(f)
        and not isinstance(f, type)
    }
    assert set(counts) == set(kernels_in)
    for name, n in counts.items():
        assert n > 0
        assert re.search(rf"\b{n} operations", getattr(kernels_in[name], name).__doc__), name


@pytest.mark.skipif(shutil.which("node") is None, reason="needs node to run the ES module")
def test_javascript_kernels_compute_the_python_numbers(tmp_path):
    """The ES module's arm and manifold kernels, run in node, equal the Python ones."""
    rng = np.random.default_rng(0)
    q = rng.uniform(-1, 1, 3) + np.array([0.0, 0.7, 0.0])
    a = [np.cos(q[0]), np.sin(q[0]), np.cos(q[0] + q[1]), np.sin(q[0] + q[1]), np.cos(q.sum()),
         np.sin(q.sum()), np.cos(q[1]), np.sin(q[1]), np.cos(q[2]), np.sin(q[2]),
         np.cos(q[1] + q[2]), np.sin(q[1] + q[2])]  # fmt: skip
    args = [*a, 1.0, 0.9, 0.2, 23.5, 7.0, 0.5, 17.0, 7.0, 0.2, 9.8]
    p = arm_terms.arm_position_terms(*args)
    v = manifold_terms.manifold_velocity_terms(0.1, 0.69, 0.3, -0.2, p, p)
    (tmp_path / "plant_terms.mjs").write_text(codegen.javascript_module())
    names = next(k for k in javascript_kernels() if k.name == "arm_position_terms").scalars
    scalars = dict(zip(names, [float(x) for x in args], strict=True))
    script = (
        "import * as k from './plant_terms.mjs';\n"
        f"const p = k.arm_position_terms({json.dumps(scalars)});\n"
        "const v = k.manifold_velocity_terms({x: 0.1, y: 0.69, xd: 0.3, thd: -0.2}, p, p);\n"
        "console.log(JSON.stringify([p, v]));\n"
    )
    (tmp_path / "run.mjs").write_text(script)
    out = subprocess.run(["node", "run.mjs"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=60, check=True)  # fmt: skip
    pj, vj = json.loads(out.stdout)
    for rec, js in ((p, pj), (v, vj)):
        mine = np.array(list(rec))
        theirs = np.array([js[f] for f in rec._fields])
        assert np.abs(mine - theirs).max() <= 1e-14 * max(1.0, np.abs(mine).max())
