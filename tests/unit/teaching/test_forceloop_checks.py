"""The sampled force loop: the checks accept right answers (worked out here another way) and reject
typical wrong ones; the checks that simulate are confirmed against a direct simulation."""

from dataclasses import replace

import numpy as np
import pytest

from dualarm import paper_scenario, simulate
from dualarm.studies.forceloop import force_loop
from dualarm.teaching import forceloop_checks as fl
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


@pytest.fixture(scope="module")
def start_eigs():
    """Eigenvalues of S_hat at the start pose, sorted (real for the paper's scenario)."""
    sc, q = fl.start_pose()
    lam = np.linalg.eigvals(force_loop(sc, q).S_hat)
    assert np.allclose(lam.imag, 0.0)
    return np.sort(lam.real)


def test_kf_limit():

    sc, q = fl.start_pose()
    lam = np.linalg.eigvals(force_loop(sc, q).S_hat).real
    assert fl.check_kf_limit(2 / lam.max())  # real eigenvalues here: 2 / lambda_max
    assert not fl.check_kf_limit(1 / lam.max())
    assert not fl.check_kf_limit(lam.max() / 2)
    assert not fl.check_kf_limit(0.02)
    assert not fl.check_kf_limit(None).answered


def test_sampled_limit_does_not_depend_on_Ts(start_eigs):
    k1, k2 = fl.sampled_force_gain_limit(1e-3), fl.sampled_force_gain_limit(2e-3)
    assert k1 == pytest.approx(k2, rel=1e-12)
    assert k2 <= 2.0 / start_eigs[-1] * (1 + 1e-9)


def test_check_force_gain_for_sampling(start_eigs):
    k = 2.0 / start_eigs[-1]  # the start pose holds the path minimum
    assert fl.sampled_force_gain_limit() == pytest.approx(k, rel=1e-2)
    assert_right(fl.check_force_gain_for_sampling(k, 0.75 * k))
    assert_wrong(fl.check_force_gain_for_sampling(k / 2.0, 0.75 * k))  # limit scaled with Ts
    assert_wrong(fl.check_force_gain_for_sampling(k, k))  # the prediction itself: diverges
    assert_wrong(fl.check_force_gain_for_sampling(k, 0.02))  # the paper's: too timid
    assert_unanswered(fl.check_force_gain_for_sampling(None, None))
    # the checker's verdicts match direct simulations at Ts = 2 ms
    sc = replace(paper_scenario(), Ts=2e-3)
    runs = [simulate(replace(sc, gains=replace(sc.gains, Kf=(f * k,) * 4)), 2.0) for f in (0.75, 1)]
    assert runs[0].success and not runs[1].success


def test_fastest_force_gain_is_the_balanced_gain(start_eigs):
    lo, hi = start_eigs[0], start_eigs[-1]
    k, rho = fl.fastest_force_gain()
    assert k == pytest.approx(2.0 / (lo + hi), rel=1e-4)
    assert rho == pytest.approx((hi - lo) / (hi + lo), abs=1e-6)


def test_check_fastest_force_gain(start_eigs):
    lo, hi = start_eigs[0], start_eigs[-1]
    assert_right(fl.check_fastest_force_gain(2.0 / (lo + hi), (hi - lo) / (hi + lo)))
    assert_wrong(fl.check_fastest_force_gain(1.0 / hi, 1.0 - lo / hi))
    assert_wrong(fl.check_fastest_force_gain(2.0 / hi, 1.0))
    assert_wrong(fl.check_fastest_force_gain(1.0 / lo, 0.0))
    assert_wrong(fl.check_fastest_force_gain(2.0 / (lo + hi), 0.5))
    k, rho = 2.0 / (lo + hi), (hi - lo) / (hi + lo)
    assert_right(fl.check_fastest_force_gain(float(f"{k:.2g}"), round(rho, 2)))  # as rounded
    assert_unanswered(fl.check_fastest_force_gain(None, None))


