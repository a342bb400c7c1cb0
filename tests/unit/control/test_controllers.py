"""The baseline controllers of dualarm.control.controllers against independent computations.

* "nominal" and "exact": the law (24) without T_d and eps equals the reduced-coordinate form
  H r_eq'' + C_r r_eq' + G_r - R s + B f (dualarm.model.reduced.reduced_dynamics, i.e. M, C, G of
  (13) mapped by J_q^{-1}), mapped to the joints by J_q^T; "nominal" uses beta_hat, "exact"
  the plant's beta.
* "hybrid": a plain-numpy re-implementation from its definition, with J_q and r_p from
  dualarm.model.reduced and the gravity torque G of dualarm.model.closed_chain.chain_dynamics with
  beta_hat.
* The loop really runs the selected law: the torques a run records are the law's at the
  recorded states; batches equal single runs for every controller; the compiled loop equals
  plain Python (DUALARM_NO_JIT=1 in a subprocess); bad names and gains raise.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from dualarm import paper_scenario, simulate, simulate_batch
from dualarm.control.controllers import (
    CONTROLLERS,
    controller_torque,
    gravity_torque,
    hybrid_torque,
    nominal_torque,
)
from dualarm.control.gains import HybridGains
from dualarm.control.interface import Measurement, Reference
from dualarm.model.closed_chain import chain_dynamics, grasp_kinematics, grasp_kinematics_dot
from dualarm.model.plant import manifold_state
from dualarm.model.reduced import (
    generalized_coordinates,
    joint_kinematics,
    reduced_dynamics,
    transformation_jacobian,
)
from dualarm.sim.loop import controller_data
from dualarm.sim.scenario import desired_force, desired_motion

FIELDS = ("t", "q", "qd", "p", "f", "s", "tau", "int_ef")
SC = paper_scenario()
LENGTHS, GEOM = SC.system.lengths, SC.system.geom
D3 = SC.system.geometry.d3


def random_inputs(rng):
    """A state on the constraint manifold with rates, a measured force, an integral of e_f and
    a desired motion and force, and the kinematics there: the inputs (meas, ref, kin) of a
    controller at one sampling instant."""
    rp = np.array([rng.uniform(-0.4, 0.4), rng.uniform(-0.3, 0.3)])
    rp_dot = rng.normal(scale=0.3, size=2)
    q, qd = manifold_state(rp, rp_dot, LENGTHS, GEOM, elbow=SC.elbow)
    t = rng.uniform(0.0, 8.0)
    rp_d, rp_d_dot, rp_d_ddot = desired_motion(t, SC.trajectory.vector, D3)
    f_d = desired_force(t, SC.trajectory.vector)
    f_meas = f_d + rng.normal(scale=3.0, size=4)
    int_ef = rng.normal(scale=0.5, size=4)
    meas = Measurement(q, qd, rp, rp_dot, f_meas, int_ef)
    return meas, Reference(rp_d, rp_d_dot, rp_d_ddot, f_d), joint_kinematics(q, qd, LENGTHS, GEOM)


def reduced_form_torque(inputs, beta, gains):
    """J_q^T (H r_eq'' + C_r r_eq' + G_r - R s + B f), everything from its definition."""
    (q, qd, rp, rp_dot, f_meas, int_ef), (rp_d, rp_d_dot, rp_d_ddot, f_d), _ = inputs
    Kf, Kp, R = gains.Kf_vector, gains.Kp_vector, gains.R_matrix
    ep, ep_dot, ef = rp - rp_d, rp_dot - rp_d_dot, f_meas - f_d
    s = np.concatenate([Kf * int_ef, ep_dot + Kp * ep])  # (22)
    rd_eq = np.concatenate([-Kf * int_ef, rp_d_dot - Kp * ep])  # (24)
    rdd_eq = np.concatenate([-Kf * ef, rp_d_ddot - Kp * ep_dot])
    H, Cr, Gr = reduced_dynamics(q, qd, beta, LENGTHS, GEOM)
    T = H @ rdd_eq + Cr @ rd_eq + Gr - R @ s + np.concatenate([f_meas, np.zeros(2)])
    return transformation_jacobian(q, LENGTHS, GEOM).T @ T, s


@pytest.mark.parametrize("name", ["nominal", "exact"])
def test_model_based_laws_equal_the_reduced_form(name):
    sc = replace(SC, controller=name)
    ctrl = controller_data(sc)
    beta = SC.system.beta if name == "exact" else SC.uncertainty.beta_hat
    np.testing.assert_array_equal(ctrl.beta_hat, beta)
    assert not np.array_equal(SC.system.beta, SC.uncertainty.beta_hat)  # they differ
    rng = np.random.default_rng(3)
    for _ in range(5):
        inputs = random_inputs(rng)
        tau, s = nominal_torque(*inputs, ctrl)
        want_tau, want_s = reduced_form_torque(inputs, beta, SC.gains)
        np.testing.assert_allclose(s, want_s, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(tau, want_tau, rtol=1e-9, atol=1e-9 * np.abs(want_tau).max())
        # the dispatch runs the same law
        tau2, _ = controller_torque(*inputs, ctrl)
        np.testing.assert_allclose(tau2, tau, rtol=1e-12, atol=1e-12)


def test_gravity_torque_is_g_of_the_chain_model():
    rng = np.random.default_rng(4)
    beta_hat = SC.uncertainty.beta_hat
    for _ in range(5):
        meas, _, _ = random_inputs(rng)
        q, qd = meas.q, meas.qd
        A, P, _ = grasp_kinematics(q, LENGTHS, GEOM)
        Ad, _ = grasp_kinematics_dot(q, qd, A, P, LENGTHS)
        G = chain_dynamics(q, np.zeros(6), beta_hat, LENGTHS, GEOM)[2]
        np.testing.assert_allclose(
            gravity_torque(q, qd, A, Ad, beta_hat, LENGTHS, GEOM), G, rtol=1e-12, atol=1e-12
        )


def test_hybrid_law_against_its_definition():
    gains = HybridGains(
        stiffness=(3000.0, 250.0),
        damping=(200.0, 20.0),
        force_proportional=(0.1, 0.2, 0.3, 0.4),
        force_integral=(50.0, 60.0, 70.0, 80.0),
    )
    sc = replace(SC, controller="hybrid", hybrid=gains)
    ctrl = controller_data(sc)
    rng = np.random.default_rng(5)
    for _ in range(5):
        inputs = random_inputs(rng)
        (q, qd, rp, rp_dot, f_meas, int_ef), (rp_d, rp_d_dot, _, f_d), _ = inputs
        np.testing.assert_allclose(generalized_coordinates(q, LENGTHS, GEOM), rp, atol=1e-10)
        T_p = -gains.stiffness_vector * (rp - rp_d) - gains.damping_vector * (rp_dot - rp_d_dot)
        T_f = (
            f_d
            - gains.force_proportional_vector * (f_meas - f_d)
            - gains.force_integral_vector * int_ef
        )
        G = chain_dynamics(q, np.zeros(6), SC.uncertainty.beta_hat, LENGTHS, GEOM)[2]
        want = G + transformation_jacobian(q, LENGTHS, GEOM).T @ np.concatenate([T_f, T_p])
        tau, _ = hybrid_torque(*inputs, ctrl)
        np.testing.assert_allclose(tau, want, rtol=1e-10, atol=1e-10 * np.abs(want).max())
        np.testing.assert_allclose(controller_torque(*inputs, ctrl)[0], tau, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", ["nominal", "exact", "hybrid"])
def test_the_loop_applies_the_selected_law(name):
    """tau[k] of a run is the law's torque at the run's own state, force and integral."""
    sc = replace(SC, controller=name, initial_error=(0.02, 0.01))
    r = simulate(sc, 0.05)
    assert r.success
    ctrl = controller_data(sc)
    law = hybrid_torque if name == "hybrid" else nominal_torque
    for k in (0, 7, 31, 50):
        q, qd = r.q[k], r.qd[k]
        Jq = transformation_jacobian(q, LENGTHS, GEOM)
        rp, rp_dot = r.p[k, [0, 2]], (Jq @ qd)[4:]
        rp_d, rp_d_dot, rp_d_ddot = desired_motion(r.t[k], sc.trajectory.vector, D3)
        meas = Measurement(q, qd, rp, rp_dot, r.f[k], r.int_ef[k])
        ref = Reference(rp_d, rp_d_dot, rp_d_ddot, r.f_des[k])
        tau, s = law(meas, ref, joint_kinematics(q, qd, LENGTHS, GEOM), ctrl)
        np.testing.assert_allclose(r.tau[k], tau, rtol=1e-8, atol=1e-8 * np.abs(tau).max())
        np.testing.assert_allclose(r.s[k], s, rtol=1e-8, atol=1e-9)


def test_batch_equals_single_runs_for_every_controller():
    scenarios = [replace(SC, controller=n, initial_error=(0.02, 0.01)) for n in CONTROLLERS]
    batch = simulate_batch(scenarios, 0.3)
    for sc, rb in zip(scenarios, batch, strict=True):
        rs = simulate(sc, 0.3)
        assert rb.success and rs.success and rb.message == rs.message
        for name in FIELDS:
            np.testing.assert_array_equal(getattr(rb, name), getattr(rs, name), err_msg=name)
    taus = [r.tau for r in batch]  # four different laws
    for i in range(len(taus)):
        for j in range(i):
            assert np.max(np.abs(taus[i] - taus[j])) > 1e-3


_PLAIN = """
import json, sys
from dataclasses import replace
from dualarm import paper_scenario, simulate_batch
from dualarm.base.jit import JIT_ENABLED
assert not JIT_ENABLED
sc = replace(paper_scenario(), initial_error=(0.02, 0.01))
runs = simulate_batch([replace(sc, controller=n) for n in NAMES], T)
json.dump({n: {k: getattr(r, k).tolist() for k in FIELDS} for n, r in zip(NAMES, runs)},
          sys.stdout)
"""


def test_compiled_loop_matches_plain_python_for_every_baseline():
    from dualarm.base.jit import JIT_ENABLED

    if not JIT_ENABLED:
        pytest.skip("the JIT is off in this process: nothing to compare")
    names, T = ("nominal", "exact", "hybrid"), 0.03
    code = f"T = {T}\nFIELDS = {FIELDS!r}\nNAMES = {names!r}\n" + _PLAIN
    proc = subprocess.run(
        [sys.executable, "-c", code],
        env=dict(os.environ, DUALARM_NO_JIT="1"),
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr
    plain = json.loads(proc.stdout)
    sc = replace(SC, initial_error=(0.02, 0.01))
    for n in names:
        r = simulate(replace(sc, controller=n), T)
        for k in FIELDS:
            a, b = getattr(r, k), np.asarray(plain[n][k])
            assert a.shape == b.shape, (n, k)
            assert np.max(np.abs(a - b)) <= 1e-11 * max(np.max(np.abs(b)), 1.0), (n, k)


def test_bad_names_and_gains_raise():
    with pytest.raises(ValueError, match="controller must be one of") as exc:
        replace(SC, controller="Hybrid")
    for name in ("nominal", "exact", "hybrid", "vsc"):
        assert repr(name) in str(exc.value)
    with pytest.raises(TypeError, match="hybrid must be a HybridGains"):
        replace(SC, hybrid=(1.0, 2.0))
    with pytest.raises(ValueError, match="stiffness"):
        HybridGains(stiffness=(-1.0, 1.0))
    with pytest.raises(ValueError, match="damping"):
        HybridGains(damping=(1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match=r"force_proportional must lie in \[0, 1\)"):
        HybridGains(force_proportional=1.0)
    with pytest.raises(ValueError, match="force_integral"):
        HybridGains(force_integral=0.0)
    assert HybridGains(force_proportional=0.0).force_proportional_vector.tolist() == [0.0] * 4


#: A fifth law for a copy of the package: the reaching term alone, T = -R s + f_d (no model).
_FIFTH_LAW = '''"""A law added to a copy of the package by the registry test."""

from dualarm.base.jit import kernel
from dualarm.base.linalg import dot
from dualarm.control.vsc import joint_torque_kernel, switching_function_kernel


@kernel(inline=False)
def reaching_torque(meas, ref, kin, ctrl):
    """T = -R s + [f_d; 0], tau = J_q^T T."""
    ep, ep_dot = meas.rp - ref.rp, meas.rp_dot - ref.rp_dot
    s = switching_function_kernel(meas.int_ef, ep, ep_dot, ctrl.Kf, ctrl.Kp)
    T = -dot(ctrl.R, s)
    for i in range(4):
        T[i] += ref.f[i]
    return joint_torque_kernel(kin.Jq, T), s
'''

_RUN_FIFTH = """
import json, sys
from dataclasses import replace
import numpy as np
import dualarm
from dualarm.control.controllers import CONTROLLERS
from dualarm.control.fifth import reaching_torque
from dualarm.sim.loop import controller_data
from dualarm.sim.period import run_slice
from dualarm.studies.bounds import controller_inputs
sc = replace(dualarm.paper_scenario(), controller="reaching", initial_error=(0.02, 0.01))
r = dualarm.simulate(sc, 0.02)
ctrl = controller_data(sc)
direct = [reaching_torque(*controller_inputs(r, k), ctrl)[0].tolist() for k in (0, 10, 20)]
others = {n: dualarm.simulate(replace(sc, controller=n), 0.02).tau[10].tolist() for n in
          ("vsc", "nominal", "exact", "hybrid")}
stats = getattr(run_slice, "stats", None)
json.dump(dict(file=dualarm.__file__, code=CONTROLLERS["reaching"], success=r.success,
               tau=r.tau[[0, 10, 20]].tolist(), direct=direct, others=others,
               hits=sum(stats.cache_hits.values()) if stats else 0,
               misses=sum(stats.cache_misses.values()) if stats else 0), sys.stdout)
"""


def _package_with_a_fifth_law(tmp_path):
    """A copy of the package with one more law: its function in a new module, and one entry in
    the registry (the two steps CONTRIBUTING.md, "Adding a controller", names)."""
    import shutil
    from pathlib import Path

    import dualarm

    root = tmp_path / "src"
    pkg = root / "dualarm"
    shutil.copytree(
        Path(dualarm.__file__).parent, pkg, ignore=shutil.ignore_patterns("__pycache__")
    )
    (pkg / "control" / "fifth.py").write_text(_FIFTH_LAW)
    registry = pkg / "control" / "controllers.py"
    text = registry.read_text()
    entry = '    "hybrid": Law(hybrid_torque_kernel),\n}'
    assert entry in text
    text = text.replace(
        entry, '    "hybrid": Law(hybrid_torque_kernel),\n    "reaching": Law(reaching_torque),\n}'
    )
    text = text.replace(
        "from dualarm.control.gains import",
        "from dualarm.control.fifth import reaching_torque\nfrom dualarm.control.gains import",
    )
    registry.write_text(text)
    return root


def _run_copy(root, jit):
    env = dict(os.environ, PYTHONPATH=str(root))
    env["DUALARM_NO_JIT"] = "0" if jit else "1"
    proc = subprocess.run(
        [sys.executable, "-c", _RUN_FIFTH], env=env, capture_output=True, text=True, timeout=1200
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


def test_a_fifth_law_is_its_function_and_one_registry_entry(tmp_path):
    """A copy of the package with a fifth law (a new module and one entry in LAWS) runs it
    through simulate, compiled and plain: the loop applies the new law's torque, code 4, and
    the four others are unchanged. The edit of the registry changes the cache key (so the
    compiled loop is rebuilt); a second process loads the compiled loop from the disk cache
    instead of compiling it again. The copy compiles into the shared cache (folder keyed on its
    sources, dualarm.base.jit.CACHE_DIR), like any copy of the package: the fifth law's loop is
    compiled once per version of the sources, not once per run."""
    from dualarm.base.jit import JIT_ENABLED, source_digest

    root = _package_with_a_fifth_law(tmp_path)
    assert source_digest(root / "dualarm") != source_digest()
    runs = [_run_copy(root, jit=False)]
    if JIT_ENABLED:
        runs.append(_run_copy(root, jit=True))
        again = _run_copy(root, jit=True)
        assert again["misses"] == 0 and again["hits"] >= 1, again
        runs.append(again)
    ours = {n: simulate(replace(SC, controller=n, initial_error=(0.02, 0.01)), 0.02).tau[10]
            for n in CONTROLLERS}  # fmt: skip
    for run in runs:
        assert run["file"].startswith(str(root)) and run["code"] == 4 and run["success"]
        np.testing.assert_allclose(run["tau"], run["direct"], rtol=1e-12, atol=1e-9)
        for n, tau in run["others"].items():
            np.testing.assert_allclose(tau, ours[n], rtol=1e-12, atol=1e-9)
            assert np.max(np.abs(np.subtract(tau, run["tau"][1]))) > 1e-3
