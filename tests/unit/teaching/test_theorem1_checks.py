"""The proof problem set on Theorem 1: each check accepts the worked answer (computed here by
hand or another way) and rejects the typical slips."""

from dataclasses import replace
from math import log, sqrt

import numpy as np
import pytest

from dualarm import paper_scenario, reaching_time_bound, simulate
from dualarm.studies.apriori import apriori_reaching_time_bound, box_inertia_bounds
from dualarm.studies.bounds import ultimate_bound
from dualarm.studies.reaching_phase import lyapunov_along
from dualarm.teaching import theorem1_checks as tc
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong

SC = replace(paper_scenario(), initial_error=(0.05, 0.0))


def _t_max(lam, eps, k_hi, V0):
    c3, c4 = 2 * lam / k_hi, eps * sqrt(2 / k_hi)
    return 2 / c3 * log(1 + c3 / c4 * sqrt(V0))


@pytest.fixture(scope="module")
def rb():
    return reaching_time_bound(SC)


def test_per_row_by_hand(rb):
    # symmetric part of the (x, theta) block: [[1000, 300], [300, 1000]], eigenvalues 700, 1300
    right = _t_max(700.0, 2.0, rb.k_hi, rb.V0)
    assert tc.per_row_t_max() == pytest.approx(right)
    assert_right(tc.check_per_row_t_max(right))
    assert_wrong(tc.check_per_row_t_max(_t_max(1000.0, 2.0, rb.k_hi, rb.V0)))  # eig of R
    assert_wrong(tc.check_per_row_t_max(_t_max(700.0, 5.0, rb.k_hi, rb.V0)))  # max eps
    assert_wrong(tc.check_per_row_t_max(_t_max(700.0, 3.0, rb.k_hi, rb.V0)))  # mean eps
    assert_wrong(tc.check_per_row_t_max(_t_max(700.0, 1.0, rb.k_hi, rb.V0)))  # the paper's eps
    assert_wrong(tc.check_per_row_t_max(rb.t_max))
    assert_right(tc.check_per_row_t_max(float(f"{right:.2g}")))  # two figures
    assert_unanswered(tc.check_per_row_t_max(None))


def test_t_max_grows_with_k_hi(rb):
    ks = np.linspace(rb.k_hi, 3 * rb.k_hi, 7)
    t = [_t_max(1000.0, 1.0, k, rb.V0) for k in ks]
    assert all(a < b for a, b in zip(t, t[1:], strict=False))
    k_box = 177.0
    right = _t_max(1000.0, 1.0, k_box, rb.V0)
    assert_right(tc.check_t_max_for_k_hi(right, k_box))
    assert_wrong(tc.check_t_max_for_k_hi(rb.t_max, k_box))
    assert_wrong(tc.check_t_max_for_k_hi(rb.t_max * k_box / rb.k_hi, k_box))
    assert_wrong(tc.check_t_max_for_k_hi(2 * right, k_box))
    # V0 at its worst over the box as well: about 1 % more, and named
    V0_box = apriori_reaching_time_bound(SC, box_inertia_bounds(SC)).V0
    box_answer = tc.check_t_max_for_k_hi(_t_max(1000.0, 1.0, k_box, V0_box), k_box)
    assert_wrong(box_answer)
    assert "worst over the box" in box_answer.message
    assert_unanswered(tc.check_t_max_for_k_hi(None, k_box))


@pytest.fixture(scope="module")
def run():
    return simulate(SC, 0.6)


def test_level_time(run):
    ub = ultimate_bound(run)
    c3 = 2 * ub.lam_R / ub.k_hi
    V_lim = ub.rho / c3
    V0 = lyapunov_along(run)[0]
    right = log((V0 - V_lim) / (2 * V_lim)) / c3
    assert_right(tc.check_level_time(right, run))
    assert_wrong(tc.check_level_time(log(V0 / (3 * V_lim)) / c3, run))  # V_lim left out
    assert_wrong(tc.check_level_time(2 * right, run))  # the sqrt(V) factor 2 / c3
    assert_wrong(tc.check_level_time(reaching_time_bound(SC).t_max, run))
    path_c3 = reaching_time_bound(SC).c3  # the path's k_r'', not the run's
    assert not np.isclose(path_c3, c3, rtol=1e-2)
    path = tc.check_level_time(log((V0 - V_lim) / (2 * V_lim)) / path_c3, run)
    assert "ultimate_bound(run).c3" in path.message
    assert_wrong(tc.check_level_time(right, "run"))
    assert_unanswered(tc.check_level_time(None, run))


def test_ball_by_hand():
    # dT = 50, eps = 10, Delta = 0.05: the parabola s 50 - 60 s^2 / 0.05 peaks at s = 1/48
    s = 50 * 0.05 / (2 * 60)
    rho_i = s * 50 - 60 * s**2 / 0.05
    radius = sqrt(135 / 1.3 * 13.3 / 1000)
    assert rho_i == pytest.approx(0.05 * 2500 / 240)
    assert_right(tc.check_ball(rho_i, radius))
    assert_wrong(tc.check_ball(0.05 * 50 / 4, radius))  # eps dropped
    assert_wrong(tc.check_ball(0.05 * 2500 / 40, radius))  # dT dropped from the denominator
    assert_wrong(tc.check_ball(0.05 * 50, radius))
    assert_wrong(tc.check_ball(rho_i, sqrt(13.3 / 1000)))  # no k ratio
    assert_wrong(tc.check_ball(rho_i, sqrt(1.3 / 135 * 13.3 / 1000)))  # ratio inverted
    assert_right(tc.check_ball(0.52, 1.18))  # to the three figures of the data
    assert_unanswered(tc.check_ball(None, None))
