"""Self-checks for the proof problem set on Theorem 1: per-row gains and a non-symmetric R, why
t_max grows with k_r'', the time the boundary-layer law needs to reach a level of V, and the
ultimate ball.

Each answer is a number that follows from the derivation the exercise asks for; the check
computes it with the library's bounds (:mod:`dualarm.studies.bounds`,
:mod:`dualarm.studies.reaching_phase`) and names the typical slip of a wrong one.
"""

from __future__ import annotations

from dataclasses import replace
from math import isclose, log, sqrt

import numpy as np

from dualarm.sim.loop import SimResult
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.apriori import apriori_reaching_time_bound, box_inertia_bounds
from dualarm.studies.bounds import reaching_time, reaching_time_bound, ultimate_bound
from dualarm.studies.reaching_phase import level_time_bound, lyapunov_along
from dualarm.teaching.exercises import CheckResult, as_float, misconception, no_answer

__all__ = [
    "PER_ROW_EPS",
    "R_COUPLING",
    "per_row_t_max",
    "check_per_row_t_max",
    "check_t_max_for_k_hi",
    "check_level_time",
    "BALL_ROW",
    "BALL_CONSTANTS",
    "check_ball",
]

#: The per-row switching gains eps_i of the exercise, in the order of s.
PER_ROW_EPS = (2.0, 2.0, 2.0, 2.0, 5.0, 5.0)
#: The entry R_{x,theta} (row 5, column 6 of R in the order of s) added to the paper's R; the
#: entry R_{theta,x} stays 0, so R is not symmetric.
R_COUPLING = 600.0


def _reaching_scenario():
    return replace(paper_scenario(), initial_error=(0.05, 0.0))


def per_row_t_max() -> float:
    """t_max of (26) with eps -> min_i eps_i and lambda_min(R) -> lambda_min((R + R^T) / 2), for
    the paper's R plus :data:`R_COUPLING` at (x, theta), eps_i = :data:`PER_ROW_EPS`, the 5 cm
    start and the path bounds."""
    rb = reaching_time_bound(_reaching_scenario())
    R = np.array(_reaching_scenario().gains.R_matrix, dtype=float)
    R[4, 5] += R_COUPLING
    lam = float(np.linalg.eigvalsh(0.5 * (R + R.T))[0])
    c3 = 2.0 * lam / rb.k_hi
    c4 = min(PER_ROW_EPS) * sqrt(2.0 / rb.k_hi)
    return float(reaching_time(c3, c4, rb.V0))


def check_per_row_t_max(answer) -> CheckResult:
    """t_max (s) for per-row eps_i = :data:`PER_ROW_EPS` and the non-symmetric R of the exercise,
    the 5 cm start, path bounds. Tolerance 1 % relative."""
    t = as_float(answer, "a number: t_max in s")
    if isinstance(t, CheckResult):
        return t
    right = per_row_t_max()
    rb = reaching_time_bound(_reaching_scenario())
    R = np.array(_reaching_scenario().gains.R_matrix, dtype=float)
    R[4, 5] += R_COUPLING

    def tmax(lam: float, eps: float) -> float:
        return float(reaching_time(2.0 * lam / rb.k_hi, eps * sqrt(2.0 / rb.k_hi), rb.V0))

    lam_sym = float(np.linalg.eigvalsh(0.5 * (R + R.T))[0])
    lam_R = float(np.min(np.linalg.eigvals(R).real))
    wrongs = (
        (
            tmax(lam_R, min(PER_ROW_EPS)),
            "The eigenvalues of a non-symmetric R say nothing about "
            "s^T R s; only its symmetric part (R + R^T)/2 does.",
        ),
        (
            tmax(lam_sym, max(PER_ROW_EPS)),
            "The largest eps_i does not bound sum_i eps_i |s_i| from below: the smallest does.",
        ),
        (
            tmax(lam_sym, float(np.mean(PER_ROW_EPS))),
            "A mean eps_i does not bound sum_i eps_i |s_i| from below: the smallest does.",
        ),
        (
            tmax(lam_sym, 1.0),
            "The eps of this exercise is per row, (2, 2, 2, 2, 5, 5), not the paper's 1.",
        ),
    )
    why = misconception(t, right, wrongs, rel_tol=1e-2)
    if why is not None:
        return CheckResult(False, why)
    if isclose(t, right, rel_tol=1.5e-2):  # 1.0 (two figures) is right
        return CheckResult(
            True,
            f"t_max = {right:.4f} s with lambda_min((R + R^T)/2) = {lam_sym:.0f} and min eps_i = "
            f"{min(PER_ROW_EPS):g}: the coupling costs R 300 of its smallest eigenvalue.",
        )
    return CheckResult(
        False,
        f"{t:.4g} s is not it: c3 = 2 lambda_min((R + R^T)/2) / k_r'', c4 = min_i eps_i "
        "sqrt(2 / k_r''), V0 as for the paper's gains.",
    )


