"""The warm-up's exercise checks accept right answers and reject the typical wrong ones."""

from __future__ import annotations

from dataclasses import replace

import pytest

from dualarm.sliding1d import (
    ModelKnowledge,
    contact_case,
    free_motion_case,
    min_boundary_layer,
    simulate_1d,
)
from dualarm.sliding1d.predictions import force_loop_gain_limit, force_run_converges
from dualarm.teaching.sliding1d_checks import (
    FORCE_SPEC,
    check_sliding1d_force_design,
    check_sliding1d_kf_limit,
    check_sliding1d_precision_design,
    check_sliding1d_reaching_time,
    design_precision_run,
    force_design_run,
)


def test_reaching_time_check():
    assert check_sliding1d_reaching_time(0.25)
    assert check_sliding1d_reaching_time(0.251)
    for wrong in (0.025, 0.5, 0.1, 0.3):
        assert not check_sliding1d_reaching_time(wrong), wrong
    assert "lambda e(0)" in check_sliding1d_reaching_time(0.025).message
    assert not check_sliding1d_reaching_time(None).answered
    assert not check_sliding1d_reaching_time("soon")


def test_kf_limit_check():
    # by hand: G = ((0.8 + 0.45) 1 + 1) / 0.05 = 45, limit 4 / (1.6 + 0.001 * 45)
    held, full = 2.5, 4.0 / (1.6 + 0.045)
    assert full == pytest.approx(2.4316, abs=1e-4)
    assert check_sliding1d_kf_limit(held, full)
    assert check_sliding1d_kf_limit(2.5, 2.432)
    for wrong, hint in (
        ((2.0 / 1.2, full), "true mass"),
        ((1.25, full), "dead-beat"),
        ((2.0, full), "m_hat = 1 kg"),
        ((held, held), "held again"),
        ((held, 4.0 / (1.6 + 45.0)), "0.001 s"),
        ((held, 4.0 / (2.4 + 0.045)), "true mass"),
        ((held, 2.367), "gives way"),
        ((held, 1.9), "Jury"),
    ):
        res = check_sliding1d_kf_limit(*wrong)
        assert not res and hint in res.message, (wrong, res.message)
    assert not check_sliding1d_kf_limit(None, None).answered
    assert not check_sliding1d_kf_limit([1, 2], full)


def test_kf_limit_check_agrees_with_the_simulated_loop():
    """95 % of the map's limit converges and 105 % does not, as the exercise says."""
    kn = ModelKnowledge(m_hat=0.8, delta_m=0.45)
    case = contact_case(8.0, knowledge=kn)
    limit = force_loop_gain_limit(case)
    for factor, converges in ((0.95, True), (1.05, False)):
        run = simulate_1d(replace(case, gains=replace(case.gains, K_f=factor * limit)), 1.0)
        assert force_run_converges(run) == converges


@pytest.mark.parametrize("lam, Delta", [(20.0, 0.04), (15.0, 0.02), (20.0, 0.01)])
def test_precision_design_accepts_designs_that_meet_the_spec(lam, Delta):
    res = check_sliding1d_precision_design((lam, Delta))
    assert res, res.message


@pytest.mark.parametrize(
    "answer, hint",
    [
        ((10.0, 0.05), "guarantees nothing"),  # the run is within 2 mm, the bound is 5 mm
        ((40.0, 0.08), "exceeds"),  # lambda beyond the limit
        ((20.0, 0.002), "chatter"),  # below twice the sampling limit
        ((20.0, 0.002), "already at its limit"),  # and lambda cannot grow
        ((15.0, 0.002), "larger lambda"),
        ((20.0, 0.0401), "2.005 mm"),  # four figures: not the spec's 2 mm
        ((5.0, 0.05), "> 2 mm"),
        ((0.0, 0.05), "> 0"),
    ],
)
def test_precision_design_rejects_typical_wrong_designs(answer, hint):
    res = check_sliding1d_precision_design(answer)
    assert not res
    assert hint in res.message


def test_precision_design_run_meets_its_bound():
    run = design_precision_run(20.0, 0.04)
    assert abs(run.e[run.t >= 1.0]).max() <= 0.04 / 20.0
    assert 2 * min_boundary_layer(free_motion_case()) < 0.01


def test_force_design_accepts_what_meets_the_spec_and_agrees_with_the_runs():
    tol, t_from = FORCE_SPEC
    for K_f in (0.8, 1.0, 1.3):
        assert check_sliding1d_force_design(K_f), K_f
        run = force_design_run(K_f)
        assert run.in_contact[1:].all() and abs(run.e_f[run.t >= t_from]).max() <= tol
    for K_f, hint in ((0.3, "slowly"), (1.75, "rings"), (1.9, "limit"), (-1.0, "> 0")):
        res = check_sliding1d_force_design(K_f)
        assert not res and hint in res.message, (K_f, res.message)
    assert not check_sliding1d_force_design(None).answered
