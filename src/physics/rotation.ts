// Minimal quaternion math for building joint frames and reading planar joint angles.

import { atan2, cos, sin } from '../core/math.ts';

/** [x, y, z, w] */
export type Quat = [number, number, number, number];
export type Point = [number, number, number];

export const IDENTITY: Quat = [0, 0, 0, 1];

export function axisAngle(axis: Point, angle: number): Quat {
  const s = sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, cos(angle / 2)];
}

export function multiply(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export function conjugate(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], q[3]];
}

export function rotate(q: Quat, v: Point): Point {
  return rotateInto(q, v, [0, 0, 0]);
}

/** q·v·q⁻¹ into `out` (no allocation), returned. */
export function rotateInto(q: Quat, v: Point, out: Point): Point {
  const [x, y, z, w] = q;
  // v + 2w(q×v) + 2q×(q×v)
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  out[0] = v[0] + w * tx + (y * tz - z * ty);
  out[1] = v[1] + w * ty + (z * tx - x * tz);
  out[2] = v[2] + w * tz + (x * ty - y * tx);
  return out;
}

/** Angle of rotation about −X (the walker's pitch axis: positive swings a hanging limb forward, +Z)
 *  of the rotation q, taken as planar; in (−π, π]. */
export function pitchOf(x: number, w: number): number {
  return 2 * atan2(-x, w);
}

export function wrapAngle(a: number): number {
  return a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
}
