// Joints that leave the pitch axis (docs/MODEL.md §2.6): a universal or ball joint is a
// btGeneric6DofConstraint whose Euler angles are the description's chain of axes, and a hinge of a
// spatial body turns about its axis wherever the parent carries it. Here: the joint frames, each
// axis's angle read from the bodies' rotations, and each axis's torque as a world vector.
import type { AngleLimits, JointDescription } from '../core/body.ts';
import { atan2 } from '../core/math.ts';
import { type Point, type Quat, rotateInto } from './rotation.ts';

/** A joint of a spatial body as built: its frame in each body, and per axis the torque channel
 *  (−1: passive) and the trace's angle name. */
export interface SpatialJoint {
  kind: 'hinge' | 'universal' | 'ball';
  /** The joint frame's rotation in the parent's and in the child's body frame. */
  parentFrame: Quat;
  childFrame: Quat;
  /** A ball's third axis against first × second: +1 or −1 (its angle and torque flip with it). */
  thirdSign: number;
  channels: number[];
  names: string[];
}

const EPSILON = 1e-9;

function dot(a: Point, b: Point): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross(a: Point, b: Point): Point {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** The rotation whose matrix has these columns (orthonormal, right-handed). */
export function quatFromColumns(x: Point, y: Point, z: Point): Quat {
  const [m00, m10, m20] = x;
  const [m01, m11, m21] = y;
  const [m02, m12, m22] = z;
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 2 * Math.sqrt(trace + 1);
    return [(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4];
  }
  if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    return [s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  }
  if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    return [(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s];
  }
  const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
  return [(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s];
}

/** Why a joint's axes cannot be built (a unit axis each, orthogonal, a ball's third ±first ×
 *  second, the middle axis's limits within ±π/2), or null. */
export function spatialAxesProblem(joint: JointDescription): string | null {
  const axes = joint.axes.map((a) => a.axis as Point);
  for (const [i, a] of axes.entries())
    if (Math.abs(dot(a, a) - 1) > EPSILON) return `axis ${i + 1} [${a.join(', ')}] is not a unit vector`;
  if (joint.kind === 'hinge') return null;
  const want = joint.kind === 'universal' ? 2 : 3;
  if (axes.length !== want) return `is a ${joint.kind} joint with ${axes.length} axes; it needs ${want}`;
  if (Math.abs(dot(axes[0]!, axes[1]!)) > EPSILON) return 'has axes 1 and 2 not orthogonal';
  if (axes.length === 3 && Math.abs(Math.abs(dot(cross(axes[0]!, axes[1]!), axes[2]!)) - 1) > EPSILON)
    return 'has an axis 3 that is not ±(axis 1 × axis 2)';
  const middle = joint.axes[1]!.limits;
  const half = Math.PI / 2 - 1e-3;
  if (!middle || middle.low < -half || middle.high > half) return 'needs axis 2 limited within ±π/2 (Bullet’s Euler angles)';
  const names = new Set(joint.axes.map((a) => a.name));
  if (joint.axes.some((a) => !a.name) || names.size !== joint.axes.length) return 'needs a distinct name on every axis';
  return null;
}

/** The joint frame in world at the start pose. A hinge turns about the frame's Z. A 6-DoF frame
 *  is (−(a1 × a2), −a2, −a1): Bullet reads the angles of (frame A)⁻¹·(frame B) as Euler X, Y, Z of
 *  its transpose, so that its Z angle turns about a1 fixed in the parent, its Y about a2 and its X
 *  about a1 × a2 fixed in the child, each positive in the description's sense (docs/MODEL.md §2.6). */
export function worldJointFrame(joint: JointDescription): { frame: Quat; thirdSign: number } {
  const a1 = joint.axes[0]!.axis as Point;
  if (joint.kind === 'hinge') {
    // Any X perpendicular to the axis; the hinge's angle is about Z alone.
    const helper: Point = Math.abs(a1[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
    const x = normalised(cross(helper, a1));
    return { frame: quatFromColumns(x, cross(a1, x), a1), thirdSign: 1 };
  }
  const a2 = joint.axes[1]!.axis as Point;
  const a3 = cross(a1, a2);
  const thirdSign = joint.axes.length === 3 && dot(joint.axes[2]!.axis as Point, a3) < 0 ? -1 : 1;
  return { frame: quatFromColumns(scaled(a3, -1), scaled(a2, -1), scaled(a1, -1)), thirdSign };
}

/** Bullet's angular limits (X, Y, Z order) for a 6-DoF joint's axes; a free axis as lower > upper,
 *  a universal's third locked at 0. */
export function sixDofLimits(joint: JointDescription, thirdSign: number): { lower: Point; upper: Point } {
  const free = (l: AngleLimits | null): [number, number] => (l ? [l.low, l.high] : [1, -1]);
  const [lo1, hi1] = free(joint.axes[0]!.limits);
  const [lo2, hi2] = free(joint.axes[1]!.limits);
  let lo3 = 0;
  let hi3 = 0;
  if (joint.axes.length === 3) {
    const l = joint.axes[2]!.limits;
    if (!l) [lo3, hi3] = [1, -1];
    else if (thirdSign > 0) [lo3, hi3] = [l.low, l.high];
    else [lo3, hi3] = [-l.high, -l.low];
  }
  return { lower: [lo3, lo2, lo1], upper: [hi3, hi2, hi1] };
}

function normalised(v: Point): Point {
  const n = Math.sqrt(dot(v, v));
  return [v[0] / n, v[1] / n, v[2] / n];
}

function scaled(v: Point, s: number): Point {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** Scratch for the readings (one thread). */
const frameA: Quat = [0, 0, 0, 1];
const frameB: Quat = [0, 0, 0, 1];
const relative: Quat = [0, 0, 0, 1];
const inverseA: Quat = [0, 0, 0, 1];

function composeInto(a: Quat, b: Quat, out: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** The joint's angles into `out` (one per axis, rad, in the axes' order) from the parent's and
 *  the child's rotations in the world. */
export function readAngles(joint: SpatialJoint, parent: Quat, child: Quat, out: number[]): void {
  composeInto(parent, joint.parentFrame, frameA);
  composeInto(child, joint.childFrame, frameB);
  // The relative rotation M = A⁻¹·B.
  inverseA[0] = -frameA[0];
  inverseA[1] = -frameA[1];
  inverseA[2] = -frameA[2];
  inverseA[3] = frameA[3];
  const [x, y, z, w] = composeInto(inverseA, frameB, relative);
  if (joint.kind === 'hinge') {
    const angle = 2 * atan2(z, w);
    out[0] = angle > Math.PI ? angle - 2 * Math.PI : angle < -Math.PI ? angle + 2 * Math.PI : angle;
    return;
  }
  // Bullet's matrixToEulerXYZ of Mᵀ: X = atan2(−M21, M22), Y = asin(M20), Z = atan2(−M10, M00).
  const m00 = 1 - 2 * (y * y + z * z);
  const m10 = 2 * (x * y + z * w);
  const m20 = Math.max(-1, Math.min(1, 2 * (x * z - y * w)));
  const m21 = 2 * (y * z + x * w);
  const m22 = 1 - 2 * (x * x + y * y);
  out[0] = atan2(-m10, m00);
  out[1] = atan2(m20, Math.sqrt(1 - m20 * m20));
  if (joint.kind === 'ball') out[2] = joint.thirdSign * atan2(-m21, m22);
}

const e1: Point = [0, 0, 0];
const e2: Point = [0, 0, 0];
const e3: Point = [0, 0, 0];
const Z: Point = [0, 0, 1];
const MINUS_Z: Point = [0, 0, -1];
const MINUS_X: Point = [-1, 0, 0];

/** Adds the joint's torque on its child (N·m, world) into `out`: each axis's channel value along
 *  that axis as it lies now — the first as the parent carries it, the last as the child does, a
 *  middle one perpendicular to both. Its parent takes the opposite. */
export function addTorque(joint: SpatialJoint, parent: Quat, child: Quat, values: Float64Array, out: Point): void {
  const c = joint.channels;
  composeInto(parent, joint.parentFrame, frameA);
  if (joint.kind === 'hinge') {
    if (c[0]! < 0) return;
    rotateInto(frameA, Z, e1);
    const t = values[c[0]!]!;
    out[0] += t * e1[0];
    out[1] += t * e1[1];
    out[2] += t * e1[2];
    return;
  }
  composeInto(child, joint.childFrame, frameB);
  rotateInto(frameA, MINUS_Z, e1);
  rotateInto(frameB, MINUS_X, e3);
  // e2 = (e3 × e1) / |e3 × e1|: a2 wherever the first axis has turned it.
  e2[0] = e3[1] * e1[2] - e3[2] * e1[1];
  e2[1] = e3[2] * e1[0] - e3[0] * e1[2];
  e2[2] = e3[0] * e1[1] - e3[1] * e1[0];
  const n = Math.sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
  const t1 = c[0]! < 0 ? 0 : values[c[0]!]!;
  const t2 = c[1]! < 0 ? 0 : values[c[1]!]! / n;
  const t3 = joint.kind === 'ball' && c[2]! >= 0 ? joint.thirdSign * values[c[2]!]! : 0;
  out[0] += t1 * e1[0] + t2 * e2[0] + t3 * e3[0];
  out[1] += t1 * e1[1] + t2 * e2[1] + t3 * e3[1];
  out[2] += t1 * e1[2] + t2 * e2[2] + t3 * e3[2];
}
