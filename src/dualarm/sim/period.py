"""The control period of the sampled loop on the reduced plant, and a slice of periods.

One period at t_k: the plant at the state (``manifold_terms``,
once), the force the sensor reads under the previous torque, the controller's kinematics and
joint state, the controller, the output row, and the RK4 steps over [t_k, t_k + Ts] with the
torque held. ``run_slice`` runs the periods k0 .. k1 - 1 and returns; everything one period
hands to the next lives in the run's carry (:data:`CARRY_WIDTH` floats: the plant state z, the
torque held and the force measured, the end of the last hold interval), so a run cut into slices
performs exactly the operations of one uncut run, bit for bit. Scratch arrays are allocated once
per slice (:class:`Work`), never inside a period.

The semantics are those :mod:`dualarm.sim.loop` describes (zero-order hold, the force f(t_k-)
measured under the previous torque, e_f integrated with the plant, the stop codes of
:data:`dualarm.sim.result.STOP_REASONS`); the controller is called through the interface of
every law (:mod:`dualarm.control.interface`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from dualarm.base.jit import kernel
from dualarm.control.controllers import controller_torque_kernel
from dualarm.control.interface import JointKinematics, Measurement, Reference
from dualarm.model.manifold_plant import (
    MANIFOLD_SINGULAR,
    ChainParams,
    Disturbance,
    ManifoldTerms,
    chain_params,
    constraint_residual,
    joint_kinematics_into,
    joint_state_into,
    manifold_response,
    manifold_terms,
)
from dualarm.model.params import (
    DIST_ARM1_PHASE,
    DIST_ARM2_PHASE,
    DIST_ARM_AMPLITUDE,
    DIST_OBJECT_AMPLITUDE,
    DIST_OBJECT_PHASE,
    DIST_OMEGA,
)
from dualarm.model.plant import MANIFOLD_OFF_CIRCLE, MANIFOLD_OK
from dualarm.sim.result import (
    COL_F,
    COL_F_DES,
    COL_INT_EF,
    COL_P,
    COL_P_DES,
    COL_Q,
    COL_QD,
    COL_RESIDUAL,
    COL_S,
    COL_T,
    COL_TAU,
    ROW_WIDTH,
    RUNNING,
    STOP_COMPLETED,
    STOP_FORCE_LIMIT,
    STOP_LEFT_CIRCLE,
    STOP_NONFINITE,
    STOP_OUT_OF_REACH,
    STOP_SINGULAR,
)
from dualarm.sim.scenario import desired_motion_terms, desired_normal_force_kernel

__all__ = [
    "CARRY_Z",
    "CARRY_TAU",
    "CARRY_F",
    "CARRY_T_END",
    "CARRY_WIDTH",
    "Work",
    "DisturbanceCoefficients",
]

#: The run's carry between periods (and slices): z = [x, theta, x', theta', int e_f (4)] ...
CARRY_Z = 0
#: ... the torque held over the current interval ...
CARRY_TAU = 8
#: ... the force measured at the last sampling instant ...
CARRY_F = 14
#: ... and the instant the last hold interval ended (t_{k-1} + Ts).
CARRY_T_END = 18
#: Floats in a run's carry.
CARRY_WIDTH = 19


class Work(NamedTuple):
    """Scratch arrays of one run, allocated once per slice (``new_work``).

    Attributes
    ----------
    q, qd : ndarray (6,)
        The joint state at t_k.
    Jq, Jq_inv, Jqd : ndarray (6, 6)
        J_q (17), its inverse and Jdot_q at t_k (the controller's kinematics).
    A, Ad : ndarray (2, 3, 3)
        The grasp Jacobians (5) and their rates at t_k.
    z, zs : ndarray (8,)
        The plant state and an RK4 stage's state.
    ks : ndarray (4, 8)
        The RK4 stage rates.
    tau : ndarray (6,)
        The torque held.
    f_meas, f_d : ndarray (4,)
        The measured and the desired force at t_k.
    rp, rp_dot, rp_d, rp_d_dot, rp_d_ddot, int_ef : ndarray
        The controller's inputs at t_k: r_p, r_p' (2,), the desired motion (2,), int e_f (4,).
    """

    q: np.ndarray
    qd: np.ndarray
    Jq: np.ndarray
    Jq_inv: np.ndarray
    Jqd: np.ndarray
    A: np.ndarray
    Ad: np.ndarray
    z: np.ndarray
    zs: np.ndarray
    ks: np.ndarray
    tau: np.ndarray
    f_meas: np.ndarray
    f_d: np.ndarray
    rp: np.ndarray
    rp_dot: np.ndarray
    rp_d: np.ndarray
    rp_d_dot: np.ndarray
    rp_d_ddot: np.ndarray
    int_ef: np.ndarray


@kernel
def new_work() -> Work:
    """A :class:`Work` of zeros."""
    return Work(
        np.zeros(6), np.zeros(6), np.zeros((6, 6)), np.zeros((6, 6)), np.zeros((6, 6)),
        np.zeros((2, 3, 3)), np.zeros((2, 3, 3)), np.zeros(8), np.zeros(8), np.zeros((4, 8)),
        np.zeros(6), np.zeros(4), np.zeros(4), np.zeros(2), np.zeros(2), np.zeros(2),
        np.zeros(2), np.zeros(2), np.zeros(4),
    )  # fmt: skip


class DisturbanceCoefficients(NamedTuple):
    """The disturbances of Section IV, a_j sin(omega t + phi_j) = a_j (sin(omega t) cos phi_j +
    cos(omega t) sin phi_j), as scalars: amplitudes ``a*``, ``cos`` and ``sin`` of the phases
    (arm 1, arm 2, object; x, y, z) and omega."""

    omega: float
    a1: float
    a2: float
    a3: float
    o1: float
    o2: float
    o3: float
    c11: float
    c12: float
    c13: float
    c21: float
    c22: float
    c23: float
    c01: float
    c02: float
    c03: float
    s11: float
    s12: float
    s13: float
    s21: float
    s22: float
    s23: float
    s01: float
    s02: float
    s03: float


@kernel
def disturbance_coefficients(dist) -> DisturbanceCoefficients:
    """:class:`DisturbanceCoefficients` of the packed disturbances of
    :attr:`dualarm.model.params.Disturbances.vector`, read by its ``DIST_*`` offsets."""
    c = np.cos
    s = np.sin
    a, o = DIST_ARM_AMPLITUDE, DIST_OBJECT_AMPLITUDE
    p1, p2, p0 = DIST_ARM1_PHASE, DIST_ARM2_PHASE, DIST_OBJECT_PHASE
    return DisturbanceCoefficients(
        dist[DIST_OMEGA], dist[a], dist[a + 1], dist[a + 2], dist[o], dist[o + 1], dist[o + 2],
        c(dist[p1]), c(dist[p1 + 1]), c(dist[p1 + 2]), c(dist[p2]), c(dist[p2 + 1]),
        c(dist[p2 + 2]), c(dist[p0]), c(dist[p0 + 1]), c(dist[p0 + 2]),
        s(dist[p1]), s(dist[p1 + 1]), s(dist[p1 + 2]), s(dist[p2]), s(dist[p2 + 1]),
        s(dist[p2 + 2]), s(dist[p0]), s(dist[p0 + 1]), s(dist[p0 + 2]),
    )  # fmt: skip


@kernel
def disturbance_at(t: float, dc: DisturbanceCoefficients) -> Disturbance:
    """f~_1, f~_2 and f~_0 of Section IV at time t (one sine and one cosine)."""
    sw = math.sin(dc.omega * t)
    cw = math.cos(dc.omega * t)
    return Disturbance(
        dc.a1 * (sw * dc.c11 + cw * dc.s11), dc.a2 * (sw * dc.c12 + cw * dc.s12),
        dc.a3 * (sw * dc.c13 + cw * dc.s13), dc.a1 * (sw * dc.c21 + cw * dc.s21),
        dc.a2 * (sw * dc.c22 + cw * dc.s22), dc.a3 * (sw * dc.c23 + cw * dc.s23),
        dc.o1 * (sw * dc.c01 + cw * dc.s01), dc.o2 * (sw * dc.c02 + cw * dc.s02),
        dc.o3 * (sw * dc.c03 + cw * dc.s03),
    )  # fmt: skip


@kernel
def initial_carry(carry, z0, f_d0) -> None:
    """The carry at t = 0: z(0), no torque yet, the sensor reading f_d(0), t_end = 0."""
    for i in range(CARRY_WIDTH):
        carry[i] = 0.0
    for i in range(8):
        carry[CARRY_Z + i] = z0[i]
    for i in range(4):
        carry[CARRY_F + i] = f_d0[i]


@kernel
def _terms_at(t, z, cp: ChainParams, dc: DisturbanceCoefficients):
    return manifold_terms(z[0], z[1], z[2], z[3], disturbance_at(t, dc), cp)


@kernel
def _rates_into(dz, t, z, m: ManifoldTerms, tau, cp: ChainParams, traj) -> None:
    """dz = [x', theta', r_p'', f - f_d(t)] of the plant ``m`` under ``tau``."""
    r = manifold_response(m, tau, cp)
    dz[0] = z[2]
    dz[1] = z[3]
    dz[2] = r.xdd
    dz[3] = r.thdd
    dz[4] = r.fx
    dz[5] = r.fy
    dz[6] = r.mz
    dz[7] = r.fn - desired_normal_force_kernel(t, traj)


@kernel(inline=False)
def plant_rates(t: float, z, tau, plant):
    """Time derivative of the plant state z = [x, theta, x', theta', int e_f (4)] under ``tau``
    at time t (the disturbances of Section IV at t), with the force (arrays; not used in the
    loop).

    Returns
    -------
    dz : ndarray (8,)
    f : ndarray (4,)
        The constraint force [f_int; f_n] at this state under ``tau``.
    status : int
        A manifold status code (:data:`dualarm.model.plant.MANIFOLD_OK`, ...).
    """
    cp = chain_params(plant.beta, plant.lengths, plant.geom, plant.elbow)
    dc = disturbance_coefficients(plant.dist)
    dz = np.zeros(8)
    f = np.zeros(4)
    m, st = _terms_at(t, z, cp, dc)
    if st != MANIFOLD_OK:
        return dz, f, st
    _rates_into(dz, t, z, m, tau, cp, plant.traj)
    r = manifold_response(m, tau, cp)
    f[0], f[1], f[2], f[3] = r.fx, r.fy, r.mz, r.fn
    return dz, f, MANIFOLD_OK


@kernel
def _rk4_interval(t, Ts, substeps, z, zs, ks, tau, cp: ChainParams, dc, traj) -> int:
    """Classical RK4 over [t, t + Ts] with the torque ``tau`` held (zero-order hold); ks[0]
    holds the rate at (t, z). Updates z in place (zs, ks: scratch); returns a manifold status
    code (a stage off the manifold contributes a zero rate; the largest status of a step)."""
    h = Ts / substeps
    for j in range(substeps):
        tj = t + j * h
        status = MANIFOLD_OK
        for i in range(4):
            if i == 0 and j == 0:
                continue
            # stage i at t_j + c_i h, z + c_i h k_{i-1}, c = (0, 1/2, 1/2, 1)
            c = 0.0 if i == 0 else (0.5 if i < 3 else 1.0)
            ch = c * h
            for e in range(8):
                zs[e] = z[e] if i == 0 else z[e] + ch * ks[i - 1, e]
            ts = tj + ch
            m, st = _terms_at(ts, zs, cp, dc)
            if st == MANIFOLD_OK:
                _rates_into(ks[i], ts, zs, m, tau, cp, traj)
            else:
                for e in range(8):
                    ks[i, e] = 0.0
            status = max(status, st)
        if status != MANIFOLD_OK:
            return status
        _update(z, ks, h)
    return MANIFOLD_OK


@kernel
def _update(z, ks, h) -> None:
    """z + (h / 6) (k1 + 2 k2 + 2 k3 + k4), in place."""
    h6 = h / 6.0
    for e in range(8):
        z[e] = z[e] + h6 * (ks[0, e] + 2.0 * ks[1, e] + 2.0 * ks[2, e] + ks[3, e])


#: 1-norm condition number of J_q above which a run stops.
JQ_CONDITION_LIMIT = 1e8


@kernel
def _manifold_stop(status: int) -> int:
    if status == MANIFOLD_OFF_CIRCLE:
        return STOP_LEFT_CIRCLE
    if status == MANIFOLD_SINGULAR:
        return STOP_SINGULAR
    return STOP_OUT_OF_REACH


@kernel
def _jq_condition(Jq, Jinv) -> float:
    """||J_q||_1 ||J_q^{-1}||_1 (inf where not finite)."""
    n1 = 0.0
    n2 = 0.0
    for j in range(6):
        a = 0.0
        b = 0.0
        for i in range(6):
            a += abs(Jq[i, j])
            b += abs(Jinv[i, j])
        n1 = max(n1, a)
        n2 = max(n2, b)
    c = n1 * n2
    return c if np.isfinite(c) else np.inf


@kernel
def _write_row(out, k, t, q, qd, s, tau, z, rp_d, f_meas, f_d, cp: ChainParams, d3) -> None:
    """Row k of ``out`` (:data:`dualarm.sim.result.ROW_LAYOUT`), entry by entry (a view of a
    shared batch buffer would share its reference count between threads)."""
    out[k, COL_T] = t
    for j in range(6):
        out[k, COL_Q + j] = q[j]
        out[k, COL_QD + j] = qd[j]
        out[k, COL_S + j] = s[j]
        out[k, COL_TAU + j] = tau[j]
    out[k, COL_P] = z[0]
    out[k, COL_P + 1] = np.sqrt(max(d3 * d3 - z[0] * z[0], 0.0))
    out[k, COL_P + 2] = z[1]
    out[k, COL_P_DES] = rp_d[0]
    out[k, COL_P_DES + 1] = np.sqrt(d3 * d3 - rp_d[0] * rp_d[0])
    out[k, COL_P_DES + 2] = rp_d[1]
    for j in range(4):
        out[k, COL_F + j] = f_meas[j]
        out[k, COL_F_DES + j] = f_d[j]
        out[k, COL_INT_EF + j] = z[4 + j]
    out[k, COL_RESIDUAL] = constraint_residual(q, cp)


@kernel
def _load(carry, z, tau, f_meas) -> float:
    """The run's carry into its state arrays; returns t_end. (The helpers of the period take
    arrays, not the :class:`Work` record: numba's inlining mishandles writes through the fields
    of a record argument in a function that also inlines an overload, the controller table.)"""
    for i in range(8):
        z[i] = carry[CARRY_Z + i]
    for i in range(6):
        tau[i] = carry[CARRY_TAU + i]
    for i in range(4):
        f_meas[i] = carry[CARRY_F + i]
    return carry[CARRY_T_END]


@kernel
def _store(carry, z, tau, f_meas, t_end) -> None:
    """The run's state back into its carry."""
    for i in range(8):
        carry[CARRY_Z + i] = z[i]
    for i in range(6):
        carry[CARRY_TAU + i] = tau[i]
    for i in range(4):
        carry[CARRY_F + i] = f_meas[i]
    carry[CARRY_T_END] = t_end


