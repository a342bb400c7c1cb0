"""The warm-up's predictions against independent computations: the force-loop limit against the
eigenvalues of the per-sample map and against the simulated loop, the layer bound against the
runs, and the chattering limit against the total variation of the input."""

from dataclasses import replace

import numpy as np
import pytest

from dualarm import sliding1d as s1
from dualarm.sliding1d import predictions as pr


def _with_kf(case, k):
    return replace(case, gains=replace(case.gains, K_f=k))


@pytest.mark.parametrize(
    "Ts, R, Delta, switching",
    [
        (1e-3, 0.0, 0.05, "sat"),
        (4e-3, 0.0, 0.05, "sat"),
        (2e-3, 30.0, 0.02, "sat"),
        (5e-3, 50.0, 0.05, "sgn"),
    ],
)
def test_force_limit_is_where_the_map_leaves_the_unit_circle(Ts, R, Delta, switching):
    case = replace(s1.contact_case(8.0), Ts=Ts)
    case = replace(case, gains=replace(case.gains, R=R, Delta=Delta, switching=switching))
    lo, hi = 1e-6, 2.0 / case.knowledge.m_hat + 1e-9  # beyond 2 / m_hat, |det A| = |Gamma| > 1
    for _ in range(80):  # bisection on the spectral radius of A, the eigenvalues themselves
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if s1.force_loop_1d(_with_kf(case, mid)).contraction < 1 else (lo, mid)
    assert pr.force_loop_gain_limit(case) == pytest.approx(lo, rel=1e-9)


def test_force_limit_without_integral_gain_is_two_over_m_hat():
    case = s1.contact_case(8.0)
    case = replace(case, gains=replace(case.gains, R=0.0, switching="sgn"))
    assert pr.force_loop_gain_limit(case) == pytest.approx(2.0 / case.knowledge.m_hat)


def test_simulated_loop_gives_way_at_the_limit_when_delta_m_is_zero():
    """With delta_m = 0 (and eps kept) the neglected term is gone: the loop and the map agree."""
    kn = s1.ModelKnowledge(m_hat=0.8, delta_m=0.0)
    case = s1.contact_case(8.0, knowledge=kn)
    case = replace(case, gains=replace(case.gains, eta=1.25 / 0.8))  # eps = 1.25 N as with 0.45
    limit = pr.force_loop_gain_limit(case)
    k_ok, k_bad = pr.observed_force_gain_limit(case, 0.9 * limit, 1.05 * limit, rtol=2e-3)
    assert k_bad == pytest.approx(limit, rel=5e-3)


def test_delta_m_lowers_the_observed_limit():
    case = s1.contact_case(8.0, knowledge=s1.ModelKnowledge(m_hat=0.8, delta_m=0.45))
    limit = pr.force_loop_gain_limit(case)
    k_ok, k_bad = pr.observed_force_gain_limit(case, 0.9 * limit, 1.05 * limit, rtol=2e-3)
    assert 0.9 * limit < k_bad < limit
    assert pr.force_run_converges(s1.simulate_1d(_with_kf(case, 0.95 * limit), 1.0))
    assert not pr.force_run_converges(s1.simulate_1d(_with_kf(case, 1.05 * limit), 1.0))


def test_observed_limit_refuses_a_bad_bracket():
    case = s1.contact_case(8.0)
    with pytest.raises(ValueError, match="lo"):
        pr.observed_force_gain_limit(case, 2.2, 2.5)
    with pytest.raises(ValueError, match="hi"):
        pr.observed_force_gain_limit(case, 0.3, 1.5)


@pytest.mark.parametrize("lam, Delta", [(5.0, 0.005), (5.0, 0.05), (20.0, 0.2), (10.0, 0.05)])
def test_layer_bound_holds_on_runs_and_tends_to_delta_over_lambda(lam, Delta):
    case = s1.free_motion_case()
    run = s1.simulate_1d(replace(case, gains=replace(case.gains, lam=lam, Delta=Delta)), 3.0)
    b = pr.layer_error_bound(run)
    assert b.held and b.t1 < 0.5
    assert b.excess(run, b.t1) <= 1e-9
    assert b.bound[-1] == pytest.approx(Delta / lam, rel=1e-3)
    assert np.all(b.bound[run.t < b.t1] == np.inf)


def test_layer_bound_by_hand():
    """e' = -lam e + s with s = Delta exactly: the bound is attained (a constant input)."""
    case = s1.free_motion_case()
    run = s1.simulate_1d(case, 1.0)
    b = pr.layer_error_bound(run)
    k1 = int(np.flatnonzero(run.t >= b.t1)[0])
    t = run.t[k1 + 100] - b.t1
    lam, Delta = case.gains.lam, case.gains.Delta
    by_hand = abs(run.e[k1]) * np.exp(-lam * t) + Delta / lam * (1 - np.exp(-lam * t))
    assert b.bound[k1 + 100] == pytest.approx(by_hand)


def test_layer_bound_needs_position_and_sat():
    with pytest.raises(ValueError, match="position"):
        pr.layer_error_bound(s1.simulate_1d(s1.contact_case(8.0), 0.01))
    with pytest.raises(TypeError):
        pr.layer_error_bound("run")


@pytest.mark.parametrize("eta, Ts", [(0.5, 1e-3), (0.5, 4e-3), (2.0, 1e-3), (2.0, 4e-3)])
def test_a_thin_layer_chatters_exactly_below_its_limit(eta, Ts):
    case = replace(s1.free_motion_case(), Ts=Ts)
    case = replace(case, gains=replace(case.gains, lam=5.0, eta=eta, Delta=0.005))
    tv = s1.simulate_1d(case, 1.5).total_variation(0.75)
    assert pr.layer_chatters(case) == (tv > 100.0), (s1.min_boundary_layer(case), tv)


def test_force_runs_from_rest_start_at_f0_with_each_gain_and_nothing_else_changed():
    """Each run starts at rest with the wall pressing f0 (the force of its first sample), at
    its own K_f, with the case's other values; bad gains and forces are refused by name."""
    case = s1.contact_case(8.0)
    runs = pr.force_runs_from_rest(case, (1.9, 2.1), f0=8.0, t_final=0.02)
    assert [r.case.gains.K_f for r in runs] == [1.9, 2.1]
    for r in runs:
        assert r.f[0] == pytest.approx(8.0, rel=1e-9) and r.t[-1] == pytest.approx(0.02)
        assert replace(r.case, x0=case.x0, gains=case.gains) == case
    assert np.array_equal(runs[0].t, runs[1].t)
    for bad, name in ((dict(K_f=()), "K_f"), (dict(K_f=(1.0, -1.0)), "K_f"),
                      (dict(f0=-1.0), "f0"), (dict(t_final=0.0), "t_final")):  # fmt: skip
        kw = dict(K_f=(1.0,), f0=8.0, t_final=0.02) | bad
        with pytest.raises(ValueError, match=name):
            pr.force_runs_from_rest(case, **kw)
