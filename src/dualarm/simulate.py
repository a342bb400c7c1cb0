"""The sampled-data closed loop of Section IV: :func:`simulate` returns a :class:`SimResult`.

How the loop is realised (the paper leaves it open, see DESIGN §3 and the ledger chapter):

* Zero-order hold at the control period ``Ts``. At each sampling instant t_k the controller
  reads the state (q, q') and the force f(t_k-) measured by the sensor, i.e. the force the plant
  produced under the previous torque (at t = 0, f_d(0)), and computes tau_k by (33).
* Inside each interval the plant is integrated by ``substeps`` classical RK4 steps in the
  k = 2 independent coordinates r_p = (x, theta) and their rates: every stage rebuilds (q, q')
  on the constraint manifold by inverse kinematics (:func:`dualarm.plant.manifold_state`), so
  ||Phi(q)|| stays at round-off by construction, and solves the constrained dynamics (12) for q''
  and the force f (:func:`dualarm.plant.constrained_accelerations`).
* The integral of e_f = f - f_d in s_f (22) is integrated together with the plant (an analog
  integrator on the force signal), so it is exact up to the RK4 error.
* A run stops early, with ``success`` False and a message naming the time and the cause, when the
  state becomes non-finite, a force exceeds ``scenario.force_limit``, the object leaves the
  circle (|x| >= d3), an arm cannot reach its grasp, or J_q becomes singular.

Speed (issue 6): the whole loop is one compiled kernel (:func:`_closed_loop`, numba) calling the
per-equation functions of the model. Each plant evaluation computes every arm's grasp kinematics
once (:func:`dualarm.closed_chain.grasp_kinematics`) and builds J_q, J_q^{-1}, Jdot_q, M, C, G
and f~ from it; at each t_k that plant state (:func:`sample_state`) also serves the controller
(whose kinematics are the same numbers: the kinematics is known exactly), the measured force and
the first RK4 stage. In numba every small temporary array costs an allocation and a few atomic
reference-count updates, which cost more than the arithmetic of a 3 x 3 product; the hot
builders are therefore written out entry by entry. :func:`simulate_batch` runs many scenarios in
one compiled call, spread over the cores (``prange``); each run is the same kernel on its own
inputs, so it equals the single run. ``benchmarks/`` times both.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dualarm import _validate
from dualarm._jit import kernel, parallel_kernel, prange
from dualarm.closed_chain import constraints
from dualarm.plant import kkt_solve, plant_state, state_rates
from dualarm.scenario import Scenario, desired_force, desired_motion
from dualarm.vsc import CONTROLLER_FIELDS, SAT, SGN, control_torque

__all__ = [
    "SimResult",
    "simulate",
    "simulate_batch",
    "scenario_arrays",
    "controller_arrays",
    "STOP_REASONS",
]

#: status code -> cause, as reported in :attr:`SimResult.message`
STOP_REASONS = {
    0: "completed",
    1: "the state or the force became non-finite",
    2: "a force component exceeded force_limit (the force loop diverged)",
    3: "the object left the circle (|x| reached d3)",
    4: "an arm can no longer reach its grasp point (inverse kinematics failed)",
    5: "J_q became singular (1-norm condition number above 1e8)",
}


@dataclass(frozen=True)
class SimResult:
    """Result of :func:`simulate`, sampled at the control instants t_k (like scipy's OdeResult).

    Attributes
    ----------
    t : ndarray (N,)
        Sampling instants, s.
    q, qd : ndarray (N, 6)
        Joint angles (rad) and rates (rad/s), [robot 1; robot 2], each in its own frame.
    p, p_des : ndarray (N, 3)
        Object pose [x, y, theta] (m, m, rad) and its desired value (38).
    f, f_des : ndarray (N, 4)
        [f_int,x, f_int,y, m_int,z, f_n] (N, N, N m, N): f[k] is the force measured at t_k, the
        one tau[k] used; f_des is f_d(t_k) of (38).
    s : ndarray (N, 6)
        Switching function (22) at t_k.
    tau : ndarray (N, 6)
        Joint torques held on [t_k, t_k + Ts), N m.
    int_ef : ndarray (N, 4)
        Integral of e_f over [0, t_k], N s.
    constraint_residual : ndarray (N,)
        ||Phi(q(t_k))|| of (14).
    success : bool
        False when the run stopped early.
    message : str
        "completed", or when and why the run stopped.
    status : int
        Key of :data:`STOP_REASONS`.
    scenario : Scenario
        The inputs.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    p: np.ndarray
    p_des: np.ndarray
    f: np.ndarray
    f_des: np.ndarray
    s: np.ndarray
    tau: np.ndarray
    int_ef: np.ndarray
    constraint_residual: np.ndarray
    success: bool
    message: str
    status: int
    scenario: Scenario

    @property
    def e_p(self) -> np.ndarray:
        """Tracking errors [e_x, e_theta] (m, rad), (N, 2)."""
        return (self.p - self.p_des)[:, [0, 2]]

    @property
    def e_f(self) -> np.ndarray:
        """Force errors f - f_d, (N, 4)."""
        return self.f - self.f_des


@kernel
def disturbance_forces(t: float, dist: np.ndarray):
    """The disturbances of Section IV at time t: f~_1, f~_2 (own frames) and f~_0 (36).

    ``dist`` packs [arm amplitude (3), object amplitude (3), omega, phase 1 (3), phase 2 (3),
    phase 0 (3)], see :func:`scenario_arrays`.
    """
    w = dist[6]
    F = np.empty((3, 3))  # rows f~_1, f~_2, f~_0
    for j in range(3):
        F[0, j] = dist[j] * np.sin(w * t + dist[7 + j])
        F[1, j] = dist[j] * np.sin(w * t + dist[10 + j])
        F[2, j] = dist[3 + j] * np.sin(w * t + dist[13 + j])
    return F[0], F[1], F[2]


@kernel
def jq_condition(Jq: np.ndarray, Jinv: np.ndarray) -> float:
    """1-norm condition number ||J_q||_1 ||J_q^{-1}||_1 of (17), the loop's singularity test.

    It takes the closed-form J_q^{-1} (:func:`dualarm.reduced.transformation_jacobian_inverse`),
    which the controller needs anyway, instead of an SVD; it lies within a factor 6 of the
    2-norm condition number of a 6 x 6 matrix, and is inf where J_q is exactly singular.
    """
    n1 = 0.0
    n2 = 0.0
    for j in range(6):  # the largest column sum of |J_q| and of |J_q^{-1}|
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
def all_finite(a: np.ndarray) -> bool:
    """True when every entry of the 1-D array ``a`` is finite (the loop's divergence test)."""
    for i in range(a.shape[0]):
        if not np.isfinite(a[i]):
            return False
    return True


@kernel
def sample_state(
    t: float,
    z: np.ndarray,
    beta: np.ndarray,
    lengths: np.ndarray,
    geom: np.ndarray,
    elbow: np.ndarray,
    dist: np.ndarray,
):
    """The plant at (t, z) up to the torque: :func:`dualarm.plant.plant_state` with the
    disturbances of Section IV at time t. Returns its tuple (q, qd, K, b, Jq, Jq_inv, Jqd,
    Jqd_qd, A, Ad, status)."""
    f1, f2, f0 = disturbance_forces(t, dist)
    return plant_state(z[0:4], f1, f2, f0, beta, lengths, geom, elbow)


@kernel
def sample_rates(t: float, z: np.ndarray, tau: np.ndarray, state, traj: np.ndarray):
    """dz and f at the state of :func:`sample_state` under ``tau``, as :func:`plant_rates`."""
    _, _, K, b, Jq, _, _, Jqd_qd, _, _, _ = state
    qdd, f = kkt_solve(K, b, tau)
    zr = state_rates(z, qdd, Jq[4:6], Jqd_qd[4:6])  # J_p and Jdot_p qd
    fd = desired_force(t, traj)
    dz = np.empty(8)
    for i in range(4):
        dz[i] = zr[i]
        dz[4 + i] = f[i] - fd[i]
    return dz, f


@kernel
def plant_rates(
    t: float,
    z: np.ndarray,
    tau: np.ndarray,
    beta: np.ndarray,
    lengths: np.ndarray,
    geom: np.ndarray,
    elbow: np.ndarray,
    dist: np.ndarray,
    traj: np.ndarray,
):
    """Time derivative of the plant state z = [x, theta, x', theta', int e_f (4)].

    The first four rates come from the constrained dynamics (12) solved on the manifold
    (:func:`dualarm.plant.reduced_state_derivative`, here as its two halves
    :func:`sample_state` and :func:`sample_rates`); the last four are e_f = f - f_d (38).

    Returns
    -------
    dz : ndarray (8,)
    f : ndarray (4,)
        The constraint force at this state under torque ``tau``.
    status : int
        0, or the manifold status of :data:`dualarm.plant.STATUS_MESSAGES`.
    """
    state = sample_state(t, z, beta, lengths, geom, elbow, dist)
    status = state[-1]
    if status != 0:
        return np.zeros(8), np.zeros(4), status
    dz, f = sample_rates(t, z, tau, state, traj)
    return dz, f, 0


@kernel
def _rk4_interval(
    t: float,
    z: np.ndarray,
    k1: np.ndarray,
    tau: np.ndarray,
    Ts: float,
    substeps: int,
    beta: np.ndarray,
    lengths: np.ndarray,
    geom: np.ndarray,
    elbow: np.ndarray,
    dist: np.ndarray,
    traj: np.ndarray,
):
    """Classical RK4 over one hold interval [t, t + Ts] with the torque held (zero-order hold).

    ``k1`` is the rate at (t, z), which the loop already has (:func:`sample_rates`).
    """
    h = Ts / substeps
    ks = np.empty((4, z.shape[0]))  # the stage rates k1 .. k4
    for j in range(substeps):
        tj = t + j * h
        status = 0
        for i in range(4):
            if i == 0 and j == 0:
                ks[0] = k1
                continue
            # stage i at t_j + c_i h, z + c_i h k_{i-1}, c = (0, 1/2, 1/2, 1); one call site, so
            # that the compiled plant is inlined once
            c = 0.0 if i == 0 else (0.5 if i < 3 else 1.0)
            zs = z if i == 0 else z + c * h * ks[i - 1]
            ki, _, st = plant_rates(tj + c * h, zs, tau, beta, lengths, geom, elbow, dist, traj)
            ks[i] = ki
            status = max(status, st)
        if status != 0:
            return z, status
        z = z + (h / 6.0) * (ks[0] + 2.0 * ks[1] + 2.0 * ks[2] + ks[3])
    return z, 0


@kernel(inline=False)
def _closed_loop(
    z0: np.ndarray,
    n: int,
    Ts: float,
    substeps: int,
    beta: np.ndarray,
    lengths: np.ndarray,
    geom: np.ndarray,
    elbow: np.ndarray,
    dist: np.ndarray,
    traj: np.ndarray,
    ctrl: tuple,
    force_limit: float,
    out: np.ndarray,
):
    """Run the sampled-data loop for n samples; write row k of ``out`` at t_k.

    Row layout of ``out`` (width :data:`ROW_WIDTH` = 44): t, q (6), qd (6), p (3), p_des (3),
    f (4), f_des (4), s (6), tau (6), int_ef (4), ||Phi|| (1). Returns (number of rows written,
    status).

    At each t_k the plant is set up once (:func:`sample_state`: manifold state, KKT system) and
    used three times: for the force measured at t_k (under the previous torque), for the
    controller's (q, q') and kinematics, and for the first RK4 stage (under the new torque).
    """
    d3 = geom[2]
    z = z0.copy()
    f_meas = desired_force(0.0, traj)
    tau = np.zeros(6)
    t_end = 0.0  # the instant the previous hold interval ended (t_{k-1} + Ts)
    for k in range(n):
        t = k * Ts
        state = sample_state(t_end, z, beta, lengths, geom, elbow, dist)
        q, qd, _, _, Jq, Jq_inv, Jqd, _, A, Ad, st = state
        if st != 0:
            return k, 3 if st == 1 else 4
        if k > 0:  # the force the sensor reads at t_k: the plant's under the previous torque
            _, f_meas = sample_rates(t_end, z, tau, state, traj)
            if not all_finite(f_meas):
                return k, 1
            if max(abs(f_meas[0]), abs(f_meas[1]), abs(f_meas[2]), abs(f_meas[3])) > force_limit:
                return k, 2
        if jq_condition(Jq, Jq_inv) > 1e8:
            return k, 5
        rpd, rpd_dot, rpd_ddot = desired_motion(t, traj, d3)
        fd = desired_force(t, traj)
        kin = (Jq, Jq_inv, Jqd, A, Ad)  # the controller's kinematics: the plant state's
        rp, rp_dot, int_ef = z[0:2], z[2:4], z[4:8]
        tau, s = control_torque(
            q, qd, rp, rp_dot, f_meas, int_ef, rpd, rpd_dot, rpd_ddot, fd, lengths, geom, ctrl, kin
        )
        # row k of out, entry by entry: a view out[k] would update the reference count of the
        # whole buffer, which in a batch the threads share
        out[k, 0] = t
        for j in range(6):
            out[k, 1 + j] = q[j]
            out[k, 7 + j] = qd[j]
            out[k, 27 + j] = s[j]
            out[k, 33 + j] = tau[j]
        out[k, 13] = z[0]
        out[k, 14] = np.sqrt(max(d3 * d3 - z[0] * z[0], 0.0))
        out[k, 15] = z[1]
        out[k, 16] = rpd[0]
        out[k, 17] = np.sqrt(d3 * d3 - rpd[0] * rpd[0])
        out[k, 18] = rpd[1]
        for j in range(4):
            out[k, 19 + j] = f_meas[j]
            out[k, 23 + j] = fd[j]
            out[k, 39 + j] = z[4 + j]
        phi = constraints(q, lengths, geom)
        out[k, 43] = np.sqrt(phi[0] ** 2 + phi[1] ** 2 + phi[2] ** 2 + phi[3] ** 2)
        for j in range(ROW_WIDTH):
            if not np.isfinite(out[k, j]):
                return k + 1, 1
        if k == n - 1:
            break
        k1, _ = sample_rates(t, z, tau, state, traj)
        z, st = _rk4_interval(t, z, k1, tau, Ts, substeps, beta, lengths, geom, elbow, dist, traj)
        if st != 0:
            return k + 1, 3 if st == 1 else 4
        if not all_finite(z):
            return k + 1, 1
        if abs(z[0]) >= d3:
            return k + 1, 3
        t_end = t + Ts
    return n, 0


def scenario_arrays(scenario: Scenario) -> dict:
    """The plain arrays the kernels take, built from a :class:`Scenario`."""
    sys, unc, dist, g = scenario.system, scenario.uncertainty, scenario.disturbances, scenario.gains
    return dict(
        beta=sys.beta,
        beta_hat=unc.beta_hat,
        delta_beta=unc.delta_beta,
        df_arm=np.asarray(unc.delta_f_arm, dtype=float),
        df_obj=np.asarray(unc.delta_f_object, dtype=float),
        lengths=np.ascontiguousarray(sys.lengths, dtype=float),
        geom=sys.geom,
        elbow=_validate.elbow_signs(scenario.elbow, "elbow", 2),
        dist=np.concatenate(
            [
                dist.arm_amplitude,
                dist.object_amplitude,
                [dist.omega],
                dist.arm1_phase,
                dist.arm2_phase,
                dist.object_phase,
            ]
        ).astype(float),
        traj=scenario.trajectory.vector,
        R=np.ascontiguousarray(g.R_matrix),
        eps=float(g.eps),
        Delta=g.Delta_vector,
        Kf=g.Kf_vector,
        Kp=g.Kp_vector,
        mode=SAT if g.switching == "sat" else SGN,
    )


def controller_arrays(scenario: Scenario) -> tuple:
    """The controller tuple ``ctrl`` of :func:`dualarm.vsc.control_torque` for a scenario: its
    :data:`dualarm.vsc.CONTROLLER_FIELDS` from :func:`scenario_arrays`, in that order."""
    a = scenario_arrays(scenario)
    return tuple(a[name] for name in CONTROLLER_FIELDS)


def initial_plant_state(scenario: Scenario) -> np.ndarray:
    """z(0) = [x(0), theta(0), 0, 0, 0, 0, 0, 0]: the object at rest at r_pd(0) + initial_error."""
    a = scenario_arrays(scenario)
    rpd, _, _ = desired_motion(0.0, a["traj"], float(a["geom"][2]))
    z0 = np.zeros(8)
    z0[0:2] = rpd + np.asarray(scenario.initial_error, dtype=float)
    return z0


#: Width of a row of the kernels' output buffer (see :func:`_closed_loop`).
ROW_WIDTH = 44

#: Per-run plant arguments of :func:`_closed_loop` after (z0, n, Ts); then come the controller
#: tuple (:data:`dualarm.vsc.CONTROLLER_FIELDS`), force_limit and the output buffer.
_PLANT_FIELDS = ("substeps", "beta", "lengths", "geom", "elbow", "dist", "traj")


def _run_arguments(scenario: Scenario) -> dict:
    a = scenario_arrays(scenario)
    a["substeps"] = int(scenario.substeps)
    a["force_limit"] = float(scenario.force_limit)
    a["z0"] = initial_plant_state(scenario)
    return a


def _result(out: np.ndarray, rows: int, status: int, n: int, scenario: Scenario, copy: bool):
    out = out[:rows]
    Ts = scenario.Ts
    if status == 0:
        message = "completed"
    else:
        t_stop = rows * Ts if rows < n else (n - 1) * Ts
        message = f"stopped at t = {t_stop:.4f} s: {STOP_REASONS[status]}"

    def col(a, b):
        block = out[:, a:b] if b - a > 1 else out[:, a]
        return block.copy() if copy else block

    return SimResult(
        t=col(0, 1),
        q=col(1, 7),
        qd=col(7, 13),
        p=col(13, 16),
        p_des=col(16, 19),
        f=col(19, 23),
        f_des=col(23, 27),
        s=col(27, 33),
        tau=col(33, 39),
        int_ef=col(39, 43),
        constraint_residual=col(43, 44),
        success=status == 0,
        message=message,
        status=int(status),
        scenario=scenario,
    )


def _samples(t_final, Ts: float) -> tuple[float, int]:
    t_final = _validate.real(t_final, "t_final", lo=0.0, lo_open=True)
    return t_final, int(round(t_final / Ts)) + 1


def simulate(scenario: Scenario, t_final: float) -> SimResult:
    """Simulate the sampled-data VSC loop of Section IV from t = 0 to ``t_final``.

    Parameters
    ----------
    scenario : Scenario
        Plant, controller knowledge, gains, trajectories and the control period; see
        :func:`dualarm.paper_scenario`.
    t_final : float
        Final time, s, > 0. The result holds the samples t_k = k Ts, k = 0 .. round(t_final/Ts).

    Returns
    -------
    SimResult
        With ``success`` False and a message giving the time and the cause when the run diverged.
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a dualarm Scenario, got {type(scenario).__name__}")
    t_final, n = _samples(t_final, scenario.Ts)
    a = _run_arguments(scenario)
    out = np.empty((n, ROW_WIDTH))  # rows past the last one written are never returned
    plant = (a[name] for name in _PLANT_FIELDS)
    ctrl = tuple(a[name] for name in CONTROLLER_FIELDS)
    rows, status = _closed_loop(a["z0"], n, scenario.Ts, *plant, ctrl, a["force_limit"], out)
    return _result(out, rows, status, n, scenario, copy=True)


@parallel_kernel
def _closed_loop_batch(
    z0,
    n,
    Ts,
    substeps,
    beta,
    lengths,
    geom,
    elbow,
    dist,
    traj,
    ctrl,
    force_limit,
    out,
    rows,
    status,
):
    """:func:`_closed_loop` for every run b of a batch (leading axis), in parallel (prange).

    Each run is exactly the single-run kernel on its own inputs, so a batch reproduces the single
    runs bit for bit; the runs are spread over the cores by numba's threading layer. Each run
    works on private copies of its inputs, and :func:`_closed_loop` writes its rows of the shared
    output entry by entry: views into the shared batch arrays would share one reference count
    between the threads, and the atomic updates of a count that two cores keep taking from each
    other serialise the runs (the one view ``out[b]`` per run costs two such updates in all).
    """
    for b in prange(z0.shape[0]):
        r, st = _closed_loop(
            z0[b].copy(),
            n,
            Ts,
            substeps[b],
            beta[b].copy(),
            lengths[b].copy(),
            geom[b].copy(),
            elbow[b].copy(),
            dist[b].copy(),
            traj[b].copy(),
            (  # run b's controller tuple, CONTROLLER_FIELDS
                ctrl[0][b].copy(),
                ctrl[1][b].copy(),
                ctrl[2][b].copy(),
                ctrl[3][b].copy(),
                ctrl[4][b].copy(),
                ctrl[5][b],
                ctrl[6][b].copy(),
                ctrl[7][b].copy(),
                ctrl[8][b].copy(),
                ctrl[9][b],
            ),
            force_limit[b],
            out[b],
        )
        rows[b] = r
        status[b] = st


def simulate_batch(scenarios, t_final: float) -> list[SimResult]:
    """Simulate many scenarios together: one compiled call, the runs spread over the cores.

    Every run is the same computation as :func:`simulate` (the same compiled kernel on its own
    inputs), so each result equals the corresponding single run; the scenarios may differ in
    anything (plant, estimates, disturbances, gains, trajectory, substeps, initial error) except
    the control period, so that all runs share the sampling instants.

    Parameters
    ----------
    scenarios : sequence of Scenario
        At least one; all with the same ``Ts``.
    t_final : float
        Final time, s, > 0, common to all runs.

    Returns
    -------
    list of SimResult
        In the order of ``scenarios``. Their arrays are views into one buffer of shape
        (len(scenarios), N, 44) (no copies: a batch of 64 paper runs of 8 s holds 180 MB).

    Raises
    ------
    TypeError
        If ``scenarios`` is not a sequence of Scenario objects.
    ValueError
        If ``scenarios`` is empty or the scenarios do not share ``Ts``, or ``t_final`` <= 0.
    """
    if isinstance(scenarios, Scenario):
        raise TypeError("scenarios must be a sequence of Scenario objects; use simulate() for one")
    try:
        scenarios = list(scenarios)
    except TypeError:
        raise TypeError(
            f"scenarios must be a sequence of Scenario objects, got {type(scenarios).__name__}"
        ) from None
    if not scenarios:
        raise ValueError("scenarios must hold at least one Scenario, got an empty sequence")
    for i, sc in enumerate(scenarios):
        if not isinstance(sc, Scenario):
            raise TypeError(f"scenarios[{i}] must be a dualarm Scenario, got {type(sc).__name__}")
    Ts = scenarios[0].Ts
    for i, sc in enumerate(scenarios):
        if sc.Ts != Ts:
            raise ValueError(
                f"scenarios must share Ts (the sampling instants): scenarios[{i}].Ts = {sc.Ts} "
                f"differs from scenarios[0].Ts = {Ts}"
            )
    t_final, n = _samples(t_final, Ts)
    args = [_run_arguments(sc) for sc in scenarios]
    stacked = {
        name: np.ascontiguousarray(np.stack([np.asarray(a[name]) for a in args]))
        for name in ("z0", *_PLANT_FIELDS, *CONTROLLER_FIELDS, "force_limit")
    }
    stacked["substeps"] = stacked["substeps"].astype(np.int64)
    stacked["mode"] = stacked["mode"].astype(np.int64)
    nb = len(scenarios)
    out = np.empty((nb, n, ROW_WIDTH))  # (np.empty: huge pages, no zeroing page faults)
    rows = np.zeros(nb, dtype=np.int64)
    status = np.zeros(nb, dtype=np.int64)
    plant = (stacked[name] for name in _PLANT_FIELDS)
    ctrl = tuple(stacked[name] for name in CONTROLLER_FIELDS)
    _closed_loop_batch(
        stacked["z0"], n, Ts, *plant, ctrl, stacked["force_limit"], out, rows, status
    )
    return [
        _result(out[b], int(rows[b]), int(status[b]), n, sc, copy=False)
        for b, sc in enumerate(scenarios)
    ]
