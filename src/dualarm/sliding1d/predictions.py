"""What the linear theory of the warm-up predicts for a run, and how to test a run against it.

The chapter's panels state claims beside their runs; these functions compute the prediction
each claim rests on, so that a status line, a cell and a test all compare a run with the same
numbers:

* :func:`force_loop_gain_limit`: the K_f limit of the sampled force loop inside the boundary
  layer, with the integral of the force error as the second state (the 2 x 2 map of
  :func:`dualarm.sliding1d.force_loop_1d`), beside the limit 2 / m_hat of the "+ B f" recursion
  alone;
* :func:`observed_force_gain_limit`: where the simulated loop gives way, by bisection;
* :func:`force_runs_from_rest`: runs at several K_f that start at rest against the wall;
* :func:`layer_error_bound`: the bound |e(t)| <= |e(t_1)| e^{-lam (t - t_1)} + (Delta / lam)
  (1 - e^{-lam (t - t_1)}) that holds once |s| <= Delta from t_1 on, with the transient in it;
* :func:`layer_chatters`: whether the sampled boundary layer is thinner than its limit
  :func:`dualarm.sliding1d.min_boundary_layer`, where it chatters like sgn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from dualarm.base import validate as _validate
from dualarm.sliding1d import (
    SlidingCase,
    SlidingRun,
    at_rest_against_wall,
    guaranteed_precision,
    min_boundary_layer,
    simulate_1d,
    switching_gain,
)

__all__ = [
    "force_loop_gain_limit",
    "force_run_converges",
    "observed_force_gain_limit",
    "force_runs_from_rest",
    "LayerErrorBound",
    "layer_error_bound",
    "layer_chatters",
]


def _case(case) -> SlidingCase:
    return _validate.instance(case, "case", SlidingCase)


def force_loop_gain_limit(case: SlidingCase) -> float:
    """The largest K_f [1/kg] for which the sampled force loop converges inside the layer.

    The per-sample map of (e_f, int e_f) of :func:`dualarm.sliding1d.force_loop_1d` is
    A = [[Gamma, -G K_f], [T_s Gamma, 1 - T_s G K_f]], Gamma = 1 - m_hat K_f, G = R + k / Delta
    (sat; G = R with sgn), k = eps + D_bar. (With G = 0 the integral is not fed back: A keeps an
    eigenvalue 1 and the limit is that of Gamma alone, 2 / m_hat.) Its determinant is Gamma and
    its trace Gamma + 1 - T_s G K_f, so by Jury's test both eigenvalues lie inside the unit
    circle exactly when |Gamma| < 1 and 1 + Gamma > |Gamma + 1 - T_s G K_f|, i.e. when

        0 < K_f < 4 / (2 m_hat + T_s G)   (= (2 / m_hat) / (1 + T_s G / (2 m_hat))).

    The "+ B f" recursion alone (the integral held) gives 2 / m_hat; the integral lowers the
    limit by the factor 1 / (1 + T_s G / (2 m_hat)), so the limit does depend on T_s. Like the
    map, the limit leaves out the delta_m |a_r| = delta_m K_f |e_f| part of the switching gain,
    which is of second order at e_f = s_f = 0.
    """
    case = _case(case)
    g = case.gains
    G = g.R + (switching_gain(case, 0.0) / g.Delta if g.switching == "sat" else 0.0)
    return 4.0 / (2.0 * case.knowledge.m_hat + case.Ts * G)


def force_run_converges(run: SlidingRun) -> bool:
    """True when a force-mode run stays in contact at every sample after the first and its
    force error over the last fifth of the run is below half its initial one (or 0.5 N).

    A loop past its limit grows its force error until the law asks for a pull, which the wall
    cannot give: the mass leaves it. The margin of 0.5 N leaves room for the ripple that the
    disturbance d(t) keeps up when K_f is small.
    """
    if not isinstance(run, SlidingRun):
        raise TypeError(f"run must be a SlidingRun, got {type(run).__name__}")
    late = run.t >= 0.8 * run.t[-1]
    limit = max(0.5 * abs(run.e_f[0]), 0.5)
    return bool(run.in_contact[1:].all() and np.abs(run.e_f[late]).max() < limit)


def observed_force_gain_limit(
    case: SlidingCase, lo: float, hi: float, t_final: float = 1.0, rtol: float = 1e-3
) -> tuple[float, float]:
    """Bracket (k_ok, k_bad) [1/kg] of the K_f at which the simulated force loop gives way.

    Bisection between ``lo`` (a K_f whose run converges, :func:`force_run_converges`) and ``hi``
    (one whose run does not), on runs of ``t_final`` s from ``case`` with only K_f changed,
    until (k_bad - k_ok) <= rtol k_bad.

    Raises
    ------
    ValueError
        If ``lo`` does not converge or ``hi`` does, or 0 < lo < hi fails.
    """
    case = _case(case)
    lo = _validate.real(lo, "lo", lo=0.0, lo_open=True)
    hi = _validate.real(hi, "hi", lo=lo, lo_open=True)
    t_final = _validate.real(t_final, "t_final", lo=0.0, hi=100.0, lo_open=True)
    rtol = _validate.real(rtol, "rtol", lo=0.0, hi=0.5, lo_open=True)

    def converges(k: float) -> bool:
        return force_run_converges(
            simulate_1d(replace(case, gains=replace(case.gains, K_f=k)), t_final)
        )

    if not converges(lo):
        raise ValueError(f"lo: the run with K_f = {lo:g} does not converge; choose a smaller lo")
    if converges(hi):
        raise ValueError(f"hi: the run with K_f = {hi:g} converges; choose a larger hi")
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if converges(mid) else (lo, mid)
    return lo, hi


def force_runs_from_rest(case: SlidingCase, K_f, f0: float, t_final: float) -> list[SlidingRun]:
    """One force-mode run of ``t_final`` s for each gain of ``K_f`` [1/kg], each starting at
    rest against the wall with contact force ``f0`` [N]
    (:func:`dualarm.sliding1d.at_rest_against_wall`); everything else is ``case``'s.

    Raises
    ------
    ValueError
        If ``K_f`` is empty or holds a gain that is not positive, or ``f0`` is negative.
    """
    case = _case(case)
    gains = [_validate.real(k, "K_f", lo=0.0, lo_open=True) for k in np.atleast_1d(K_f)]
    if not gains:
        raise ValueError("K_f must hold at least one gain, got none")
    f0 = _validate.real(f0, "f0", lo=0.0)
    t_final = _validate.real(t_final, "t_final", lo=0.0, hi=100.0, lo_open=True)
    start = replace(case, x0=at_rest_against_wall(case.plant, f0))
    return [simulate_1d(replace(start, gains=replace(start.gains, K_f=k)), t_final) for k in gains]


@dataclass(frozen=True)
class LayerErrorBound:
    """The precision bound of a position-mode run with the boundary layer, transient included.

    Attributes
    ----------
    t1 : float
        First sample with |s| <= Delta [s] (inf if never; a sampled s may also jump across the
        layer, which :func:`dualarm.sliding1d.measured_reaching_time_1d` counts as reaching).
    held : bool
        |s_k| <= Delta at every sample from t1 on (within 1e-9 relative): the bound applies.
    bound : ndarray (N,)
        |e(t_1)| e^{-lam (t - t_1)} + (Delta / lam)(1 - e^{-lam (t - t_1)}) [m] for t >= t_1,
        inf before t_1 (and everywhere when the layer is not held).
    precision : float
        Delta / lam [m], the limit of ``bound``.
    """

    t1: float
    held: bool
    bound: np.ndarray
    precision: float

    def excess(self, run: SlidingRun, start: float = 0.0) -> float:
        """max over t_k >= ``start`` of |e(t_k)| - bound(t_k) [m]: <= 0 when the bound holds."""
        sel = run.t >= start
        return float(np.max(np.abs(run.e[sel]) - self.bound[sel]))


def layer_error_bound(run: SlidingRun) -> LayerErrorBound:
    """The bound on |e| that the boundary layer implies for ``run``, with its transient.

    With s = e' + lam e and |s(t)| <= Delta for t >= t_1, e' = -lam e + s gives
    e(t) = e(t_1) e^{-lam (t - t_1)} + int_{t_1}^t e^{-lam (t - u)} s(u) du, hence
    |e(t)| <= |e(t_1)| e^{-lam (t - t_1)} + (Delta / lam)(1 - e^{-lam (t - t_1)}). Only the
    limit Delta / lam is the "guaranteed precision": until the transient has died out
    (a few 1 / lam) the bound is larger. The layer is only checked at the samples.
    """
    if not isinstance(run, SlidingRun):
        raise TypeError(f"run must be a SlidingRun, got {type(run).__name__}")
    g = run.case.gains
    if run.case.task.mode != "position" or g.switching != "sat":
        raise ValueError("run: layer_error_bound needs a position-mode run with switching='sat'")
    inside = np.flatnonzero(np.abs(run.s) <= g.Delta)
    precision = guaranteed_precision(g)
    bound = np.full(run.t.shape, np.inf)
    if inside.size == 0:
        return LayerErrorBound(math.inf, False, bound, precision)
    t1 = float(run.t[inside[0]])
    after = run.t >= t1
    held = bool(np.all(np.abs(run.s[after]) <= g.Delta * (1 + 1e-9)))
    if held:
        k1 = int(np.flatnonzero(after)[0])
        decay = np.exp(-g.lam * (run.t[after] - t1))
        bound[after] = abs(run.e[k1]) * decay + precision * (1.0 - decay)
    return LayerErrorBound(t1, held, bound, precision)


def layer_chatters(case: SlidingCase) -> bool:
    """True when the boundary layer is thinner than :func:`dualarm.sliding1d.min_boundary_layer`:
    the sampled law inside it then oscillates from sample to sample, like sgn."""
    case = _case(case)
    return bool(case.gains.Delta < min_boundary_layer(case))
