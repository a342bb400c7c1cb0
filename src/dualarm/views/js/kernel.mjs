// The sampled-data closed loop of Section IV in the browser: dualarm.simulate in JavaScript.
//
// GENERATED (./model.mjs, by `python -m dualarm.checks.codegen` from the symbolic model
// dualarm.checks.kernel_model, the one the Python kernels are printed from): every model term
// -- each arm's J_i, J_i^{-1}, M_i, G_i, Jdot_i qd_i, C_i qd_i, Jdot_i, its hand pose and its
// regressor Y_i (6); on the constraint manifold the joint rates, H_pp^{-1}, the bias and the
// force pieces, r_p'' and f = [f_int; f_n] (10), (12), and J_q, J_q^{-1}, Jdot_q (17), A_i (5)
// -- and the loop's named numbers (row layout, stop codes, indices).
//
// WRITTEN (this file), line for line the Python glue it mirrors: the inverse kinematics in trig
// atoms and the order of the generated steps (dualarm.model.manifold_plant), the disturbances,
// the desired motion (38), RK4 at h = Ts / substeps with the torque held, the measured force
// f(t_k-) under the previous torque, the divergence checks and their stop codes
// (dualarm.sim.period.run_slice), and the laws: (22)-(25), (33) with sat and sgn, its variants
// without robust terms ("nominal", "exact") and the hybrid position/force law
// (dualarm.control.vsc, dualarm.control.controllers).
//
// simulate(input) takes what dualarm.views.browser_kernel.kernel_input writes and returns
// {out, rows, status, width}: the rows t_k = k Ts laid out as ROW_LAYOUT, the rows written and a
// stop code. No dependency; nothing is allocated inside a control period: every record of the
// generated terms is made once per run and written into again (their `out` argument).

import * as G from "./model.mjs";
import { DIST_ARM1_PHASE, DIST_ARM2_PHASE, DIST_ARM_AMPLITUDE, DIST_OBJECT_AMPLITUDE,
  DIST_OBJECT_PHASE, DIST_OMEGA, GEOM_ALPHA, GEOM_D1, GEOM_D2, GEOM_D3, GEOM_G, IK_SLACK,
  JQ_CONDITION_LIMIT, LAW_EXACT, LAW_HYBRID, LAW_NOMINAL, LAW_VSC, MANIFOLD_OFF_CIRCLE, MANIFOLD_OK,
  MANIFOLD_ROBOT1_OUT_OF_REACH, MANIFOLD_ROBOT2_OUT_OF_REACH, MANIFOLD_SINGULAR, ROW_LAYOUT,
  ROW_WIDTH, SGN, STOP_COMPLETED, STOP_FORCE_LIMIT, STOP_LEFT_CIRCLE, STOP_NONFINITE,
  STOP_OUT_OF_REACH, STOP_SINGULAR, TRAJ_FN_AMP, TRAJ_FN_MEAN, TRAJ_FN_OMEGA, TRAJ_X_AMP,
  TRAJ_X_OMEGA,
} from "./model.mjs";

export { ROW_LAYOUT, ROW_WIDTH } from "./model.mjs";
export {
  STOP_COMPLETED, STOP_NONFINITE, STOP_FORCE_LIMIT, STOP_LEFT_CIRCLE, STOP_OUT_OF_REACH,
  STOP_SINGULAR, RUNNING,
} from "./model.mjs";

const W = ROW_WIDTH;
const COL = Object.fromEntries(ROW_LAYOUT.map(([name, start]) => [name, start]));
const COL_T = COL.t, COL_Q = COL.q, COL_QD = COL.qd, COL_S = COL.s, COL_TAU = COL.tau;
const COL_P = COL.p, COL_P_DES = COL.p_des, COL_F = COL.f, COL_F_DES = COL.f_des;
const COL_INT_EF = COL.int_ef, COL_RESIDUAL = COL.constraint_residual;

/** The plant's parameters as scalars (ChainParams of dualarm.model.manifold_plant). */
function chainParams(inp) {
  const L = inp.lengths, b = inp.beta, g = inp.geom;
  return {
    L11: L[0], L12: L[1], L13: L[2], L21: L[3], L22: L[4], L23: L[5], m0: b[0], I0: b[1],
    b1: Float64Array.from(b.slice(2, 8)), b2: Float64Array.from(b.slice(8, 14)),
    d1: g[GEOM_D1], d2: g[GEOM_D2],
    d3: g[GEOM_D3], alpha: g[GEOM_ALPHA], g: g[GEOM_G], elbow1: inp.elbow[0],
    elbow2: inp.elbow[1],
  };
}

/** One arm's trig atoms by the closed-form inverse kinematics (manifold_plant.arm_atoms) at
 * the hand pose a.xe, a.ye, a.ce, a.se, into the arm's record a (of armRecord); returns the
 * status 0, 1 (out of reach) or 2 (stretched or folded). */
