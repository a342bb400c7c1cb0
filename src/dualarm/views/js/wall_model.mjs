// The wall problem's model terms, generated: DO NOT EDIT.
// Regenerate with `python -m dualarm.checks.codegen` (sympy 1.14.0, common-subexpression
// elimination), printed from the symbolic model dualarm.checks.wall_kernel_model (the Lagrange
// derivation of dualarm.checks.wall_symbolic in trig atoms and the wall frame). Records are plain
// objects; the tests hold every kernel against the Python wall model dualarm.wall.model.

// The loop's named numbers (dualarm.wall.sim, .model, .control).
export const STOP_COMPLETED = 0;
export const STOP_NONFINITE = 1;
export const STOP_FORCE_LIMIT = 2;
export const STOP_CONTACT_LOST = 3;
export const STOP_OUT_OF_REACH = 4;
export const STOP_SINGULAR = 5;
export const IK_OK = 0;
export const IK_OUT_OF_REACH = 1;
export const CONTROLLER_VSC = 0;
export const CONTROLLER_NOMINAL = 1;
export const CONTROLLER_HYBRID = 2;
export const SWITCH_SAT = 0;
export const SWITCH_SGN = 1;
export const J_CONDITION_LIMIT = 1000000.0;
export const ROW_WIDTH = 18;
/** Stop code -> cause (STOP_REASONS). */
export const STOP_REASONS = {
  0: "completed",
  1: "the state or the force became non-finite",
  2: "|f| exceeded force_limit (the force loop diverged)",
  3: "the contact force became negative: the tip would leave the wall",
  4: "the tip left the arm's reach along the wall (inverse kinematics failed)",
  5: "J became singular (condition number above J_CONDITION_LIMIT)",
};
/** The output row: [field, first column, columns] (ROW_LAYOUT). */
export const ROW_LAYOUT = [
  ["t", 0, 1],
  ["q", 1, 2],
  ["qd", 3, 2],
  ["rp", 5, 1],
  ["rp_dot", 6, 1],
  ["rp_d", 7, 1],
  ["f", 8, 1],
  ["f_d", 9, 1],
  ["s", 10, 2],
  ["T", 12, 2],
  ["tau", 14, 2],
  ["int_ef", 16, 1],
  ["constraint_residual", 17, 1],
];

/** The tip p, J, J^{-1}, Phi (14), D (13), r, J_q and J_q^{-1} (17) from the trig atoms. Into out when given (a record of this function), else into a new record. (51 operations) */
export function wall_kinematics_terms(c1, s1, c12, s12, s2, l1, l2, wx, wy, nx, ny, tx, ty, out) {
  const e0 = c12*l2;
  const e1 = c1*l1 + e0;
  const e2 = l2*s12;
  const e3 = e2 + l1*s1;
  const e4 = 1/(l1*s2);
  const e5 = c12*e4;
  const e6 = e4*s12;
  const e7 = e4/l2;
  const e8 = e1*e7;
  const e9 = e3*e7;
  const e10 = e1 - wx;
  const e11 = e3 - wy;
  const e12 = e10*nx + e11*ny;
  const e13 = e1*ny - e3*nx;
  const e14 = e0*ny - e2*nx;
  if (out === undefined) out = {};
  out.px = e1;
  out.py = e3;
  out.J11 = -e3;
  out.J12 = -e2;
  out.J21 = e1;
  out.J22 = e0;
  out.Ji11 = e5;
  out.Ji12 = e6;
  out.Ji21 = -e8;
  out.Ji22 = -e9;
  out.Phi = e12;
  out.D1 = e13;
  out.D2 = e14;
  out.rf = e12;
  out.rp = e10*tx + e11*ty;
  out.Jq11 = e13;
  out.Jq12 = e14;
  out.Jq21 = e1*ty - e3*tx;
  out.Jq22 = e0*ty - e2*tx;
  out.Jqi11 = e5*nx + e6*ny;
  out.Jqi12 = e5*tx + e6*ty;
  out.Jqi21 = -e8*nx - e9*ny;
  out.Jqi22 = -e8*tx - e9*ty;
  return out;
}

/** J' along q', J' q', the drift n^T J' q' and J_q' = W^T J' from the trig atoms. Into out when given (a record of this function), else into a new record. (59 operations) */
export function wall_rate_terms(c1, s1, c12, s12, qd1, qd2, l1, l2, nx, ny, tx, ty, out) {
  const e0 = l1*qd1;
  const e1 = c12*l2;
  const e2 = e1*qd1;
  const e3 = c1*e0 + e1*qd2 + e2;
  const e4 = qd1 + qd2;
  const e5 = e1*e4;
  const e6 = l2*s12;
  const e7 = e6*qd1;
  const e8 = e0*s1 + e6*qd2 + e7;
  const e9 = e4*e6;
  const e10 = (qd1*qd1);
  const e11 = e10*l1;
  const e12 = (qd2*qd2);
  const e13 = 2*qd2;
  const e14 = -c1*e11 - e1*e10 - e1*e12 - e13*e2;
  const e15 = -e10*e6 - e11*s1 - e12*e6 - e13*e7;
  if (out === undefined) out = {};
  out.Jd11 = -e3;
  out.Jd12 = -e5;
  out.Jd21 = -e8;
  out.Jd22 = -e9;
  out.Jdqd1 = e14;
  out.Jdqd2 = e15;
  out.drift = e14*nx + e15*ny;
  out.Jqd11 = -e3*nx - e8*ny;
  out.Jqd12 = -e5*nx - e9*ny;
  out.Jqd21 = -e3*tx - e8*ty;
  out.Jqd22 = -e5*tx - e9*ty;
  return out;
}

