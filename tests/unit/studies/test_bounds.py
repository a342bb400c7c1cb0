"""Properties 4 and 7 and the reaching-time bound (26)-(28) against simulation and theory."""

import math
import warnings
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from dualarm import paper_scenario, reaching_time_bound, simulate
from dualarm.model.closed_chain import chain_dynamics
from dualarm.model.reduced import reduced_dynamics
from dualarm.studies.bounds import (
    inertia_bounds,
    measured_reaching_time,
    path_configurations,
    reaching_envelope,
)
from tests.unit.fuzzing import FUZZ, PAPER, arg, check_call

SC = replace(paper_scenario(), initial_error=(0.05, 0.0))


@pytest.fixture(scope="module")
def reaching_run():
    return simulate(SC, 1.5)


def test_property4_upper_bound_as_printed_is_not_an_upper_bound():
    """Erratum 7 of the ledger: max(k_1'', k_2'') leaves out alpha A_i^T M_0 A_i."""
    b = inertia_bounds(SC)
    assert b.kq_hi > 2.0 * b.kq_hi_paper
    assert b.kq_lo >= b.kq_lo_paper  # the lower bound of Property 4 is valid


def test_bounds_hold_on_visited_states(reaching_run):
    """k_r' <= eig(H) <= k_r'' at the simulated states, for the valid routes."""
    b = inertia_bounds(SC)
    system = SC.system
    lam = np.array(
        [
            np.linalg.eigvalsh(
                reduced_dynamics(q, np.zeros(6), system.beta, system.lengths, system.geom)[0]
            )[[0, -1]]
            for q in reaching_run.q[::25]
        ]
    )
    for method in ("property7",):
        lo, hi = b.kr(method)
        assert lam[:, 0].min() >= lo and lam[:, 1].max() <= hi
    lo, hi = b.kr("path")  # path bounds: grid over the path; visited states stay near it
    assert lam[:, 0].min() >= 0.98 * lo and lam[:, 1].max() <= 1.02 * hi
    lam_M = np.array(
        [
            np.linalg.eigvalsh(
                chain_dynamics(q, np.zeros(6), system.beta, system.lengths, system.geom)[0]
            )[[0, -1]]
            for q in path_configurations(SC)
        ]
    )
    assert lam_M[:, 0].min() == pytest.approx(b.kq_lo) and lam_M[:, 1].max() == pytest.approx(
        b.kq_hi
    )


def test_t_max_solves_the_comparison_equation():
    """(26) is the zero of the solution of d sqrt(V)/dt = -(c3/2) sqrt(V) - c4/2 ((31)-(32))."""
    rb = reaching_time_bound(SC)
    sol = solve_ivp(
        lambda t, w: [-0.5 * rb.c3 * w[0] - 0.5 * rb.c4],
        (0, 10),
        [np.sqrt(rb.V0)],
        events=lambda t, w: w[0],
        rtol=1e-12,
        atol=1e-14,
    )
    assert sol.t_events[0][0] == pytest.approx(rb.t_max, rel=1e-8)


def test_reaching_time_below_t_max(reaching_run):
    t_reach = measured_reaching_time(reaching_run)
    for method in ("path", "property7"):
        rb = reaching_time_bound(SC, method)
        assert 0.0 < t_reach < rb.t_max, (method, t_reach, rb.t_max)


def test_norm_s_below_corrected_envelope(reaching_run):
    r = reaching_run
    t_reach = measured_reaching_time(r)
    rb = reaching_time_bound(SC)
    phase = r.t <= t_reach
    assert phase.sum() > 10
    assert np.all(np.linalg.norm(r.s[phase], axis=1) <= reaching_envelope(r.t[phase], rb))


def test_envelope_as_printed_fails_at_t0():
    """Erratum 6 of the ledger: with sqrt(2/k_r'') the bound (28) is below ||s(0)|| already."""
    rb = reaching_time_bound(SC)
    assert np.linalg.norm(rb.s0) > reaching_envelope(0.0, rb, printed=True)
    assert np.linalg.norm(rb.s0) <= reaching_envelope(0.0, rb)


