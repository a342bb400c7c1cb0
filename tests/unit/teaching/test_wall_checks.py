"""The transfer chapter's checks: the design check accepts designs that meet the specification
and rejects the typical wrong ones, each for the part of the specification it fails; the other
checks accept the worked answers (computed here another way) and reject typical slips."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dualarm.teaching import wall_checks as wc
from dualarm.wall import analysis as an
from dualarm.wall import model as wm
from dualarm.wall.cases import design_case
from dualarm.wall.params import WallCase, WallGains
from dualarm.wall.sim import simulate_wall
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong

BOX = (0.9, 0.6)  # 30 % of m_hat = (3, 2) kg
GOOD = WallGains(K_f=0.8, K_p=20.0, R=(200.0, 50.0), eps=1.0, Delta=(0.05, 0.03))


@pytest.mark.parametrize(
    "gains",
    [GOOD, WallGains(K_f=1.2, K_p=25.0, R=(0.0, 50.0), eps=1.0, Delta=(0.05, 0.04))],
    ids=["worked", "another"],
)
def test_designs_that_meet_the_specification_are_accepted(gains):
    assert_right(wc.check_wall_design(gains, BOX))


@pytest.mark.parametrize(
    "gains, box, part",
    [
        # a gain beyond the sampled force loop's limit 2 / S_hat
        (WallGains(K_f=3.5, R=(200.0, 50.0), Delta=(0.05, 0.03)), BOX, "force-loop limit 2/S_hat"),
        # inside 2 / S_hat but beyond the limit with the layer's integral feedback
        (WallGains(K_f=2.5, R=(200.0, 50.0), Delta=(0.05, 0.03)), BOX, "limit with the boundary"),
        # Delta_p / K_p = 1 mm bought with a layer too thin for h
        (WallGains(K_f=0.8, K_p=5.0, R=(200.0, 50.0), Delta=(0.05, 0.005)), BOX,
         "Delta_p = 0.005 m/s is too thin for h"),
        # a thin force layer
        (WallGains(K_f=0.8, R=(200.0, 50.0), Delta=(0.0005, 0.03)), BOX,
         "Delta_f = 0.0005 m/s is too thin for h"),
        # a box of 20 %: misses the true masses the specification allows
        (GOOD, (0.6, 0.4), "box misses the true mass"),
        # precision not guaranteed by the layer, although the runs stay within 2 mm
        (WallGains(K_f=0.8, K_p=10.0, R=(200.0, 50.0), Delta=(0.05, 0.03)), BOX,
         "precision is not guaranteed"),
        # the library's defaults: sound on paper, but the force loop is too slow
        (WallGains(), BOX, "the force error after 0.5 s reaches"),
        (WallGains(K_f=0.8, R=(200.0, 50.0), switching="sgn"), BOX, "use the boundary layer"),
        # no reaching term in the motion row: R_p = 0 and eps = 0, although the runs pass
        (WallGains(K_f=0.8, K_p=20.0, R=(200.0, 0.0), eps=0.0, Delta=(0.05, 0.03)), BOX,
         "nothing proves that s reaches"),
    ],
    ids=["kf-limit", "kf-layer", "thin-delta-p", "thin-delta-f", "box", "precision", "defaults",
         "sgn", "no-reaching-term"],
)  # fmt: skip
def test_typical_wrong_designs_are_rejected_for_the_part_they_fail(gains, box, part):
    res = wc.check_wall_design(gains, box)
    assert_wrong(res)
    assert part in res.message, res.message


def test_rejections_agree_with_the_simulation():
    """The design rejected for its thin motion layer does chatter: its torque varies far more
    than the accepted design's, and it misses the force tolerance."""
    bad = wc.evaluate_wall_design(WallGains(K_f=0.8, K_p=5.0, R=(200.0, 50.0),
                                            Delta=(0.05, 0.005)), BOX)  # fmt: skip
    good = wc.evaluate_wall_design(GOOD, BOX)
    tv_bad = max(r.total_variation(0.5).sum() for r in bad.runs)
    tv_good = max(r.total_variation(0.5).sum() for r in good.runs)
    assert tv_bad > 10 * tv_good
    assert np.nanmax(bad.errors[:, 0]) > wc.WALL_SPEC.force_tol
    # the box that misses: the runs meet the tolerances, the proof does not hold
    missed = wc.evaluate_wall_design(GOOD, (0.6, 0.4))
    assert np.nanmax(missed.errors[:, 1]) < wc.WALL_SPEC.track_tol
    assert len(missed.failures) == 1


def test_design_check_refuses_malformed_answers():
    assert_unanswered(wc.check_wall_design(None, None))
    assert_wrong(wc.check_wall_design("fast", BOX))
    assert_wrong(wc.check_wall_design(GOOD, (3.0, 0.1)))  # delta_m >= m_hat
    assert "not valid" in wc.check_wall_design(GOOD, (3.0, 0.1)).message
    assert_wrong(wc.check_wall_design(GOOD, (0.9,)))


