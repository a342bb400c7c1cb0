"""The wall problem's sampled loop: what it records, how accurate it is, how it stops."""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from dualarm.wall import model as wm
from dualarm.wall.control import control_force, controller_data, task_data
from dualarm.wall.params import Disturbance, MassKnowledge, WallCase, WallTask, beta_of
from dualarm.wall.sim import STOP_REASONS, disturbance_torque, plant_data, simulate_wall


@pytest.fixture(scope="module")
def run():
    return simulate_wall(WallCase(), 1.5)


def test_default_run_completes_on_the_wall(run):
    assert run.success, run.message
    assert run.message == "completed"
    assert len(run.t) == 751
    np.testing.assert_allclose(np.diff(run.t), 2e-3, rtol=1e-12)
    assert run.constraint_residual.max() < 1e-14  # on the wall by construction
    assert run.f.min() > 0


def test_the_measured_force_is_the_one_the_previous_torque_produced(run):
    """f[k] is the KKT force at (q[k], q'[k]) under tau[k-1], with f[0] = f_d(0)."""
    case = run.case
    plant, wf = plant_data(case), wm.wall_frame(case.wall)
    assert run.f[0] == case.task.f_d
    for k in (1, 2, 50, 400, 750):
        _, f = wm.kkt_dynamics(run.q[k], run.qd[k], run.tau[k - 1],
                               disturbance_torque(run.t[k], plant), plant.beta, plant.lengths,
                               plant.g, wf)  # fmt: skip
        assert abs(f - run.f[k]) < 1e-9 * max(1.0, abs(f))


def test_the_recorded_torque_is_the_controller_at_the_sample(run):
    for k in (0, 10, 300):
        out = control_force(run.case, run.q[k], run.qd[k], run.f[k], run.int_ef[k], run.t[k])
        np.testing.assert_allclose(out.tau, run.tau[k], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(out.s, run.s[k], rtol=1e-12, atol=1e-15)


def test_rk4_converges_with_the_substeps():
    case = WallCase()
    a = simulate_wall(replace(case, substeps=2), 0.3)
    b = simulate_wall(replace(case, substeps=4), 0.3)
    c = simulate_wall(replace(case, substeps=16), 0.3)
    err_a = np.abs(a.rp - c.rp).max()
    err_b = np.abs(b.rp - c.rp).max()
    assert err_b < 1e-9 and err_b < err_a / 8  # fourth order: 2x the steps, ~16x less error


def test_exact_model_without_disturbance_leaves_only_the_sampling_error():
    """The controller told the true masses (a box of zero width), no disturbance and no
    initial error: what is left is the error of holding the torque over T_s, micrometres and
    millinewtons, and it shrinks with T_s."""
    case = WallCase()
    exact = MassKnowledge(m_hat=tuple(case.arm.masses), delta_m=(0.0, 0.0), delta_f=(0.0, 0.0))
    quiet = Disturbance(bias=(0.0, 0.0), amp=(0.0, 0.0))
    base = replace(case, knowledge=exact, disturbance=quiet, initial_error=0.0)
    errs = []
    for Ts in (2e-3, 1e-3):
        r = simulate_wall(replace(base, Ts=Ts), 1.0)
        assert r.success
        errs.append((np.abs(r.e_p).max(), np.abs(r.e_f).max()))
    assert errs[0][0] < 3e-5 and errs[0][1] < 1e-2
    assert errs[1][0] < 0.6 * errs[0][0] and errs[1][1] < 0.6 * errs[0][1]


def test_compiled_and_plain_python_loops_agree():
    code = (
        "import numpy as np\n"
        "from dualarm.wall.params import WallCase\n"
        "from dualarm.wall.sim import simulate_wall\n"
        "r = simulate_wall(WallCase(), 0.04)\n"
        "print(repr(np.concatenate([r.rp, r.f, r.tau.ravel()]).tolist()))\n"
    )
    env = dict(os.environ, DUALARM_NO_JIT="1")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         check=True)  # fmt: skip
    plain = np.array(eval(out.stdout))  # a list of floats printed by repr
    r = simulate_wall(WallCase(), 0.04)
    compiled = np.concatenate([r.rp, r.f, r.tau.ravel()])
    np.testing.assert_allclose(compiled, plain, rtol=1e-10, atol=1e-12)


def test_a_force_gain_beyond_the_limit_stops_and_says_when_and_why():
    case = WallCase()
    r = simulate_wall(replace(case, gains=replace(case.gains, K_f=4.0)), 1.0)
    assert not r.success
    assert r.message.startswith("stopped at t = ")
    assert r.message.endswith(STOP_REASONS[r.status])
    assert "leave the wall" in r.message or "force_limit" in r.message
    assert len(r.t) < 501 and np.all(np.isfinite(r.f))


def test_leaving_the_reach_stops_the_run():
    """A path that runs past the arm's reach (hybrid law, a firm push so the contact holds)."""
    task = WallTask(r_center=0.5, r_amp=0.8, r_omega=1.0, f_d=80.0)
    r = simulate_wall(replace(WallCase(), controller="hybrid", task=task), 3.2)
    assert not r.success and "reach" in r.message, r.message
    assert 2.0 < r.t[-1] < 2.3


def test_bad_arguments_are_refused_by_name():
    with pytest.raises(TypeError, match="case must be a WallCase"):
        simulate_wall("paper", 1.0)
    with pytest.raises(ValueError, match=r"t_final must lie in \(0.0, 60.0\]"):
        simulate_wall(WallCase(), 0.0)
    far = replace(WallCase(), initial_error=5.0)
    with pytest.raises(ValueError, match="out of the arm's reach"):
        simulate_wall(far, 1.0)


def test_controller_data_carries_the_box_as_a_beta_box():
    case = WallCase()
    ctrl = controller_data(case)
    lo, hi = case.knowledge.m_range
    np.testing.assert_allclose(ctrl.beta_hat - ctrl.delta_beta, beta_of(case.arm, lo))
    np.testing.assert_allclose(ctrl.beta_hat + ctrl.delta_beta, beta_of(case.arm, hi))
    assert task_data(case).f_d == case.task.f_d


@pytest.mark.parametrize("controller", ["nominal", "hybrid"])
def test_the_baselines_run(controller):
    r = simulate_wall(replace(WallCase(), controller=controller), 1.0)
    assert r.success, r.message


def test_the_hybrid_force_loop_gives_way_where_jury_says():
    """Its sampled force map has Gamma = -K_fp and K_fi in place of G_f K_f: stable for
    |K_fp| < 1 and T_s K_fi < 2 (1 - K_fp), i.e. K_fp < 0.95 with K_fi = 50 1/s, T_s = 2 ms."""
    case = replace(WallCase(), controller="hybrid")
    limit = 1.0 - case.Ts * case.hybrid.K_fi / 2.0
    assert limit == pytest.approx(0.95)
    ok = simulate_wall(replace(case, hybrid=replace(case.hybrid, K_fp=0.94)), 1.0)
    bad = simulate_wall(replace(case, hybrid=replace(case.hybrid, K_fp=0.96)), 1.0)
    assert ok.success and not bad.success
