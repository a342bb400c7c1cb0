"""Self-checks for the exercises on the closed chain and its coordinates r: grasp forces, load
sharing, degrees of freedom, J_q of (17) and Property 4."""

from __future__ import annotations

from math import isclose

import numpy as np

from dualarm.model.closed_chain import internal_force
from dualarm.model.params import Geometry, ObjectParams
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.analysis import condition_along_circle
from dualarm.studies.bounds import inertia_bounds
from dualarm.teaching.exercises import (
    CheckResult,
    as_float,
    as_vector,
    compare_vector,
    format_vector,
    no_answer,
)

__all__ = [
    "static_grasp_forces",
    "check_static_grasp",
    "check_closed_chain_dof",
    "LOAD_LIMIT_ROBOT2",
    "check_load_sharing",
    "SQUEEZE_SPEC",
    "check_squeeze_design",
    "check_jq_condition_at_top",
    "check_jq_singular_x",
    "check_property4_ratio",
]


def static_grasp_forces(f_int=(0.0, 0.0, 0.0), f_n: float = -50.0) -> tuple[np.ndarray, np.ndarray]:
    """F_1 and F_2 of (11) for the object at rest at the top of the circle (x = 0, phi = pi/2),
    with no disturbance: F_1 = alpha (G_0 + J_c^T f_n) + f_int, F_2 = (1 - alpha)(...) - f_int."""

    geo, obj = Geometry(), ObjectParams()
    W = np.array([0.0, obj.m0 * geo.g, 0.0]) + np.array([0.0, 1.0, 0.0]) * f_n
    f_int = np.asarray(f_int, dtype=float)
    return geo.alpha * W + f_int, (1.0 - geo.alpha) * W - f_int


def check_static_grasp(F1, F2=None, f_int=(0.0, 0.0, 0.0), f_n: float = -50.0) -> CheckResult:
    """The wrenches F_1 (and optionally F_2) [f_x (N), f_y (N), m_z (N m)] the robots
    apply to the object at rest at the top of the circle, for the given f_int and f_n.
    Tolerance 1e-3 relative (1e-3 absolute)."""
    F1_ok, F2_ok = static_grasp_forces(f_int, f_n)
    names = ["f_x", "f_y", "m_z"]
    a = as_vector(F1, 3, "a list [f_x, f_y, m_z] for F_1 (N, N, N m)")
    if isinstance(a, CheckResult):
        return a
    alpha = Geometry().alpha
    if f_n != 0 and np.allclose(a, F1_ok - 2.0 * alpha * np.array([0.0, f_n, 0.0]), atol=1e-3):
        return CheckResult(
            False,
            "The sign of the contact term: F_c = J_c^T f_n is the force "
            "the object exerts on the disc, so the disc pushes back with "
            "-F_c and the arms carry less than the weight when f_n < 0.",
        )
    res = compare_vector(
        a,
        F1_ok,
        1e-3,
        1e-3,
        [f"F_1 {n}" for n in names],
        "Use (11) with p'' = 0 and no disturbance: F_1 = alpha (G_0 + F_c) + "
        f"f_int, with F_c = J_c^T f_n, J_c = [0, 1, 0] at the top and g = {Geometry().g:g} m/s^2.",
    )
    if not res or F2 is None:
        return res
    b = as_vector(F2, 3, "a list [f_x, f_y, m_z] for F_2 (N, N, N m)")
    if isinstance(b, CheckResult):
        return b
    res2 = compare_vector(
        b,
        F2_ok,
        1e-3,
        1e-3,
        [f"F_2 {n}" for n in names],
        "F_2 = (1 - alpha)(G_0 + F_c) - f_int: the internal force enters with the opposite sign.",
    )
    if not res2:
        return res2
    return CheckResult(
        True,
        f"F_1 = {format_vector(F1_ok)}, F_2 = {format_vector(F2_ok)}: they sum to the weight "
        "minus the disc's push, and (1 - alpha) F_1 - alpha F_2 = f_int.",
    )