function armAtoms(a) {
  const xe = a.xe, ye = a.ye, ce = a.ce, se = a.se;
  const L1 = a.L1, L2 = a.L2, L3 = a.L3, elbow = a.elbow;
  const wx = xe - L3 * ce;
  const wy = ye - L3 * se;
  let c2 = (wx * wx + wy * wy - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
  let status = 0;
  if (!(c2 >= -1.0 - IK_SLACK && c2 <= 1.0 + IK_SLACK)) status = 1;
  c2 = Math.min(1.0, Math.max(-1.0, c2));
  const s2 = elbow * Math.sqrt(1.0 - c2 * c2);
  if (status === 0 && s2 === 0.0) status = 2;
  const k1 = L1 + L2 * c2;
  const k2 = L2 * s2;
  let n = Math.sqrt((wx * wx + wy * wy) * (k1 * k1 + k2 * k2));
  if (!(n > 0.0)) {
    n = 1.0;
    if (status === 0) status = 2;
  }
  const c1 = (wx * k1 + wy * k2) / n;
  const s1 = (wy * k1 - wx * k2) / n;
  const c12 = c1 * c2 - s1 * s2;
  const s12 = s1 * c2 + c1 * s2;
  const c3 = ce * c12 + se * s12;
  const s3 = se * c12 - ce * s12;
  a.c1 = c1; a.s1 = s1; a.c12 = c12; a.s12 = s12; a.c123 = ce; a.s123 = se; a.c2 = c2;
  a.s2 = s2; a.c3 = c3; a.s3 = s3; a.c23 = c2 * c3 - s2 * s3; a.s23 = s2 * c3 + c2 * s3;
  a.wx = wx; a.wy = wy; a.k1 = k1; a.k2 = k2;
  return status;
}

/** An arm's trig atoms at a pose where every generated term is finite (for a state off the
 * manifold, whose terms are not used). */
function harmlessAtoms(a) {
  a.c1 = 1.0; a.s1 = 0.0; a.c12 = 1.0; a.s12 = 0.0; a.c123 = 1.0; a.s123 = 0.0; a.c2 = 0.0;
  a.s2 = 1.0; a.c3 = 1.0; a.s3 = 0.0; a.c23 = 0.0; a.s23 = 1.0; a.wx = 1.0; a.wy = 0.0;
  a.k1 = 1.0; a.k2 = 1.0;
}

/** An arm's record, the scalars of its generated kernels: its trig atoms (armAtoms writes
 * them from the hand pose xe, ye, cos and sin of its angle), its lengths, elbow sign, parameters
 * and g, and the joint rates qd, accelerations a and rates v the kernels are called at (set
 * before each call). A number passed to a function the engine does not inline is boxed on the
 * heap; a field of a record is written in place. */
function armRecord(L1, L2, L3, elbow, b, g) {
  const a = { xe: 0.0, ye: 0.0, ce: 1.0, se: 0.0, elbow, c1: 0.0, s1: 0.0, c12: 0.0, s12: 0.0, c123: 0.0, s123: 0.0, c2: 0.0, s2: 0.0,
    c3: 0.0, s3: 0.0, c23: 0.0, s23: 0.0, wx: 0.0, wy: 0.0, k1: 0.0, k2: 0.0, L1, L2, L3,
    beta1: b[0], beta2: b[1], beta3: b[2], beta4: b[3], beta5: b[4], beta6: b[5], g,
    qd1: 0.0, qd2: 0.0, qd3: 0.0, a1: 0.0, a2: 0.0, a3: 0.0, v1: 0.0, v2: 0.0, v3: 0.0 };
  harmlessAtoms(a);
  return a;
}

// The generated kernels of an arm a (its record of armRecord) at joint rates w, each into its
// record o.
const position = (o, a) => G.arm_position_terms(a, o);
function rates(o, a, w1, w2, w3) {
  a.qd1 = w1; a.qd2 = w2; a.qd3 = w3;
  return G.arm_rate_terms(a, o);
}
function jacobianRate(o, a, w1, w2, w3) {
  a.qd1 = w1; a.qd2 = w2; a.qd3 = w3;
  return G.arm_jacobian_rate_terms(a, o);
}
/** Y_i (6) at joint rates w, accelerations a1..a3 and rates v1..v3 (arm_regressor_terms). */
function regressor(o, a, w1, w2, w3, a1, a2, a3, v1, v2, v3) {
  a.qd1 = w1; a.qd2 = w2; a.qd3 = w3;
  a.a1 = a1; a.a2 = a2; a.a3 = a3;
  a.v1 = v1; a.v2 = v2; a.v3 = v3;
  return G.arm_regressor_terms(a, o);
}

/** The record of the plant at a manifold state (manifoldTerms writes it): the scalars of the
 * manifold's generated kernels (the state, y and yd, the parameters, the torque tau1..tau6 the
 * response is asked at) and the records of the arms and of each generated term. */
function manifoldRecord(cp) {
  const g = cp.g;
  const a1 = armRecord(cp.L11, cp.L12, cp.L13, cp.elbow1, cp.b1, g);
  const a2 = armRecord(cp.L21, cp.L22, cp.L23, cp.elbow2, cp.b2, g);
  const m = { t: 0.0, x: 0.0, theta: 0.0, xd: 0.0, thd: 0.0, y: 1.0, yd: 0.0, m0: cp.m0, I0: cp.I0, g,
    alpha: cp.alpha, d3: cp.d3, tau1: 0.0, tau2: 0.0, tau3: 0.0, tau4: 0.0, tau5: 0.0, tau6: 0.0,
    a1, a2, p1: null, p2: null, v: null, r1: null, r2: null, d: null, dist: null };
  m.p1 = position(undefined, a1);
  m.p2 = position(undefined, a2);
  m.v = G.manifold_velocity_terms(m, m.p1, m.p2);
  m.r1 = rates(undefined, a1, 0.0, 0.0, 0.0);
  m.r2 = rates(undefined, a2, 0.0, 0.0, 0.0);
  m.dist = disturbanceRecord();
  m.d = G.manifold_dynamics_terms(m, m.p1, m.p2, m.r1, m.r2, m.v, m.dist);
  return m;
}

/** The plant at the manifold state z[0..3] = (x, theta, xd, thd) up to the torque, with the
 * disturbances at time m.t (manifold_plant.manifold_terms), into m (of manifoldRecord): the
 * manifold status. */
function manifoldTerms(m, z, dc, cp) {
  const x = z[0], theta = z[1], xd = z[2], thd = z[3];
  const d3 = cp.d3;
  let status = MANIFOLD_OK;
  let y = 1.0;
  if (Math.abs(x) < d3) y = Math.sqrt(d3 * d3 - x * x);
  if (!(Math.abs(x) < d3 && y > 0.0)) {
    status = MANIFOLD_OFF_CIRCLE;
    y = 1.0;
  }
  const ce = Math.cos(theta);
  const se = Math.sin(theta);
  const { a1, a2, p1, p2, v, r1, r2, d, dist } = m;
  a1.xe = x + cp.d1; a1.ye = y; a1.ce = ce; a1.se = se;
  a2.xe = cp.d2 - x; a2.ye = y; a2.ce = ce; a2.se = -se;
  const st1 = armAtoms(a1);
  const st2 = armAtoms(a2);
  if (status === MANIFOLD_OK) {
    if (st1 === 1) status = MANIFOLD_ROBOT1_OUT_OF_REACH;
    else if (st2 === 1) status = MANIFOLD_ROBOT2_OUT_OF_REACH;
    else if (st1 === 2 || st2 === 2) status = MANIFOLD_SINGULAR;
  }
  if (status !== MANIFOLD_OK) {
    harmlessAtoms(a1);
    harmlessAtoms(a2);
  }
  m.x = x; m.theta = theta; m.xd = xd; m.thd = thd; m.y = y;
  position(p1, a1);
  position(p2, a2);
  G.manifold_velocity_terms(m, p1, p2, v);
  m.yd = v.yd;
  rates(r1, a1, v.qd11, v.qd12, v.qd13);
  rates(r2, a2, v.qd21, v.qd22, v.qd23);
  disturbanceAt(dist, m.t, dc);
  G.manifold_dynamics_terms(m, p1, p2, r1, r2, v, dist, d);
  return status;
}

/** r_p'' and f of the plant m under the torque tau (manifold_plant.manifold_response), into
 * the record o (one of this function's). */
function response(o, m, tau) {
  m.tau1 = tau[0]; m.tau2 = tau[1]; m.tau3 = tau[2];
  m.tau4 = tau[3]; m.tau5 = tau[4]; m.tau6 = tau[5];
  return G.manifold_response_terms(m, m.p1, m.p2, m.v, m.d, o);
}

/** The disturbances of Section IV as coefficients (period.disturbance_coefficients). */
function disturbanceCoefficients(dist) {
  const a = DIST_ARM_AMPLITUDE, o = DIST_OBJECT_AMPLITUDE;
  const ph = [DIST_ARM1_PHASE, DIST_ARM2_PHASE, DIST_OBJECT_PHASE];
  const amp = Float64Array.of(dist[a], dist[a + 1], dist[a + 2], dist[o], dist[o + 1],
    dist[o + 2]);
  // the cosine and the sine of each phase, in the order arm 1, arm 2, object
  const c = Float64Array.from(ph.flatMap((p) => [0, 1, 2].map((j) => Math.cos(dist[p + j]))));
  const s = Float64Array.from(ph.flatMap((p) => [0, 1, 2].map((j) => Math.sin(dist[p + j]))));
  return { omega: dist[DIST_OMEGA], amp, c, s };
}

/** A record of the disturbances (disturbanceAt writes it). */
const disturbanceRecord = () => ({ f1x: 0.0, f1y: 0.0, f1z: 0.0, f2x: 0.0, f2y: 0.0, f2z: 0.0,
  f0x: 0.0, f0y: 0.0, f0z: 0.0 });

/** f~_1, f~_2, f~_0 at time t (period.disturbance_at), into the record o. */
function disturbanceAt(o, t, dc) {
  const sw = Math.sin(dc.omega * t);
  const cw = Math.cos(dc.omega * t);
  const amp = dc.amp, c = dc.c, s = dc.s;
  o.f1x = amp[0] * (sw * c[0] + cw * s[0]);
  o.f1y = amp[1] * (sw * c[1] + cw * s[1]);
  o.f1z = amp[2] * (sw * c[2] + cw * s[2]);
  o.f2x = amp[0] * (sw * c[3] + cw * s[3]);
  o.f2y = amp[1] * (sw * c[4] + cw * s[4]);
  o.f2z = amp[2] * (sw * c[5] + cw * s[5]);
  o.f0x = amp[3] * (sw * c[6] + cw * s[6]);
  o.f0y = amp[4] * (sw * c[7] + cw * s[7]);
  o.f0z = amp[5] * (sw * c[8] + cw * s[8]);
}

/** x_d, theta_d and their rates, (38) (scenario.desired_motion_terms), into ref's rp, rpDot,
 * rpDdot. */
function desiredMotion(ref, t, traj, d3) {
  const a = traj[TRAJ_X_AMP];
  const w = traj[TRAJ_X_OMEGA];
  const x = -a * Math.cos(w * t);
  const xd = a * w * Math.sin(w * t);
  const xdd = a * w * w * Math.cos(w * t);
  const u = x / d3, ud = xd / d3, udd = xdd / d3;
  const c = Math.sqrt(1.0 - u * u);
  ref.rp[0] = x;
  ref.rp[1] = -Math.asin(u);
  ref.rpDot[0] = xd;
  ref.rpDot[1] = -ud / c;
  ref.rpDdot[0] = xdd;
  ref.rpDdot[1] = -udd / c - (u * ud * ud) / (c * c * c);
}

/** f_nd(t) of (38). */
const desiredNormalForce = (t, traj) =>
  traj[TRAJ_FN_MEAN] + traj[TRAJ_FN_AMP] * Math.sin(traj[TRAJ_FN_OMEGA] * t);

/** The rates of z at the plant m (at its time m.t) under tau, into dz[o..o + 7]. */
function ratesInto(dz, o, z, m, r, tau, traj) {
  response(r, m, tau);
  dz[o] = z[2];
  dz[o + 1] = z[3];
  dz[o + 2] = r.xdd;
  dz[o + 3] = r.thdd;
  dz[o + 4] = r.fx;
  dz[o + 5] = r.fy;
  dz[o + 6] = r.mz;
  dz[o + 7] = r.fn - desiredNormalForce(m.t, traj);
}

/** RK4 over [t, t + Ts] with tau held; ks[0..7] holds the rate at (t, z) (period._rk4_interval);
 * m and r are the records of a stage. Returns a manifold status code. */
function rk4Interval(t, Ts, substeps, z, zs, ks, m, r, tau, cp, dc, traj) {
  const h = Ts / substeps;
  for (let j = 0; j < substeps; j++) {
    const tj = t + j * h;
    let status = MANIFOLD_OK;
    for (let i = 0; i < 4; i++) {
      if (i === 0 && j === 0) continue;
      const ch = (i === 0 ? 0.0 : i < 3 ? 0.5 : 1.0) * h;
      for (let e = 0; e < 8; e++) zs[e] = i === 0 ? z[e] : z[e] + ch * ks[8 * (i - 1) + e];
      m.t = tj + ch;
      const st = manifoldTerms(m, zs, dc, cp);
      if (st === MANIFOLD_OK) ratesInto(ks, 8 * i, zs, m, r, tau, traj);
      else for (let e = 0; e < 8; e++) ks[8 * i + e] = 0.0;
      status = Math.max(status, st);
    }
    if (status !== MANIFOLD_OK) return status;
    const h6 = h / 6.0;
    for (let e = 0; e < 8; e++) {
      z[e] = z[e] + h6 * (ks[e] + 2.0 * ks[8 + e] + 2.0 * ks[16 + e] + ks[24 + e]);
    }
  }
  return MANIFOLD_OK;
}

function manifoldStop(status) {
  if (status === MANIFOLD_OFF_CIRCLE) return STOP_LEFT_CIRCLE;
  if (status === MANIFOLD_SINGULAR) return STOP_SINGULAR;
  return STOP_OUT_OF_REACH;
}

/** ||J_q||_1 ||J_q^{-1}||_1, Infinity where not finite (period._jq_condition). */
function jqCondition(Jq, Jinv) {
  let n1 = 0.0, n2 = 0.0;
  for (let j = 0; j < 6; j++) {
    let a = 0.0, b = 0.0;
    for (let i = 0; i < 6; i++) {
      a += Math.abs(Jq[6 * i + j]);
      b += Math.abs(Jinv[6 * i + j]);
    }
    if (a > n1) n1 = a;
    if (b > n2) n2 = b;
  }
  const c = n1 * n2;
  return Number.isFinite(c) ? c : Infinity;
}

/** The joint angles of an arm's atoms with its hand at angle thetae (manifold_plant.arm_angles). */
function armAngles(a, thetae, q, o) {
  const q2 = Math.atan2(a.s2, a.c2);
  const q1 = Math.atan2(a.wy, a.wx) - Math.atan2(a.k2, a.k1);
  q[o] = q1;
  q[o + 1] = q2;
  q[o + 2] = thetae - q1 - q2;
}

/** An arm's pose record: arm_pose_terms' result, its scalars (angles, lengths) in `at`. */
function poseRecord(L1, L2, L3) {
  const at = { q1: 0.0, q2: 0.0, q3: 0.0, L1, L2, L3 };
  const h = G.arm_pose_terms(at);
  h.at = at;
  return h;
}

/** ||Phi(q)|| of (14) from the angles themselves (manifold_plant.constraint_residual); h1, h2
 * are the arms' records of poseRecord. */
function constraintResidual(q, cp, h1, h2) {
  const a1 = h1.at, a2 = h2.at;
  a1.q1 = q[0]; a1.q2 = q[1]; a1.q3 = q[2];
  a2.q1 = q[3]; a2.q2 = q[4]; a2.q3 = q[5];
  G.arm_pose_terms(a1, h1);
  G.arm_pose_terms(a2, h2);
  const p1x = h1.xe - cp.d1, p1y = h1.ye, p1t = h1.thetae;
  const p2x = cp.d2 - h2.xe, p2y = h2.ye, p2t = -h2.thetae;
  const a = cp.alpha;
  const c = a * (Math.sqrt(p1x * p1x + p1y * p1y) - cp.d3)
    + (1.0 - a) * (Math.sqrt(p2x * p2x + p2y * p2y) - cp.d3);
  const dx = p1x - p2x, dy = p1y - p2y, dt = p1t - p2t;
  return Math.sqrt(dx * dx + dy * dy + dt * dt + c * c);
}

// ------------------------------------------------------------------------------ the controller

/** Y (6, 14) of (15)-(16), flat, at the equivalent motion qdd_eq, qd_eq
 * (closed_chain.chain_regressor_from_grasps with the generated arm regressor). */
function chainRegressorInto(Y, m, cp, A, Ad, qddEq, qdEq, pdd, y1, y2) {
  Y.fill(0.0);
  const v = m.v;
  for (let k = 0; k < 2; k++) {
    const w = k === 0 ? cp.alpha : 1.0 - cp.alpha;
    const o = 3 * k;
    for (let r = 0; r < 3; r++) {
      let a = 0.0, v = 0.0;
      for (let j = 0; j < 3; j++) {
        a += A[9 * k + 3 * r + j] * qddEq[o + j];
        v += Ad[9 * k + 3 * r + j] * qdEq[o + j];
      }
      pdd[r] = a + v;
    }
    // Y_0 of (36): [[pdd_x, 0], [pdd_y + g, 0], [0, pdd_theta]]; w_i A_i^T Y_0
    for (let r = 0; r < 3; r++) {
      Y[14 * (o + r)] = w * (A[9 * k + r] * pdd[0] + A[9 * k + 3 + r] * (pdd[1] + cp.g));
      Y[14 * (o + r) + 1] = w * (A[9 * k + 6 + r] * pdd[2]);
    }
    const y = k === 0
      ? regressor(y1, m.a1, v.qd11, v.qd12, v.qd13, qddEq[0], qddEq[1], qddEq[2], qdEq[0],
        qdEq[1], qdEq[2])
      : regressor(y2, m.a2, v.qd21, v.qd22, v.qd23, qddEq[3], qddEq[4], qddEq[5], qdEq[3],
        qdEq[4], qdEq[5]);
    const b = 14 * o + 2 + 6 * k;  // Y_i's block: rows o .. o + 2, columns 2 + 6 k ..
    Y[b] = y.Y11; Y[b + 1] = y.Y12; Y[b + 2] = y.Y13; Y[b + 3] = y.Y14; Y[b + 4] = y.Y15;
    Y[b + 5] = y.Y16;
    Y[b + 14] = y.Y21; Y[b + 15] = y.Y22; Y[b + 16] = y.Y23; Y[b + 17] = y.Y24;
    Y[b + 18] = y.Y25; Y[b + 19] = y.Y26;
    Y[b + 28] = y.Y31; Y[b + 29] = y.Y32; Y[b + 30] = y.Y33; Y[b + 31] = y.Y34;
    Y[b + 32] = y.Y35; Y[b + 33] = y.Y36;
  }
}

/** The controller's scratch arrays and records, allocated once per run. */
function controllerWork(m) {
  const f = (n) => new Float64Array(n);
  const y = (a) => regressor(undefined, a, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  return { rdEq: f(6), rddEq: f(6), qdEq: f(6), qddEq: f(6), tmp: f(6), Y: f(84),
    pdd: f(3), dfbar: f(6), T: f(6), y1: y(m.a1), y2: y(m.a2) };
}

/** The law's gains with every array a Float64Array (one element kind in the loop). */
function controllerGains(ctrl) {
  const out = {};
  for (const [key, value] of Object.entries(ctrl)) {
    out[key] = Array.isArray(value) ? Float64Array.from(value) : value;
  }
  return out;
}

/** tau (6,) and s (6,) of the law ctrl.code at a sampling instant (controllers.controller_torque):
 * the VSC law (24) as (33) with sat or sgn, (24) without its robust terms, or the hybrid law. */
function controllerTorque(tau, s, meas, ref, kin, ctrl, cp, cw, m) {
  const { q, qd, rp, rpDot, f, intEf } = meas;
  const { Jq, Jinv, Jqd, A, Ad } = kin;
  const { rdEq, rddEq, qdEq, qddEq, tmp, Y, pdd, dfbar, T } = cw;
  // (22) and (24): s, r_eq', r_eq''
  for (let i = 0; i < 4; i++) {
    s[i] = ctrl.Kf[i] * intEf[i];
    rdEq[i] = -ctrl.Kf[i] * intEf[i];
    rddEq[i] = -ctrl.Kf[i] * (f[i] - ref.f[i]);
  }
  for (let i = 0; i < 2; i++) {
    const ep = rp[i] - ref.rp[i];
    const epDot = rpDot[i] - ref.rpDot[i];
    s[4 + i] = epDot + ctrl.Kp[i] * ep;
    rdEq[4 + i] = ref.rpDot[i] - ctrl.Kp[i] * ep;
    rddEq[4 + i] = ref.rpDdot[i] - ctrl.Kp[i] * epDot;
  }
  if (ctrl.code === LAW_HYBRID) {
    hybridTorque(tau, meas, ref, kin, ctrl, cp, cw, m);
    return;
  }
  // Y_r = J_q^{-T} Y(q, qd, qdd_eq, qd_eq), qd_eq = J_q^{-1} rd_eq,
  // qdd_eq = J_q^{-1} (rdd_eq - Jdot_q qd_eq) (reduced.reduced_regressor_from_grasps)
  matVec(qdEq, Jinv, rdEq);
  matVec(tmp, Jqd, qdEq);
  for (let i = 0; i < 6; i++) tmp[i] = rddEq[i] - tmp[i];
  matVec(qddEq, Jinv, tmp);
  chainRegressorInto(Y, m, cp, A, Ad, qddEq, qdEq, pdd, cw.y1, cw.y2);
  const robust = ctrl.code === LAW_VSC;
  if (robust) {  // delta f-bar of (25)
    for (let k = 0; k < 2; k++) {
      const w = k === 0 ? cp.alpha : 1.0 - cp.alpha;
      for (let r = 0; r < 3; r++) {
        let a = 0.0;
        for (let j = 0; j < 3; j++) a += Math.abs(A[9 * k + 3 * j + r]) * ctrl.df_obj[j];
        dfbar[3 * k + r] = ctrl.df_arm[r] + w * a;
      }
    }
  }
  const betaHat = ctrl.beta_hat, deltaBeta = ctrl.delta_beta, R = ctrl.R, Delta = ctrl.Delta;
  const sgn = ctrl.mode === SGN, eps = ctrl.eps;
  for (let i = 0; i < 6; i++) {
    // row i of Y_r, summed into Y_r beta_hat and |Y_r| delta_beta as it is made; Y's blocks:
    // columns 0, 1 (the object) in every row, 2..7 (arm 1) in rows 0..2 only, 8..13 (arm 2)
    // in rows 3..5 only (the zeros of the others add nothing)
    let yb = 0.0, a = 0.0;
    for (let c = 0; c < 14; c++) {
      const j0 = c < 8 ? 0 : 3, j1 = c < 2 ? 6 : j0 + 3;
      let yr = 0.0;
      for (let j = j0; j < j1; j++) yr += Jinv[6 * j + i] * Y[14 * j + c];
      yb += yr * betaHat[c];
      a += Math.abs(yr) * deltaBeta[c];
    }
    let rs = 0.0;
    for (let j = 0; j < 6; j++) rs += R[6 * i + j] * s[j];
    T[i] = yb - rs;
    if (robust) {  // delta T of (25) and the switching term
      let b = 0.0;
      for (let j = 0; j < 6; j++) b += Math.abs(Jinv[6 * j + i]) * dfbar[j];
      const sw = sgn ? Math.sign(s[i]) : Math.min(1.0, Math.max(-1.0, s[i] / Delta[i]));
      T[i] = T[i] - (a + b) * sw - eps * sw;
    }
  }
  for (let i = 0; i < 4; i++) T[i] += f[i];  // + B f
  for (let i = 0; i < 6; i++) {  // tau = J_q^T T (33)
    let acc = 0.0;
    for (let j = 0; j < 6; j++) acc += Jq[6 * j + i] * T[j];
    tau[i] = acc;
  }
}

/** The hybrid position/force law (controllers.hybrid_torque): tau = G_hat(q) + J_q^T [T_f; T_p],
 * T_f = f_d - K_FP e_f - K_FI int e_f, T_p = -K_P e_p - K_D e_p', G_hat = Y(q, qd, 0, 0) beta_hat. */
function hybridTorque(tau, meas, ref, kin, ctrl, cp, cw, m) {
  const { rp, rpDot, f, intEf } = meas;
  const { Y, pdd, T, qdEq, qddEq } = cw;
  for (let i = 0; i < 4; i++) {
    const ef = f[i] - ref.f[i];
    T[i] = ref.f[i] - ctrl.force_proportional[i] * ef - ctrl.force_integral[i] * intEf[i];
  }
  for (let i = 0; i < 2; i++) {
    const ep = rp[i] - ref.rp[i];
    const epDot = rpDot[i] - ref.rpDot[i];
    T[4 + i] = -ctrl.stiffness[i] * ep - ctrl.damping[i] * epDot;
  }
  qdEq.fill(0.0);
  qddEq.fill(0.0);
  chainRegressorInto(Y, m, cp, kin.A, kin.Ad, qddEq, qdEq, pdd, cw.y1, cw.y2);
  for (let i = 0; i < 6; i++) {
    let acc = 0.0;
    for (let j = 0; j < 6; j++) acc += kin.Jq[6 * j + i] * T[j];
    let g = 0.0;
    for (let j = 0; j < 14; j++) g += Y[14 * i + j] * ctrl.beta_hat[j];
    tau[i] = acc + g;
  }
}

function matVec(out, Mat, x) {
  for (let i = 0; i < 6; i++) {
    let acc = 0.0;
    for (let j = 0; j < 6; j++) acc += Mat[6 * i + j] * x[j];
    out[i] = acc;
  }
}

// ------------------------------------------------------------------------------------ the loop

function writeRow(out, k, t, q, qd, s, tau, z, rpD, fMeas, fD, cp, h1, h2) {
  const o = W * k;
  const d3 = cp.d3;
  out[o + COL_T] = t;
  for (let j = 0; j < 6; j++) {
    out[o + COL_Q + j] = q[j];
    out[o + COL_QD + j] = qd[j];
    out[o + COL_S + j] = s[j];
    out[o + COL_TAU + j] = tau[j];
  }
  out[o + COL_P] = z[0];
  out[o + COL_P + 1] = Math.sqrt(Math.max(d3 * d3 - z[0] * z[0], 0.0));
  out[o + COL_P + 2] = z[1];
  out[o + COL_P_DES] = rpD[0];
  out[o + COL_P_DES + 1] = Math.sqrt(d3 * d3 - rpD[0] * rpD[0]);
  out[o + COL_P_DES + 2] = rpD[1];
  for (let j = 0; j < 4; j++) {
    out[o + COL_F + j] = fMeas[j];
    out[o + COL_F_DES + j] = fD[j];
    out[o + COL_INT_EF + j] = z[4 + j];
  }
  out[o + COL_RESIDUAL] = constraintResidual(q, cp, h1, h2);
}

/**
 * Simulate the sampled-data loop of Section IV (dualarm.simulate).
 * @param {object} input what dualarm.views.browser_kernel.kernel_input writes
 * @returns {{out: Float64Array, rows: number, status: number, width: number}}
 */
export function simulate(input) {
  const { Ts, n, substeps } = input;
  const traj = Float64Array.from(input.traj);
  const forceLimit = input.force_limit;
  const cp = chainParams(input);
  const dc = disturbanceCoefficients(input.dist);
  const ctrl = controllerGains(input.ctrl);
  if (![LAW_VSC, LAW_NOMINAL, LAW_EXACT, LAW_HYBRID].includes(ctrl.code)) {
    throw new Error(`the browser kernel has no law with code ${ctrl.code}`);
  }
  const d3 = cp.d3;
  const out = new Float64Array(n * W);
  const f64 = (k) => new Float64Array(k);
  const z = Float64Array.from(input.z0), zs = f64(8), ks = f64(32);
  const tau = f64(6), tauK = f64(6), s = f64(6), q = f64(6), qd = f64(6);
  const fMeas = Float64Array.from(input.f_d0), fD = f64(4);
  const rp = f64(2), rpDot = f64(2), rpD = f64(2), rpDDot = f64(2), rpDDdot = f64(2);
  const intEf = f64(4);
  const kin = { Jq: f64(36), Jinv: f64(36), Jqd: f64(36), A: f64(18), Ad: f64(18) };
  const meas = { q, qd, rp, rpDot, f: fMeas, intEf };
  const ref = { rp: rpD, rpDot: rpDDot, rpDdot: rpDDdot, f: fD };
  // the records of the plant at t_k and at an RK4 stage, of its response, of the rows' poses
  const m = manifoldRecord(cp), mStage = manifoldRecord(cp);
  const r = response(undefined, m, tau), rStage = response(undefined, m, tau);
  const j1 = jacobianRate(undefined, m.a1, 0.0, 0.0, 0.0);
  const j2 = jacobianRate(undefined, m.a2, 0.0, 0.0, 0.0);
  const h1 = poseRecord(cp.L11, cp.L12, cp.L13), h2 = poseRecord(cp.L21, cp.L22, cp.L23);
  const cw = controllerWork(m);
  const done = (rows, status) => ({ out, rows, status, width: W });
  let tEnd = 0.0;
  for (let k = 0; k < n; k++) {
    const t = k * Ts;
    m.t = tEnd;
    const st = manifoldTerms(m, z, dc, cp);
    if (st !== MANIFOLD_OK) return done(k, manifoldStop(st));
    if (k > 0) {  // the force the sensor reads at t_k: the plant's under the previous torque
      response(r, m, tau);
      fMeas[0] = r.fx;
      fMeas[1] = r.fy;
      fMeas[2] = r.mz;
      fMeas[3] = r.fn;
      for (let i = 0; i < 4; i++) if (!Number.isFinite(fMeas[i])) return done(k, STOP_NONFINITE);
      const big = Math.max(Math.abs(r.fx), Math.abs(r.fy), Math.abs(r.mz), Math.abs(r.fn));
      if (big > forceLimit) return done(k, STOP_FORCE_LIMIT);
    }
    const v = m.v;
    jacobianRate(j1, m.a1, v.qd11, v.qd12, v.qd13);
    jacobianRate(j2, m.a2, v.qd21, v.qd22, v.qd23);
    G.joint_kinematics_into(kin.Jq, kin.Jinv, kin.Jqd, kin.A, kin.Ad, m, m.p1, m.p2, j1, j2);
    if (jqCondition(kin.Jq, kin.Jinv) > JQ_CONDITION_LIMIT) return done(k, STOP_SINGULAR);
    armAngles(m.a1, m.theta, q, 0);
    armAngles(m.a2, -m.theta, q, 3);
    qd[0] = v.qd11; qd[1] = v.qd12; qd[2] = v.qd13;
    qd[3] = v.qd21; qd[4] = v.qd22; qd[5] = v.qd23;
    desiredMotion(ref, t, traj, d3);
    fD[3] = desiredNormalForce(t, traj);
    rp[0] = z[0]; rp[1] = z[1]; rpDot[0] = z[2]; rpDot[1] = z[3];
    for (let i = 0; i < 4; i++) intEf[i] = z[4 + i];
    controllerTorque(tauK, s, meas, ref, kin, ctrl, cp, cw, m);
    tau.set(tauK);
    writeRow(out, k, t, q, qd, s, tau, z, rpD, fMeas, fD, cp, h1, h2);
    for (let j = 0; j < W; j++) if (!Number.isFinite(out[W * k + j])) return done(k + 1, STOP_NONFINITE);
    if (k === n - 1) return done(n, STOP_COMPLETED);
    m.t = t;
    ratesInto(ks, 0, z, m, rStage, tau, traj);
    const st2 = rk4Interval(t, Ts, substeps, z, zs, ks, mStage, rStage, tau, cp, dc, traj);
    if (st2 !== MANIFOLD_OK) return done(k + 1, manifoldStop(st2));
    for (let i = 0; i < 8; i++) if (!Number.isFinite(z[i])) return done(k + 1, STOP_NONFINITE);
    if (Math.abs(z[0]) >= d3) return done(k + 1, STOP_LEFT_CIRCLE);
    tEnd = t + Ts;
  }
  return done(n, STOP_COMPLETED);
}

/**
 * The joint angles on the constraint manifold at r_p = (x, theta), as the loop finds them
 * (dualarm.model.plant.manifold_configuration): the inverse kinematics above, for drawing.
 * @param {number} x the object's x, m
 * @param {number} theta the object's angle, rad
 * @param {{lengths: number[], geom: number[], elbow: number[]}} inp as kernel_input writes them
 * @returns {{q: Float64Array, status: number}} q (6,), zeros unless status is MANIFOLD_OK
 */
export function manifoldConfiguration(x, theta, inp) {
  const L = inp.lengths, g = inp.geom, d3 = g[GEOM_D3];
  const q = new Float64Array(6);
  if (!(Math.abs(x) < d3)) return { q, status: MANIFOLD_OFF_CIRCLE };
  const y = Math.sqrt(d3 * d3 - x * x), ce = Math.cos(theta), se = Math.sin(theta);
  const a1 = armRecord(L[0], L[1], L[2], inp.elbow[0], [0, 0, 0, 0, 0, 0], 0.0);
  const a2 = armRecord(L[3], L[4], L[5], inp.elbow[1], [0, 0, 0, 0, 0, 0], 0.0);
  a1.xe = x + g[GEOM_D1]; a1.ye = y; a1.ce = ce; a1.se = se;
  a2.xe = g[GEOM_D2] - x; a2.ye = y; a2.ce = ce; a2.se = -se;
  const st1 = armAtoms(a1);
  const st2 = armAtoms(a2);
  if (st1 === 1) return { q, status: MANIFOLD_ROBOT1_OUT_OF_REACH };
  if (st2 === 1) return { q, status: MANIFOLD_ROBOT2_OUT_OF_REACH };
  armAngles(a1, theta, q, 0);
  armAngles(a2, -theta, q, 3);
  return { q, status: st1 === 2 || st2 === 2 ? MANIFOLD_SINGULAR : MANIFOLD_OK };
}

/**
 * H of the transformed model (18) at rest on the constraint manifold: J_q^{-T} M J_q^{-1}, M of
 * (13) (dualarm.model.reduced.reduced_dynamics at qd = 0), from the same generated terms as
 * the loop.
 * @param {object} inp the plant, as dualarm.views.browser_kernel.kernel_input writes it
 * @returns {function(number, number): {H: Float64Array, status: number}} at(x, theta): H at
 *   r_p = (x, theta) (6 x 6, row by row; one array, rewritten by each call) and the manifold
 *   status; H is zeros unless the status is MANIFOLD_OK
 */
export function reducedInertia(inp) {
  const cp = chainParams(inp);
  const dc = disturbanceCoefficients(inp.dist);
  const m = manifoldRecord(cp);
  const j1 = jacobianRate(undefined, m.a1, 0.0, 0.0, 0.0);
  const j2 = jacobianRate(undefined, m.a2, 0.0, 0.0, 0.0);
  const f64 = (k) => new Float64Array(k);
  const Jq = f64(36), Jinv = f64(36), Jqd = f64(36), A = f64(18), Ad = f64(18);
  const M = f64(36), MJ = f64(36), H = f64(36), Mk = f64(9);
  const M0 = [cp.m0, cp.m0, cp.I0];
  const answer = { H, status: MANIFOLD_OK };
  const rest = f64(4); // the manifold state (x, theta) at rest
  return function at(x, theta) {
    H.fill(0.0);
    rest[0] = x;
    rest[1] = theta;
    m.t = 0.0;
    answer.status = manifoldTerms(m, rest, dc, cp);
    if (answer.status !== MANIFOLD_OK) return answer;
    jacobianRate(j1, m.a1, 0.0, 0.0, 0.0);
    jacobianRate(j2, m.a2, 0.0, 0.0, 0.0);
    G.joint_kinematics_into(Jq, Jinv, Jqd, A, Ad, m, m.p1, m.p2, j1, j2);
    // M of (13): block k is M_k + w_k A_k^T M_0 A_k, M_0 = diag(m0, m0, I0), w = (alpha, 1 - alpha)
    M.fill(0.0);
    for (let k = 0; k < 2; k++) {
      const p = k === 0 ? m.p1 : m.p2, w = k === 0 ? cp.alpha : 1.0 - cp.alpha;
      Mk[0] = p.M11; Mk[1] = p.M12; Mk[2] = p.M13; Mk[3] = p.M12; Mk[4] = p.M22;
      Mk[5] = p.M23; Mk[6] = p.M13; Mk[7] = p.M23; Mk[8] = p.M33;
      for (let i = 0; i < 3; i++) {
        for (let j = 0; j < 3; j++) {
          let sum = 0.0;
          for (let l = 0; l < 3; l++) sum += A[9 * k + 3 * l + i] * M0[l] * A[9 * k + 3 * l + j];
          M[6 * (3 * k + i) + 3 * k + j] = Mk[3 * i + j] + w * sum;
        }
      }
    }
    for (let i = 0; i < 6; i++) { // M J_q^{-1}
      for (let j = 0; j < 6; j++) {
        let sum = 0.0;
        for (let l = 0; l < 6; l++) sum += M[6 * i + l] * Jinv[6 * l + j];
        MJ[6 * i + j] = sum;
      }
    }
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        let sum = 0.0;
        for (let l = 0; l < 6; l++) sum += Jinv[6 * l + i] * MJ[6 * l + j];
        H[6 * i + j] = sum;
      }
    }
    return answer;
  };
}
