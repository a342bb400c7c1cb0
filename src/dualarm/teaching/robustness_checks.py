"""Self-checks for the exercises on robustness: the Monte Carlo margin and the box a tool of
unknown mass needs."""

from __future__ import annotations

from dataclasses import replace
from math import ceil, isclose, log

import numpy as np

from dualarm.model.params import ArmParams, Uncertainty
from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.montecarlo import precision_ratio
from dualarm.teaching.arm_checks import arm_with_third_link_mass
from dualarm.teaching.exercises import CheckResult, as_float, as_vector

__all__ = [
    "check_monte_carlo_margin",
    "TOOL_MASS_MAX",
    "tool_uncertainty",
    "check_tool_uncertainty",
    "check_runs_for_rate",
]


def check_monte_carlo_margin(answer, mc) -> CheckResult:
    """The margin 1 - max ratio of a Monte Carlo (the fraction of the box
    precision that the worst plant leaves unused), as a fraction. Tolerance 5e-3 absolute (a
    margin rounded to two decimals is right)."""
    m = as_float(answer, "a number between 0 and 1")
    if isinstance(m, CheckResult):
        return m
    expected = 1.0 - mc.worst_ratio
    if isclose(m, expected, abs_tol=5e-3):
        return CheckResult(
            True,
            f"margin {expected:.3f}: the worst plant uses "
            f"{mc.worst_ratio:.1%} of the box precision.",
        )
    if isclose(m, mc.worst_ratio, abs_tol=5e-3):
        return CheckResult(
            False, "That is the used fraction (the worst ratio); the margin is what is left of 1."
        )
    if isclose(m / 100.0, expected, abs_tol=5e-3):
        return CheckResult(False, f"Give the margin as a fraction of 1, not in per cent: {m:g} %.")
    return CheckResult(False, f"{m:.4g} is not it: use mc.worst_ratio.")


#: kg, the heaviest tool of the exercise.
TOOL_MASS_MAX = 2.0


def tool_uncertainty(m_max: float = TOOL_MASS_MAX) -> np.ndarray:
    """The smallest delta_beta_arm, around the paper's beta_hat_arm, whose box of (7) holds the
    true beta_i for every tool mass 0 ... ``m_max`` kg added to the third link (at l_ic3)."""

    hat = np.asarray(Uncertainty().beta_hat_arm, dtype=float)
    m3 = ArmParams().links[2].m
    ends = [np.asarray(arm_with_third_link_mass(m3 + m).beta, dtype=float) for m in (0.0, m_max)]
    return np.max([np.abs(b - hat) for b in ends], axis=0)


def check_tool_uncertainty(delta_beta_arm) -> CheckResult:
    """delta_beta_arm (6 numbers) for a tool of 0 ... 2 kg on the third link of both arms: the
    smallest box around the paper's beta_hat_arm (tolerance 1e-3 relative), confirmed by a 1.5 s
    run with the heaviest tool that keeps the box precision after 1 s."""
    a = as_vector(delta_beta_arm, 6, "a list of the six numbers delta_beta_i1 ... delta_beta_i6")
    if isinstance(a, CheckResult):
        return a

    unc = Uncertainty()
    expected = tool_uncertainty()
    hat = np.asarray(unc.beta_hat_arm, dtype=float)
    tool = np.asarray(
        arm_with_third_link_mass(ArmParams().links[2].m + TOOL_MASS_MAX).beta
    ) - np.asarray(ArmParams().beta)
    if np.allclose(a, np.asarray(unc.delta_beta_arm), rtol=1e-3):
        short = [f"delta_beta_i{k + 1}" for k in np.flatnonzero(a < expected * (1 - 1e-3))]
        return CheckResult(
            False,
            f"That is the paper's box, made for the arm without a tool: {', '.join(short)} "
            "too small once the tool's mass is added.",
        )
    if np.allclose(a, tool, rtol=1e-3):
        return CheckResult(
            False,
            "That is only what the tool adds; the box is centred on beta_hat, and the true beta "
            "already sits away from it.",
        )
    if np.any(a < expected * (1 - 1e-3)):
        k = int(np.argmax(expected - a)) + 1
        return CheckResult(
            False, f"delta_beta_i{k} is too small: some tool mass puts beta_i{k} outside the box."
        )
    if not np.allclose(a, expected, rtol=1e-3):
        k = int(np.argmax(a - expected)) + 1
        return CheckResult(
            False,
            f"The box holds every tool, but delta_beta_i{k} is larger than needed: a larger "
            "box means a larger switching gain T_d. Take max over both ends of |beta - beta_hat|.",
        )

    sc = paper_scenario()
    heavy = arm_with_third_link_mass(ArmParams().links[2].m + TOOL_MASS_MAX)
    system = replace(sc.system, arm1=heavy, arm2=heavy)
    run = simulate(
        replace(sc, system=system, uncertainty=replace(unc, delta_beta_arm=tuple(a))), 1.5
    )
    ratio = precision_ratio(run)
    if ratio > 1.0:
        return CheckResult(
            False, f"The box is right, but the heavy-tool run uses {ratio:.0%} of the precision."
        )
    return CheckResult(
        True,
        f"delta_beta_arm = {np.round(expected, 4)} (hat {hat}); with the 2 kg tool the run keeps "
        f"{ratio:.0%} of the box precision after 1 s.",
    )


def check_runs_for_rate(answer, rate: float = 0.01, confidence: float = 0.95) -> CheckResult:
    """The smallest number n of failure-free independent draws for which 1 - (1 - confidence)^(1/n)
    < ``rate``: the draws needed to bound the failure probability below ``rate`` (default 1 %) at
    ``confidence`` (default 95 %). An integer; exact."""
    n = as_float(answer, "a number of draws (an integer)")
    if isinstance(n, CheckResult):
        return n
    alpha = 1.0 - confidence
    right = ceil(log(alpha) / log(1.0 - rate))
    if n != int(n):
        return CheckResult(False, "A number of draws is an integer.")
    if int(n) == right:
        return CheckResult(
            True,
            f"n = {right}: ln {alpha:g} / ln(1 - {rate:g}) = {log(alpha) / log(1 - rate):.1f}, "
            "about 3 / rate (the rule of three). It speaks of the sampling distribution only.",
        )
    if int(n) == right - 1:
        return CheckResult(False, "One short: n must exceed ln(alpha) / ln(1 - rate), round up.")
    if int(n) > right:
        three = " (3 / rate, the rule of three's approximation)" if isclose(n, 3.0 / rate) else ""
        return CheckResult(
            False,
            f"{n:g} draws{three} are enough, but not the fewest: the question asks for the "
            "smallest n with (1 - rate)^n < 1 - confidence.",
        )
    if isclose(n, 1.0 / rate, rel_tol=1e-9):
        return CheckResult(
            False, "1 / rate draws give confidence 1 - (1 - rate)^n, about 63 %, not 95 %."
        )
    if isclose(n, confidence / rate, rel_tol=1e-2):
        return CheckResult(False, "Solve (1 - rate)^n < 1 - confidence for n.")
    return CheckResult(False, f"{n:g} is not it: solve (1 - rate)^n < 1 - confidence for n.")