def check_t_max_for_k_hi(answer, k_hi) -> CheckResult:
    """t_max (s) of (26) for the 5 cm start with k_r'' = ``k_hi`` in c3 and c4, V0 and the gains
    unchanged (the path's V0 with the true beta). Tolerance 0.5 % relative (an answer with V0
    at its worst over the box is about 1 % larger, and is told so)."""
    t = as_float(answer, "a number: t_max in s")
    if isinstance(t, CheckResult):
        return t
    k = as_float(k_hi, "a number: the k_r'' to use")
    if isinstance(k, CheckResult):
        return k
    sc = _reaching_scenario()
    rb = reaching_time_bound(sc)
    lam = float(np.linalg.eigvalsh(sc.gains.R_matrix)[0])
    right = float(reaching_time(2.0 * lam / k, sc.gains.eps * sqrt(2.0 / k), rb.V0))
    if isclose(t, rb.t_max, rel_tol=1e-2):
        return CheckResult(
            False, "That is t_max with the true beta's k_r''; put k_hi in c3 and c4."
        )
    if isclose(t, rb.t_max * k / rb.k_hi, rel_tol=1e-2):
        return CheckResult(
            False,
            "t_max is not proportional to k_r'': k_r'' also sits inside the logarithm, through "
            "c3 / c4 = (lambda sqrt 2 / eps) / sqrt(k_r'').",
        )
    if isclose(t, right, rel_tol=5e-3):
        return CheckResult(
            True,
            f"t_max = {right:.4f} s against {rb.t_max:.4f} s: a larger k_r'' is still a valid "
            "bound (t_max grows with it), but a worse one.",
        )
    V0_box = apriori_reaching_time_bound(sc, box_inertia_bounds(sc)).V0
    if isclose(t, float(reaching_time(2.0 * lam / k, sc.gains.eps * sqrt(2.0 / k), V0_box)),
               rel_tol=5e-3):  # fmt: skip
        return CheckResult(
            False, "That takes V0 at its worst over the box too; keep the path's V0 (true beta)."
        )
    return CheckResult(
        False, f"{t:.4g} s is not it: c3 = 2 lambda_min(R) / k_hi, c4 = eps sqrt(2 / k_hi)."
    )


def check_level_time(answer, run, factor: float = 3.0) -> CheckResult:
    """The bound (s) on the time the boundary-layer run ``run`` needs to bring V below ``factor``
    V_lim, with rho, c3 from its certificate (:func:`dualarm.studies.bounds.ultimate_bound`:
    c3 = 2 lambda_min(R) / k_r'', V_lim = rho / c3) and V0 = V(0). Tolerance 1 % relative."""
    t = as_float(answer, "a number: the bound in s")
    if isinstance(t, CheckResult):
        return t
    if not isinstance(run, SimResult):
        return CheckResult(
            False, "Pass the run of the chapter (a SimResult) as the second argument."
        )
    ub = ultimate_bound(run)
    c3, V_lim = ub.c3, ub.V_limit
    V0 = float(lyapunov_along(run)[0])
    target = factor * V_lim
    right = level_time_bound(V0, V_lim, c3, target)
    wrongs = (
        (
            log(V0 / target) / c3,
            "That leaves out V_lim: V approaches V_lim, not 0, so the exponential is in V - V_lim.",
        ),
        (
            2.0 / c3 * log((V0 - V_lim) / (target - V_lim)),
            "The factor 2 / c3 belongs to the "
            "sqrt(V) form of (32); here V itself obeys dV/dt <= -c3 (V - V_lim).",
        ),
        (
            reaching_time_bound(run.scenario).t_max,
            "That is t_max of (26), the sgn law's bound; "
            "the question asks for the boundary-layer law's level bound.",
        ),
        (
            level_time_bound(V0, V_lim, reaching_time_bound(run.scenario).c3, target),
            "That c3 is reaching_time_bound's, whose k_r'' is the path's; the certificate's c3 "
            "(ultimate_bound(run).c3) takes k_r'' from the run's own configurations, as rho.",
        ),
    )
    why = misconception(t, right, wrongs, rel_tol=1e-2)
    if why is not None:
        return CheckResult(False, why)
    if isclose(t, right, rel_tol=1e-2):
        return CheckResult(
            True,
            f"t <= ln((V0 - V_lim)/({factor:g} V_lim - V_lim)) / c3 = {right:.4f} s "
            f"(V0 = {V0:.2f} J, V_lim = {V_lim:.3f} J, c3 = {c3:.2f} 1/s).",
        )
    return CheckResult(
        False, f"{t:.4g} s is not it: solve V_lim + (V0 - V_lim) e^(-c3 t) = V_target."
    )