def test_reaching_bound_fields_and_monotonicity():
    rb = reaching_time_bound(SC)
    assert rb.c3 == pytest.approx(2 * 1000.0 / rb.k_hi)
    assert rb.c4 == pytest.approx(1.0 * np.sqrt(2 / rb.k_hi))
    assert rb.V0 > 0 and rb.k_lo < rb.k_hi
    faster = replace(SC, gains=replace(SC.gains, eps=10.0))
    assert reaching_time_bound(faster).t_max < rb.t_max  # Remark 1
    zero = reaching_time_bound(paper_scenario())
    assert zero.V0 == 0.0 and zero.t_max == 0.0


def test_bad_method():
    with pytest.raises(ValueError, match="method"):
        reaching_time_bound(SC, "guess")


def test_controller_inputs_rebuild_the_torque_the_controller_applied():
    """The inputs switching_amplitude_along rebuilds from the samples give back tau[k] through
    the law (33) itself, so its delta T is the one the controller used."""
    from dualarm.control.vsc import vsc_torque
    from dualarm.sim.loop import controller_data
    from dualarm.studies.bounds import controller_inputs, switching_amplitude_along

    run = simulate(SC, 0.05)
    ctrl = controller_data(SC)
    for k in (0, 7, len(run.t) - 1):
        tau, s = vsc_torque(*controller_inputs(run, k), ctrl)
        assert np.allclose(tau, run.tau[k], rtol=1e-9, atol=1e-9)
        assert np.allclose(s, run.s[k], atol=1e-12)
    dT = switching_amplitude_along(run)
    assert dT.shape == (len(run.t), 6) and np.all(dT > 0)


def test_sat_law_dissipation_inequality():
    """-s^T R s - sum s_i (dT_i + eps) sat(s_i / Delta_i) + s^T w <= -lambda_min(R)||s||^2 + rho
    for every |w_i| <= dT_i: the inequality :func:`ultimate_bound` rests on."""
    rng = np.random.default_rng(3)
    R = np.diag([2000.0, 2000, 2000, 2000, 1000, 1000])
    lam = 1000.0
    eps = 1.0
    Delta = np.array([0.03, 0.03, 0.03, 0.05, 0.05, 0.03])
    for _ in range(2000):
        dT = rng.uniform(0, 500, 6)
        s = rng.normal(size=6) * rng.choice([1e-3, 1e-2, 1e-1, 1.0])
        w = dT * rng.uniform(-1, 1, 6)
        flip = rng.random(6) < 0.5
        w[flip] = (dT * np.sign(s))[flip]  # the worst error, where it opposes the law
        w = np.clip(w, -dT, dT)
        sat = np.clip(s / Delta, -1, 1)
        lhs = -s @ R @ s - np.sum(s * (dT + eps) * sat) + s @ w
        rho = np.sum(Delta * dT**2 / (4 * (dT + eps)))
        assert lhs <= -lam * (s @ s) + rho + 1e-9
    # and it is tight: at s_i = Delta_i dT_i / (2 (dT_i + eps)), w = dT, R -> 0 it is an equality
    dT = np.full(6, 100.0)
    s = Delta * dT / (2 * (dT + eps))
    lhs = -np.sum(s * (dT + eps) * s / Delta) + s @ dT
    assert lhs == pytest.approx(np.sum(Delta * dT**2 / (4 * (dT + eps))))


def test_ultimate_bound_holds_on_the_paper_run_and_exceeds_the_box():
    from dualarm.studies.bounds import ultimate_bound

    sc = paper_scenario()
    run = simulate(sc, 3.0)
    ub = ultimate_bound(run)
    late = run.t >= 1.0
    assert np.linalg.norm(run.s[late], axis=1).max() <= ub.radius
    assert ub.radius > ub.box_radius  # the provable ball is coarser than the box
    assert np.allclose(ub.motion_precision, ub.radius / sc.gains.Kp_vector)
    with pytest.raises(ValueError, match="stride"):
        ultimate_bound(run, stride=0)