@kernel(inline=False, nogil=True)
def run_slice(k0, k1, n, Ts, plant, ctrl, force_limit, out, carry):
    """Periods k0 .. k1 - 1 (of n) of one run; row k of ``out`` at t_k (the row layout
    :data:`dualarm.sim.result.ROW_LAYOUT`). ``carry`` (:data:`CARRY_WIDTH`,) holds the run's
    state between periods: it is read at the start and written back at the end.

    At each t_k the plant is set up once (``manifold_terms`` at
    the end of the last hold interval) and used three times: for the force measured at t_k
    (under the previous torque), for the controller's (q, q') and kinematics, and for the first
    RK4 stage (under the new torque).

    Returns
    -------
    rows : int
        Rows of ``out`` written so far (k1 while the run goes on).
    status : int
        :data:`dualarm.sim.result.RUNNING` when the slice ended before the run, else a stop code.
    """
    w = new_work()
    # the work arrays by name (the record itself is not written through, see _load)
    q, qd, tau, f_meas, f_d, z, zs, ks = w.q, w.qd, w.tau, w.f_meas, w.f_d, w.z, w.zs, w.ks
    rp, rp_dot, rp_d = w.rp, w.rp_dot, w.rp_d
    rp_d_dot, rp_d_ddot, int_ef = w.rp_d_dot, w.rp_d_ddot, w.int_ef
    Jq, Jq_inv, Jqd, A, Ad = w.Jq, w.Jq_inv, w.Jqd, w.A, w.Ad
    cp = chain_params(plant.beta, plant.lengths, plant.geom, plant.elbow)
    dc = disturbance_coefficients(plant.dist)
    traj = plant.traj
    d3 = cp.d3
    t_end = _load(carry, z, tau, f_meas)
    for k in range(k0, k1):
        t = k * Ts
        m, st = _terms_at(t_end, z, cp, dc)
        if st != MANIFOLD_OK:
            return k, _manifold_stop(st)
        if k > 0:  # the force the sensor reads at t_k: the plant's under the previous torque
            r = manifold_response(m, tau, cp)
            f_meas[0] = r.fx
            f_meas[1] = r.fy
            f_meas[2] = r.mz
            f_meas[3] = r.fn
            for i in range(4):
                if not np.isfinite(f_meas[i]):
                    return k, STOP_NONFINITE
            if max(abs(r.fx), abs(r.fy), abs(r.mz), abs(r.fn)) > force_limit:
                return k, STOP_FORCE_LIMIT
        joint_kinematics_into(Jq, Jq_inv, Jqd, A, Ad, m, cp)
        if _jq_condition(Jq, Jq_inv) > JQ_CONDITION_LIMIT:
            return k, STOP_SINGULAR
        joint_state_into(q, qd, m)
        x_d, th_d, x_d1, th_d1, x_d2, th_d2 = desired_motion_terms(t, traj, d3)
        rp_d[0], rp_d[1] = x_d, th_d
        rp_d_dot[0], rp_d_dot[1] = x_d1, th_d1
        rp_d_ddot[0], rp_d_ddot[1] = x_d2, th_d2
        f_d[3] = desired_normal_force_kernel(t, traj)
        rp[0], rp[1], rp_dot[0], rp_dot[1] = z[0], z[1], z[2], z[3]
        for i in range(4):
            int_ef[i] = z[4 + i]
        meas = Measurement(q, qd, rp, rp_dot, f_meas, int_ef)
        ref = Reference(rp_d, rp_d_dot, rp_d_ddot, f_d)
        kin = JointKinematics(Jq, Jq_inv, Jqd, A, Ad)  # the plant state's kinematics
        tau_k, s = controller_torque_kernel(meas, ref, kin, ctrl)
        for i in range(6):
            tau[i] = tau_k[i]
        _write_row(out, k, t, q, qd, s, tau, z, rp_d, f_meas, f_d, cp, d3)
        for j in range(ROW_WIDTH):
            if not np.isfinite(out[k, j]):
                _store(carry, z, tau, f_meas, t_end)
                return k + 1, STOP_NONFINITE
        if k == n - 1:
            _store(carry, z, tau, f_meas, t_end)
            return n, STOP_COMPLETED
        _rates_into(ks[0], t, z, m, tau, cp, traj)
        st = _rk4_interval(t, Ts, plant.substeps, z, zs, ks, tau, cp, dc, traj)
        if st != MANIFOLD_OK:
            return k + 1, _manifold_stop(st)
        for i in range(8):
            if not np.isfinite(z[i]):
                return k + 1, STOP_NONFINITE
        if abs(z[0]) >= d3:
            return k + 1, STOP_LEFT_CIRCLE
        t_end = t + Ts
    _store(carry, z, tau, f_meas, t_end)
    return k1, RUNNING