#: (delta T_i [N], eps [N], Delta_i) of one row in the ball exercise.
BALL_ROW = (50.0, 10.0, 0.05)
#: (rho, lambda_min(R), k_r', k_r'') of the ball exercise.
BALL_CONSTANTS = (13.3, 1000.0, 1.3, 135.0)


def check_ball(rho_row, radius) -> CheckResult:
    """The largest per-row term gamma_Delta,i = max over |s_i| <= Delta_i of |s_i| dT_i -
    (dT_i + eps) s_i^2 / Delta_i for :data:`BALL_ROW`, and the ultimate radius
    sqrt((k_r''/k_r') gamma_Delta / lambda_min(R)) for :data:`BALL_CONSTANTS`. Tolerance 1 %
    relative (the data are given to three figures). ``rho_row`` is gamma_Delta,i."""
    if rho_row is None or radius is None:
        return no_answer("two numbers: the row's gamma_Delta,i and the radius of the ball")
    a = as_float(rho_row, "a number: gamma_Delta,i")
    if isinstance(a, CheckResult):
        return a
    b = as_float(radius, "a number: the radius of the ball")
    if isinstance(b, CheckResult):
        return b
    dT, eps, Delta = BALL_ROW
    rho, lam, k_lo, k_hi = BALL_CONSTANTS
    right_row = Delta * dT**2 / (4.0 * (dT + eps))
    right_radius = sqrt(k_hi / k_lo * rho / lam)
    if not isclose(a, right_row, rel_tol=1e-2):
        if isclose(a, Delta * dT / 4.0, rel_tol=1e-2):
            why = (
                "Delta dT / 4 drops eps from the quadratic term: the maximum is at |s_i| = "
                "Delta dT / (2 (dT + eps)), not at Delta / 2."
            )
        elif isclose(a, Delta * dT**2 / (4.0 * eps), rel_tol=1e-2):
            why = "The quadratic term is (dT + eps) s_i^2 / Delta: both gains shrink in the layer."
        elif isclose(a, Delta * dT, rel_tol=1e-2):
            why = "|s_i| dT at the edge of the layer leaves out the negative term."
        else:
            why = f"{a:.4g} is not it: maximise the parabola |s| dT - (dT + eps) s^2 / Delta."
        return CheckResult(False, why)
    if not isclose(b, right_radius, rel_tol=1e-2):
        if isclose(b, sqrt(rho / lam), rel_tol=1e-2):
            why = (
                "sqrt(rho / lambda_min(R)) is where V stops decreasing; passing through V to "
                "||s|| costs the factor sqrt(k_r'' / k_r') of (29)."
            )
        elif isclose(b, sqrt(k_lo / k_hi * rho / lam), rel_tol=1e-2):
            why = (
                "The factor is k_r'' / k_r' (from V <= k_r'' ||s||^2 / 2 back to ||s||), not "
                "its inverse."
            )
        else:
            why = f"{b:.4g} is not it: radius = sqrt((k_r'' / k_r') rho / lambda_min(R))."
        return CheckResult(False, why)
    return CheckResult(
        True,
        f"gamma_Delta,i = Delta dT^2 / (4 (dT + eps)) = {right_row:.4f}, attained at |s_i| = "
        f"{Delta * dT / (2 * (dT + eps)):.4f}; radius = {right_radius:.4f}.",
    )
