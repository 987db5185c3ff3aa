// Builds a body description's layout (body-layout.ts) into a Bullet world: one rigid body per
// segment, one constraint per joint, in the description's order. The order of additions and every
// float are those of the thesis humanoid's hand-written build, so that it replays bit for bit.
import { CONTACT } from '../core/constants.ts';
import { PITCH_AXIS, axisNames, isSpatial, type BodyDescription, type JointDescription } from '../core/body.ts';
import type { Vec3 } from '../core/types.ts';
import type { AmmoModule } from './ammo.ts';
import type { AmmoOwner } from './ammo-owner.ts';
import { bodyStateView, bodyTorqueView, rotationOf, type BodyStateView, type BodyTorqueView } from './body-state.ts';
import type { BodyLayout, SegmentLayout } from './body-layout.ts';
import { axisAngle, conjugate, multiply, pitchOf, rotate, type Point, type Quat } from './rotation.ts';
import { sixDofLimits, spatialAxesProblem, worldJointFrame, type SpatialJoint } from './spatial-joints.ts';

type Ammo = AmmoModule;
type RigidBody = InstanceType<Ammo['btRigidBody']>;
export type Hinge = InstanceType<Ammo['btHingeConstraint']>;
type Constraint = InstanceType<Ammo['btTypedConstraint']>;
type Shape = InstanceType<Ammo['btCollisionShape']>;

/** Bullet's DISABLE_DEACTIVATION: applyTorque does not wake a sleeping body (docs/MODEL.md §11). */
const DISABLE_DEACTIVATION = 4;
/** Hinge limit softness, bias, relaxation: all five arguments, or Bullet gives NaN (docs/MODEL.md §11). */
export const LIMIT_SOFTNESS = 0.9;
export const LIMIT_BIAS = 0.3;
export const LIMIT_RELAXATION = 1.0;

/** Joint frame: Bullet's hinge turns about the frame's Z; this rotation takes Z to the pitch axis −X. */
const JOINT_FRAME: Quat = axisAngle([0, 1, 0], -Math.PI / 2);

/** Where and how a body is added: its world, the scratch vector, and with a shared world (a race)
 *  the user index and collision group and mask of its bodies. */
export interface BuildContext {
  ammo: Ammo;
  owner: AmmoOwner;
  world: InstanceType<Ammo['btDiscreteDynamicsWorld']>;
  scratch: InstanceType<Ammo['btVector3']>;
  shared: { tag: number; group: number; mask: number } | null;
  /** Every body added, in order (removed in reverse). */
  bodies: RigidBody[];
}

/** A segment as built: its body and its state as last read. */
export interface Segment {
  name: string;
  body: RigidBody;
  /** Where its state lives in the wasm heap (read without a call per number). */
  state: BodyStateView;
  /** Where its torque accumulator lives (torques added without a call into wasm). */
  torqueView: BodyTorqueView;
  /** Its rotation [x, y, z, w] as of world state `rotationVersion` (read once per step). */
  rotation: Quat;
  rotationVersion: number;
  /** Its pitch less the start pitch, rad, as of world state `pitchVersion` (the joints and the sample both read it). */
  pitch: number;
  pitchVersion: number;
  /** Pitch at start, rad. */
  startPitch: number;
  /** The actuators' net torque on it for the coming step, N·m (set with the torques). */
  actuatorTorque: number;
  /** kg, and the moment of inertia about the pitch axis through its centre of mass, kg·m² (0 when locked). */
  mass: number;
  pitchInertia: number;
  /** Principal moments about its body axes, kg·m² (zero when locked). */
  inertia: Vec3;
  rotationLocked: boolean;
}

/** A joint as built. */
export interface Joint {
  description: JointDescription;
  /** The hinge (null for a fixed joint). */
  hinge: Hinge | null;
  constraint: Constraint;
  parent: Segment;
  child: Segment;
  /** Its limits and the index of its torque channel (−1: passive), for a hinge. */
  limits: { low: number; high: number } | null;
  channel: number;
  /** The child's inertia about the joint's axis through its anchor, kg·m². */
  childInertia: number;
  /** In a spatial body (isSpatial): its frames and per axis its channel and angle name; else null. */
  spatial: SpatialJoint | null;
}

/** Reads the segments' rotations and pitches once per world state. */
export class SegmentReader {
  /** Counts the world's steps: the cached rotations are of this state or older. */
  stateVersion = 0;

