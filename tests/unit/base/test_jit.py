"""Tests of dualarm.base.jit's compile cache: one cache per content of the sources, shared by
every copy of the package (a clone, a worktree, a test's copy)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import dualarm
from dualarm.base import jit
from dualarm.model.arm import forward_kinematics_kernel

Q, L = np.array([0.3, -0.2, 0.1]), np.array([1.0, 0.8, 0.3])

#: Run in a copy of the package: the copy's digest, where its kernel is cached, and whether the
#: call loaded it from the disk cache or compiled it.
_CALL_IN_COPY = """
import json, sys
import numpy as np
from dualarm.base import jit
from dualarm.model.arm import forward_kinematics_kernel as fk
fk(np.array([0.3, -0.2, 0.1]), np.array([1.0, 0.8, 0.3]))
json.dump(dict(file=jit.__file__, digest=jit.source_digest(), path=str(fk.stats.cache_path),
               hits=sum(fk.stats.cache_hits.values()),
               misses=sum(fk.stats.cache_misses.values())), sys.stdout)
"""


def test_a_module_is_cached_by_its_place_in_the_package():
    package = Path(dualarm.__file__).resolve().parent
    assert jit.package_cache_subpath(package / "model" / "arm.py") == "dualarm-model"
    assert jit.package_cache_subpath(package / "model" / "generated" / "x.py") == (
        "dualarm-model-generated"
    )
    assert jit.package_cache_subpath(package / "__init__.py") == "dualarm"
    assert jit.package_cache_subpath(package.parent / "elsewhere.py") is None


@pytest.mark.skipif(not jit.SHARED_CACHE, reason="no JIT, or a numba keyed on time stamps")
def test_a_copy_of_the_package_loads_the_kernels_this_one_compiled(tmp_path):
    forward_kinematics_kernel(Q, L)  # compiled, or loaded, into the shared cache
    assert Path(forward_kinematics_kernel.stats.cache_path) == jit.CACHE_DIR / "dualarm-model"
    copy = tmp_path / "clone"
    shutil.copytree(
        Path(dualarm.__file__).parent, copy / "dualarm", ignore=shutil.ignore_patterns("*.pyc")
    )
    env = dict(os.environ, PYTHONPATH=str(copy))
    proc = subprocess.run(
        [sys.executable, "-c", _CALL_IN_COPY], env=env, capture_output=True, text=True,
        timeout=600, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    run = json.loads(proc.stdout)
    assert run["file"].startswith(str(copy)) and run["digest"] == jit.source_digest()
    assert Path(run["path"]) == jit.CACHE_DIR / "dualarm-model"
    assert run["hits"] >= 1 and run["misses"] == 0, run
