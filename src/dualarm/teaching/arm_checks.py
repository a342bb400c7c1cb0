"""Self-checks for the exercises on one arm: the parameters beta_i of (35), Property 1 and the
uncertainty box of (7)."""

from __future__ import annotations

from dataclasses import replace
from math import isclose

import numpy as np

from dualarm.model.params import ArmParams, Uncertainty
from dualarm.studies.analysis import arm_inertia_bounds
from dualarm.teaching.exercises import CheckResult, as_float, as_vector, compare_vector, no_answer

__all__ = [
    "tool_arm_beta",
    "check_tool_arm_beta",
    "check_arm_inertia_bounds",
    "edge_parameters",
    "check_edge_parameters",
    "arm_with_third_link_mass",
    "link3_mass_range",
    "check_link3_mass_range",
]


def tool_arm_beta() -> np.ndarray:
    """beta_i of (35) for the paper's arm with the third link's mass doubled (m_i3 = 4 kg)."""

    arm = ArmParams()
    links = list(arm.links)
    links[2] = replace(links[2], m=2.0 * links[2].m)
    return np.asarray(replace(arm, links=tuple(links)).beta, dtype=float)


def check_tool_arm_beta(answer) -> CheckResult:
    """Beta_i = [beta_i1, ..., beta_i6] of (35) when a tool doubles the mass of the
    third link (m_i3 = 4 kg, its centre of mass still at l_ic3 = 0.1 m, I_i3 unchanged).
    Tolerance 2e-3 relative (three figures are right); the likely slips are named."""
    a = as_vector(answer, 6, "a list of the six numbers beta_i1 ... beta_i6")
    if isinstance(a, CheckResult):
        return a
    expected = tool_arm_beta()
    names = [f"beta_i{k}" for k in range(1, 7)]

    if np.allclose(a, np.asarray(ArmParams().beta), rtol=1e-3):
        return CheckResult(
            False,
            "These are the paper's values for m_i3 = 2 kg: the tool changes "
            "every entry of (35) that contains m_i3.",
        )
    first, third = ArmParams().links[0], ArmParams().links[2]  # the tool's mass is third.m
    slips = (
        (expected - third.m * third.lc**2 * np.eye(6)[0], "beta_i1 also holds m_i3 l_ic3^2."),
        (expected - third.m * first.L * np.eye(6)[3],
         "beta_i4 = m_i1 l_ic1 + (m_i2 + m_i3) L_i1 grows with m_i3 too."),
        (expected + third.I * np.array([1.0, 1.0, 1.0, 0, 0, 0]),
         "The tool adds mass at the centre of mass, not inertia: I_i3 is unchanged."),
    )  # fmt: skip
    for wrong, why in slips:
        if np.allclose(a, wrong, atol=5e-3) and not np.allclose(a, expected, atol=5e-3):
            return CheckResult(False, why)
    return compare_vector(
        a,
        expected,
        2e-3,
        1e-6,
        names,
        "m_i3 appears in every beta_ik of (35) except beta_i4's first term; "
        "remember m_i3 multiplies L_i1^2 + L_i2^2 in beta_i1.",
    )


def check_arm_inertia_bounds(
    k_lo, k_hi, expected: tuple[float, float] | None = None
) -> CheckResult:
    """The constants k_i' and k_i'' of Property 1 (kg m^2) over the whole joint space,
    for the arm of :func:`check_tool_arm_beta` (the third link's mass doubled). Tolerance 1 %
    relative (a grid of about 20 points per angle is enough)."""
    lo = as_float(k_lo, "a number: k_i' (kg m^2)")
    if isinstance(lo, CheckResult):
        return lo
    hi = as_float(k_hi, "a number: k_i'' (kg m^2)")
    if isinstance(hi, CheckResult):
        return hi
    if expected is None:
        b = arm_inertia_bounds(tool_arm_beta(), np.array([1.0, 1.0, 0.2]))
        expected = (b.k_lo, b.k_hi)
    e_lo, e_hi = expected
    if lo > hi:
        return CheckResult(False, "k_i' is the lower bound, k_i'' the upper one: swap them.")
    ok_lo = isclose(lo, e_lo, rel_tol=1e-2)
    ok_hi = isclose(hi, e_hi, rel_tol=1e-2)
    if ok_lo and ok_hi:
        return CheckResult(
            True,
            f"k_i' = {e_lo:.4g} and k_i'' = {e_hi:.4g} kg m^2: both at the "
            "stretched arm q_i2 = q_i3 = 0, a spread of a factor "
            f"{e_hi / e_lo:.0f}.",
        )

    arm = ArmParams()
    paper = arm_inertia_bounds(arm.beta, arm.Li)
    if isclose(hi, paper.k_hi, rel_tol=1e-2):
        return CheckResult(
            False,
            f"k_i'' = {hi:.4g} is the paper's arm; use beta_i of the arm "
            "with the tool (m_i3 = 4 kg).",
        )
    msg = []
    if not ok_lo:
        msg.append(f"k_i' = {lo:.4g} is off (is it the smallest eigenvalue over all q_i2, q_i3?)")
    if not ok_hi:
        msg.append(f"k_i'' = {hi:.4g} is off (is it the largest eigenvalue over all q_i2, q_i3?)")
    return CheckResult(
        False, "; ".join(msg) + ". M_i depends on q_i2 and q_i3 only: scan both over a full turn."
    )