  pitch(heap: Float32Array, segment: Segment): number {
    if (segment.pitchVersion !== this.stateVersion) {
      const r = this.rotation(heap, segment);
      segment.pitch = pitchOf(r[0], r[3]) - segment.startPitch;
      segment.pitchVersion = this.stateVersion;
    }
    return segment.pitch;
  }

  /** The segment's rotation now, computed once per world state. */
  rotation(heap: Float32Array, segment: Segment): Quat {
    if (segment.rotationVersion !== this.stateVersion) {
      rotationOf(heap, segment.state, segment.rotation);
      segment.rotationVersion = this.stateVersion;
    }
    return segment.rotation;
  }
}

/** Adds a rigid body to the context's world (in its collision group when shared). */
export function addBody(
  ctx: BuildContext,
  shape: Shape,
  mass: number,
  inertia: Vec3,
  position: Point,
  rotation: Quat,
  friction: number,
): RigidBody {
  const A = ctx.ammo;
  const owner = ctx.owner;
  const transform = owner.own(new A.btTransform());
  transform.setIdentity();
  const origin = owner.own(new A.btVector3(...position));
  transform.setOrigin(origin);
  const quaternion = owner.own(new A.btQuaternion(...rotation));
  transform.setRotation(quaternion);
  const motionState = owner.own(new A.btDefaultMotionState(transform));
  const localInertia = owner.own(new A.btVector3(...inertia));
  const info = owner.own(new A.btRigidBodyConstructionInfo(mass, motionState, shape, localInertia));
  const body = owner.own(new A.btRigidBody(info));
  body.setFriction(friction);
  body.setRestitution(CONTACT.restitution);
  if (ctx.shared) {
    body.setUserIndex(ctx.shared.tag);
    ctx.world.addRigidBody(body, ctx.shared.group, ctx.shared.mask);
  } else ctx.world.addRigidBody(body);
  ctx.bodies.push(body);
  return body;
}

/** The segment's Bullet shape: a primitive for one part, else a compound of the parts. */
function segmentShape(ctx: BuildContext, segment: SegmentLayout): Shape {
  const A = ctx.ammo;
  const owner = ctx.owner;
  const primitive = (placed: SegmentLayout['shapes'][number]): Shape => {
    if (placed.kind === 'sphere') return owner.own(new A.btSphereShape(placed.radius));
    if (placed.kind === 'capsuleY') return owner.own(new A.btCapsuleShape(placed.radius, placed.segment));
    return owner.own(new A.btCapsuleShapeZ(placed.radius, placed.segment));
  };
  const shapes = segment.shapes;
  if (shapes.length === 1) return primitive(shapes[0]!);
  const compound = owner.own(new A.btCompoundShape());
  const childTransform = owner.own(new A.btTransform());
  // Every part of a compound shares the rotation into the principal axes (body-layout.ts).
  const childRotation = owner.own(new A.btQuaternion(...shapes[0]!.rotation));
  childTransform.setRotation(childRotation);
  for (const placed of shapes) {
    ctx.scratch.setValue(...placed.offset);
    childTransform.setOrigin(ctx.scratch);
    compound.addChildShape(childTransform, primitive(placed));
  }
  return compound;
}

/** Adds the layout's segments, in order; segments whose parts are one array share one shape. */
export function buildSegments(ctx: BuildContext, layout: BodyLayout): Segment[] {
  const shapes = new Map<object, Shape>();
  return layout.segments.map((segment) => {
    const { parts, rotationLocked } = segment.description;
    let shape = shapes.get(parts);
    if (!shape) {
      shape = segmentShape(ctx, segment);
      shapes.set(parts, shape);
    }
    const locked = rotationLocked === true;
    const { mass, inertia, position, rotation } = segment;
    const body = addBody(ctx, shape, mass, locked ? [0, 0, 0] : inertia, position, rotation, CONTACT.bodyFriction);
    const torqueView = bodyTorqueView(ctx.ammo, body, ctx.scratch);
    body.setActivationState(DISABLE_DEACTIVATION);
    // Locked: zero inverse inertia and angular factor, it cannot rotate (docs/MODEL.md §2).
    if (locked) {
      ctx.scratch.setValue(0, 0, 0);
      body.setAngularFactor(ctx.scratch);
    }
    // Each body's inertia is given in axes turned about X only (a compound's principal frame
    // too), so X is a principal axis and its first moment is the pitch inertia.
    return {
      name: segment.name,
      body,
      state: bodyStateView(ctx.ammo, body),
      torqueView,
      rotation: [0, 0, 0, 1],
      rotationVersion: -1,
      pitch: 0,
      pitchVersion: -1,
      startPitch: pitchOf(rotation[0], rotation[3]),
      actuatorTorque: 0,
      mass,
      pitchInertia: locked ? 0 : inertia[0],
      inertia: locked ? [0, 0, 0] : inertia,
      rotationLocked: locked,
    };
  });
}

