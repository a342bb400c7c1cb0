"""Tools from nonlinear control, computed on the one-degree-of-freedom system.

The chapter "Tools from nonlinear control" states and proves, on the mass of
:mod:`dualarm.sliding1d`, the results the paper's Theorem 1 rests on. This module computes
them, each function naming the result it implements:

* Lyapunov's direct method: V = m s^2 / 2 and its rate along the continuous-time law
  (:func:`lyapunov_rate`);
* the comparison lemma: the envelope of |s(t)| that d|s|/dt <= -a |s| - eta gives
  (:func:`comparison_envelope`), and that of |e(t)| once |s| <= Delta
  (:func:`precision_envelope`);
* finite-time convergence from V' <= -a V - c sqrt(V) (:func:`settling_time_bound`; for the
  mass, :func:`lyapunov_reaching_bound`): the form of the paper's (26);
* Filippov solutions and the equivalent control: the weight of Filippov's convex combination
  on the surface (:func:`filippov_weight`), and for several inputs the sliding velocity found
  in Filippov's convex hull by linear programming (:func:`filippov_sliding`), to compare with
  the equivalent control; a second mass on the first gives a two-input example
  (:func:`cart_slider_inertia`, :func:`two_input_sliding`);
* the matching condition: the projection of the sliding motion (:func:`sliding_projection`)
  and the split of a disturbance into matched and unmatched parts (:func:`matched_split`);
  :func:`simulate_on_belt` runs the law against an unmatched disturbance, a conveyor belt
  under the mass.

Everything here is continuous-time theory except :func:`simulate_on_belt`, which runs the
sampled law (zero-order hold at T_s) like :func:`dualarm.sliding1d.simulate_1d`.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog

from dualarm.base import validate as _validate
from dualarm.sliding1d import (
    SlidingCase,
    SlidingRun,
    acceleration,
    control_input,
    desired_position,
    equivalent_control,
    switching_gain,
)

__all__ = [
    "LyapunovRate",
    "FilippovSliding",
    "lyapunov_rate",
    "comparison_envelope",
    "precision_envelope",
    "settling_time_bound",
    "lyapunov_reaching_bound",
    "filippov_weight",
    "filippov_weight_along",
    "filippov_sliding",
    "cart_slider_inertia",
    "two_input_sliding",
    "sliding_projection",
    "matched_split",
    "simulate_on_belt",
]


def _position_case(case) -> SlidingCase:
    if not isinstance(case, SlidingCase):
        raise TypeError(f"case must be a SlidingCase, got {type(case).__name__}")
    if case.task.mode != "position":
        raise ValueError(f"case.task.mode must be 'position' (free motion), got {case.task.mode!r}")
    return case


def _free(case: SlidingCase, x: float) -> None:
    if x > case.plant.x_w:
        raise ValueError(
            f"x = {x:g} m is beyond the wall at x_w = {case.plant.x_w:g} m: these results are "
            "for free motion"
        )


def _surface_state(case: SlidingCase, t: float, x: float, v: float) -> tuple[float, float]:
    """(s [m/s], a_r [m/s^2]) of the position law at (t, x, v)."""
    x_d, v_d, a_d = desired_position(case.task, t)
    lam = case.gains.lam
    return (v - v_d) + lam * (x - x_d), a_d - lam * (v - v_d)


@dataclass(frozen=True)
class LyapunovRate:
    """V = m s^2 / 2 and its rate along the continuous-time law, with the bound it must meet.

    Attributes
    ----------
    V : float
        m s^2 / 2 [J] (m the true mass, s in m/s).
    V_dot : float
        dV/dt = m s s' [W] along the true plant with the law applied at this state.
    bound : float
        -R s^2 - eps |s| [W], eps = (m_hat + delta_m) eta: what the reaching condition
        guarantees (everywhere for sgn; where |s| >= Delta for sat).
    """

    V: float
    V_dot: float
    bound: float


def lyapunov_rate(case: SlidingCase, t: float, x: float, v: float) -> LyapunovRate:
    """Lyapunov's direct method on the mass: V = m s^2 / 2 and V' at the state (t, x, v).

    The law :func:`dualarm.sliding1d.control_input` is evaluated at the state itself (the
    continuous-time law, no sampling) and the true plant gives s' = x'' - a_r. The 1-D (29)-(31):
    m s s' = (m_hat - m) a_r s + d s - R s^2 - k s sgn(s) <= -R s^2 - eps |s|.

    Parameters
    ----------
    case : SlidingCase
        A position-control case (``task.mode == "position"``).
    t : float
        Time [s].
    x, v : float
        Position [m], in free motion (x <= x_w), and velocity [m/s].
    """
    case = _position_case(case)
    t = _validate.real(t, "t")
    x, v = _validate.real(x, "x"), _validate.real(v, "v")
    _free(case, x)
    u, s = control_input(case, t, x, v, 0.0, 0.0)
    _, a_r = _surface_state(case, t, x, v)
    s_dot = acceleration(case.plant, t, x, v, u) - a_r
    m = case.plant.m
    eps = (case.knowledge.m_hat + case.knowledge.delta_m) * case.gains.eta
    return LyapunovRate(
        V=0.5 * m * s * s, V_dot=m * s * s_dot, bound=-case.gains.R * s * s - eps * abs(s)
    )


def comparison_envelope(s0: float, a: float, eta: float, t) -> np.ndarray:
    """The comparison lemma's bound on |s(t)| from d|s|/dt <= -a |s| - eta.

    The solution of the comparison equation y' = -a y - eta, y(0) = |s0|, floored at 0:
    (|s0| + eta / a) exp(-a t) - eta / a, or |s0| - eta t for a = 0. It reaches 0 at
    :func:`dualarm.sliding1d.reaching_time_bound_1d`.

    Parameters
    ----------
    s0 : float
        s(0).
    a : float
        Linear rate [1/s], >= 0.
    eta : float
        Constant rate [units of s per second], >= 0.
    t : array_like
        Times [s], >= 0.
    """
    s0 = abs(_validate.real(s0, "s0"))
    a = _validate.real(a, "a", lo=0.0)
    eta = _validate.real(eta, "eta", lo=0.0)
    t = np.asarray(t, dtype=float)
    if np.any(~np.isfinite(t)) or np.any(t < 0):
        raise ValueError("t must be finite times >= 0")
    if a == 0.0:
        y = s0 - eta * t
    else:
        y = (s0 + eta / a) * np.exp(-a * t) - eta / a
    return np.maximum(y, 0.0)


def precision_envelope(e0: float, Delta: float, lam: float, t) -> np.ndarray:
    """The comparison lemma's bound on |e(t)| while |s| <= Delta, with s = e' + lam e.

    From e' = -lam e + s: d|e|/dt <= -lam |e| + Delta, so
    |e(t)| <= exp(-lam t) |e0| + (Delta / lam)(1 - exp(-lam t)), which tends to Delta / lam:
    the guaranteed precision :func:`dualarm.sliding1d.guaranteed_precision`.

    Parameters
    ----------
    e0 : float
        e at the start of the interval [m].
    Delta : float
        Bound on |s| [m/s], >= 0.
    lam : float
        lambda [1/s], > 0.
    t : array_like
        Times since the start [s], >= 0.
    """
    e0 = abs(_validate.real(e0, "e0"))
    Delta = _validate.real(Delta, "Delta", lo=0.0)
    lam = _validate.real(lam, "lam", lo=0.0, lo_open=True)
    t = np.asarray(t, dtype=float)
    if np.any(~np.isfinite(t)) or np.any(t < 0):
        raise ValueError("t must be finite times >= 0")
    decay = np.exp(-lam * t)
    return decay * e0 + (Delta / lam) * (1.0 - decay)


def settling_time_bound(V0: float, c: float, a: float = 0.0) -> float:
    """Finite-time convergence: the time by which V' <= -a V - c sqrt(V) brings V to 0.

    With W = sqrt(V), W' <= -(a / 2) W - c / 2 while V > 0, so (comparison lemma)
    T <= 2 sqrt(V0) / c for a = 0 and T <= (2 / a) ln(1 + a sqrt(V0) / c) for a > 0: the form
    of the paper's (26) with a = c3 and c = c4.

    Parameters
    ----------
    V0 : float
        V(0), >= 0.
    c : float
        The coefficient of sqrt(V) [units of sqrt(V) per second], > 0.
    a : float
        The coefficient of V [1/s], >= 0.

    Returns
    -------
    float
        The bound [s].
    """
    V0 = _validate.real(V0, "V0", lo=0.0)
    c = _validate.real(c, "c", lo=0.0, lo_open=True)
    a = _validate.real(a, "a", lo=0.0)
    w0 = math.sqrt(V0)
    if a == 0.0:
        return 2.0 * w0 / c
    return 2.0 / a * math.log1p(a * w0 / c)


def lyapunov_reaching_bound(case: SlidingCase) -> float:
    """The reaching time of the mass from its initial state, by :func:`settling_time_bound`.

    V = m s^2 / 2 obeys V' <= -(2 R / m) V - eps sqrt(2 / m) sqrt(V); for every mass of the
    box, m <= m_max = m_hat + delta_m, so a = 2 R / m_max, c = eps sqrt(2 / m_max) and
    V0 <= m_max s(0)^2 / 2 hold for all of them (the 1-D c3, c4 and V0 of (27)). The result
    equals :func:`dualarm.sliding1d.reaching_time_bound_1d` with a = R / m_max: two routes, one
    bound.
    """
    case = _position_case(case)
    s0, _ = _surface_state(case, 0.0, case.x0, case.v0)
    m_max = case.knowledge.m_hat + case.knowledge.delta_m
    eps = m_max * case.gains.eta
    if eps == 0.0:
        return math.inf
    return settling_time_bound(
        0.5 * m_max * s0 * s0, eps * math.sqrt(2.0 / m_max), 2.0 * case.gains.R / m_max
    )


def filippov_weight(case: SlidingCase, t: float, x: float, v: float) -> float:
    """The weight psi of Filippov's convex combination on the surface, for the sgn law.

    Across s = 0 the input jumps between u+ = u_hat - K_s (s > 0) and u- = u_hat + K_s
    (s < 0), u_hat = m_hat a_r - R s, K_s the switching gain. The Filippov velocity
    psi F+ + (1 - psi) F- is tangent to the surface exactly when psi u+ + (1 - psi) u- equals
    the equivalent control u_eq (:func:`dualarm.sliding1d.equivalent_control`):
    psi = (u_hat + K_s - u_eq) / (2 K_s). A sliding motion exists where 0 < psi < 1, i.e.
    |u_eq - u_hat| < K_s.

    Parameters
    ----------
    case : SlidingCase
        A position-control case.
    t : float
        Time [s].
    x, v : float
        Position [m] (free motion) and velocity [m/s], on or near the surface.

    Returns
    -------
    float
        psi, the share of time the input spends at u+ (dimensionless).
    """
    case = _position_case(case)
    t = _validate.real(t, "t")
    x, v = _validate.real(x, "x"), _validate.real(v, "v")
    _free(case, x)
    s, a_r = _surface_state(case, t, x, v)
    k = switching_gain(case, a_r)
    if k == 0.0:
        raise ValueError("the switching gain is 0: there is no Filippov combination to weigh")
    u_hat = case.knowledge.m_hat * a_r - case.gains.R * s
    return (u_hat + k - equivalent_control(case, t, x, v)) / (2.0 * k)


def filippov_weight_along(run: SlidingRun) -> np.ndarray:
    """:func:`filippov_weight` at every sample of a position run (its own case), one per t_k."""
    if not isinstance(run, SlidingRun):
        raise TypeError(f"run must be a SlidingRun, got {type(run).__name__}")
    return np.array(
        [filippov_weight(run.case, t, x, v) for t, x, v in zip(run.t, run.x, run.v, strict=True)]
    )


@dataclass(frozen=True)
class FilippovSliding:
    """A sliding motion on the intersection of the surfaces s = 0, from Filippov's hull.

    Attributes
    ----------
    exists : bool
        True when a convex combination of the vertex velocities is tangent to every surface
        with the combined input strictly inside the box: a tangent Filippov velocity. It is a
        sliding motion when the surfaces attract, which depends on which of lo_i, hi_i acts on
        which side of s_i = 0; this function is not told that, and does not check it.
    u_bar : ndarray (m,)
        The input of that combination (NaN where none is tangent).
    u_eq : ndarray (m,)
        The equivalent control -(S G)^{-1} S f, computed by a linear solve.
    weights : ndarray (2**m,)
        The convex weights of the vertices (NaN where none is tangent).
    """

    exists: bool
    u_bar: np.ndarray
    u_eq: np.ndarray
    weights: np.ndarray


def filippov_sliding(Sf, SG, lo, hi) -> FilippovSliding:
    """Filippov's sliding velocity on s = 0 for s' = S f + S G u, u_i switching in [lo_i, hi_i].

    Each input u_i jumps between lo_i and hi_i on its own surface s_i = 0, so on the
    intersection the Filippov set is the convex hull of the 2^m velocities S f + S G v_j,
    v_j the vertices of the box. A linear program looks for convex weights whose combination
    is tangent to every surface (s' = 0); the combined input is u_bar = sum_j w_j v_j. The
    equivalent control u_eq = -(S G)^{-1} S f is computed separately, by a linear solve: the
    two agree whenever a sliding motion exists (the chapter proves it).

    Parameters
    ----------
    Sf : array_like (m,)
        S f, the drift of s.
    SG : array_like (m, m)
        S G, the input matrix of s; invertible.
    lo, hi : array_like (m,)
        The two values of each input, lo < hi; m <= 8.
    """
    Sf = _validate.real_array(Sf, "Sf", (0, 1, 2)).reshape(-1)
    m = Sf.size
    if not 1 <= m <= 8:
        raise ValueError(f"Sf must have 1 to 8 entries, got {m}")
    SG = _validate.array(SG, "SG", (m, m))
    lo = _validate.array(lo, "lo", (m,))
    hi = _validate.array(hi, "hi", (m,))
    if not np.all(np.isfinite(Sf)):
        raise ValueError("Sf must be finite")
    if np.any(hi <= lo):
        raise ValueError("every hi must exceed its lo")
    if np.linalg.cond(SG) > 1e12:
        raise ValueError("SG must be invertible (the surfaces must depend on the inputs)")
    u_eq = -np.linalg.solve(SG, Sf)
    vertices = np.array(list(itertools.product(*zip(lo, hi, strict=True))))  # (2^m, m)
    velocities = Sf[None, :] + vertices @ SG.T  # s' at each vertex
    A_eq = np.vstack([velocities.T, np.ones(len(vertices))])
    b_eq = np.concatenate([np.zeros(m), [1.0]])
    # HiGHS's default feasibility tolerance (1e-7) would leave s' up to 1e-7 off zero, and
    # u_bar as far from u_eq: ask for round-off instead
    res = linprog(
        np.zeros(len(vertices)),
        A_eq=A_eq,
        b_eq=b_eq,
        bounds=(0.0, None),
        method="highs",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    if res.status != 0:
        nan = np.full(m, np.nan)
        return FilippovSliding(False, nan, u_eq, np.full(len(vertices), np.nan))
    weights = np.clip(res.x, 0.0, None)  # the solver's feasibility tolerance: no negatives
    weights = weights / weights.sum()
    u_bar = weights @ vertices
    margin = 1e-9 * (1.0 + np.abs(vertices).max())
    inside = bool(np.all(u_bar > lo + margin) and np.all(u_bar < hi - margin))
    return FilippovSliding(inside, u_bar, u_eq, weights)


def cart_slider_inertia(m_a: float, m_b: float) -> np.ndarray:
    """Inertia [kg] of a cart (mass m_a) carrying a slider (mass m_b) on a line.

    Coordinates r = [x_1, x_2]: the cart's position and the slider's position relative to the
    cart. The kinetic energy m_a x_1'^2 / 2 + m_b (x_1' + x_2')^2 / 2 gives
    H = [[m_a + m_b, m_b], [m_b, m_b]]: two inputs (the generalised forces on x_1 and x_2) and
    an inertia that couples them, like the H of (18).
    """
    m_a = _validate.real(m_a, "m_a", lo=0.0, lo_open=True)
    m_b = _validate.real(m_b, "m_b", lo=0.0, lo_open=True)
    return np.array([[m_a + m_b, m_b], [m_b, m_b]])


def two_input_sliding(H, H_hat, a_r, d, k) -> FilippovSliding:
    """Filippov's sliding motion of a two-input law on H r'' = T + d, on s = 0.

    The law T = H_hat a_r - R s - k o sgn(s) (o: element-wise), with s = r' - r_eq' and
    s' = H^{-1} (T + d) - a_r. On s = 0 the input ranges over the box H_hat a_r + [-k, k]:
    :func:`filippov_sliding` with S f = H^{-1} (H_hat a_r + d) - a_r and S G = H^{-1}, shifted
    by H_hat a_r. The equivalent control is T_eq = H a_r - d, and the sliding motion exists
    exactly when |((H - H_hat) a_r - d)_i| < k_i for each row.

    Parameters
    ----------
    H, H_hat : array_like (2, 2)
        True and estimated inertia [kg], symmetric positive definite.
    a_r : array_like (2,)
        The reference acceleration r_eq'' [m/s^2].
    d : array_like (2,)
        The disturbance [N].
    k : array_like (2,)
        The switching gains [N], > 0.
    """
    H = _validate.array(H, "H", (2, 2))
    H_hat = _validate.array(H_hat, "H_hat", (2, 2))
    a_r = _validate.array(a_r, "a_r", (2,))
    d = _validate.array(d, "d", (2,))
    k = _validate.array(k, "k", (2,), positive=True)
    for name, M in (("H", H), ("H_hat", H_hat)):
        if not np.allclose(M, M.T) or np.linalg.eigvalsh(M).min() <= 0:
            raise ValueError(f"{name} must be symmetric positive definite")
    Hinv = np.linalg.inv(H)
    base = H_hat @ a_r
    res = filippov_sliding(Hinv @ (base + d) - a_r, Hinv, -k, k)
    return FilippovSliding(res.exists, res.u_bar + base, res.u_eq + base, res.weights)


def sliding_projection(S, G) -> np.ndarray:
    """P = I - G (S G)^{-1} S: the sliding motion on S x = const is x' = P (f + E w).

    On the surface the equivalent control removes every component of the velocity that S sees
    along the input directions G: P G = 0 and S P = 0.

    Parameters
    ----------
    S : array_like (m, n)
        The surface's Jacobian ds/dx.
    G : array_like (n, m)
        The input matrix; S G invertible.
    """
    S = np.atleast_2d(_validate.real_array(S, "S"))
    m, n = S.shape
    G = _validate.real_array(G, "G")
    if G.size != n * m:
        raise ValueError(f"G must have shape ({n}, {m}) (S is {m} x {n}), got shape {G.shape}")
    G = G.reshape(n, m)
    SG = S @ G
    if np.linalg.cond(SG) > 1e12:
        raise ValueError("S G must be invertible")
    return np.eye(n) - G @ np.linalg.solve(SG, S)


def matched_split(G, E) -> tuple[np.ndarray, np.ndarray]:
    """E = G K + E_perp: the matched part G K (in the range of G) and the unmatched E_perp.

    K = G^+ E (least squares), so E_perp is orthogonal to the range of G. A disturbance E w
    satisfies the matching condition exactly when E_perp = 0; then the sliding motion does
    not depend on w (:func:`sliding_projection` annihilates G K).

    Parameters
    ----------
    G : array_like (n, m)
    E : array_like (n, p)

    Returns
    -------
    K : ndarray (m, p)
    E_perp : ndarray (n, p)
    """
    G = _validate.real_array(G, "G")
    G = G.reshape(G.shape[0], -1)
    E = _validate.real_array(E, "E")
    if E.shape[0] != G.shape[0]:
        raise ValueError(f"E must have {G.shape[0]} rows, as G has, got shape {E.shape}")
    E = E.reshape(G.shape[0], -1)
    K = np.linalg.lstsq(G, E, rcond=None)[0]
    return K, E - G @ K


def _disturbance_impulses(case: SlidingCase, t0: float, tau: float) -> tuple[float, float]:
    """(int_0^tau d, int_0^tau int_0^sigma d) for d = d_bias + d_amp sin(d_freq t) from t0."""
    p = case.plant
    i1, i2 = p.d_bias * tau, 0.5 * p.d_bias * tau * tau
    w = p.d_freq
    if w > 0.0 and p.d_amp != 0.0:
        c0, s0 = math.cos(w * t0), math.sin(w * t0)
        i1 += p.d_amp / w * (c0 - math.cos(w * (t0 + tau)))
        i2 += p.d_amp / w * (tau * c0 - (math.sin(w * (t0 + tau)) - s0) / w)
    return i1, i2


def simulate_on_belt(case: SlidingCase, v_b: float, t_final: float) -> SlidingRun:
    """The sampled position law with the mass on a conveyor belt of unknown speed v_b.

    The mass slides on a belt that moves at the constant speed ``v_b``: its position x is
    measured against the ground, its velocity v against the belt (an encoder on the belt), so
    the plant is x' = v + v_b, m v' = u + d(t). The controller of
    :func:`dualarm.sliding1d.control_input` takes (x, v) as if v were x'. The drift v_b enters
    the position equation, not the input's: it is not matched, and on s = 0 the error obeys
    e' = -lam e + v_b, settling at v_b / lam whatever the switching gain. Free motion only; each
    hold interval is integrated in closed form.

    Parameters
    ----------
    case : SlidingCase
        A position-control case; the mass must stay off the wall (x <= x_w).
    v_b : float
        Belt speed [m/s].
    t_final : float
        Simulated time [s], in (0, 100].

    Returns
    -------
    SlidingRun
        ``v`` is the ground velocity v + v_b; ``s`` the switching function the law computed
        from the measured (belt) velocity; ``f`` is 0.
    """
    case = _position_case(case)
    v_b = _validate.real(v_b, "v_b")
    t_final = _validate.real(t_final, "t_final", lo=0.0, hi=100.0, lo_open=True)
    n = int(math.floor(t_final / case.Ts + 1e-9)) + 1
    m = case.plant.m
    x, v = case.x0, case.v0 - v_b  # v: velocity against the belt
    out = np.empty((n, 6))
    for k in range(n):
        t = k * case.Ts
        _free(case, x)
        u, s = control_input(case, t, x, v, 0.0, 0.0)
        out[k] = (t, x, v + v_b, desired_position(case.task, t)[0], s, u)
        i1, i2 = _disturbance_impulses(case, t, case.Ts)
        h = case.Ts
        x, v = x + (v + v_b) * h + (0.5 * u * h * h + i2) / m, v + (u * h + i1) / m
    cols = out.T
    zeros = np.zeros(n)
    return SlidingRun(
        case=case,
        t=cols[0].copy(),
        x=cols[1].copy(),
        v=cols[2].copy(),
        x_d=cols[3].copy(),
        f=zeros,
        I_ef=zeros.copy(),
        s=cols[4].copy(),
        u=cols[5].copy(),
        in_contact=np.zeros(n, dtype=bool),
    )