def test_delayed_limits_by_hand(start_eigs):
    hi = start_eigs[-1]
    # z^2 - z + k lambda = 0 has both roots inside the unit circle iff 0 < k lambda < 1
    assert fl.delayed_force_gain_limit() == pytest.approx(1.0 / hi, rel=1e-6)
    # z^2 = 1 - k lambda: inside iff |1 - k lambda| < 1, the undelayed 2 / lambda_max
    assert fl.delayed_force_gain_limit(delayed="both") == pytest.approx(2.0 / hi, rel=1e-6)
    # z^2 + k lambda z - 1 = 0: the roots multiply to -1, never both inside
    assert fl.delayed_force_gain_limit(delayed="feedthrough") == 0.0
    with pytest.raises(ValueError, match="delayed"):
        fl.delayed_force_gain_limit(delayed="sensor")


def test_delayed_recursions_by_iteration(start_eigs):
    """The limits against iterating the recursions themselves on the eigenvalue lambda_max."""
    lam = start_eigs[-1]

    def decays(k, delayed, n=4000):
        e_old, e = 1.0, 1.0
        for _ in range(n):
            e_B = e_old if delayed in ("both", "feedthrough") else e
            e_E = e_old if delayed in ("both", "error") else e
            e_old, e = e, e_B - k * lam * e_E
        return abs(e) < 1e-3

    for delayed, limit in (("both", 2.0 / lam), ("error", 1.0 / lam)):
        assert decays(0.98 * limit, delayed) and not decays(1.02 * limit, delayed)
    assert not decays(0.5 / lam, "feedthrough")


def test_check_delayed_force_limits(start_eigs):
    hi = start_eigs[-1]
    assert_right(fl.check_delayed_force_limits(2.0 / hi, 1.0 / hi))
    swapped = fl.check_delayed_force_limits(1.0 / hi, 2.0 / hi)
    assert_wrong(swapped)
    assert "Swapped" in swapped.message
    assert_wrong(fl.check_delayed_force_limits(1.0 / hi, 1.0 / hi))  # both taken as e_f only
    assert_wrong(fl.check_delayed_force_limits(2.0 / hi, 2.0 / hi))  # the undelayed limit
    assert_wrong(fl.check_delayed_force_limits(2.0 / hi, 0.25 / hi))  # non-oscillatory bound
    assert_wrong(fl.check_delayed_force_limits(2.0 / hi, 0.5 / hi))
    assert_wrong(fl.check_delayed_force_limits("no", 1.0 / hi))
    assert_unanswered(fl.check_delayed_force_limits(None, None))


def test_delayed_retune_by_hand(start_eigs):
    lo, hi = start_eigs[0], start_eigs[-1]
    # real roots of z^2 - z + k lambda need k lambda <= 1/4; the slowest root is
    # (1 + sqrt(1 - 4 k lambda_min)) / 2
    k = 0.25 / hi
    slowest = (1 + np.sqrt(1 - 4 * k * lo)) / 2
    assert np.max(np.abs(fl.delayed_error_roots(k))) == pytest.approx(slowest, rel=1e-9)
    assert slowest <= fl.DELAYED_CONTRACTION_SPEC
    assert_right(fl.check_delayed_retune(k))
    assert_right(fl.check_delayed_retune(0.22 / hi))
    assert_wrong(fl.check_delayed_retune(0.02))  # the paper's: the fast modes oscillate
    assert_wrong(fl.check_delayed_retune(1.0 / hi))  # the limit itself
    assert_wrong(fl.check_delayed_retune(0.1 / hi))  # real roots, but too slow
    assert_wrong(fl.check_delayed_retune(-1.0))
    assert_unanswered(fl.check_delayed_retune(None))


def test_slow_mode_decay_by_hand():
    sc, q = fl.start_pose()
    rho = force_loop(sc, q).contraction
    n = int(np.ceil(np.log(0.01) / np.log(rho)))
    assert rho**n <= 0.01 < rho ** (n - 1)
    assert_right(fl.check_slow_mode_decay(n))
    assert_wrong(fl.check_slow_mode_decay(n * sc.Ts))  # seconds
    assert_wrong(fl.check_slow_mode_decay(-1 / np.log(rho)))  # the time constant
    assert_wrong(fl.check_slow_mode_decay(n / 2))
    assert_right(fl.check_slow_mode_decay(np.log(0.01) / np.log(round(rho, 3))))  # rho rounded
    assert_right(fl.check_slow_mode_decay(np.log(0.01) / (rho - 1)))  # ln rho ~ rho - 1
    assert_unanswered(fl.check_slow_mode_decay(None))