def test_scaled_bound_is_unit_dependent_but_invariant_under_uniform_scaling():
    from dualarm.studies.bounds import scaled_reaching_time_bound

    qs = path_configurations(SC, n=15)
    rb = reaching_time_bound(SC, qs=qs)
    one = scaled_reaching_time_bound(SC, np.ones(6), qs)
    three = scaled_reaching_time_bound(SC, np.full(6, 3.0), qs)
    assert one.t_max == pytest.approx(rb.t_max) and one.V0 == pytest.approx(rb.V0)
    assert three.t_max == pytest.approx(rb.t_max)
    cm = scaled_reaching_time_bound(SC, np.array([100, 100, 1, 100, 100, 1.0]), qs)
    assert cm.V0 == pytest.approx(rb.V0)  # V is the same number in any units
    assert cm.t_max > 10 * rb.t_max
    with pytest.raises(ValueError, match="w must be"):
        scaled_reaching_time_bound(SC, np.zeros(6))


def test_inertia_bounds_cache_returns_what_a_fresh_computation_gives():
    """The kept results (keyed by the plant and the configurations) equal a computation from
    scratch, a changed plant is computed anew, and a caller's edit does not reach the cache."""
    from dualarm.studies import bounds

    qs = bounds.path_configurations(SC)[::7]
    first = inertia_bounds(SC, qs)
    first.k_arm_lo[:] = -1.0  # a caller's edit
    again = inertia_bounds(SC, qs)
    bounds.INERTIA_CACHE.clear()
    fresh = inertia_bounds(SC, qs)  # computed anew
    assert again == replace(fresh, k_arm_lo=again.k_arm_lo, k_arm_hi=again.k_arm_hi)
    np.testing.assert_array_equal(again.k_arm_lo, fresh.k_arm_lo)
    np.testing.assert_array_equal(again.k_arm_hi, fresh.k_arm_hi)
    system = SC.system
    heavier = replace(SC, system=replace(system, obj=replace(system.obj, m0=2.0 * system.obj.m0)))
    assert inertia_bounds(heavier, qs).kq_hi != again.kq_hi
    assert len(bounds.INERTIA_CACHE) <= bounds.INERTIA_CACHE_SIZE


# Fuzzing (tests/unit/fuzzing.py): valid or junk arguments, a clear error or a finite result.


@given(
    scenario=arg(st.just(PAPER)),
    method=arg(st.sampled_from(["path", "property7", "paper"])),
    qs=arg(st.one_of(st.none(), st.just(None))),
)
@settings(FUZZ, max_examples=25)
def test_reaching_time_bound(**kwargs):
    out = check_call(reaching_time_bound, **kwargs)
    if out is not None:
        assert math.isfinite(out.t_max) and out.t_max >= 0.0


@given(q=st.lists(st.lists(st.floats(-4.0, 4.0), min_size=6, max_size=6), min_size=1, max_size=3))
@settings(FUZZ, max_examples=25)
def test_reaching_time_bound_at_any_configuration(q):
    out = check_call(reaching_time_bound, scenario=(PAPER, False), qs=(q, False))
    if out is not None:
        assert math.isfinite(out.t_max) and out.t_max >= 0.0


def test_a_singular_configuration_is_refused_by_name():
    """At q = 0 (each arm stretched along the x axis) the closed chain is singular: J_q loses
    rank and H of (19) is not defined. Both functions say so, naming qs, without a numpy
    warning or a ZeroDivisionError."""
    qs = np.zeros((1, 6))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="^qs: .*singular"):
            inertia_bounds(PAPER, qs)
        for method in ("path", "property7", "paper"):
            with pytest.raises(ValueError, match="^qs: .*singular"):
                reaching_time_bound(PAPER, method, qs)
