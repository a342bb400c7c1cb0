"""Self-checks for the exercises on the baselines: what the robust terms buy, what the nominal
law would need for a ball as small as the box, and a reaching gain that lets the nominal law
meet the box precision."""

from __future__ import annotations

from dataclasses import replace
from math import isclose, sqrt

import numpy as np

from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.bounds import UltimateBound
from dualarm.studies.montecarlo import precision_ratio
from dualarm.teaching.exercises import CheckResult, as_float, misconception

__all__ = [
    "check_robust_terms_factor",
    "nominal_ball_gain",
    "check_nominal_ball_gain",
    "NOMINAL_R_LIMIT",
    "nominal_run",
    "check_nominal_gain_design",
]


def check_robust_terms_factor(answer, figures) -> CheckResult:
    """The factor by which the VSC law's max |e_x| after 1 s is smaller than the nominal law's
    on the paper's task, from ``figures`` of :func:`dualarm.studies.baselines.compare_controllers`.
    Tolerance 1 % relative."""
    a = as_float(answer, "a number: max |e_x| of the nominal law divided by that of the VSC law")
    if isinstance(a, CheckResult):
        return a
    try:
        nominal, vsc, hybrid = (figures[k].e_x for k in ("nominal", "vsc", "hybrid"))
    except (KeyError, TypeError, AttributeError):
        return CheckResult(
            False, "Pass the `figures` of compare_controllers as the second argument."
        )
    right = nominal / vsc
    if isclose(a, 1.0 / right, rel_tol=1e-2):
        return CheckResult(False, "Inverted: divide the nominal law's error by the VSC law's.")
    if isclose(a, nominal / hybrid, rel_tol=1e-2):
        return CheckResult(False, "That compares the nominal law with the hybrid controller.")
    if isclose(a, right, rel_tol=1e-2):
        return CheckResult(
            True,
            f"{right:.2f}: T_d and eps take the nominal law's {nominal * 1e3:.2f} mm down to "
            f"{vsc * 1e3:.2f} mm, with the same estimate beta_hat and the same R.",
        )
    return CheckResult(
        False, f"{a:.4g} is not it: use figures['nominal'].e_x / figures['vsc'].e_x."
    )


def nominal_ball_gain(ub: UltimateBound) -> float:
    """lambda_min(R) for which the nominal law's ultimate ball sqrt(k_r''/k_r') w / lambda_min(R)
    equals the box radius ||Delta||, with w = ||dT_max|| (|w_i| <= delta T_i of (25)) and k_r',
    k_r'' of the certificate ``ub`` (:func:`dualarm.studies.bounds.ultimate_bound`)."""
    return sqrt(ub.k_hi / ub.k_lo) * float(np.linalg.norm(ub.dT_max)) / ub.box_radius


def check_nominal_ball_gain(answer, ub) -> CheckResult:
    """The lambda_min(R) of :func:`nominal_ball_gain` for the certificate ``ub`` of the paper's
    run. Tolerance 1 % relative."""
    a = as_float(answer, "a number: lambda_min(R)")
    if isinstance(a, CheckResult):
        return a
    if not isinstance(ub, UltimateBound):
        return CheckResult(
            False, "Pass the certificate ultimate_bound(paper_run) as the second argument."
        )
    right = nominal_ball_gain(ub)
    w = float(np.linalg.norm(ub.dT_max))
    wrongs = (
        (
            w / ub.box_radius,
            "That is where V stops decreasing in ||s||; passing through V to "
            "||s|| costs the factor sqrt(k_r'' / k_r').",
        ),
        (
            ub.k_hi / ub.k_lo * w / ub.box_radius,
            "The factor is sqrt(k_r'' / k_r'), from ||s||^2 <= 2 V / k_r' and V <= k_r'' r^2 / 2.",
        ),
        (
            sqrt(ub.k_hi / ub.k_lo) * float(np.sum(ub.dT_max)) / ub.box_radius,
            "s^T w <= ||s|| ||w||: the Euclidean norm of delta T, not the sum of its entries.",
        ),
        (
            sqrt(ub.k_hi / ub.k_lo) * float(np.max(ub.dT_max)) / ub.box_radius,
            "s^T w <= ||s|| ||w||: the Euclidean norm of delta T, not its largest entry.",
        ),
        (
            right / ub.lam_R,
            "That is the factor on the paper's lambda_min(R); the question asks for "
            "lambda_min(R) itself.",
        ),
    )
    why = misconception(a, right, wrongs, rel_tol=1e-2)
    if why is not None:
        return CheckResult(False, why)
    if isclose(a, right, rel_tol=1e-2):
        return CheckResult(
            True,
            f"lambda_min(R) = {right:.3g}, {right / ub.lam_R:.0f} times the paper's: the sampled "
            f"nominal loop diverges long before ({NOMINAL_R_LIMIT:g} times the paper's R "
            "already does).",
        )
    return CheckResult(
        False, f"{a:.4g} is not it: solve sqrt(k_r''/k_r') ||delta T|| / lambda_min(R) = ||Delta||."
    )


#: A factor on R beyond which the sampled nominal loop is known to diverge within the task.
NOMINAL_R_LIMIT = 12.0


def nominal_run(scale: float, t_final: float = 8.0):
    """The paper's task with the nominal law (T_d = 0, eps = 0) and R = ``scale`` R_paper."""
    sc = replace(paper_scenario(), controller="nominal")
    R = np.asarray(sc.gains.R_matrix, dtype=float) * scale
    return simulate(replace(sc, gains=replace(sc.gains, R=R)), t_final)


def check_nominal_gain_design(scale) -> CheckResult:
    """A factor c > 0 on the paper's R with which the nominal law runs the whole 8 s task and
    keeps the box precision after 1 s (precision ratio <= 1); confirmed by simulation."""
    c = as_float(scale, "a number: the factor c of R = c R_paper")
    if isinstance(c, CheckResult):
        return c
    if c <= 0.0:
        return CheckResult(False, "R must stay positive definite: c > 0.")
    run = nominal_run(c)
    if not run.success:
        return CheckResult(
            False,
            f"With c = {c:g} the sampled loop diverges ({run.message}): R T_s is no longer "
            "small against the inertia H.",
        )
    ratio = precision_ratio(run)
    if ratio > 1.0:
        return CheckResult(
            False,
            f"With c = {c:g} the nominal law uses {ratio:.0%} of the box precision: the model "
            "error Y (beta - beta_hat) is resisted by R s alone, and the error scales with 1/R.",
        )
    return CheckResult(
        True,
        f"c = {c:g}: the nominal law keeps {ratio:.0%} of the box precision over the task. It "
        "needs that high gain for this plant; nothing bounds its error for another plant of the "
        "box, as T_d does for the VSC law.",
    )