/** The sagittal plane by Bullet's per-body factors: no sideways motion (linear X), no roll or
 *  yaw (angular Y, Z). They zero those components of each velocity update, so they add no force
 *  and no torque in the plane: pitch moves as if they were not there. */
export function keepInSagittalPlane(ctx: BuildContext, segments: readonly Segment[]): void {
  for (const segment of segments) {
    ctx.scratch.setValue(0, 1, 1);
    segment.body.setLinearFactor(ctx.scratch);
    ctx.scratch.setValue(1, 0, 0);
    segment.body.setAngularFactor(ctx.scratch);
  }
}

/** Why the builder cannot build a description (naming the joint or segment), or null: checked
 *  before any ammo object is made. */
export function unbuildable(description: BodyDescription): string | null {
  const names = new Set(description.segments.map((s) => s.name));
  const angleNames = new Set<string>();
  for (const joint of description.joints) {
    const where = `body '${description.name}': joint '${joint.name}'`;
    for (const end of [joint.parent, joint.child]) if (!names.has(end)) return `${where} names no segment '${end}'`;
    if (joint.kind === 'fixed') {
      if (joint.axes.length !== 0) return `${where} is fixed but has axes`;
      continue;
    }
    if (joint.kind === 'hinge' && joint.axes.length !== 1)
      return `${where} is a hinge with ${joint.axes.length} axes; it needs 1`;
    const problem = spatialAxesProblem(joint);
    if (problem) return `${where} ${problem}`;
    for (const name of axisNames(joint)) {
      if (angleNames.has(name)) return `${where}: the angle name '${name}' is used twice`;
      angleNames.add(name);
    }
  }
  if (!names.has(description.root)) return `body '${description.name}': no root segment '${description.root}'`;
  return null;
}

