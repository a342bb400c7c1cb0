"""Eigenvalue bounds (Properties 1, 4, 7) and the reaching-time bound of Theorem 1, Eqs. (26)-(28).

Two slips of the paper matter here:

* Property 4's k_q'' = max(k_1'', k_2'') leaves out the object term alpha A_i^T M_0 A_i, so it is
  not an upper bound of M. :func:`inertia_bounds` reports it beside the true extreme eigenvalues.
* The left inequality of (29) must read (1/2) k_r' ||s||^2 <= V, hence (28) must use
  sqrt(2 / k_r'), not sqrt(2 / k_r''). :func:`reaching_envelope` implements the corrected bound;
  ``printed=True`` gives (28) as printed, which is already violated at t = 0.

With the boundary layer sat(s_i / Delta_i) the Lyapunov argument of (31) no longer gives s = 0,
nor does it keep the box |s_i| <= Delta_i invariant (H is not diagonal): it bounds ||s|| on a
ball, ultimately. :func:`ultimate_bound` computes that ball; :func:`switching_amplitude_along`
the amplitude delta T of (25) the controller used along a run.
:func:`scaled_reaching_time_bound` evaluates (26)-(27) for the same controller written in
rescaled coordinates r' = W r, which shows that t_max depends on the units of r.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from dualarm.base import validate as _validate
from dualarm.control.interface import ControllerData, Measurement, Reference
from dualarm.control.vsc import equivalent_motion_regressor_kernel, switching_amplitude_kernel
from dualarm.model.arm import arm_dynamics
from dualarm.model.closed_chain import chain_dynamics
from dualarm.model.params import GEOM_D3, GEOM_G
from dualarm.model.plant import manifold_state
from dualarm.model.reduced import (
    JointKinematics,
    joint_kinematics,
    reduced_dynamics,
    transformation_jacobian,
)
from dualarm.sim.loop import controller_data, initial_plant_state
from dualarm.sim.result import SimResult
from dualarm.sim.scenario import Scenario, desired_motion

__all__ = [
    "InertiaBounds",
    "ReachingBound",
    "PATH_SAMPLES",
    "path_configurations",
    "inertia_bounds",
    "reaching_time",
    "reaching_time_bound",
    "reaching_envelope",
    "measured_reaching_time",
    "UltimateBound",
    "ControllerInputs",
    "controller_inputs",
    "switching_amplitude_along",
    "ultimate_bound",
    "scaled_reaching_time_bound",
]

METHODS = ("path", "property7", "paper")
#: What ``qs`` allows, as the errors of :func:`inertia_bounds` and :func:`reaching_time_bound` say.
_QS_ALLOWED = (
    "configurations of the closed chain away from singularities (default: the desired path)"
)
#: Most configurations ``qs`` :func:`reaching_time_bound` takes (each costs a few eigenvalue
#: problems, about 0.1 ms).
MAX_CONFIGURATIONS = 100_000


@dataclass(frozen=True)
class InertiaBounds:
    """Eigenvalue and singular-value extremes over a set of configurations.

    Attributes
    ----------
    k_arm_lo, k_arm_hi : ndarray (2,)
        k_i', k_i'' of Property 1 for robot i = 1, 2 (extreme eigenvalues of M_i), kg m^2.
    kq_lo_paper, kq_hi_paper : float
        Property 4 as printed: min(k_1', k_2'), max(k_1'', k_2'').
    kq_lo, kq_hi : float
        The true extreme eigenvalues of the chain inertia M(q) of (13).
    c1, c2 : float
        max sigma_max(J_q), min sigma_min(J_q) (Property 7).
    kr_lo_paper, kr_hi_paper : float
        Property 7 from Property 4 as printed: kq_lo_paper / c1^2, kq_hi_paper / c2^2.
    kr_lo_prop7, kr_hi_prop7 : float
        Property 7 from the true M bounds: kq_lo / c1^2, kq_hi / c2^2 (valid, conservative).
    kr_lo_path, kr_hi_path : float
        The extreme eigenvalues of H(r) of (19) over the configurations themselves.
    n : int
        Number of configurations.
    """

    k_arm_lo: np.ndarray
    k_arm_hi: np.ndarray
    kq_lo_paper: float
    kq_hi_paper: float
    kq_lo: float
    kq_hi: float
    c1: float
    c2: float
    kr_lo_paper: float
    kr_hi_paper: float
    kr_lo_prop7: float
    kr_hi_prop7: float
    kr_lo_path: float
    kr_hi_path: float
    n: int

    def kr(self, method: str = "path") -> tuple[float, float]:
        """(k_r', k_r'') by ``method`` in {"path", "property7", "paper"}."""
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        suffix = {"path": "path", "property7": "prop7", "paper": "paper"}[method]
        return getattr(self, f"kr_lo_{suffix}"), getattr(self, f"kr_hi_{suffix}")


@dataclass(frozen=True)
class ReachingBound:
    """The reaching-time bound of Theorem 1, Eqs. (26)-(27).

    Attributes
    ----------
    t_max : float
        (2 / c3) ln(1 + (c3 / c4) sqrt(V0)), s (26).
    c3 : float
        2 lambda_min(R) / k_r'', 1/s (27).
    c4 : float
        eps sqrt(2 / k_r'') (27).
    V0 : float
        (1/2) s(0)^T H(r(0)) s(0) (27).
    k_lo, k_hi : float
        k_r', k_r'' used.
    s0 : ndarray (6,)
        s(0).
    method : str
        How k_r', k_r'' were obtained.
    """

    t_max: float
    c3: float
    c4: float
    V0: float
    k_lo: float
    k_hi: float
    s0: np.ndarray
    method: str


#: The object poses x that :func:`path_configurations` samples by default.
PATH_SAMPLES = 121


def path_configurations(scenario: Scenario, n: int = PATH_SAMPLES) -> np.ndarray:
    """Configurations q (n_conf, 6) covering the desired path of (38) and the initial pose.

    The object poses are x on a grid over [min x_d, max x_d] widened to include x(0), and
    theta = theta_d(x) + {0, dtheta(0)} (the orientation error of the initial condition).
    """
    _validate.instance(scenario, "scenario", Scenario)
    n = _validate.integer(n, "n", lo=2, hi=10**5)
    traj = scenario.trajectory
    geom = scenario.system.geom
    lengths = scenario.system.lengths
    dx, dth = (float(v) for v in scenario.initial_error)
    x0 = -traj.x_amp + dx
    xs = np.linspace(min(-traj.x_amp, x0), max(traj.x_amp, x0), n)
    offsets = [0.0] if dth == 0.0 else [0.0, dth]
    qs = []
    for x in xs:
        for off in offsets:
            th = -np.arcsin(x / geom[GEOM_D3]) + off
            q, _ = manifold_state(np.array([x, th]), np.zeros(2), lengths, geom, scenario.elbow)
            qs.append(q)
    return np.array(qs)


#: Most :func:`inertia_bounds` results kept (see there).
INERTIA_CACHE_SIZE = 16
#: The results :func:`inertia_bounds` keeps, oldest first (at most ``INERTIA_CACHE_SIZE``);
#: ``INERTIA_CACHE.clear()`` empties it.
INERTIA_CACHE: dict[bytes, InertiaBounds] = {}


def inertia_bounds(scenario: Scenario, qs: np.ndarray | None = None) -> InertiaBounds:
    """Properties 1, 4 and 7 evaluated over configurations ``qs`` (default: the desired path).

    Uses the true parameters of ``scenario.system`` (the Lyapunov function of Theorem 1 is built
    on the true H). The result depends only on the plant and the configurations, not on the
    gains, while an explorer asks for t_max (26) on every change of a gain: the last
    ``INERTIA_CACHE_SIZE`` results are kept, keyed by the bytes of those inputs, and a kept
    one is returned as a copy.

    Raises
    ------
    TypeError, ValueError
        For a scenario that is not a Scenario, or a configuration of ``qs`` at which the
        closed chain is singular (J_q of Property 7 loses rank, and H of (19) is not defined).
    """
    _validate.instance(scenario, "scenario", Scenario)
    if qs is None:
        qs = path_configurations(scenario)
    qs = np.atleast_2d(np.asarray(qs, dtype=float))
    system = scenario.system
    key = b"|".join(
        np.ascontiguousarray(a, dtype=float).tobytes() + repr(np.shape(a)).encode()
        for a in (qs, system.beta, system.lengths, system.geom)
    )
    if key not in INERTIA_CACHE:
        if len(INERTIA_CACHE) >= INERTIA_CACHE_SIZE:
            INERTIA_CACHE.pop(next(iter(INERTIA_CACHE)))  # the oldest
        try:
            INERTIA_CACHE[key] = _inertia_bounds(system, qs)
        except (np.linalg.LinAlgError, ZeroDivisionError) as exc:
            raise ValueError(
                f"qs: a configuration is singular ({exc}); allowed: {_QS_ALLOWED}"
            ) from None
    b = INERTIA_CACHE[key]
    return replace(b, k_arm_lo=b.k_arm_lo.copy(), k_arm_hi=b.k_arm_hi.copy())


def _inertia_bounds(system, qs: np.ndarray) -> InertiaBounds:
    """:func:`inertia_bounds` computed, for the plant ``system`` at the configurations ``qs``."""
    beta, lengths, geom = system.beta, system.lengths, system.geom
    z = np.zeros(6)
    arm_lo, arm_hi = np.full(2, np.inf), np.zeros(2)
    kq_lo, kq_hi, c1, c2, kh_lo, kh_hi = np.inf, 0.0, 0.0, np.inf, np.inf, 0.0
    for k, q in enumerate(qs):
        for i in range(2):
            Mi = arm_dynamics(
                q[3 * i : 3 * i + 3], z[:3], beta[2 + 6 * i : 8 + 6 * i], lengths[i], geom[GEOM_G]
            )[0]
            lam = np.linalg.eigvalsh(Mi)
            arm_lo[i], arm_hi[i] = min(arm_lo[i], lam[0]), max(arm_hi[i], lam[-1])
        lam = np.linalg.eigvalsh(chain_dynamics(q, z, beta, lengths, geom)[0])
        kq_lo, kq_hi = min(kq_lo, lam[0]), max(kq_hi, lam[-1])
        sv = np.linalg.svd(transformation_jacobian(q, lengths, geom), compute_uv=False)
        if not sv[-1] > 0.0:
            raise ValueError(
                f"qs: J_q is singular at configuration {k} (its smallest singular value is "
                f"{sv[-1]:.3g}), so Property 7 bounds nothing there; allowed: {_QS_ALLOWED}"
            )
        c1, c2 = max(c1, sv[0]), min(c2, sv[-1])
        lam = np.linalg.eigvalsh(reduced_dynamics(q, z, beta, lengths, geom)[0])
        kh_lo, kh_hi = min(kh_lo, lam[0]), max(kh_hi, lam[-1])
    kq_lo_p, kq_hi_p = float(arm_lo.min()), float(arm_hi.max())
    return InertiaBounds(
        k_arm_lo=arm_lo,
        k_arm_hi=arm_hi,
        kq_lo_paper=kq_lo_p,
        kq_hi_paper=kq_hi_p,
        kq_lo=float(kq_lo),
        kq_hi=float(kq_hi),
        c1=float(c1),
        c2=float(c2),
        kr_lo_paper=kq_lo_p / c1**2,
        kr_hi_paper=kq_hi_p / c2**2,
        kr_lo_prop7=float(kq_lo) / c1**2,
        kr_hi_prop7=float(kq_hi) / c2**2,
        kr_lo_path=float(kh_lo),
        kr_hi_path=float(kh_hi),
        n=len(qs),
    )


def initial_switching_function(scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """s(0) of (22) and q(0) for the scenario's initial condition (object at rest, int e_f = 0)."""
    z0 = initial_plant_state(scenario)
    geom = scenario.system.geom
    rp_d, rp_d_dot, _ = desired_motion(0.0, scenario.trajectory.vector, float(geom[GEOM_D3]))
    q0, _ = manifold_state(z0[:2], z0[2:4], scenario.system.lengths, geom, scenario.elbow)
    s0 = np.zeros(6)
    s0[4:] = (z0[2:4] - rp_d_dot) + scenario.gains.Kp_vector * (z0[:2] - rp_d)
    return s0, q0


def reaching_time(c3: float, c4: float, V0: float) -> float:
    """t_max = (2 / c3) ln(1 + (c3 / c4) sqrt(V0)) of (26): the time by which V reaches zero
    when V' <= -c3 V - c4 sqrt(V) (27), from V(0) = V0."""
    c3 = _validate.real(c3, "c3", lo=0.0, lo_open=True)
    c4 = _validate.real(c4, "c4", lo=0.0, lo_open=True)
    V0 = _validate.real(V0, "V0", lo=0.0)
    return (2.0 / c3) * np.log1p((c3 / c4) * np.sqrt(V0))


def reaching_time_bound(
    scenario: Scenario, method: str = "path", qs: np.ndarray | None = None
) -> ReachingBound:
    """Upper bound t_max of the reaching time, Eqs. (26)-(27), for the scenario's initial error.

    Parameters
    ----------
    scenario : Scenario
    method : {"path", "property7", "paper"}
        Where k_r', k_r'' come from: the eigenvalues of H over the configurations ("path",
        default: the tightest of the three, but valid only for the configurations in ``qs``),
        Property 7 with the true bounds of M ("property7", valid and conservative), or
        Properties 4 and 7 as printed ("paper"; its k_q'' is not an
        upper bound of M, so neither is its k_r'').
    qs : ndarray (n, 6), optional
        Configurations to take the extremes over, 1 <= n <= ``MAX_CONFIGURATIONS``;
        default :func:`path_configurations`.

    Raises
    ------
    TypeError, ValueError
        For a scenario that is not a Scenario, an unknown method, a qs of the wrong shape or
        not finite, or configurations at which H is not positive definite.
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a dualarm Scenario, got {type(scenario).__name__}")
    if not isinstance(method, str) or method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if qs is not None:
        qs = _validate.rows(qs, "qs", 6, MAX_CONFIGURATIONS)
    b = inertia_bounds(scenario, qs)  # a singular configuration raises its ValueError
    k_lo, k_hi = b.kr(method)
    gains = scenario.gains
    lam_R = float(np.linalg.eigvalsh(gains.R_matrix)[0])
    c3 = 2.0 * lam_R / k_hi
    c4 = gains.eps * np.sqrt(2.0 / k_hi)
    s0, q0 = initial_switching_function(scenario)
    system = scenario.system
    H0 = reduced_dynamics(q0, np.zeros(6), system.beta, system.lengths, system.geom)[0]
    V0 = 0.5 * float(s0 @ H0 @ s0)
    t_max = reaching_time(c3, c4, V0)
    if not (k_lo > 0.0 and np.isfinite(k_hi) and np.isfinite(V0) and t_max >= 0.0):
        raise ValueError(
            f"qs: H is not positive definite and bounded over these configurations (k_r' = "
            f"{k_lo:.4g}, k_r'' = {k_hi:.4g}), so (26) gives no bound; allowed: {_QS_ALLOWED}"
        )
    return ReachingBound(
        t_max=float(t_max),
        c3=float(c3),
        c4=float(c4),
        V0=V0,
        k_lo=float(k_lo),
        k_hi=float(k_hi),
        s0=s0,
        method=method,
    )


def reaching_envelope(t, bound: ReachingBound, printed: bool = False) -> np.ndarray:
    """Envelope of ||s(t)|| during the reaching phase, Eq. (28), corrected.

    ||s|| <= sqrt(2 / k_r') [ (sqrt(V0) + c4/c3) exp(-(c3/2) t) - c4/c3 ], clipped at 0 for
    t >= t_max. With ``printed=True`` the factor is sqrt(2 / k_r'') as printed in the paper.
    """
    _validate.instance(bound, "bound", ReachingBound)
    t = np.asarray(t, dtype=float)
    k = bound.k_hi if printed else bound.k_lo
    r = bound.c4 / bound.c3
    env = np.sqrt(2.0 / k) * ((np.sqrt(bound.V0) + r) * np.exp(-0.5 * bound.c3 * t) - r)
    return np.maximum(env, 0.0)


def measured_reaching_time(result: SimResult, Delta: np.ndarray | None = None) -> float:
    """First sampling instant at which every |s_i| <= Delta_i (the boundary layer is reached).

    ``Delta`` defaults to the scenario's boundary layer. Returns ``inf`` when never reached.
    The same as :meth:`dualarm.sim.result.SimResult.reaching_time`, which computes it.
    """
    _validate.instance(result, "result", SimResult)
    return result.reaching_time(Delta)


@dataclass(frozen=True)
class UltimateBound:
    """The ball that the Lyapunov argument of (31) gives for the boundary-layer law.

    With every sgn(s_i) of (24)-(25) replaced by sat(s_i / Delta_i) and |(Y Delta beta + F~)_i|
    <= delta T_i (the domination step of (31)),

        dV/dt <= -lambda_min(R) ||s||^2 + rho,   rho = sum_i Delta_i dT_i^2 / (4 (dT_i + eps)),

    so V decreases whenever ||s||^2 > rho / lambda_min(R), and ultimately
    ||s|| <= radius = sqrt((k_r'' / k_r') rho / lambda_min(R)) (through (29)).

    Attributes
    ----------
    radius : float
        Ultimate bound on ||s|| (mixed units, those of s).
    rho : float
        The constant of the inequality above.
    lam_R : float
        lambda_min(R).
    k_lo, k_hi : float
        k_r', k_r'' over the configurations used.
    dT_max : ndarray (6,)
        The largest delta T_i of (25) along the run.
    box_radius : float
        ||Delta||, the radius of the smallest ball around the box |s_i| <= Delta_i.
    motion_precision : ndarray (2,)
        radius / K_p,i: the bound on |e_x|, |e_theta| (m, rad) the ball implies, ultimately.
    """

    radius: float
    rho: float
    lam_R: float
    k_lo: float
    k_hi: float
    dT_max: np.ndarray
    box_radius: float
    motion_precision: np.ndarray

    @property
    def c3(self) -> float:
        """c3 = 2 lambda_min(R) / k_r'' [1/s]: the rate of dV/dt <= -c3 V + rho on this ball."""
        return 2.0 * self.lam_R / self.k_hi

    @property
    def V_limit(self) -> float:
        """rho / c3 [J]: the level that V approaches under dV/dt <= -c3 V + rho."""
        return self.rho / self.c3


class ControllerInputs(NamedTuple):
    """What a law received at one sample of a run (:func:`controller_inputs`): every law is
    ``torque(*inputs, ctrl)`` (:mod:`dualarm.control.interface`).

    Attributes
    ----------
    meas : Measurement
    ref : Reference
    kin : dualarm.model.reduced.JointKinematics
    """

    meas: Measurement
    ref: Reference
    kin: JointKinematics


def controller_inputs(result: SimResult, k: int) -> ControllerInputs:
    """The measurement, the reference and the kinematics the controller of a run had at sample
    ``k``, rebuilt from the run's samples: ``vsc_torque(*controller_inputs(run, k), ctrl)``
    gives back ``run.tau[k]``."""
    _validate.instance(result, "result", SimResult)
    k = _validate.integer(k, "k", lo=0, hi=len(result.t) - 1)
    sc = result.scenario
    lengths = np.ascontiguousarray(sc.system.lengths, dtype=float)
    geom = sc.system.geom
    q, qd = result.q[k], result.qd[k]
    kin = joint_kinematics(q, qd, lengths, geom)
    pd = kin.A[0] @ qd[:3]  # object velocity (5), seen from robot 1
    rp_d, rp_d_dot, rp_d_ddot = desired_motion(
        float(result.t[k]), sc.trajectory.vector, float(geom[GEOM_D3])
    )
    meas = Measurement(q, qd, result.p[k, [0, 2]], pd[[0, 2]], result.f[k], result.int_ef[k])
    ref = Reference(rp_d, rp_d_dot, rp_d_ddot, result.f_des[k])
    return ControllerInputs(meas, ref, kin)


def switching_amplitude_along(result: SimResult, ctrl: ControllerData | None = None) -> np.ndarray:
    """delta T of (25) at every sampling instant of a run (N, 6), as the controller computed it.

    The law's own functions at the inputs rebuilt from the stored samples
    (:func:`controller_inputs`): the regressor along the equivalent motion
    (:func:`dualarm.control.vsc.equivalent_motion_regressor`) and the amplitude
    (:func:`dualarm.control.vsc.switching_amplitude`). ``ctrl`` defaults to the scenario's
    controller record (:func:`dualarm.sim.loop.controller_data`).
    """
    _validate.instance(result, "result", SimResult)
    if ctrl is not None:
        _validate.instance(ctrl, "ctrl", ControllerData)
    if ctrl is None:
        ctrl = controller_data(result.scenario)
    out = np.empty((len(result.t), 6))
    for k in range(len(result.t)):
        meas, ref, kin = controller_inputs(result, k)
        # the kernels: the records are built here, from a run's own samples
        _, Y_r = equivalent_motion_regressor_kernel(meas, ref, kin, ctrl)
        out[k] = switching_amplitude_kernel(Y_r, kin, ctrl)
    return out


def ultimate_bound(result: SimResult, stride: int = 10) -> UltimateBound:
    """The ultimate bound on ||s|| of the boundary-layer law, for the states a run visits.

    delta T is taken at its largest along ``result`` (:func:`switching_amplitude_along`), and
    k_r', k_r'' over every ``stride``-th configuration of the run (:func:`inertia_bounds`), so
    the bound holds for that run's region of the state space, not for every state. The
    argument is the continuous-time one of (31); the sampled loop is not covered by it.
    """
    _validate.instance(result, "result", SimResult)
    if not isinstance(stride, (int, np.integer)) or stride < 1:
        raise ValueError(f"stride must be an integer >= 1, got {stride!r}")
    sc = result.scenario
    g = sc.gains
    if g.switching != "sat":
        raise ValueError(f"ultimate_bound needs switching='sat', got {g.switching!r}")
    dT = switching_amplitude_along(result).max(axis=0)
    b = inertia_bounds(sc, result.q[::stride])
    lam_R = float(np.linalg.eigvalsh(g.R_matrix)[0])
    Delta = g.Delta_vector
    rho = float(np.sum(Delta * dT**2 / (4.0 * (dT + g.eps))))
    radius = float(np.sqrt(b.kr_hi_path / b.kr_lo_path * rho / lam_R))
    return UltimateBound(
        radius=radius,
        rho=rho,
        lam_R=lam_R,
        k_lo=b.kr_lo_path,
        k_hi=b.kr_hi_path,
        dT_max=dT,
        box_radius=float(np.linalg.norm(Delta)),
        motion_precision=radius / g.Kp_vector,
    )


def scaled_reaching_time_bound(
    scenario: Scenario, w, qs: np.ndarray | None = None
) -> ReachingBound:
    """(26)-(27) for the same plant and controller written in the coordinates r' = W r.

    W = diag(w), w > 0 (6,), e.g. lengths in cm instead of m: s' = W s, H' = W^-1 H W^-1, the
    gain R' = W^-1 R W^-1 and the row gains eps / w_i (T' = W^-1 T). V = s'^T H' s' / 2 and V0
    are the same; k_r'', lambda_min(R') and min_i eps / w_i are not, so t_max changes unless w is
    uniform. k_r' and k_r'' come from the eigenvalues of H' over ``qs`` (default: the path).
    """
    _validate.instance(scenario, "scenario", Scenario)
    w = np.asarray(w, dtype=float)
    if w.shape != (6,) or not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(f"w must be 6 positive finite numbers, got {w!r}")
    if qs is None:
        qs = path_configurations(scenario)
    sys = scenario.system
    winv = 1.0 / w
    k_lo, k_hi = np.inf, 0.0
    for q in np.atleast_2d(qs):
        H = reduced_dynamics(q, np.zeros(6), sys.beta, sys.lengths, sys.geom)[0]
        lam = np.linalg.eigvalsh(winv[:, None] * H * winv[None, :])
        k_lo, k_hi = min(k_lo, lam[0]), max(k_hi, lam[-1])
    g = scenario.gains
    lam_R = float(np.linalg.eigvalsh(winv[:, None] * g.R_matrix * winv[None, :])[0])
    c3 = 2.0 * lam_R / k_hi
    c4 = float(np.min(g.eps * winv)) * np.sqrt(2.0 / k_hi)
    s0, q0 = initial_switching_function(scenario)
    H0 = reduced_dynamics(q0, np.zeros(6), sys.beta, sys.lengths, sys.geom)[0]
    V0 = 0.5 * float(s0 @ H0 @ s0)
    t_max = reaching_time(c3, c4, V0)
    return ReachingBound(
        t_max=float(t_max),
        c3=float(c3),
        c4=float(c4),
        V0=V0,
        k_lo=float(k_lo),
        k_hi=float(k_hi),
        s0=w * s0,
        method="path, scaled",
    )