def check_closed_chain_dof(
    answer, n1: int = 4, n2: int = 4, n0: int = 3, m: int = 1
) -> CheckResult:
    """Degrees of freedom k = n1 + n2 - (n0 + n_c) of a closed chain (default: two
    four-joint planar arms holding the object on the circle)."""
    if answer is None:
        return no_answer("an integer")
    try:
        k = float(answer)
    except (TypeError, ValueError):
        return CheckResult(False, f"Expected an integer, got {answer!r}.")
    expected = n1 + n2 - (n0 + m)
    if k == expected:
        return CheckResult(
            True,
            f"k = {n1} + {n2} - ({n0} + {m}) = {expected}: "
            f"{n0 - m} for the object on the surface and "
            f"{expected - (n0 - m)} for the arms' self-motion.",
        )
    if k == n1 + n2 - n0:
        return CheckResult(False, "That forgets the surface: the circle takes away n_c more.")
    if k == n0 - m:
        return CheckResult(
            False,
            f"{n0 - m} is the object's freedom on the surface; redundant "
            "arms add self-motion (n_i > n_0).",
        )
    return CheckResult(
        False,
        f"k = n1 + n2 - (n0 + n_c) with n1 = {n1}, n2 = {n2}, n0 = {n0}, "
        f"n_c = {m}; {answer!r} is not it.",
    )


#: N, the vertical force robot 2's wrist may carry in the load-sharing exercise.
LOAD_LIMIT_ROBOT2 = 40.0


def _static_load() -> np.ndarray:
    """G_0 + F_c at the top of the circle, at rest, f_n = -50 N (exercise ex-static-grasp)."""

    geo, obj = Geometry(), ObjectParams()
    return np.array([0.0, obj.m0 * geo.g - 50.0, 0.0])


def check_load_sharing(alpha, f_int_y) -> CheckResult:
    """A load-sharing weight alpha that leaves robot 2 at most 40 N of the static load at the top
    (with f_int = 0), and the internal force f_int,y (N) that this alpha assigns to the hand
    wrenches F_1 = F_2 = [0, 73, 0] of the alpha = 0.5 grasp. Tolerance 1e-3."""
    if alpha is None or f_int_y is None:
        return no_answer("two numbers: alpha and f_int,y in N")
    a = as_float(alpha, "a number: alpha between 0 and 1")
    if isinstance(a, CheckResult):
        return a
    f = as_float(f_int_y, "a number: f_int,y in N")
    if isinstance(f, CheckResult):
        return f

    W = _static_load()
    a_min = 1.0 - LOAD_LIMIT_ROBOT2 / W[1]
    if not 0.0 <= a <= 1.0:
        return CheckResult(False, f"alpha = {a:g} is outside 0 <= alpha <= 1 of (10).")
    if isclose(a, 1.0 - a_min, abs_tol=1e-3) or a < 0.5:
        return CheckResult(
            False,
            f"With alpha = {a:g} robot 2 carries (1 - alpha) {W[1]:g} = {(1 - a) * W[1]:.1f} N: "
            "F_2 = (1 - alpha)(G_0 + F_c), so robot 2's share shrinks as alpha grows.",
        )
    if (1.0 - a) * W[1] > LOAD_LIMIT_ROBOT2 * (1 + 1e-3):  # a printed bound, rounded, is right
        return CheckResult(
            False,
            f"Robot 2 still carries {(1 - a) * W[1]:.2f} N > {LOAD_LIMIT_ROBOT2:g} N: "
            f"alpha must be at least 1 - 40/{W[1]:g}.",
        )
    half = 0.5 * W
    expected = float(internal_force(half, half, a)[1])
    if isclose(f, 0.0, abs_tol=1e-3) and not isclose(expected, 0.0, abs_tol=1e-3):
        return CheckResult(
            False,
            "f_int = (1 - alpha) F_1 - alpha F_2 (10) depends on alpha: the same hand wrenches "
            "split differently look like an internal force.",
        )
    if not isclose(f, expected, rel_tol=1e-3, abs_tol=1e-3):
        return CheckResult(
            False,
            f"alpha = {a:g} is a good choice, but f_int,y = {f:.4g} N is not "
            "(1 - alpha) F_1y - alpha F_2y with F_1y = F_2y = 73 N.",
        )
    return CheckResult(
        True,
        f"alpha = {a:g} (>= {a_min:.4f}) and f_int,y = {expected:.2f} N: with this alpha the "
        "controller would read the unsqueezed grasp as a vertical internal force and act on it.",
    )


