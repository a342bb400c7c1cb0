"""The exercise checks of the discrete-time sliding-mode chapter accept the worked answers and
reject the typical wrong ones, each with its hint."""

from __future__ import annotations

import inspect

import pytest

from dualarm.teaching import discrete_checks as dc
from dualarm.teaching.exercises import CheckResult

CHECKERS = [name for name in dc.__all__ if name.startswith("check_")]


@pytest.mark.parametrize("name", CHECKERS)
def test_no_answer_and_a_malformed_one_give_a_check_result(name):
    check = getattr(dc, name)
    n = len(inspect.signature(check).parameters)
    unanswered = check(*[None] * n)
    assert isinstance(unanswered, CheckResult) and not unanswered.answered and not unanswered
    malformed = check(*["soon"] * n)
    assert isinstance(malformed, CheckResult) and malformed.answered and not malformed


def test_two_cycle_amplitude():
    kT, qT = 2e-3, 0.2  # kappa T_s and q T_s of the exercise, worked by hand
    assert dc.check_two_cycle_amplitude(kT / (2 - qT))
    for wrong, hint in (
        (kT / 2, "q = 0"),
        (kT / (1 - qT), "crosses"),
        (kT, "invariant band"),
        (kT / (2 + qT), "sign slip"),
        (2 * kT / (2 - qT), "peak-to-peak"),
        (0.5, "not it"),
    ):
        res = dc.check_two_cycle_amplitude(wrong)
        assert not res and hint in res.message, (wrong, res.message)


def test_integrator_kf_limit():
    m, T, G = 0.8, 2e-3, (1.25 + 1.0) / 0.05  # m_hat, T_s, (eps + D_bar) / Delta
    assert dc.check_integrator_kf_limit(4 / (2 * m + T * G))
    for wrong, hint in (
        (2 / m, "Gamma alone"),
        (2 / (m + T * G), "factor 2"),
        (4 / (2 * m - T * G), "sign slip"),
        (4 / (2 * m + 1e-3 * G), "h = 2 ms"),
        (2 / (0.8 + 0.45), "sgn"),
        (1.0, "Jury"),
    ):
        res = dc.check_integrator_kf_limit(wrong)
        assert not res and hint in res.message, (wrong, res.message)


def test_sgn_force_cycle():
    k0, m, dm, K = 2.3, 1.0, 0.3, 1.0  # eps + D_bar = 1.3 + 1
    A, lim = k0 / (2 - (m + dm) * K), 2 / (m + dm)
    assert dc.check_sgn_force_cycle(A, lim)
    for (a, k), hint in (
        ((k0 / (2 - m * K), lim), "grows with the measured force"),
        ((k0 / 2, lim), "Gamma"),
        ((2 * A, lim), "peak-to-peak"),
        ((A, 2 / m), "linear map"),
        ((A, 1.0), "denominator"),
    ):
        res = dc.check_sgn_force_cycle(a, k)
        assert not res and hint in res.message, (a, k, res.message)


def test_sampled_force_design_accepts_designs_that_meet_the_spec():
    res = dc.check_sampled_force_design(2e-3, 0.03)  # the worked answer
    assert res, res.message
    assert dc.check_sampled_force_design(2.5e-3, 0.03)


@pytest.mark.parametrize(
    "Ts, k, hint",
    [
        (2e-3, 0.02, "1 / K_f"),  # the paper's K_f: the f_n error is about 0.32 N
        (2e-3, 0.8 * 0.0543, "Gamma alone"),  # 0.8 x the limit of Gamma: no margin
        (1e-3, 0.03, "budget"),  # too fast a controller
        (4e-3, 0.028, "motion rows"),  # (M) allows it, the loop does not
        (2e-3, 0.037, "limit of the map (M) itself"),  # 1.25 k = 0.046 > (M)'s 0.0435
        (2e-3, -0.01, "> 0"),
        (2.0, 0.03, "seconds"),
    ],
)
def test_sampled_force_design_rejects_typical_wrong_designs(Ts, k, hint):
    res = dc.check_sampled_force_design(Ts, k)
    assert not res
    assert hint in res.message, res.message