def edge_parameters() -> set[int]:
    """1-based indices k of beta_i whose true value lies on the edge of the box of (7)."""

    unc = Uncertainty()
    beta = np.asarray(ArmParams().beta, dtype=float)
    hat = np.asarray(unc.beta_hat_arm, dtype=float)
    delta = np.asarray(unc.delta_beta_arm, dtype=float)
    gap = delta - np.abs(beta - hat)
    return {k + 1 for k in range(6) if abs(gap[k]) <= 1e-9 * max(1.0, delta[k])}


def check_edge_parameters(answer) -> CheckResult:
    """The set of indices k (1 ... 6) for which the true beta_ik lies exactly on the
    edge of the uncertainty box |beta_ik - beta_hat_ik| <= delta_beta_ik of (7)."""
    if answer is None:
        return no_answer("a set of indices such as {1, 2}")
    try:
        got = {int(k) for k in answer}
    except (TypeError, ValueError):
        return CheckResult(False, f"Expected a set of integers 1 ... 6, got {answer!r}.")
    if got and (min(got) < 1 or max(got) > 6):
        return CheckResult(False, "Use the paper's 1-based indices: beta_i1 ... beta_i6.")
    expected = edge_parameters()
    if got == expected:
        return CheckResult(
            True,
            f"beta_ik for k in {sorted(expected)} sit exactly on the edge of "
            "the box: (7) holds, but with no margin at all.",
        )
    if got == {k - 1 for k in expected}:
        return CheckResult(False, "These look like 0-based indices; the paper counts from 1.")
    missing = sorted(expected - got)
    extra = sorted(got - expected)
    parts = []
    if missing:
        parts.append(f"missing {missing}")
    if extra:
        parts.append(f"{extra} {'is' if len(extra) == 1 else 'are'} strictly inside the box")
    return CheckResult(
        False,
        "; ".join(parts) + ". Compare |beta_i - beta_hat_i| with delta_beta_i entry by entry.",
    )


def arm_with_third_link_mass(m3: float):
    """The paper's arm with the third link's mass set to ``m3`` kg (l_ic3 and I_i3 unchanged)."""

    arm = ArmParams()
    links = (arm.links[0], arm.links[1], replace(arm.links[2], m=m3))
    return replace(arm, links=links)


def link3_mass_range() -> tuple[float, float]:
    """The masses m_i3 >= 0 (kg) of the third link (l_ic3 and I_i3 unchanged) for which the true
    beta_i of (35) stays in the box |beta_i - beta_hat_i| <= delta_beta_i of (7).

    beta_i is affine in m_i3, beta_i(m) = beta_i(0) + m b; each entry gives an interval of m,
    and the answer is their intersection with m >= 0.
    """

    unc = Uncertainty()
    hat, delta = np.asarray(unc.beta_hat_arm), np.asarray(unc.delta_beta_arm)
    b1 = np.asarray(arm_with_third_link_mass(1.0).beta, dtype=float)
    b = np.asarray(arm_with_third_link_mass(2.0).beta, dtype=float) - b1  # a link needs a mass > 0
    b0 = b1 - b
    lo, hi = 0.0, np.inf
    for k in range(6):
        a, c = hat[k] - delta[k] - b0[k], hat[k] + delta[k] - b0[k]  # a <= m b_k <= c
        if b[k] > 0:
            lo, hi = max(lo, a / b[k]), min(hi, c / b[k])
        elif not a <= 0.0 <= c:
            return (np.nan, np.nan)
    return float(lo), float(hi)


def check_link3_mass_range(m_lo, m_hi) -> CheckResult:
    """The interval [m_lo, m_hi] (kg) of third-link masses covered by the box of (7).
    Tolerance 1e-3 kg."""
    if m_lo is None or m_hi is None:
        return no_answer("two numbers: the lightest and the heaviest m_i3 in kg")
    lo = as_float(m_lo, "a number: the lightest m_i3 (kg)")
    if isinstance(lo, CheckResult):
        return lo
    hi = as_float(m_hi, "a number: the heaviest m_i3 (kg)")
    if isinstance(hi, CheckResult):
        return hi
    e_lo, e_hi = link3_mass_range()
    ok_lo, ok_hi = isclose(lo, e_lo, abs_tol=1e-3), isclose(hi, e_hi, abs_tol=1e-3)
    if ok_lo and ok_hi:
        return CheckResult(
            True,
            f"m_i3 in [{e_lo:g}, {e_hi:g}] kg: the paper's 2 kg is the heaviest third link the "
            "box covers, since beta_i4, beta_i5, beta_i6 all grow with m_i3 and sit on the edge.",
        )
    if not ok_hi and hi > e_hi:
        return CheckResult(
            False,
            f"m_i3 = {hi:g} kg leaves the box: every beta_ik with an m_i3 term grows with it; "
            "find the entry that reaches beta_hat_ik + delta_beta_ik first.",
        )
    if lo > hi:
        return CheckResult(False, "The lower bound comes first: [lightest, heaviest] in kg.")
    if not ok_lo and lo > e_lo:
        return CheckResult(
            False,
            f"A third link lighter than {lo:g} kg is still inside the box: which entry could "
            "leave it from below, and at which mass?",
        )
    return CheckResult(
        False,
        f"[{lo:g}, {hi:g}] kg is not it: write beta_ik(m) = beta_ik(0) + m b_k and solve "
        "|beta_ik(m) - beta_hat_ik| <= delta_beta_ik for every k (m >= 0).",
    )