def check_jq_condition_at_top(answer) -> CheckResult:
    """Cond(J_q) of (17) for the object at rest at the top of the circle (x = 0,
    theta = 0), both arms elbow up. Tolerance 1 % relative."""
    c = as_float(answer, "a number: the condition number sigma_max / sigma_min")
    if isinstance(c, CheckResult):
        return c

    expected = float(condition_along_circle([0.0]).jq[0])
    if c < 1.0:
        return CheckResult(
            False, "A condition number is sigma_max / sigma_min >= 1; did you divide the other way?"
        )
    if isclose(c, expected**2, rel_tol=1e-2):
        return CheckResult(
            False,
            "That is cond(J_q)^2 (the condition of J_q^T J_q); take the "
            "singular values of J_q itself.",
        )
    if isclose(c, expected, rel_tol=1e-2):
        return CheckResult(
            True, f"cond(J_q) = {expected:.3f} at the top: the best-conditioned point of the path."
        )
    return CheckResult(
        False,
        f"{c:.4g} is not it. Build q with manifold_state([0, 0], [0, 0], "
        "...) and take np.linalg.cond(transformation_jacobian(q, ...)).",
    )


def check_jq_singular_x(answer) -> CheckResult:
    """All the positions x (m) of the object on the upper half of the circle where J_q of (17)
    becomes singular for the choice r_p = [x, theta]: a list of numbers, in any order
    (x = -d3 and x = +d3). Tolerance 1e-2 m each."""
    if answer is None:
        return no_answer("a list of the positions x in m, e.g. [-0.1, 0.2]")
    try:
        vals = sorted(answer) if isinstance(answer, (set, frozenset)) else answer
        xs = sorted(float(v) for v in np.atleast_1d(np.asarray(vals, dtype=float)).ravel())
    except (TypeError, ValueError):
        return CheckResult(False, f"Expected a list of positions x in m, got {answer!r}.")
    if not xs or not np.all(np.isfinite(xs)):
        return CheckResult(False, f"Expected finite positions x in m, got {answer!r}.")
    d3 = Geometry().d3
    tol = 1e-2 + 1e-9  # 1 cm, with room for the round-off of an answer such as 0.71 - 0.7
    if any(abs(x) > d3 + tol for x in xs):
        return CheckResult(False, f"|x| > d3 = {d3} m is off the circle.")
    wrong = [x for x in xs if abs(abs(x) - d3) > tol]
    if wrong:
        return CheckResult(
            False,
            f"At x = {wrong[0]:+.3g} m the circle's tangent is not vertical, so a motion along "
            "it always changes x. Look where sin(phi) = 0.",
        )
    signs = {x > 0 for x in xs}
    if len(signs) < 2:
        return CheckResult(
            False,
            f"x = {xs[0]:+.2f} m is one of them; the circle is symmetric: where is the other?",
        )
    return CheckResult(
        True,
        f"x = -d3 and x = +d3 = ±{d3} m: there the circle's tangent is vertical, the object "
        "can move without changing x, and x stops being a coordinate of the motion.",
    )