/** M, C (Christoffel form) and G of (12) in beta from the trig atoms and q'. Into out when given (a record of this function), else into a new record. (17 operations) */
export function wall_dynamics_terms(c1, c12, c2, s2, qd1, qd2, b1, b2, b3, b4, b5, g, out) {
  const e0 = b3*c2;
  const e1 = b3*s2;
  const e2 = b5*c12;
  if (out === undefined) out = {};
  out.M11 = b1 + b2 + 2*e0;
  out.M12 = b2 + e0;
  out.M22 = b2;
  out.C11 = -e1*qd2;
  out.C12 = -e1*(qd1 + qd2);
  out.C21 = e1*qd1;
  out.C22 = 0;
  out.G1 = g*(b4*c1 + e2);
  out.G2 = e2*g;
  return out;
}

/** H, C_r and G_r of the reduced model (19) in the wall coordinates. Into out when given (a record of this function), else into a new record. (70 operations) */
export function wall_reduced_terms(k, r, d, out) {
  const k_Jqi11 = k.Jqi11;
  const k_Jqi12 = k.Jqi12;
  const k_Jqi21 = k.Jqi21;
  const k_Jqi22 = k.Jqi22;
  const r_Jqd11 = r.Jqd11;
  const r_Jqd12 = r.Jqd12;
  const r_Jqd21 = r.Jqd21;
  const r_Jqd22 = r.Jqd22;
  const d_M11 = d.M11;
  const d_M12 = d.M12;
  const d_M22 = d.M22;
  const d_C11 = d.C11;
  const d_C12 = d.C12;
  const d_C21 = d.C21;
  const d_C22 = d.C22;
  const d_G1 = d.G1;
  const d_G2 = d.G2;
  const e0 = d_M11*k_Jqi11 + d_M12*k_Jqi21;
  const e1 = d_M12*k_Jqi11 + d_M22*k_Jqi21;
  const e2 = d_M11*k_Jqi12 + d_M12*k_Jqi22;
  const e3 = d_M12*k_Jqi12 + d_M22*k_Jqi22;
  const e4 = d_C11 - e0*r_Jqd11 - e2*r_Jqd21;
  const e5 = d_C21 - e1*r_Jqd11 - e3*r_Jqd21;
  const e6 = e4*k_Jqi11 + e5*k_Jqi21;
  const e7 = d_C12 - e0*r_Jqd12 - e2*r_Jqd22;
  const e8 = d_C22 - e1*r_Jqd12 - e3*r_Jqd22;
  const e9 = e7*k_Jqi11 + e8*k_Jqi21;
  const e10 = e4*k_Jqi12 + e5*k_Jqi22;
  const e11 = e7*k_Jqi12 + e8*k_Jqi22;
  if (out === undefined) out = {};
  out.H11 = e0*k_Jqi11 + e1*k_Jqi21;
  out.H12 = e0*k_Jqi12 + e1*k_Jqi22;
  out.H21 = e2*k_Jqi11 + e3*k_Jqi21;
  out.H22 = e2*k_Jqi12 + e3*k_Jqi22;
  out.Cr11 = e6*k_Jqi11 + e9*k_Jqi21;
  out.Cr12 = e6*k_Jqi12 + e9*k_Jqi22;
  out.Cr21 = e10*k_Jqi11 + e11*k_Jqi21;
  out.Cr22 = e10*k_Jqi12 + e11*k_Jqi22;
  out.Gr1 = d_G1*k_Jqi11 + d_G2*k_Jqi21;
  out.Gr2 = d_G1*k_Jqi12 + d_G2*k_Jqi22;
  return out;
}

/** The regressor Y (2 x 5), Y beta = M a + C(q, q') v + G (15), from the trig atoms. Into out when given (a record of this function), else into a new record. (18 operations) */
export function wall_regressor_terms(c1, c12, c2, s2, qd1, qd2, a1, a2, v1, v2, g, out) {
  const e0 = a1 + a2;
  const e1 = s2*v2;
  const e2 = s2*v1;
  const e3 = c12*g;
  if (out === undefined) out = {};
  out.Y11 = a1;
  out.Y12 = e0;
  out.Y13 = 2*a1*c2 + a2*c2 - e1*qd1 - e1*qd2 - e2*qd2;
  out.Y14 = c1*g;
  out.Y15 = e3;
  out.Y21 = 0;
  out.Y22 = e0;
  out.Y23 = a1*c2 + e2*qd1;
  out.Y24 = 0;
  out.Y25 = e3;
  return out;
}