def test_spec_masses_are_the_corners_of_thirty_percent():
    m = wc.spec_masses()
    assert sorted(map(tuple, np.round(m, 12))) == [(2.1, 1.4), (2.1, 2.6), (3.9, 1.4), (3.9, 2.6)]
    case = design_case(GOOD, BOX, masses=(3.9, 1.4))
    assert simulate_wall(case, 0.1).success


def test_selection_matrix_check():
    phi = math.radians(30.0)
    t = np.array([math.cos(phi), math.sin(phi)])
    assert_right(wc.check_wall_selection(np.outer(t, t)))
    assert_right(wc.check_wall_selection([[0.75, 0.43], [0.43, 0.25]]))  # two decimals
    assert_wrong(wc.check_wall_selection([[0.75, 0.42], [0.42, 0.25]]))
    assert_wrong(wc.check_wall_selection(np.eye(2) - np.outer(t, t)))
    assert "n n^T" in wc.check_wall_selection(np.eye(2) - np.outer(t, t)).message
    assert "wall frame" in wc.check_wall_selection(np.diag([0.0, 1.0])).message
    assert_wrong(wc.check_wall_selection(np.eye(2)))
    assert_unanswered(wc.check_wall_selection(None))


def test_force_limit_check_against_the_reduced_inertia():
    """The worked answer 2 / S with S = H_ff - H_fp^2 / H_pp (the check uses the KKT matrix)."""
    case = WallCase()
    q0 = an.workspace_configurations(WallCase(initial_error=0.0), n=2)[0]
    H = wm.reduced_dynamics(q0, np.zeros(2), case.arm.beta, case.arm.lengths, case.arm.g,
                            wm.wall_frame(case.wall))[0]  # fmt: skip
    S = H[0, 0] - H[0, 1] ** 2 / H[1, 1]
    assert_right(wc.check_wall_force_limit(2 / S))
    assert "dead-beat" in wc.check_wall_force_limit(1 / S).message
    assert "coupling" in wc.check_wall_force_limit(2 / H[0, 0]).message
    # the chapter's printed 2 / S_hat: the controller's estimate, the worst pose of the path
    estimate = an.force_loop(case, masses="true").kf_limit
    assert not math.isclose(estimate, 2 / S, rel_tol=0.01)
    assert "estimate m_hat" in wc.check_wall_force_limit(estimate).message
    assert_wrong(wc.check_wall_force_limit(0.3))
    assert_unanswered(wc.check_wall_force_limit(None))


def test_motion_gain_limit_check():
    case = WallCase()
    H = an.motion_loop(case).H_pp_min
    assert_right(wc.check_wall_motion_gain_limit(2 * H / case.Ts))
    assert_wrong(wc.check_wall_motion_gain_limit(H / case.Ts))
    assert_wrong(wc.check_wall_motion_gain_limit(2 * an.inertia_bounds(case).k_lo / case.Ts))
    assert_unanswered(wc.check_wall_motion_gain_limit(None))


def test_mass_gain_check_against_the_regressor():
    """The worked answer from the reduced regressor and B (the check uses beta_of instead);
    the typical slips: delta T itself, the disturbance left out, J_q^{-1} for J_q^{-T}."""
    from dualarm.wall.control import reduced_regressor
    from dualarm.wall.params import mass_to_beta_matrix

    case = WallCase()
    kn, arm = case.knowledge, case.arm
    q, _ = wm.manifold_state(arm, case.wall, -0.1)
    zero = np.zeros(2)
    Yr, JiT = reduced_regressor(q, zero, zero, zero, arm.lengths, arm.g, wm.wall_frame(case.wall))
    B, dm, df = mass_to_beta_matrix(arm), np.array(kn.delta_m), np.array(kn.delta_f)
    right = np.abs(Yr @ B) @ dm + np.abs(JiT) @ df
    loose = np.abs(Yr) @ (B @ dm) + np.abs(JiT) @ df
    assert loose[0] > 1.1 * right[0] and loose[1] == pytest.approx(right[1])
    assert_right(wc.check_wall_mass_gain(right))
    assert "multiply Y_r by Q" in wc.check_wall_mass_gain(loose).message
    assert "disturbance is missing" in wc.check_wall_mass_gain(right - np.abs(JiT) @ df).message
    transposed = np.abs(Yr @ B) @ dm + np.abs(JiT.T) @ df
    assert "not J_q^{-1}" in wc.check_wall_mass_gain(transposed).message
    assert_wrong(wc.check_wall_mass_gain(2 * right))
    assert_unanswered(wc.check_wall_mass_gain(None))