/** Adds the description's joints, in order (a description that unbuildable() accepts). */
export function buildJoints(
  ctx: BuildContext,
  layout: BodyLayout,
  segments: readonly Segment[],
  channels: readonly string[],
): Joint[] {
  const A = ctx.ammo;
  const spatial = isSpatial(layout.description);
  const byName = (name: string): [Segment, SegmentLayout] => {
    const i = segments.findIndex((s) => s.name === name);
    return [segments[i]!, layout.segments[i]!];
  };
  return layout.description.joints.map((joint) => {
    const [parent] = byName(joint.parent);
    const [child, childLayout] = byName(joint.child);
    const origin = childLayout.description.origin;
    const anchor = joint.anchor;
    const jointWorld: Point = [origin[0] + anchor[0], origin[1] + anchor[1], origin[2] + anchor[2]];
    // The joint frame in world at the start pose: a pitch hinge's as the thesis's build made it.
    const pitchHinge = joint.kind !== 'hinge' || sameAxis(joint.axes[0]!.axis, PITCH_AXIS);
    const { frame: worldFrame, thirdSign } =
      joint.kind === 'fixed' || (joint.kind === 'hinge' && pitchHinge)
        ? { frame: JOINT_FRAME, thirdSign: 1 }
        : worldJointFrame(joint);
    const localFrames: Quat[] = [];
    const frameIn = (segment: Segment): InstanceType<Ammo['btTransform']> => {
      const t = segment.body.getWorldTransform();
      const o = t.getOrigin();
      const r = t.getRotation();
      const inverse = conjugate([r.x(), r.y(), r.z(), r.w()]);
      const local = rotate(inverse, [jointWorld[0] - o.x(), jointWorld[1] - o.y(), jointWorld[2] - o.z()]);
      const frame = ctx.owner.own(new A.btTransform());
      const rotation = multiply(inverse, worldFrame);
      localFrames.push(rotation);
      const q = ctx.owner.own(new A.btQuaternion(...rotation));
      frame.setRotation(q);
      ctx.scratch.setValue(...local);
      frame.setOrigin(ctx.scratch);
      return frame;
    };
    // The child's inertia about the pitch axis through the anchor (parallel axes), from the
    // centre's offset to the anchor in the segment's frame.
    const dy = anchor[1] - childLayout.centre[1];
    const dz = anchor[2] - childLayout.centre[2];
    const childInertia = childLayout.inertia[0] + childLayout.mass * (dy * dy + dz * dz);
    if (joint.kind === 'fixed') {
      // A 6-DoF constraint with every axis locked (0..0): ammo.js's btFixedConstraint (Bullet 2.82's)
      // does not hold the relative rotation (measured: a welded knee bent 0.6 rad in one step).
      const constraint = ctx.owner.own(
        new A.btGeneric6DofConstraint(parent.body, child.body, frameIn(parent), frameIn(child), true),
      );
      ctx.scratch.setValue(0, 0, 0);
      constraint.setLinearLowerLimit(ctx.scratch);
      constraint.setLinearUpperLimit(ctx.scratch);
      constraint.setAngularLowerLimit(ctx.scratch);
      constraint.setAngularUpperLimit(ctx.scratch);
      ctx.world.addConstraint(constraint, true);
      return {
        description: joint,
        hinge: null,
        constraint,
        parent,
        child,
        limits: null,
        channel: -1,
        childInertia,
        spatial: null,
      };
    }
    const channelOf = (actuator: string | null): number => (actuator === null ? -1 : channels.indexOf(actuator));
    const spatialJoint = (): SpatialJoint => ({
      kind: joint.kind as SpatialJoint['kind'],
      parentFrame: localFrames[0]!,
      childFrame: localFrames[1]!,
      thirdSign,
      channels: joint.axes.map((a) => channelOf(a.actuator)),
      names: axisNames(joint),
    });
    if (joint.kind !== 'hinge') {
      // A universal or ball joint: a 6-DoF constraint, its pivot locked, its angles limited per axis.
      const constraint = ctx.owner.own(
        new A.btGeneric6DofConstraint(parent.body, child.body, frameIn(parent), frameIn(child), true),
      );
      ctx.scratch.setValue(0, 0, 0);
      constraint.setLinearLowerLimit(ctx.scratch);
      constraint.setLinearUpperLimit(ctx.scratch);
      const { lower, upper } = sixDofLimits(joint, thirdSign);
      ctx.scratch.setValue(...lower);
      constraint.setAngularLowerLimit(ctx.scratch);
      ctx.scratch.setValue(...upper);
      constraint.setAngularUpperLimit(ctx.scratch);
      ctx.world.addConstraint(constraint, true);
      return {
        description: joint,
        hinge: null,
        constraint,
        parent,
        child,
        limits: null,
        channel: -1,
        childInertia,
        spatial: spatialJoint(),
      };
    }
    const axis = joint.axes[0]!;
    const hinge = ctx.owner.own(new A.btHingeConstraint(parent.body, child.body, frameIn(parent), frameIn(child), true));
    const limits = axis.limits;
    if (limits) hinge.setLimit(limits.low, limits.high, LIMIT_SOFTNESS, LIMIT_BIAS, LIMIT_RELAXATION);
    ctx.world.addConstraint(hinge, true);
    const channel = channelOf(axis.actuator);
    return {
      description: joint,
      hinge,
      constraint: hinge,
      parent,
      child,
      limits,
      channel,
      childInertia,
      spatial: spatial ? spatialJoint() : null,
    };
  });
}

/** Bullet 2.82's BT_ENABLE_GYROPSCOPIC_FORCE: the rigid-body flag that adds ω × Iω (explicitly). */
const GYROSCOPIC_FORCE = 2;

/** A spatial body's segments feel the gyroscopic term: without it Bullet keeps each body's ω
 *  fixed in the world while its inertia turns, and a free 3D body's angular momentum drifts by a
 *  part in a few whatever the step (docs/MODEL.md §2.6). A planar body spins about a principal
 *  axis, where the term is 0, and keeps Bullet's default. */
export function enableGyroscopicForce(segments: readonly Segment[]): void {
  // Bullet computes it from the inverse inertia's reciprocal: a locked body's would be NaN.
  for (const segment of segments) if (!segment.rotationLocked) segment.body.setFlags(GYROSCOPIC_FORCE);
}

function sameAxis(a: Vec3, b: Vec3): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}
