// t_max (26) at any initial error, in the browser: the inertia figures it needs, from the same
// model as the loop (kernel.mjs's reducedInertia, generated terms).
//
// reachingInertia(input) returns the motion block of H(q(0)) that V0 = s(0)' H s(0) / 2 uses
// (only s_p(0) is non-zero at the start), and k_r'', the largest eigenvalue of H over the
// configurations that dualarm.studies.bounds.path_configurations lists for that initial error
// (the desired path widened to x(0), at theta_d(x) and theta_d(x) + the orientation error), as
// dualarm.studies.bounds.reaching_time_bound computes them with the path method.

import { reducedInertia } from "./kernel.mjs";
import { GEOM_D3, MANIFOLD_OK, TRAJ_X_AMP } from "./model.mjs";

/** The largest eigenvalue of the symmetric n x n matrix S (row by row), by cyclic Jacobi
 * rotations (S is copied, not changed). */
export function largestEigenvalue(S, n) {
  const a = Float64Array.from(S);
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0.0, diag = 0.0;
    for (let i = 0; i < n; i++) {
      diag += a[n * i + i] * a[n * i + i];
      for (let j = i + 1; j < n; j++) off += a[n * i + j] * a[n * i + j];
    }
    if (off <= 1e-32 * diag) break;
    for (let p = 0; p < n - 1; p++) {
      for (let q = p + 1; q < n; q++) {
        const apq = a[n * p + q];
        if (apq === 0.0) continue;
        const theta = (a[n * q + q] - a[n * p + p]) / (2.0 * apq);
        const t = Math.sign(theta || 1.0) / (Math.abs(theta) + Math.sqrt(theta * theta + 1.0));
        const c = 1.0 / Math.sqrt(t * t + 1.0), s = t * c;
        for (let k = 0; k < n; k++) { // columns p and q
          const akp = a[n * k + p], akq = a[n * k + q];
          a[n * k + p] = c * akp - s * akq;
          a[n * k + q] = s * akp + c * akq;
        }
        for (let k = 0; k < n; k++) { // rows p and q
          const apk = a[n * p + k], aqk = a[n * q + k];
          a[n * p + k] = c * apk - s * aqk;
          a[n * q + k] = s * apk + c * aqk;
        }
      }
    }
  }
  let big = -Infinity;
  for (let i = 0; i < n; i++) big = Math.max(big, a[n * i + i]);
  return big;
}

/**
 * The inertia figures of t_max (26) for the kernel input inp (its z(0) holds the initial pose)
 * and the initial error (dx, dtheta) of it.
 * @param {{inp: object, dx: number, dtheta: number, n: number}} input n, the path's x samples
 *   (path_configurations' n)
 * @returns {{H44: number, H45: number, H55: number, kHi: number}} NaN where a pose is off the
 *   manifold (out of reach or singular)
 */
export function reachingInertia(input) {
  const { inp, dx, dtheta, n } = input;
  const nan = { H44: NaN, H45: NaN, H55: NaN, kHi: NaN };
  const at = reducedInertia(inp);
  const h0 = at(inp.z0[0], inp.z0[1]);
  if (h0.status !== MANIFOLD_OK) return nan;
  const H44 = h0.H[6 * 4 + 4], H45 = h0.H[6 * 4 + 5], H55 = h0.H[6 * 5 + 5];
  const xAmp = inp.traj[TRAJ_X_AMP], d3 = inp.geom[GEOM_D3];
  const x0 = -xAmp + dx;
  const start = Math.min(-xAmp, x0), stop = Math.max(xAmp, x0), step = (stop - start) / (n - 1);
  const offsets = dtheta === 0.0 ? [0.0] : [0.0, dtheta];
  let kHi = 0.0;
  for (let i = 0; i < n; i++) {
    const x = i === n - 1 ? stop : i * step + start; // as numpy.linspace
    for (const off of offsets) {
      const h = at(x, -Math.asin(x / d3) + off);
      if (h.status !== MANIFOLD_OK) return nan;
      kHi = Math.max(kHi, largestEigenvalue(h.H, 6));
    }
  }
  return { H44, H45, H55, kHi };
}
