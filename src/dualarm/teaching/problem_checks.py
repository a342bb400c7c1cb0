"""Self-checks for the exercises of the problem statement: the frames and the desired force."""

from __future__ import annotations

import math
from math import asin, isclose, sqrt

import numpy as np

from dualarm.model.params import Geometry
from dualarm.teaching.exercises import CheckResult, as_float, as_vector, compare_vector

__all__ = [
    "robot2_pose_at_start",
    "check_robot2_pose",
    "peak_contact_force",
    "check_peak_contact_force",
]


def robot2_pose_at_start() -> np.ndarray:
    """Hand pose [x_e2, y_e2, theta_e2] of robot 2 in its own (mirrored) base frame at t = 0.

    The object starts at the desired pose of (38): x_d(0) = -0.5 m on the circle of radius d3,
    theta_d(0) = -asin(x_d(0)/d3); Section IV's relation p = [d2 - x_e2, y_e2, -theta_e2] inverted
    (the paper writes theta_2 for the hand angle theta_e2).
    """
    geo = Geometry()
    x = -0.5
    y = sqrt(geo.d3**2 - x**2)
    theta = -asin(x / geo.d3)
    return np.array([geo.d2 - x, y, -theta])


def check_robot2_pose(answer) -> CheckResult:
    """Robot 2's hand pose [x_e2 (m), y_e2 (m), theta_e2 (rad)] at t = 0,
    in robot 2's own base frame. Tolerance 1e-3 relative (1e-3 absolute) on the positions,
    5e-3 rad on the angle (two decimals), which counts modulo 2 pi."""
    a = as_vector(answer, 3, "a list [x_e2, y_e2, theta_e2] (m, m, rad)")
    if isinstance(a, CheckResult):
        return a
    expected = robot2_pose_at_start()
    a = np.array(a, dtype=float)
    turn = math.remainder(a[2] - expected[2], 2.0 * math.pi)  # the angle's offset, in (-pi, pi]
    if abs(turn) <= 5e-3:
        a[2] = expected[2]  # the same angle, up to a whole turn or rounding
    elif abs(math.remainder(math.radians(a[2]) - expected[2], 2.0 * math.pi)) <= 5e-3:
        return CheckResult(False, "theta_e2 looks like degrees: give it in radians.")
    res = compare_vector(
        a,
        expected,
        1e-3,
        1e-3,
        ["x_e2", "y_e2", "theta_e2"],
        "Robot 2's x axis points along -X from its base at X = +d2, so x_e2 = d2 - x, and the "
        "mirror also flips the sense of rotation: theta_e2 = -theta.",
    )
    if res:
        return res
    if isclose(a[0], -expected[0], abs_tol=1e-3):
        return CheckResult(
            False,
            "x_e2 is measured from robot 2's base along its own x axis, "
            "which points along -X: x_e2 = d2 - x, a positive number here.",
        )
    if abs(math.remainder(a[2] + expected[2], 2.0 * math.pi)) <= 5e-3 and isclose(
        a[0], expected[0], abs_tol=1e-3
    ):
        return CheckResult(
            False,
            "theta_e2 has the wrong sign: the mirrored frame turns the other way, "
            "theta_e2 = -theta.",
        )
    if np.allclose(a[:2], expected[:2], rtol=1e-3, atol=1e-3):
        return CheckResult(
            False,
            "x_e2 and y_e2 are right; theta_e2 is not: the mirror flips the sense of rotation, "
            "theta_e2 = -theta, with theta the hand's angle in the world frame.",
        )
    return res


def peak_contact_force() -> tuple[float, float]:
    """Largest |f_nd| of (38) over one period, and the first time it occurs (s)."""
    return 75.0, 1.0


def check_peak_contact_force(magnitude, time) -> CheckResult:
    """The largest magnitude of the desired contact force f_nd(t) of (38) (N), and the
    first time t > 0 at which it is reached (s). Tolerance 1e-3 relative."""
    m = as_float(magnitude, "a force in N: the largest |f_nd|")
    if isinstance(m, CheckResult):
        return m
    t = as_float(time, "a time in s: the first t > 0 at which the largest |f_nd| is reached")
    if isinstance(t, CheckResult):
        return t
    m_ok, t_ok = peak_contact_force()
    if isclose(abs(m), 25.0, rel_tol=1e-3):
        return CheckResult(
            False,
            "25 N is the amplitude of the oscillation; the peak of |f_nd| adds the 50 N offset.",
        )
    if not isclose(abs(m), m_ok, rel_tol=1e-3):
        return CheckResult(
            False,
            f"{abs(m):g} N is not the peak of |f_nd| = |-50 - 25 sin(pi t / 2)|: at which value "
            "of the sine is it largest?",
        )
    if isclose(t, 3.0, rel_tol=1e-3):
        return CheckResult(
            False, "At t = 3 s, f_nd = -25 N: that is the smallest push, not the largest."
        )
    if not isclose(t, t_ok, rel_tol=1e-3):
        return CheckResult(
            False,
            f"The peak |f_nd| = {m_ok:g} N is right, but not t = {t:g} s: when is "
            "sin(pi t / 2) = 1 for the first time after t = 0?",
        )
    return CheckResult(
        True,
        f"|f_nd| peaks at {m_ok:g} N at t = {t_ok:g} s (and every 4 s after): "
        "the object presses hardest into the disc there.",
    )
