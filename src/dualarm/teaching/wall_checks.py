"""Self-checks for the exercises of the transfer chapter (an arm pressing on a wall).

The design problem (:func:`check_wall_design`) has a specification (:data:`WALL_SPEC`): after
0.5 s the force error stays within 1 N and the tracking error within 2 mm, at h = 2 ms, for
every true link mass within 30 % of the estimate and the disturbance of
:func:`dualarm.wall.cases.design_case`,
with the tip on the wall throughout. The check takes the reader's gains and mass box, tests what
the theory of the chapter requires (a box that holds the true masses, a reaching term: eps > 0 or
every R_i > 0, a force gain inside the sampled force loop's limit, boundary layers the sampling
allows, a tracking precision the layer guarantees) and then simulates the design at the four
corners of the specified mass range.
Every failed part is named, with the reason and the numbers.

The other checks confirm a derived number another way than the worked solution does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from dualarm.teaching.exercises import CheckResult, as_float, as_vector, format_vector, no_answer
from dualarm.wall import analysis as an
from dualarm.wall import model as wm
from dualarm.wall.cases import MASS_ERROR, design_case
from dualarm.wall.params import MassKnowledge, WallCase, WallGains, beta_of, mass_to_beta_matrix
from dualarm.wall.sim import simulate_wall

__all__ = [
    "WallSpec",
    "WALL_SPEC",
    "spec_masses",
    "DesignReport",
    "evaluate_wall_design",
    "check_wall_design",
    "check_wall_selection",
    "check_wall_force_limit",
    "check_wall_motion_gain_limit",
    "check_wall_mass_gain",
]


@dataclass(frozen=True)
class WallSpec:
    """The specification of the design problem.

    Attributes
    ----------
    Ts : float
        Control period [s].
    mass_error : float
        The true masses lie anywhere in m_hat (1 -+ mass_error).
    force_tol : float
        max |f - f_d| after ``t_settle`` [N].
    track_tol : float
        max |r_p - r_pd| after ``t_settle`` [m].
    t_settle : float
        [s].
    t_final : float
        Simulated time of each check run [s].
    """

    Ts: float = 2.0e-3
    mass_error: float = MASS_ERROR
    force_tol: float = 1.0
    track_tol: float = 2.0e-3
    t_settle: float = 0.5
    t_final: float = 1.5


#: The specification of the chapter's design problem.
WALL_SPEC = WallSpec()


def spec_masses() -> np.ndarray:
    """The four corners (4, 2) of the true masses the specification allows [kg]."""
    kn = design_case().knowledge
    return an.box_corners(kn)


@dataclass(frozen=True)
class DesignReport:
    """What :func:`evaluate_wall_design` found.

    Attributes
    ----------
    failures : tuple of str
        One sentence per failed part of the specification (empty: the design is right).
    notes : tuple of str
        The numbers of the parts that hold.
    runs : tuple
        The :class:`dualarm.wall.sim.WallRun` at each corner of :func:`spec_masses`.
    errors : ndarray (4, 2)
        max |e_f| [N] and max |e_p| [m] after t_settle at each corner (nan for a stopped run).
    """

    failures: tuple
    notes: tuple
    runs: tuple
    errors: np.ndarray


def evaluate_wall_design(gains: WallGains, delta_m) -> DesignReport:
    """Test a design against :data:`WALL_SPEC` (see the module docstring); never raises for a
    design that :class:`dualarm.wall.params.WallGains` and
    :class:`dualarm.wall.params.MassKnowledge` accept."""
    spec = WALL_SPEC
    case = design_case(gains, delta_m)
    kn, g = case.knowledge, case.gains
    failures, notes = [], []
    lo, hi = kn.m_range
    corners = spec_masses()
    m_lo, m_hi = corners.min(axis=0), corners.max(axis=0)
    missed = [i for i in range(2) if lo[i] > m_lo[i] + 1e-9 or hi[i] < m_hi[i] - 1e-9]
    if missed:
        which = "; ".join(
            f"m_{i + 1} may lie in [{m_lo[i]:.3g}, {m_hi[i]:.3g}] kg, your box is "
            f"[{lo[i]:.3g}, {hi[i]:.3g}] kg"
            for i in missed
        )
        failures.append(
            f"the uncertainty box misses the true mass ({which}): delta T of (25) then need not "
            "dominate the model error, and the reaching condition is not proven for every plant "
            "the specification allows"
        )
    fl = an.force_loop(case, masses=corners)
    d_f, d_p = an.min_boundary_layers(case, masses=corners)
    if g.eps == 0.0 and min(g.R) == 0.0:
        failures.append(
            f"R = ({g.R[0]:g}, {g.R[1]:g}) with eps = 0: with a zero entry of R and no eps the "
            "reaching condition gives only dV/dt <= 0, so nothing proves that s reaches the "
            "boundary layer (t_max is infinite); make eps > 0 or every R_i > 0"
        )
    if g.switching == "sgn":
        failures.append(
            "switching = 'sgn': the sampled ideal law switches the full gain every sample and "
            "the force loop it closes has no linear range; use the boundary layer 'sat'"
        )
    if g.K_f >= fl.kf_limit:
        failures.append(
            f"K_f = {g.K_f:g} 1/kg violates the sampled force-loop limit 2/S_hat = "
            f"{fl.kf_limit:.3g} 1/kg (S_hat up to {fl.S_hat:.3g} kg over the path and the masses):"
            f" Gamma = 1 - S_hat K_f = {fl.Gamma:.3g}, so the force error grows every sample"
        )
    elif g.switching == "sat" and math.isinf(d_f):
        kf_thick = 4.0 / (2.0 * fl.S_hat + spec.Ts * g.R[0])
        failures.append(
            f"K_f = {g.K_f:g} 1/kg violates the sampled force-loop limit with the boundary layer,"
            f" 4/(2 S_hat + h G_f) = {fl.kf_limit_layer:.3g} 1/kg (G_f = {fl.G_f:.4g} N s/m),"
            f" and no layer can save it: even a thick one leaves G_f = R_f, which needs "
            f"K_f < {kf_thick:.3g} 1/kg"
        )
    elif g.switching == "sat" and g.Delta[0] <= d_f:
        failures.append(
            f"the force boundary layer Delta_f = {g.Delta[0]:g} m/s is too thin for h = "
            f"{spec.Ts * 1e3:g} ms at K_f = {g.K_f:g} 1/kg: Jury's condition h K_f G_f < "
            f"2 (2 - S_hat K_f) fails (G_f = {fl.G_f:.4g} N s/m); it needs Delta_f > "
            f"{d_f:.3g} m/s at this K_f, or K_f < {fl.kf_limit_layer:.3g} 1/kg with this layer"
        )
    else:
        notes.append(f"K_f = {g.K_f:g} < {fl.kf_limit_layer:.3g} 1/kg")
        if g.switching == "sat":
            notes.append(f"Delta_f = {g.Delta[0]:g} > {d_f:.3g} m/s")
    if g.switching == "sat":
        if g.Delta[1] <= d_p:
            failures.append(
                f"the motion boundary layer Delta_p = {g.Delta[1]:g} m/s is too thin for h = "
                f"{spec.Ts * 1e3:g} ms: inside it G_p h / H_pp >= 2, so the sampled sat law "
                f"chatters like sgn; it needs Delta_p > {d_p:.3g} m/s"
            )
        else:
            notes.append(f"Delta_p = {g.Delta[1]:g} > {d_p:.3g} m/s")
    if g.precision > spec.track_tol:
        failures.append(
            f"the tracking precision is not guaranteed: Delta_p / K_p = {g.precision * 1e3:.3g} mm"
            f" > {spec.track_tol * 1e3:g} mm"
        )
    else:
        notes.append(f"Delta_p / K_p = {g.precision * 1e3:.3g} mm")
    runs, errors, stops = [], np.full((len(corners), 2), np.nan), []
    for j, m in enumerate(corners):
        run = simulate_wall(design_case(gains, delta_m, masses=m), spec.t_final)
        runs.append(run)
        if run.success:
            errors[j] = run.max_errors(spec.t_settle)
        else:
            stops.append((run.t[-1], m, run.message))
    if stops:
        t_stop, m, msg = min(stops, key=lambda x: x[0])
        failures.append(
            f"in simulation the run stops at {len(stops)} of the 4 mass corners (first with "
            f"masses {_masses(m)} kg, {msg})"
        )
    ok = np.isfinite(errors[:, 0])
    if ok.any():
        j_f, j_p = np.nanargmax(errors[:, 0]), np.nanargmax(errors[:, 1])
        if errors[j_f, 0] > spec.force_tol:
            failures.append(
                f"the force error after {spec.t_settle:g} s reaches {errors[j_f, 0]:.3g} N > "
                f"{spec.force_tol:g} N (masses {_masses(corners[j_f])} kg)"
            )
        if errors[j_p, 1] > spec.track_tol:
            failures.append(
                f"the tracking error after {spec.t_settle:g} s reaches {errors[j_p, 1] * 1e3:.3g} "
                f"mm > {spec.track_tol * 1e3:g} mm (masses {_masses(corners[j_p])} kg)"
            )
        if ok.all():
            notes.append(
                f"simulated at the four mass corners: max |e_f| = {np.nanmax(errors[:, 0]):.3g} N,"
                f" max |e_p| = {np.nanmax(errors[:, 1]) * 1e3:.3g} mm after {spec.t_settle:g} s"
            )
    return DesignReport(tuple(failures), tuple(notes), tuple(runs), errors)


def _masses(m) -> str:
    return "(" + ", ".join(f"{v:.3g}" for v in m) + ")"


def check_wall_design(gains, delta_m) -> CheckResult:
    """Exercise: gains and a mass box that meet :data:`WALL_SPEC` (see the module docstring).

    Parameters
    ----------
    gains : WallGains
        The VSC gains (K_f, K_p, R, eps, Delta, switching).
    delta_m : (float, float)
        The controller's mass box |m_i - m_hat_i| <= delta_m_i [kg], m_hat = (3, 2) kg.
    """
    if gains is None or delta_m is None:
        return no_answer("a WallGains(...) and a pair delta_m = (dm_1, dm_2) in kg")
    if not isinstance(gains, WallGains):
        return CheckResult(False, f"Expected gains as a WallGains(...), got {gains!r}.")
    dm = as_vector(delta_m, 2, "a pair delta_m = (dm_1, dm_2) in kg")
    if isinstance(dm, CheckResult):
        return dm
    try:
        MassKnowledge(m_hat=(3.0, 2.0), delta_m=tuple(dm))
    except ValueError as exc:
        return CheckResult(False, f"The mass box is not valid: {exc}.")
    report = evaluate_wall_design(gains, tuple(dm))
    if report.failures:
        n = len(report.failures)
        head = "One part of the specification fails" if n == 1 else f"{n} parts fail"
        return CheckResult(False, f"{head}: " + "; ".join(report.failures) + ".")
    return CheckResult(True, "The design meets the specification: " + "; ".join(report.notes) + ".")


def check_wall_selection(P) -> CheckResult:
    """Exercise: the motion selection matrix P (2, 2) in the world frame for the slanted wall
    phi = 30 deg of the exercise. Right: P = t t^T with t = [cos phi, sin phi] (to within 5e-3
    an entry: an answer rounded to two decimals is right)."""
    a = as_vector(P, 4, "a 2 x 2 matrix P")
    if isinstance(a, CheckResult):
        return a
    A = a.reshape(2, 2)
    phi = math.radians(30.0)
    t = np.array([math.cos(phi), math.sin(phi)])
    n = np.array([math.sin(phi), -math.cos(phi)])
    right = np.outer(t, t)
    if np.allclose(A, right, atol=5e-3):
        return CheckResult(True, "P = t t^T: it keeps the component along the wall, and I - P = "
                                 "n n^T keeps the one into it.")  # fmt: skip
    if np.allclose(A, np.outer(n, n), atol=5e-3):
        return CheckResult(False, "That is n n^T = I - P, the force selection: P selects the "
                                  "motion, along the tangent t.")  # fmt: skip
    if np.allclose(A, np.diag([0.0, 1.0]), atol=5e-3):
        return CheckResult(False, "diag(0, 1) is P in the wall frame [n, t]; the question asks for "
                                  "the world frame: W diag(0, 1) W^T.")  # fmt: skip
    return CheckResult(False, "Not P. Write the tangent t of the wall and take the projector "
                              "onto it.")  # fmt: skip


def check_wall_force_limit(answer) -> CheckResult:
    """Exercise: the largest K_f [1/kg] of the sampled force loop of the chapter's case with an
    exact model (m_hat the true masses, no box), at the start pose, without the layer's integral
    feedback. Right: 2 / S at that pose, S = 1 / (D M^{-1} D^T) (1 %); the check computes S from
    the KKT matrix instead."""
    a = as_float(answer, "a gain K_f in 1/kg")
    if isinstance(a, CheckResult):
        return a
    case = WallCase()
    q0 = an.workspace_configurations(replace(case, initial_error=0.0), n=2)[0]
    M = wm.mass_matrix(q0, case.arm.beta)
    D = wm.constraint_jacobian(q0, case.arm.lengths, wm.wall_frame(case.wall))
    K = np.zeros((3, 3))
    K[:2, :2], K[:2, 2], K[2, :2] = M, D, D
    S = -np.linalg.inv(K)[2, 2]  # the corner of K^{-1} is (-D M^{-1} D^T)^{-1} = -S
    right = 2.0 / S
    if math.isclose(a, right, rel_tol=0.01):
        return CheckResult(True, f"K_f < 2 / S = 2 / {S:.4g} kg = {right:.4g} 1/kg.")
    if math.isclose(a, 1.0 / S, rel_tol=0.01):
        return CheckResult(False, "1 / S makes Gamma = 0 (dead-beat); the limit is Gamma = -1.")
    H = wm.reduced_dynamics(q0, np.zeros(2), case.arm.beta, case.arm.lengths, case.arm.g,
                            wm.wall_frame(case.wall))[0]  # fmt: skip
    if math.isclose(a, 2.0 / H[0, 0], rel_tol=0.01):
        return CheckResult(False, "2 / H_ff leaves out the coupling: S = H_ff - H_fp^2 / H_pp, "
                                  "because the motion row moves too.")  # fmt: skip
    if math.isclose(a, an.force_loop(case, masses="true").kf_limit, rel_tol=0.01):
        return CheckResult(False, "That is the chapter's 2 / S_hat, with the controller's "
                                  "estimate m_hat in S_hat and its worst pose along the path; the "
                                  "exercise asks for the exact model (m_hat the true masses) at "
                                  "the start pose.")  # fmt: skip
    return CheckResult(False, f"{a:g} 1/kg is not the limit. Write Gamma = 1 - S K_f.")


def check_wall_motion_gain_limit(answer) -> CheckResult:
    """Exercise: the largest R_p [N s/m] that the sampled motion row allows with sgn replaced by
    a very thick layer (G_p = R_p) in the chapter's case, over the mass box. Right:
    2 H_pp,min / h (1 %); the check bisects the spectral radius of the exact zero-order-hold
    map instead."""
    a = as_float(answer, "a gain R_p in N s/m")
    if isinstance(a, CheckResult):
        return a
    case = WallCase()
    H = an.motion_loop(case).H_pp_min
    Ts, Kp = case.Ts, case.gains.K_p

    def radius(G: float) -> float:
        x, c = G * Ts / H, Kp * Ts
        A = np.array([[1 - x * c / 2, Ts * (1 - x / 2)], [-x * c / Ts, 1 - x]])
        return float(np.max(np.abs(np.linalg.eigvals(A))))

    lo, hi = 0.0, 10.0 * H / Ts
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(mid) < 1 else (lo, mid)
    if math.isclose(a, lo, rel_tol=0.01):
        return CheckResult(True, f"R_p < 2 H_pp,min / h = {lo:.4g} N s/m, whatever K_p.")
    if math.isclose(a, lo / 2, rel_tol=0.01):
        return CheckResult(False, "That is H_pp / h: the limit of a sample is G h / H < 2.")
    if math.isclose(a, 2 * an.inertia_bounds(case).k_lo / Ts, rel_tol=0.01):
        return CheckResult(False, "k_r' is the smallest eigenvalue of H; the motion row sees H_pp.")
    return CheckResult(False, f"{a:g} N s/m is not the limit. Hold e_p'' over h and use Jury.")


def _gravity_gains(case: WallCase):
    """At the start pose r_p = -0.1 m, at rest: the gravity in wall coordinates per kilogram of
    each link, G_r(m_hat + e_j) - G_r(m_hat) (2, 2) [N/kg] (exact: G_r is linear in m), and
    J_q^{-T} (2, 2), from the joint-space gravity and the rotated tip Jacobian."""
    arm, frame = case.arm, wm.wall_frame(case.wall)
    q, _ = wm.manifold_state(arm, case.wall, -0.1)
    JiT = np.linalg.inv(wm.transformation_jacobian(q, arm.lengths, frame)).T
    m_hat = np.array(case.knowledge.m_hat)

    def G_r(m):
        return JiT @ wm.gravity_vector(q, beta_of(arm, m), arm.g)

    per_kg = np.column_stack([G_r(m_hat + e) - G_r(m_hat) for e in np.eye(2)])
    return per_kg, JiT


def check_wall_mass_gain(answer) -> CheckResult:
    """Exercise: delta T' = |Y_r Q| delta m + |J_q^{-T}| delta f_bar (2,) [N] of the chapter's
    case at the start pose r_p = -0.1 m, holding still (r'_eq = r''_eq = 0, so Y_r beta = G_r).
    Right within 0.1 %; the check takes Y_r Q as the gravity per kilogram of each link, from
    beta_of, instead of the regressor."""
    a = as_vector(answer, 2, "delta T' = [dT_f, dT_p] in N")
    if isinstance(a, CheckResult):
        return a
    case = WallCase()
    kn = case.knowledge
    per_kg, JiT = _gravity_gains(case)
    dm, df = np.array(kn.delta_m), np.array(kn.delta_f)
    dist = np.abs(JiT) @ df
    right = np.abs(per_kg) @ dm + dist
    B = mass_to_beta_matrix(case.arm)
    q, _ = wm.manifold_state(case.arm, case.wall, -0.1)
    Yr = JiT @ wm.regressor(q, np.zeros(2), np.zeros(2), np.zeros(2), case.arm.g)
    loose = np.abs(Yr) @ (B @ dm) + dist

    def near(v) -> bool:
        return bool(np.allclose(a, v, rtol=1e-3, atol=1e-6))

    if near(right):
        return CheckResult(True, f"delta T' = {format_vector(right)} N, against delta T = "
                                 f"{format_vector(loose)} N: smaller in the force row, where the "
                                 "two gravity parameters of link 2 work against each other, "
                                 "equal in the motion row.")  # fmt: skip
    if near(loose):
        return CheckResult(False, "That is delta T = |Y_r| delta beta: multiply Y_r by Q before "
                                  "taking the absolute value.")  # fmt: skip
    if near(right - dist):
        return CheckResult(False, "The disturbance is missing: add |J_q^{-T}| delta f_bar.")
    if near(np.abs(per_kg) @ dm + np.abs(JiT.T) @ df):
        return CheckResult(False, "The disturbance acts on the joints: in the wall coordinates it "
                                  "is J_q^{-T} f~, not J_q^{-1} f~.")  # fmt: skip
    return CheckResult(False, f"{format_vector(a)} N is not delta T'. At rest Y_r beta is the "
                              "gravity G_r = J_q^{-T} G(q).")  # fmt: skip
