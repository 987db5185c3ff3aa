// A body as plain data (docs/MODEL.md §2.4): its segments (shapes, masses, start pose), the joints
// between them (anchor, axes, limits, which torque channel drives each), its feet and whether it is
// held in the sagittal plane. src/physics builds the Bullet world from a description and the page
// draws from it; a new body is a new description, not edits across the tree.
import type { Vec3 } from './types.ts';

/** A collision and drawing primitive, centred on its part's offset. A capsule's `length` is the
 *  distance between its hemisphere centres (Bullet's height), along its segment's local `axis`. */
export type ShapeDescription =
  | { kind: 'sphere'; radius: number }
  | { kind: 'capsule'; axis: 'y' | 'z'; radius: number; length: number };

/** One solid of uniform density inside a segment. */
export interface PartDescription {
  name: string;
  shape: ShapeDescription;
  /** kg. */
  mass: number;
  /** The shape's centre relative to the segment's `origin`, in world axes at the start pose, m.
   *  Parts of one segment lie in the plane x = origin's x (the sagittal plane), or mirror each other
   *  about it in pairs (same shape and mass at x and −x), so that X stays a principal axis. */
  offset: Vec3;
}

export interface SegmentDescription {
  name: string;
  /** Where the segment's frame sits at the start pose (world, m); its parts are placed from it.
   *  The rigid body sits at the parts' common centre of mass, turned to their principal axes. */
  origin: Vec3;
  /** One part, or several joined rigidly into one compound body (the thesis's shin and foot). Two
   *  segments with the same `parts` array (the same object) share one Bullet shape. */
  parts: readonly PartDescription[];
  /** Principal moments about the centre of mass, kg·m²; computed from the parts when absent. */
  inertia?: Vec3;
  /** Cannot rotate: zero inverse inertia and angular factor (the thesis's locked pelvis). */
  rotationLocked?: boolean;
}

/** Relative angle limits of one axis, rad (Bullet's hinge limit; low ≤ high). */
export interface AngleLimits {
  low: number;
  high: number;
}

/** One rotational degree of freedom of a joint. */
export interface JointAxisDescription {
  /** The axis's angle in the trace (TraceSample.joints), e.g. "leftHipAbduction": needed by every
   *  axis of a universal or ball joint; a hinge's angle is named by its joint. */
  name?: string;
  /** Unit axis in world at the start pose; a positive angle turns the child about it. */
  axis: Vec3;
  /** null: no limit (the whole circle). */
  limits: AngleLimits | null;
  /** The torque channel that drives this axis (a key of the controller's torques, e.g. the
   *  thesis's "leftThigh"); null: passive. */
  actuator: string | null;
}

/** "hinge": one axis (Bullet's btHingeConstraint); "fixed": no axis, the child welded to the parent
 *  (a btGeneric6DofConstraint with every axis locked); "universal" (2 axes) and "ball" (3 axes): a
 *  btGeneric6DofConstraint whose angles are a chain of rotations in the axes' order — the first
 *  turns with the parent, the last with the child, each axis by its own angle (docs/MODEL.md §2.6).
 *  The axes are orthogonal at the start pose; a ball's third is ±(first × second), and its middle
 *  one's limits lie within ±π/2 (Bullet's Euler angles). */
export type JointKind = 'hinge' | 'fixed' | 'universal' | 'ball';

export interface JointDescription {
  /** The joint angle's name in the trace (TraceSample.joints), e.g. "leftKnee". */
  name: string;
  kind: JointKind;
  parent: string;
  child: string;
  /** The joint's centre relative to the child segment's `origin`, in world axes at the start pose, m. */
  anchor: Vec3;
  /** A hinge's one axis, a universal's two, a ball's three, in order; none for a fixed joint. */
  axes: readonly JointAxisDescription[];
}

/** A foot: a capsule part of a segment that touches the ground (contact, clearance, slip). */
export interface FootDescription {
  segment: string;
  part: string;
  /** A foot of two capsules side by side: the other capsule, of `part`'s shape. The foot's centre
   *  is then the two's midpoint and its clearance the lower one's; its manifold contact points and
   *  a slope's lift still read `part` alone. */
  twin?: string;
}

/** "sagittal": every body held in the Y–Z plane by Bullet's per-body factors (no sideways motion,
 *  no roll or yaw); "none": free in 3D (only the joints hold it; a body whose joints all turn about
 *  the pitch axis stays planar through them, as the thesis's locked pelvis does). */
export type PlaneConstraint = 'sagittal' | 'none';

export interface BodyDescription {
  name: string;
  /** In build order, which is also the pose frame's order (bodies added to the world in this order). */
  segments: readonly SegmentDescription[];
  /** In build order (constraints added in this order). */
  joints: readonly JointDescription[];
  /** The segment the trace follows as "pelvis" (height, fall, pushes act on its centre). */
  root: string;
  /** Left, then right: the trace's leftFoot / rightFoot. */
  feet: readonly [FootDescription, FootDescription];
  plane: PlaneConstraint;
  /** Joints inside one rigid body, reported in the trace with angle 0 (the thesis's ankles: each
   *  shin and its foot are one compound). */
  rigidJoints: readonly string[];
}

/** The pitch axis in world: −X, so that a positive angle or torque swings a child segment forward
 *  (+Z; docs/MODEL.md §1). Planar bodies' hinges turn about it. */
export const PITCH_AXIS: Vec3 = [-1, 0, 0];

/** Whether a description's joints leave the pitch axis (a universal or ball joint, or a hinge about
 *  another axis): its torques act about each joint axis as it turns in the world and its sample
 *  reads each axis's angle (docs/MODEL.md §2.6). Otherwise every torque and angle is about −X. */
export function isSpatial(body: BodyDescription): boolean {
  return body.joints.some(
    (joint) =>
      joint.kind === 'universal' ||
      joint.kind === 'ball' ||
      joint.axes.some((a) => a.axis[0] !== PITCH_AXIS[0] || a.axis[1] !== PITCH_AXIS[1] || a.axis[2] !== PITCH_AXIS[2]),
  );
}

/** The trace's angle names of a joint: a hinge's is the joint's, a universal's or ball's its axes'. */
export function axisNames(joint: JointDescription): string[] {
  if (joint.kind === 'hinge') return [joint.name];
  return joint.axes.map((axis, i) => axis.name ?? `${joint.name}${i}`);
}

/** The torque channels of a description: each actuated axis's, in joint order. */
export function actuatorChannels(body: BodyDescription): string[] {
  return body.joints.flatMap((joint) => joint.axes.flatMap((axis) => (axis.actuator === null ? [] : [axis.actuator])));
}

/** The left hip's height at the start pose, m: the leg's length as gait figures scale by it
 *  (NaN for a body without a "leftHip" joint). */
export function legLengthOf(body: BodyDescription): number {
  const hip = body.joints.find((j) => j.name === 'leftHip');
  const thigh = hip ? body.segments.find((s) => s.name === hip.child) : undefined;
  return thigh && hip ? thigh.origin[1] + hip.anchor[1] : Number.NaN;
}

/** A description's segment by name; @throws Error naming the body and the segment when absent. */
export function segmentNamed(body: BodyDescription, name: string): SegmentDescription {
  const segment = body.segments.find((s) => s.name === name);
  if (!segment) throw new Error(`body '${body.name}': no segment named '${name}'`);
  return segment;
}
