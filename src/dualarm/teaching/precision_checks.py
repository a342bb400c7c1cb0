"""Self-checks for the exercises on the precision of the boundary layer and the errors of a run."""

from __future__ import annotations

from dataclasses import replace
from math import isclose, log

import numpy as np

from dualarm.control.gains import Gains
from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.teaching.exercises import CheckResult, as_float, no_answer

__all__ = [
    "check_box_precision",
    "check_settling_time",
    "PRECISION_SPEC",
    "KP_MAX",
    "check_precision_design",
    "check_contact_force_error",
]


def check_box_precision(precision_mm, kp_for_1mm) -> CheckResult:
    """The box precision Delta_x / K_p,x in mm for the paper's gains, and the
    K_p,x (1/s) that gives 1 mm with the same layer. Tolerance 1 % relative."""
    p = as_float(precision_mm, "a number: the precision in mm")
    if isinstance(p, CheckResult):
        return p
    k = as_float(kp_for_1mm, "a number: K_p,x in 1/s")
    if isinstance(k, CheckResult):
        return k

    gains = Gains()
    expected_p = gains.precision_band[0] * 1e3
    expected_k = gains.Delta_vector[4] / 1e-3
    # 2 %: the chapter's own 3.3 mm (two figures) is right
    if isclose(p, expected_p / 1e3, rel_tol=2e-2):
        return CheckResult(False, "That is in metres: the question asks for millimetres.")
    if not isclose(p, expected_p, rel_tol=2e-2):
        return CheckResult(
            False, f"{p:.4g} mm is not Delta_x / K_p,x (Delta_x = 0.05, K_p,x = 15 1/s)."
        )
    if not isclose(k, expected_k, rel_tol=1e-2):
        return CheckResult(
            False,
            f"The precision is right; K_p,x = {k:.4g} 1/s is not: solve Delta_x / K_p,x = 1 mm.",
        )
    return CheckResult(True, f"{expected_p:.2f} mm, and K_p,x = {expected_k:.0f} 1/s for 1 mm.")


def check_settling_time(answer, t1: float = 0.05) -> CheckResult:
    """The time (s) after which the initial error's term e^{-K_p,x (t - t1)} of the
    precision bound has decayed below 1 %, when the layer is reached at ``t1`` (s), for the
    paper's K_p,x: t = t1 + ln(100) / K_p,x. Tolerance 1 % relative."""
    t = as_float(answer, "a number: the time in s")
    if isinstance(t, CheckResult):
        return t

    kp = float(Gains().Kp_vector[0])
    expected = t1 + log(100.0) / kp
    if isclose(t, expected, rel_tol=1e-2):
        return CheckResult(True, f"t = {t1:g} + ln(100)/{kp:g} = {expected:.3f} s.")
    if isclose(t, log(100.0) / kp, rel_tol=1e-2):
        return CheckResult(False, f"That is the time after t1: the clock starts at t1 = {t1:g} s.")
    if isclose(t, t1 + log(10.0) / kp, rel_tol=1e-2):
        return CheckResult(False, "That is 10 %: 1 % needs K_p (t - t1) > ln 100.")
    return CheckResult(
        False, f"{t:.4g} s is not it: solve exp(-K_p,x (t - t1)) = 0.01 with K_p,x = {kp:g} 1/s."
    )


#: m, the box precision asked for, and the |e_x| a run must achieve after the transient.
PRECISION_SPEC = 1.5e-3


#: 1/s, the largest K_p,x the exercise allows.
KP_MAX = 30.0


def check_precision_design(Delta_x, Kp_x) -> CheckResult:
    """Delta_x and K_p,x (1/s) with K_p,x <= 30 1/s whose box precision Delta_x / K_p,x is at most
    1.5 mm, confirmed by a 1.5 s simulation: max |e_x| after 1 s <= 1.5 mm. (The box precision
    holds if s stays in the box |s_i| <= Delta_i, which is observed, not proven.)"""
    if Delta_x is None or Kp_x is None:
        return no_answer("two numbers: Delta_x (the layer of s_x, m/s) and K_p,x (1/s)")
    d = as_float(Delta_x, "a number: Delta_x")
    if isinstance(d, CheckResult):
        return d
    k = as_float(Kp_x, "a number: K_p,x in 1/s")
    if isinstance(k, CheckResult):
        return k
    if d <= 0.0 or k <= 0.0:
        return CheckResult(False, "Delta_x and K_p,x must both be positive.")
    if k > KP_MAX:
        return CheckResult(
            False,
            f"K_p,x = {k:g} 1/s exceeds the allowed {KP_MAX:g} 1/s: reach the precision with "
            "the layer instead.",
        )
    precision = d / k
    if precision > PRECISION_SPEC * (1 + 1e-9):
        unit = " (Delta_x is in m/s, not mm/s)" if precision > 100 * PRECISION_SPEC else ""
        return CheckResult(
            False,
            f"Box precision Delta_x / K_p,x = {precision * 1e3:.3g} mm > 1.5 mm{unit}.",
        )

    sc = paper_scenario()
    Delta = np.asarray(sc.gains.Delta_vector, dtype=float)
    Delta[4] = d
    gains = replace(sc.gains, Delta=tuple(Delta), Kp=(k, float(sc.gains.Kp_vector[1])))
    run = simulate(replace(sc, gains=gains), 1.5)
    if not run.success:
        return CheckResult(False, f"The simulated run stops: {run.message}.")
    e = run.summary(t_after=1.0).e_x
    if e > PRECISION_SPEC:
        return CheckResult(
            False,
            f"Box precision {precision * 1e3:.2f} mm, but the run reaches {e * 1e3:.2f} mm "
            "between 1 and 1.5 s.",
        )
    return CheckResult(
        True,
        f"Box precision {precision * 1e3:.2f} mm (observed to hold, not proven); the "
        f"simulated max |e_x| between 1 and 1.5 s is "
        f"{e * 1e3:.2f} mm.",
    )


def check_contact_force_error(answer, result) -> CheckResult:
    """Max |f_n - f_nd| (N) after the start-up transient (t >= 1 s) of a run.
    Tolerance 2 % relative (two figures are right)."""
    e = as_float(answer, "a number: the largest contact-force error in N")
    if isinstance(e, CheckResult):
        return e
    expected = result.summary(t_after=1.0).fn_error
    whole = result.summary(t_after=0.0).fn_error
    smallest = float(np.abs(result.f_des[:, 3]).min())
    if isclose(e, expected, rel_tol=2e-2):
        return CheckResult(
            True, f"{expected:.3f} N, {expected / smallest:.1%} of the smallest |f_nd|."
        )
    if isclose(-e, expected, rel_tol=2e-2):
        return CheckResult(False, "The largest error in size: take the absolute value first.")
    if isclose(e / 1e3, expected, rel_tol=2e-2):
        return CheckResult(False, "That is in mN: the question asks for newtons.")
    if isclose(e, whole, rel_tol=2e-2):
        return CheckResult(
            False,
            "That includes the start-up transient of the sampled force loop; take t >= 1 s only.",
        )
    return CheckResult(False, f"{e:.4g} N is not it: use result.e_f[:, 3] on result.t >= 1.")
