"""Self-checks for the exercises of the chapter on discrete-time sliding mode.

Three derivations (the two-sample cycle of Gao's reaching law, the K_f limit of the sampled
force map with its integrator, the force cycle of the sgn law) are checked against the library's
closed forms for the exercise's numbers, with a hint for each typical slip; the design (a
sampling period and a K_f that meet a force-error band with a gain margin) is checked by
simulating the paper's loop. Each returns a :class:`~dualarm.teaching.exercises.CheckResult`
and never raises on a malformed answer.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.sliding1d import ModelKnowledge, contact_case
from dualarm.sliding1d.discrete import (
    ReachingLaw,
    force_kf_limit_1d,
    layer_gain_1d,
    sgn_force_amplitude_1d,
    sgn_force_kf_limit_1d,
    two_cycle,
)
from dualarm.studies.forceloop import force_loop
from dualarm.studies.quasisliding import sampled_kf_limit, start_state
from dualarm.teaching.exercises import CheckResult, as_float, misconception, no_answer

__all__ = [
    "CYCLE_LAW",
    "cycle_exercise_law",
    "check_two_cycle_amplitude",
    "kf_limit_exercise_case",
    "check_integrator_kf_limit",
    "sgn_exercise_case",
    "check_sgn_force_cycle",
    "FORCE_BAND",
    "TS_MIN",
    "GAIN_MARGIN",
    "design_runs",
    "check_sampled_force_design",
]

#: (q [1/s], kappa [m/s^2], h [s]) of the two-cycle exercise.
CYCLE_LAW = (200.0, 2.0, 1e-3)


# The tolerance of this module's checks: 0.5 % relative (and 1e-15 absolute, for zeros).
_CLOSE_RTOL, _CLOSE_ATOL = 5e-3, 1e-15


def _close(a: float, b: float, rtol: float = _CLOSE_RTOL) -> bool:
    return math.isclose(a, b, rel_tol=rtol, abs_tol=_CLOSE_ATOL)


def cycle_exercise_law() -> ReachingLaw:
    """The reaching law (G) of the two-cycle exercise: q = 200 1/s, kappa = 2, h = 1 ms."""
    q, kappa, Ts = CYCLE_LAW
    return ReachingLaw(q=q, kappa=kappa, Ts=Ts)


def check_two_cycle_amplitude(answer) -> CheckResult:
    """Exercise: the half-amplitude of the two-sample cycle of (G) without perturbation, for
    :data:`CYCLE_LAW`. Right: kappa h / (2 - q h) (0.5 %)."""
    a = as_float(answer, "a number: the half-amplitude of s in the cycle")
    if isinstance(a, CheckResult):
        return a
    law = cycle_exercise_law()
    right = two_cycle(law).half_amplitude
    kT, qT = law.kT, law.qT
    if _close(a, right):
        return CheckResult(
            True,
            f"kappa h / (2 - q h) = {kT:g} / {2 - qT:g} = {right:.4g}: the cycle "
            f"attracts at the rate 1 - q h = {1 - qT:g} per step.",
        )
    wrongs = (
        (kT / 2.0, "kappa h / 2 is the cycle for q = 0; the proportional part shrinks it"),
        (
            kT / (1.0 - qT),
            "kappa h / (1 - q h) is the band inside which every step crosses "
            "the surface, not the cycle",
        ),
        (kT, "kappa h is the invariant band, an upper bound; the cycle lies inside it"),
        (kT / (2.0 + qT), "a sign slip: write s_- = (1 - q h) s_+ - kappa h with s_- = -s_+"),
        (2.0 * right, "that is the peak-to-peak; the question asks for the half-amplitude"),
    )
    why = misconception(a, right, wrongs, rel_tol=_CLOSE_RTOL, abs_tol=_CLOSE_ATOL)
    if why is not None:
        return CheckResult(False, f"{why}.")
    return CheckResult(
        False, f"{a:.4g} is not it: look for s_+ = -s_- with s_- = (1 - q h) s_+ - kappa h."
    )


def kf_limit_exercise_case():
    """The 1-D force case of the K_f-limit exercise: m_hat = 0.8 kg, delta_m = 0.45 kg,
    D_bar = 1 N, h = 2 ms, the boundary layer Delta = 0.05 (G = K_s0 / Delta = 45 N s/m)."""
    return contact_case(knowledge=ModelKnowledge(m_hat=0.8, delta_m=0.45), Ts=2e-3)


def check_integrator_kf_limit(answer) -> CheckResult:
    """Exercise: the exact K_f limit of the sampled 1-D force map with its integrator for
    :func:`kf_limit_exercise_case`. Right: 4 / (2 m_hat + h G) (0.5 %)."""
    a = as_float(answer, "a gain K_f in 1/kg")
    if isinstance(a, CheckResult):
        return a
    case = kf_limit_exercise_case()
    right = force_kf_limit_1d(case)
    m, T, G = case.knowledge.m_hat, case.Ts, layer_gain_1d(case)
    if _close(a, right):
        return CheckResult(
            True,
            f"4 / (2 m_hat + h G) = 4 / ({2 * m:g} + {T * G:g}) = {right:.4g} 1/kg, "
            f"below 2 / m_hat = {2 / m:g}: the p(-1) > 0 condition binds.",
        )
    wrongs = (
        (
            2.0 / m,
            "2 / m_hat is the limit of Gamma alone; the integrator adds h G K_f to "
            "the trace of the map",
        ),
        (2.0 / (m + T * G), "close: check p(-1) = 2 (1 + Gamma) - h G K_f again (a factor 2)"),
        (4.0 / (2.0 * m - T * G), "a sign slip in p(-1)"),
        (4.0 / (2.0 * m + 1e-3 * G), "use the exercise's h = 2 ms"),
        (
            sgn_force_kf_limit_1d(case),
            "2 / (m_hat + delta_m) is the limit of the sgn law's "
            "force cycle; the question is about the linear map of the sat law",
        ),
    )
    why = misconception(a, right, wrongs, rel_tol=_CLOSE_RTOL, abs_tol=_CLOSE_ATOL)
    if why is not None:
        return CheckResult(False, f"{why}.")
    return CheckResult(
        False,
        f"{a:.4g} 1/kg is not it: write the characteristic polynomial of the 2 x 2 map "
        "and apply the Jury conditions.",
    )


def sgn_exercise_case():
    """The 1-D force case of the sgn-cycle exercise: the chapter's contact case (m_hat = 1 kg,
    delta_m = 0.3 kg, K_s0 = 2.3 N), the ideal sgn law, R = 0, K_f = 1 1/kg."""
    case = contact_case()
    return replace(case, gains=replace(case.gains, switching="sgn", K_f=1.0))


def check_sgn_force_cycle(amplitude, kf_limit) -> CheckResult:
    """Exercise: the half-amplitude of the force error in the sgn law's two-sample cycle [N]
    and the K_f beyond which the cycle grows without bound [1/kg], for
    :func:`sgn_exercise_case`. Right: K_s0 / (2 - (m_hat + delta_m) K_f) and
    2 / (m_hat + delta_m) (0.5 %)."""
    if amplitude is None or kf_limit is None:
        return no_answer("two numbers: the half-amplitude A (N) and the limit of K_f (1/kg)")
    A = as_float(amplitude, "a number: the half-amplitude of the force error (N)")
    if isinstance(A, CheckResult):
        return A
    K = as_float(kf_limit, "a number: the limit of K_f (1/kg)")
    if isinstance(K, CheckResult):
        return K
    case = sgn_exercise_case()
    kn, Kf = case.knowledge, case.gains.K_f
    right_A, right_K = sgn_force_amplitude_1d(case), sgn_force_kf_limit_1d(case)
    k0 = right_A * (2.0 - (kn.m_hat + kn.delta_m) * Kf)
    if not _close(A, right_A):
        wrongs = (
            (
                k0 / (2.0 - kn.m_hat * Kf),
                "the switching gain grows with the measured force "
                "error: K_s = K_s0 + delta_m K_f |e_f| (the delta_m |a_r| of the law)",
            ),
            (k0 / 2.0, "K_s0 / 2 leaves out Gamma = 1 - m_hat K_f: e_{n+1} = Gamma e_n - K_s sgn"),
            (2.0 * right_A, "that is the peak-to-peak; the question asks for the half-amplitude"),
        )
        why = misconception(A, right_A, wrongs, rel_tol=_CLOSE_RTOL, abs_tol=_CLOSE_ATOL)
        if why is not None:
            return CheckResult(False, f"{why}.")
        return CheckResult(False, f"A = {A:.4g} N is not it: set e_a = -A, e_b = +A in the cycle.")
    if not _close(K, right_K):
        if _close(K, 2.0 / kn.m_hat):
            return CheckResult(
                False,
                "A is right. 2 / m_hat is the linear map's limit; where does the "
                "denominator of A vanish?",
            )
        return CheckResult(False, f"A is right; {K:.4g} is not where its denominator vanishes.")
    return CheckResult(
        True,
        f"A = {right_A:.4g} N for every h, and it grows without bound as K_f -> "
        f"2 / (m_hat + delta_m) = {right_K:.4g} 1/kg, below the 2 / m_hat of the linear map.",
    )


#: The force-error band of the design exercise: |e_f,i| <= 0.25 (N, N m) for t >= 1 s.
FORCE_BAND = 0.25
#: The shortest control period the design may use [s] (the processor budget): h >= 2 ms.
TS_MIN = 2e-3
#: The gain margin of the design: the loop must still converge with K_f scaled by 1.25.
GAIN_MARGIN = 1.25


def design_runs(Ts: float, k: float):
    """The two simulations that check a design (h, K_f = k_f I) of the paper's loop: 8 s with
    the design, and 3 s with k scaled by :data:`GAIN_MARGIN`."""
    sc = paper_scenario()
    sc = replace(sc, Ts=Ts, gains=replace(sc.gains, Kf=(k,) * 4))
    margin = replace(sc, gains=replace(sc.gains, Kf=(GAIN_MARGIN * k,) * 4))
    return simulate(sc, 8.0), simulate(margin, 3.0)


def check_sampled_force_design(Ts, k) -> CheckResult:
    """Exercise: a control period h >= 2 ms and K_f = k_f I for the paper's loop such that every
    force error stays within 0.25 (N, N m) after 1 s, and the loop still converges with
    1.25 k (a gain margin). Any design that meets the three is right; confirmed by simulation.
    """
    if Ts is None or k is None:
        return no_answer("two numbers: h (s) and k_f of K_f = k_f I (1/kg)")
    T = as_float(Ts, "a number: the control period h (s)")
    if isinstance(T, CheckResult):
        return T
    kk = as_float(k, "a number: k_f of K_f = k_f I (1/kg)")
    if isinstance(kk, CheckResult):
        return kk
    if kk <= 0.0:
        return CheckResult(False, "k must be > 0.")
    if not 0.0 < T <= 0.01:
        return CheckResult(False, f"h = {T:g} s: give the period in seconds, in (0, 0.01].")
    if T < TS_MIN * (1 - 1e-9):
        return CheckResult(
            False,
            f"h = {T * 1e3:g} ms is faster than the budget allows (h >= "
            f"{TS_MIN * 1e3:g} ms). A faster loop would make the design easy; that is the point.",
        )
    sc = replace(paper_scenario(), Ts=T)
    gamma_only = force_loop(sc, start_state(sc).q).kf_limit
    run, margin = design_runs(T, kk)
    if not run.success:
        return CheckResult(False, f"The loop diverges with k = {kk:.4g}: {run.message}.")
    k_map = sampled_kf_limit(start_state(sc))
    if not margin.success:
        if _close(kk, 0.8 * gamma_only, 0.02):
            hint = (
                "0.8 x the limit of Gamma alone ignores the integrator, whose term h G_f lowers "
                "the limit as h grows (sampled_kf_limit)"
            )
        elif GAIN_MARGIN * kk >= k_map:
            hint = (
                f"{GAIN_MARGIN:g} k is beyond the limit of the map (M) itself, {k_map:.4g} "
                "1/kg at this h (sampled_kf_limit): keep k below it divided by the margin"
            )
        else:
            hint = (
                "the map (M) leaves out the motion rows; at long h check the limit in the "
                "loop itself (observed_kf_limit)"
            )
        return CheckResult(
            False,
            f"No gain margin: with {GAIN_MARGIN:g} k = {GAIN_MARGIN * kk:.4g} the loop "
            f"diverges ({margin.message}). {hint[0].upper() + hint[1:]}.",
        )
    err = np.abs(run.e_f[run.t >= 1.0]).max(axis=0)
    if err.max() > FORCE_BAND:
        names = ("f_int,x", "f_int,y", "m_int,z", "f_n")
        worst = int(np.argmax(err))
        return CheckResult(
            False,
            f"max |{names[worst]} error| after 1 s = {err[worst]:.3g} > {FORCE_BAND:g}: "
            "the band scales like 1 / K_f (e_f = s_f' / K_f); a larger k, within the margin.",
        )
    return CheckResult(
        True,
        f"h = {T * 1e3:g} ms, k_f = {kk:.4g}: max |e_f| after 1 s = {err.max():.3g} <= "
        f"{FORCE_BAND:g}, and {GAIN_MARGIN:g} k still converges (the map (M) puts the limit "
        f"at {k_map:.4g}, Gamma alone at {gamma_only:.4g}).",
    )
