"""Self-checks for the exercises of the chapter "Tools from nonlinear control".

Each exercise is a proof with a number at its end; ``check_*`` takes the reader's number,
works out the right one with :mod:`dualarm.sliding1d.nonlinear_tools` and returns a
:class:`~dualarm.teaching.exercises.CheckResult`; a typical wrong number gets a hint that says
what it most likely missed. They never raise on a malformed answer.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from dualarm.sliding1d import ModelKnowledge, SlidingGains, free_motion_case
from dualarm.sliding1d.nonlinear_tools import cart_slider_inertia, lyapunov_reaching_bound
from dualarm.teaching.exercises import CheckResult, as_float

__all__ = [
    "check_precision_time",
    "check_lyapunov_settling_time",
    "check_filippov_weight",
    "check_unmatched_offset",
    "check_ultimate_radius",
]


def _close(a: float, b: float, rtol: float = 0.02) -> bool:
    return math.isclose(a, b, rel_tol=rtol, abs_tol=1e-12)


def _hint(a: float, wrong: dict[str, float], default: str, rtol: float = 0.02) -> CheckResult:
    for message, value in wrong.items():
        if _close(a, value, rtol):
            return CheckResult(False, message)
    return CheckResult(False, default)


def check_precision_time(answer) -> CheckResult:
    """Exercise: lam = 10 1/s, Delta = 0.05 m/s, |e| = 3 cm when the layer is entered; how long
    until the comparison bound guarantees |e| <= 1.5 Delta / lam? Right: ln(10) / lam = 0.230 s."""
    a = as_float(answer, "a time in seconds")
    if isinstance(a, CheckResult):
        return a
    lam, Delta, e1 = 10.0, 0.05, 0.03
    target = 1.5 * Delta / lam
    right = math.log((e1 - Delta / lam) / (target - Delta / lam)) / lam
    if _close(a, right):
        return CheckResult(
            True,
            f"exp(-lam t)(|e| - Delta/lam) + Delta/lam = 1.5 Delta/lam gives t = {right:.3f} s.",
        )
    return _hint(
        a,
        {
            "That is when exp(-lam t)|e| alone falls to 1.5 Delta/lam: the bound also has the "
            "term (Delta/lam)(1 - exp(-lam t)).": math.log(e1 / target) / lam,
            "That is when exp(-lam t)|e| reaches Delta/lam; the bound itself never gets below "
            "Delta/lam, the question asks for 1.5 Delta/lam.": math.log(e1 * lam / Delta) / lam,
            "Use lam = 10 1/s: the error decays at the rate lam.": math.log(10.0),
        },
        f"{a:g} s is not it. Solve exp(-lam t)(|e| - Delta/lam) + Delta/lam = 1.5 Delta/lam.",
    )


def _settling_case():
    return replace(
        free_motion_case(),
        knowledge=ModelKnowledge(m_hat=1.0, delta_m=0.3, D_bar=1.0),
        gains=SlidingGains(lam=10.0, eta=1.0, R=2.0, switching="sgn"),
        x0=-0.05,
        v0=0.0,
    )


def check_lyapunov_settling_time(answer) -> CheckResult:
    """Exercise: the bound T of V' <= -a V - c sqrt(V) for the mass with m_hat = 1 kg,
    delta_m = 0.3 kg, R = 2 N s/m, eta = 1 m/s^2, lam = 10 1/s, at rest 5 cm behind x_d.
    Right: (m_max / R) ln(1 + R |s(0)| / eps) = 0.371 s."""
    a = as_float(answer, "a time in seconds")
    if isinstance(a, CheckResult):
        return a
    right = lyapunov_reaching_bound(_settling_case())
    m_max, R, s0 = 1.3, 2.0, 0.5
    if _close(a, right):
        return CheckResult(
            True,
            f"c3 = 2R/m_max, c4 = eps sqrt(2/m_max), V0 = m_max s(0)^2/2 give t_max = "
            f"{right:.3f} s.",
        )
    return _hint(
        a,
        {
            "That is 2 sqrt(V0)/c4, the bound without the linear term: with R > 0 the term "
            "-c3 V shortens it.": s0 / 1.0,
            "Use the largest mass of the box, m_max = m_hat + delta_m = 1.3 kg: the bound must "
            "hold for every mass the law is robust to.": (1.0 / R) * math.log1p(R * s0 / 1.0),
            "The factor is 2/c3 with c3 = 2R/m_max, i.e. m_max/R, not 2 m_max/R.": 2.0
            * (m_max / R)
            * math.log1p(R * s0 / m_max),
            "With c3 = 2R/m_max the bound is (2/c3) ln(...), not (1/c3) ln(...).": 0.5
            * (m_max / R)
            * math.log1p(R * s0 / m_max),
        },
        f"{a:g} s is not it. Write c3 = 2R/m_max, c4 = eps sqrt(2/m_max) and V0 = m_max s0^2/2.",
    )


def check_filippov_weight(answer) -> CheckResult:
    """Exercise: u_hat = 1.2 N, K_s = 2 N, u_eq = 0.4 N on the surface; Filippov's weight psi of
    the side s > 0 (where u = u_hat - K_s). Right: (u_hat + K_s - u_eq) / (2 K_s) = 0.7."""
    a = as_float(answer, "a weight between 0 and 1")
    if isinstance(a, CheckResult):
        return a
    u_hat, K_s, u_eq = 1.2, 2.0, 0.4
    right = (u_hat + K_s - u_eq) / (2 * K_s)
    if _close(a, right):
        return CheckResult(
            True, f"psi (u_hat - K_s) + (1 - psi)(u_hat + K_s) = u_eq gives psi = {right:g}."
        )
    return _hint(
        a,
        {
            "That is the weight of the other side, s < 0, where u = u_hat + K_s.": 1 - right,
            "psi weighs the two values u_hat - K_s and u_hat + K_s, so it lies in [0, 1]: solve "
            "psi (u_hat - K_s) + (1 - psi)(u_hat + K_s) = u_eq.": (u_eq - u_hat) / (2 * K_s),
            "The two values differ by 2 K_s, not K_s.": (u_hat - u_eq) / K_s,
        },
        f"{a:g} is not it. Solve psi (u_hat - K_s) + (1 - psi)(u_hat + K_s) = u_eq for psi.",
    )


def check_unmatched_offset(answer) -> CheckResult:
    """Exercise: the belt moves at v_b = 4 mm/s, lam = 20 1/s; the error e on s = 0 settles at?
    Right: v_b / lam = 0.2 mm = 2e-4 m (positive)."""
    a = as_float(answer, "an error in metres")
    if isinstance(a, CheckResult):
        return a
    v_b, lam = 0.004, 20.0
    right = v_b / lam
    if _close(a, right):
        return CheckResult(True, f"On s = 0, e' = -lam e + v_b, so e -> v_b/lam = {right:g} m.")
    if a == 0.0:
        return CheckResult(
            False,
            "The sliding mode rejects only matched disturbances; v_b enters x' = v + v_b, which "
            "the input does not reach: on s = 0, e' = -lam e + v_b.",
        )
    return _hint(
        a,
        {
            "Mind the sign: e' = -lam e + v_b settles where lam e = v_b.": -right,
            "Answer in metres: 0.2 mm is 2e-4 m.": right * 1e3,
            "The offset is v_b / lam, not v_b lam.": v_b * lam,
            "The error settles at v_b / lam; v_b is a speed.": v_b,
        },
        f"{a:g} m is not it. Write e' on s = 0, with x' = v + v_b.",
    )


def check_ultimate_radius(answer) -> CheckResult:
    """Exercise: H of a cart of 2 kg carrying a slider of 0.5 kg, V' < 0 wherever
    ||s|| >= nu = 0.05 m/s; the radius of the ball that ||s|| ends up in. Right:
    sqrt(k''/k') 0.05 = 0.131 m/s."""
    a = as_float(answer, "a radius in m/s")
    if isinstance(a, CheckResult):
        return a
    lo, hi = np.linalg.eigvalsh(cart_slider_inertia(2.0, 0.5))
    nu = 0.05
    right = math.sqrt(hi / lo) * nu
    if _close(a, right):
        return CheckResult(
            True, f"k' = {lo:.3f} kg, k'' = {hi:.3f} kg: sqrt(k''/k') nu = {right:.3f} m/s."
        )
    return _hint(
        a,
        {
            "The radius is nu times the square root of k''/k': V <= k'' nu^2/2 on the ball, and "
            "k' ||s||^2/2 <= V.": hi / lo * nu,
            "V decreases only outside the ball of radius nu; the smallest level set of V that "
            "contains that ball reaches further out, to sqrt(k''/k') nu.": nu,
            "The ratio is k''/k' (largest over smallest), not its inverse.": math.sqrt(lo / hi)
            * nu,
        },
        f"{a:g} m/s is not it. Compare k' ||s||^2/2 <= V with V <= k'' nu^2/2.",
    )