def check_property4_ratio(answer, expected: float | None = None) -> CheckResult:
    """The ratio lambda_max(M(q)) / k_q'' between the largest eigenvalue of the
    closed-chain inertia (13) along the path and Property 4's printed bound. Tolerance 2 %."""
    r = as_float(answer, "a number: the ratio")
    if isinstance(r, CheckResult):
        return r
    if expected is None:
        b = inertia_bounds(paper_scenario())
        expected = b.kq_hi / b.kq_hi_paper
    if isclose(r, 1.0 / expected, rel_tol=2e-2):
        return CheckResult(
            False, "That is the inverse ratio: divide the largest eigenvalue by the bound."
        )
    if isclose(r, expected, rel_tol=2e-2):
        return CheckResult(
            True,
            f"lambda_max(M) is {expected:.2f} times the printed k_q'': the "
            "object term alpha A_i^T M_0 A_i is missing from Property 4.",
        )
    return CheckResult(
        False,
        f"{r:.3g} is not it. Take the largest eigenvalue of the 6 x 6 M(q) "
        "of (13) over the path, and divide it by max(k_1'', k_2'') of the "
        "arms alone.",
    )


#: (squeeze [N], robot 1's vertical limit [N], robot 2's vertical limit [N]) of the squeeze design.
SQUEEZE_SPEC = (20.0, 120.0, 40.0)


def check_squeeze_design(alpha, f_int_x) -> CheckResult:
    """A load-sharing weight alpha and an internal force f_int = [f_int_x, 0, 0] (N) with which, at
    rest at the top of the circle (f_n = -50 N), the hands squeeze the object with 20 N (robot 1
    pushes along +X, robot 2 along -X, 20 N each) and carry at most 120 N (robot 1) and 40 N
    (robot 2) vertically, by (10)-(11). Any pair that meets the specification is right."""
    if alpha is None or f_int_x is None:
        return no_answer("two numbers: alpha and f_int,x in N")
    a = as_float(alpha, "a number: alpha between 0 and 1")
    if isinstance(a, CheckResult):
        return a
    fx = as_float(f_int_x, "a number: f_int,x in N")
    if isinstance(fx, CheckResult):
        return fx
    if not 0.0 <= a <= 1.0:
        return CheckResult(False, f"alpha = {a:g} is outside 0 <= alpha <= 1 of (10).")
    squeeze, lim1, lim2 = SQUEEZE_SPEC
    W = _static_load()
    f_int = np.array([fx, 0.0, 0.0])
    F1, F2 = a * W + f_int, (1.0 - a) * W - f_int
    if isclose(fx, -squeeze, abs_tol=1e-6):
        return CheckResult(
            False,
            "With f_int,x = -20 N robot 1 pulls along -X and robot 2 along +X: that stretches the "
            "object. F_1 = alpha (G_0 + F_c) + f_int, so a squeeze needs f_int,x > 0.",
        )
    if not isclose(F1[0], squeeze, abs_tol=1e-6) or not isclose(F2[0], -squeeze, abs_tol=1e-6):
        return CheckResult(
            False,
            f"The hands push with F_1x = {F1[0]:.4g} N and F_2x = {F2[0]:.4g} N; a squeeze of "
            f"{squeeze:g} N needs +{squeeze:g} and -{squeeze:g}: f_int,x is the squeeze itself.",
        )
    if F2[1] > lim2 * (1 + 1e-3):  # a printed bound of alpha, rounded, is right
        return CheckResult(
            False,
            f"Robot 2 carries (1 - alpha) {W[1]:g} = {F2[1]:.2f} N > {lim2:g} N: raise alpha.",
        )
    if F1[1] > lim1 * (1 + 1e-3):
        return CheckResult(
            False, f"Robot 1 carries alpha {W[1]:g} = {F1[1]:.2f} N > {lim1:g} N: lower alpha."
        )
    return CheckResult(
        True,
        f"alpha = {a:g}, f_int = [{fx:g}, 0, 0]: F_1 = {format_vector(F1)}, F_2 = "
        f"{format_vector(F2)}; alpha may lie in [{1 - lim2 / W[1]:.3f}, {lim1 / W[1]:.3f}], and "
        "the squeeze does not depend on it.",
    )
