// The closed chain's pose in the browser, for the pose slider of the problem chapter
// (dualarm.views.pose_widget), computed as the library computes it, not drawn from pictures.
//
// GENERATED (./model.mjs): each arm's elbow, wrist and hand from its joint angles
// (arm_points_terms). WRITTEN: the inverse kinematics is the loop's own (./kernel.mjs,
// manifoldConfiguration); here only theta = theta_d(x) (38), each robot's frame in the world
// (robot 1 shifted to (-d1, 0), robot 2 mirrored about X = d2: dualarm.views.drawing) and the
// object at the alpha-weighted average of the two grasps (dualarm.views.drawing.draw_scene).

import { manifoldConfiguration } from "./kernel.mjs";
import { arm_points_terms, GEOM_ALPHA, GEOM_D1, GEOM_D2, GEOM_D3 } from "./model.mjs";

/**
 * The pose at the object's x with theta = theta_d(x), at rest.
 * @param {number} x the object's x, m
 * @param {{lengths: number[], geom: number[], elbow: number[]}} inp dualarm.views.pose_widget.pose_input
 * @returns {{x: number, theta: number, q: number[], status: number, arms: number[][][],
 *   object: number[]}} arms[i] = [base, elbow, wrist, hand] of robot i + 1 in the world frame
 */
export function posePoints(x, inp) {
  const g = inp.geom, L = inp.lengths;
  const theta = -Math.asin(x / g[GEOM_D3]);
  const { q, status } = manifoldConfiguration(x, theta, inp);
  const arms = [0, 1].map((i) => {
    const o = 3 * i;
    const p = arm_points_terms({ q1: q[o], q2: q[o + 1], q3: q[o + 2], L1: L[o], L2: L[o + 1],
      L3: L[o + 2] });
    const own = [[0.0, 0.0], [p.elbow_x, p.elbow_y], [p.wrist_x, p.wrist_y], [p.hand_x, p.hand_y]];
    return own.map(([a, b]) => (i === 0 ? [a - g[GEOM_D1], b] : [g[GEOM_D2] - a, b]));
  });
  const w = g[GEOM_ALPHA];
  const h1 = arms[0][3], h2 = arms[1][3];
  const object = [w * h1[0] + (1.0 - w) * h2[0], w * h1[1] + (1.0 - w) * h2[1],
    w * (q[0] + q[1] + q[2]) - (1.0 - w) * (q[3] + q[4] + q[5])];
  return { x, theta, q: Array.from(q), status, arms, object };
}
