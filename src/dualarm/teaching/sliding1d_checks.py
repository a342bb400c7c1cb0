"""Self-checks for the exercises of the sliding-mode warm-up (one degree of freedom).

Each ``check_*`` takes the reader's answer, works out the right one with
:mod:`dualarm.sliding1d` (by simulation where the exercise asks for a design) and returns a
:class:`~dualarm.teaching.exercises.CheckResult`; a typical wrong answer gets a hint that says
what it most likely missed. They never raise on a malformed answer.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from dualarm.sliding1d import (
    ModelKnowledge,
    contact_case,
    force_loop_1d,
    free_motion_case,
    guaranteed_precision,
    min_boundary_layer,
    reaching_time_bound_1d,
    simulate_1d,
)
from dualarm.sliding1d.predictions import force_loop_gain_limit
from dualarm.teaching.exercises import CheckResult, as_float, as_vector, no_answer

__all__ = [
    "PRECISION_SPEC_1D",
    "LAM_MAX",
    "design_precision_run",
    "check_sliding1d_reaching_time",
    "check_sliding1d_kf_limit",
    "check_sliding1d_precision_design",
    "FORCE_SPEC",
    "force_design_run",
    "check_sliding1d_force_design",
]

#: The tracking specification of the design exercise: |e| <= 2 mm after 1 s [m].
PRECISION_SPEC_1D = 2.0e-3
#: The largest lambda the design may use [1/s] (a bandwidth limit of the actuator).
LAM_MAX = 20.0


def _close(a: float, b: float, rtol: float = 0.02) -> bool:
    return math.isclose(a, b, rel_tol=rtol, abs_tol=1e-12)


def check_sliding1d_reaching_time(answer) -> CheckResult:
    """Exercise: the bound on the reaching time with lam = 10 1/s, eta = 2 m/s^2, R = 0, from
    5 cm behind x_d at rest. Right: |s(0)| / eta = lam |e(0)| / eta = 0.25 s (2 %)."""
    a = as_float(answer, "a time in seconds")
    if isinstance(a, CheckResult):
        return a
    lam, eta, e0 = 10.0, 2.0, 0.05
    right = reaching_time_bound_1d(lam * e0, eta)
    if _close(a, right):
        return CheckResult(True, f"t_r <= |s(0)| / eta = {lam * e0:g} / {eta:g} = {right:g} s.")
    if _close(a, e0 / eta):
        return CheckResult(False, "s(0) is not e(0): with e'(0) = 0, s(0) = lambda e(0).")
    if _close(a, lam * e0 / 1.0):
        return CheckResult(False, "Use the eta of the exercise (2 m/s^2), not the default 1.")
    if _close(a, 1.0 / lam):
        return CheckResult(
            False,
            "1 / lambda is the time constant on the surface; the question asks how long "
            "it takes to reach the surface.",
        )
    return CheckResult(False, f"{a:g} s is not the bound. Integrate d|s|/dt <= -eta from s(0).")


def check_sliding1d_kf_limit(k_held, k_map) -> CheckResult:
    """Exercise: the K_f limits of the sampled force loop when the controller believes
    m_hat = 0.8 kg, delta_m = 0.45 kg (true mass 1.2 kg), the chapter's contact case otherwise.

    ``k_held``: the limit of the "+ B f" recursion with s_f held, 2 / m_hat = 2.5 1/kg;
    ``k_map``: the limit of the (e_f, int e_f) map, 4 / (2 m_hat + T_s G) with
    G = R + (eps + D_bar) / Delta (:func:`dualarm.sliding1d.predictions.force_loop_gain_limit`),
    2.432 1/kg. Tolerance 0.5 % each.
    """
    if k_held is None or k_map is None:
        return no_answer("two gains in 1/kg: the limit with s_f held, and that of the map")
    a = as_float(k_held, "a gain K_f in 1/kg (the limit with s_f held)")
    if isinstance(a, CheckResult):
        return a
    b = as_float(k_map, "a gain K_f in 1/kg (the limit of the (e_f, int e_f) map)")
    if isinstance(b, CheckResult):
        return b
    case = contact_case(8.0, knowledge=ModelKnowledge(m_hat=0.8, delta_m=0.45))
    held, full = force_loop_1d(case).kf_limit, force_loop_gain_limit(case)
    m_true, m_hat = case.plant.m, case.knowledge.m_hat
    if not _close(a, held, 5e-3):
        if _close(a, 2.0 / m_true, 5e-3) or _close(a, 4.0 / (2 * m_true), 5e-3):
            why = (
                "The true mass does not enter Gamma: the loop gain comes from the controller's "
                "own m_hat K_f, through '+ B f'."
            )
        elif _close(a, 1.0 / m_hat, 5e-3):
            why = "1 / m_hat makes Gamma = 0 (dead-beat); the limit is |Gamma| = 1."
        elif _close(a, 2.0, 5e-3):
            why = "2 1/kg is the limit for m_hat = 1 kg; here m_hat = 0.8 kg."
        else:
            why = f"{a:g} 1/kg is not it. Write Gamma = 1 - m_hat K_f and ask |Gamma| < 1."
        return CheckResult(False, why)
    if not _close(b, full, 5e-3):
        G = (4.0 / full - 2.0 * m_hat) / case.Ts  # full = 4 / (2 m_hat + T_s G)
        if _close(b, held, 5e-3):
            why = (
                "That is the limit with s_f held again: the integral adds T_s G K_f to the "
                "trace of the map, and 1 + det A > |tr A| is the condition it tightens."
            )
        elif _close(b, 4.0 / (2.0 * m_hat + 1e3 * case.Ts * G), 5e-3):
            why = "T_s is 0.001 s, not 1 (ms)."
        elif _close(b, 4.0 / (2.0 * m_true + case.Ts * G), 5e-3):
            why = "The true mass does not enter the map either: m_hat does."
        elif 0.95 * full < b < full:
            why = (
                f"{b:.4g} is about where the simulated loop gives way; the question asks for "
                "the limit of the map, which leaves out the delta_m |a_r| part of k."
            )
        else:
            why = (
                f"{b:.4g} 1/kg is not it. det A = Gamma, tr A = Gamma + 1 - T_s G K_f with "
                f"G = (eps + D_bar) / Delta = {G:.4g}; apply Jury's test."
            )
        return CheckResult(False, why)
    return CheckResult(
        True,
        f"K_f < 2 / m_hat = {held:g} 1/kg with s_f held (neither m nor T_s enters), and "
        f"K_f < 4 / (2 m_hat + T_s G) = {full:.4g} 1/kg with the integral, which T_s does enter.",
    )


def design_precision_run(lam: float, Delta: float):
    """The simulation that checks a design (lam, Delta): the chapter's free-motion case (mass
    and disturbance errors) tracking x_d(t) = 0.02 sin(3 t) m for 2.5 s."""
    case = free_motion_case()
    case = replace(
        case,
        gains=replace(case.gains, lam=lam, Delta=Delta),
        task=replace(case.task, x_d_amp=0.02, x_d_freq=3.0),
    )
    return simulate_1d(case, 2.5)


def check_sliding1d_precision_design(answer) -> CheckResult:
    """Exercise: choose (lam, Delta) so that |e| <= 2 mm after 1 s, with lam <= 20 1/s and a
    boundary layer at least twice the sampling limit :func:`min_boundary_layer` (a smooth
    input). Any pair that meets the three is right; confirmed by simulation."""
    a = as_vector(answer, 2, "a pair (lam, Delta) in (1/s, m/s)")
    if isinstance(a, CheckResult):
        return a
    lam, Delta = float(a[0]), float(a[1])
    if lam <= 0 or Delta <= 0:
        return CheckResult(False, "lambda and Delta must both be > 0.")
    if lam > LAM_MAX:
        return CheckResult(False, f"lambda = {lam:g} 1/s exceeds the limit {LAM_MAX:g} 1/s.")
    case = free_motion_case()
    d_min = min_boundary_layer(case)
    if Delta < 2 * d_min:
        instead = (
            "Use a larger lambda instead."
            if lam < LAM_MAX
            else f"lambda is already at its limit {LAM_MAX:g} 1/s: keep Delta above it."
        )
        return CheckResult(
            False,
            f"Delta = {Delta:g} m/s is thinner than twice the sampling limit, 2 x {d_min:.3g} = "
            f"{2 * d_min:.3g} m/s: the sampled input would chatter. {instead}",
        )
    gains = replace(case.gains, lam=lam, Delta=Delta)
    bound = guaranteed_precision(gains)
    run = design_precision_run(lam, Delta)
    e_max = float(np.abs(run.e[run.t >= 1.0]).max())
    if bound > PRECISION_SPEC_1D:
        if e_max <= PRECISION_SPEC_1D:
            return CheckResult(
                False,
                f"The run happens to stay within 2 mm (max |e| = {e_max * 1e3:.3g} mm), "
                f"but Delta / lambda = {bound * 1e3:.4g} mm guarantees nothing below that: "
                "another disturbance in the bounds could use the whole layer.",
            )
        return CheckResult(
            False, f"Delta / lambda = {bound * 1e3:.3g} mm > 2 mm (max |e| = {e_max * 1e3:.3g} mm)."
        )
    if e_max > PRECISION_SPEC_1D:
        return CheckResult(False, f"The run misses the spec: max |e| = {e_max * 1e3:.3g} mm.")
    return CheckResult(
        True,
        f"Delta / lambda = {bound * 1e3:.3g} mm <= 2 mm, lambda <= {LAM_MAX:g} 1/s, Delta >= "
        f"2 x {d_min:.3g} m/s; simulated max |e| after 1 s = {e_max * 1e3:.3g} mm.",
    )


#: The force specification of the force-design exercise: |f - f_d| <= 0.1 N for t >= 0.1 s [N, s].
FORCE_SPEC = (0.1, 0.1)


def force_design_run(K_f: float):
    """The run that checks a force design: the chapter's contact case from rest on the wall with
    8 N, T_s = 4 ms, K_f as given, 1 s."""
    case = replace(contact_case(8.0), Ts=4e-3)
    return simulate_1d(replace(case, gains=replace(case.gains, K_f=K_f)), 1.0)


def check_sliding1d_force_design(answer) -> CheckResult:
    """Exercise: a K_f (1/kg) with which the force loop at T_s = 4 ms, from f(0) = 8 N, keeps
    contact throughout and |f - f_d| <= 0.1 N from t = 0.1 s on; confirmed by simulation. Any
    K_f that meets the specification is right."""
    k = as_float(answer, "a gain K_f in 1/kg")
    if isinstance(k, CheckResult):
        return k
    if k <= 0.0:
        return CheckResult(False, "K_f must be > 0: s_f = K_f int e_f.")
    case = replace(contact_case(8.0), Ts=4e-3)
    limit = force_loop_gain_limit(case)
    if k >= limit:
        return CheckResult(
            False,
            f"K_f = {k:g} is past the limit {limit:.3g} 1/kg of the (e_f, int e_f) map at 4 ms "
            "(2 / m_hat = 2 lowered by the integral): the loop cannot converge.",
        )
    run = force_design_run(k)
    tol, t_from = FORCE_SPEC
    if not run.in_contact[1:].all():
        return CheckResult(
            False, f"With K_f = {k:g} the mass leaves the wall: too close to the limit."
        )
    err = float(np.abs(run.e_f[run.t >= t_from]).max())
    if err > tol:
        slow = k < 1.0 / case.knowledge.m_hat
        why = (
            "a small K_f rejects the changing disturbance slowly: the error it leaves is about "
            "max |d'| / (G K_f), through the layer's integral, so raise K_f"
            if slow
            else "the loop rings: the map's slowest mode is close to the unit circle"
        )
        return CheckResult(
            False, f"max |f - f_d| after {t_from:g} s is {err:.3g} N > {tol:g} N: {why}."
        )
    return CheckResult(
        True,
        f"K_f = {k:g}: in contact throughout, max |f - f_d| after {t_from:g} s = {err:.3g} N "
        f"(the map's limit at 4 ms is {limit:.3g} 1/kg).",
    )
