// The world and a humanoid in ammo.js: build, drive, read, free (docs/MODEL.md §2). The body is a
// description (src/core/body.ts; the thesis's by default: pelvis, two thighs, and each shin with its
// foot as one compound body), laid out by body-layout.ts and built by body-builder.ts; the joint
// limits (joint-limits.ts), the ground (ground.ts) and the sample (trace-sampler.ts) are their own.
import type { BodyDescription } from '../core/body.ts';
import { PITCH_AXIS, actuatorChannels, isSpatial, segmentNamed } from '../core/body.ts';
import { thesisHumanoid } from '../core/bodies.ts';
import { GRAVITY } from '../core/constants.ts';
import type { ActuationMode, KneeMode, LimitMode, PelvisMode, Push, ContactForceMode } from '../core/settings.ts';
import type { SegmentTorques, TorqueMode, TraceReference, TraceSample } from '../core/types.ts';
import type { AmmoModule } from './ammo.ts';
import { AmmoOwner } from './ammo-owner.ts';
import { addTorqueVector, addTorqueX, originOf } from './body-state.ts';
import {
  buildJoints,
  buildSegments,
  enableGyroscopicForce,
  keepInSagittalPlane,
  SegmentReader,
  unbuildable,
  type BuildContext,
  type Joint,
  type Segment,
} from './body-builder.ts';
import { layoutBody, POSE_STRIDE, type BodyLayout } from './body-layout.ts';
import { FootContactReader } from './foot-contact.ts';
import { Ground } from './ground.ts';
import { JointLimits } from './joint-limits.ts';
import * as momentum from './momentum.ts';
import { conjugate, rotate, type Point } from './rotation.ts';
import { TraceSampler, type SampledFoot } from './trace-sampler.ts';
import { addTorque as addSpatialTorque } from './spatial-joints.ts';
import { SpatialLimits } from './spatial-limits.ts';

type Ammo = AmmoModule;
type RigidBody = InstanceType<Ammo['btRigidBody']>;

const AXES = [0, 1, 2] as const;

export interface HumanoidOptions {
  knee: KneeMode;
  torqueMode: TorqueMode;
  limits: LimitMode;
  pelvis: PelvisMode;
  /** How the torques reach Bullet (SimulationSettings.actuation); "force" when absent. */
  actuation?: ActuationMode;
  /** Which contact points may push (SimulationSettings.contactForces); "bullet" when absent. */
  contactForces?: ContactForceMode;
  /** Pushes on the pelvis and the ground's tilt in degrees (see SimulationSettings). */
  pushes: readonly Push[];
  slope: number;
  solverIterations: number;
  /** Physics step, s: the hip guard predicts one step ahead. */
  dt: number;
  /** For tests of conservation laws: gravity (m/s², default the model's) and whether there is ground. */
  gravity?: number;
  ground?: boolean;
  /** Read each foot's contact from Bullet's manifolds into every sample (leftContact, rightContact):
   *  a pass over the manifolds per sample, so only when something reads them. */
  readContacts?: boolean;
  /** The body to build; the thesis's humanoid with `knee` and `pelvis` when absent (a description
   *  given here decides its own joints' limits and whether its root turns). */
  body?: BodyDescription;
}

/** How a humanoid joins a world that others share (src/physics/race.ts): the race builds the world,
 *  its gravity, solver and ground, and steps it; the humanoid adds its bodies there, moved rigidly
 *  by `offset` (m) from the usual start, each body's user index set to `tag` (to tell whose body a
 *  contact touches) and in collision group `group`, colliding with `mask`. */
export interface SharedPlacement {
  world: InstanceType<Ammo['btDiscreteDynamicsWorld']>;
  offset: Point;
  tag: number;
  group: number;
  mask: number;
}

/** How the actuators' torques reach one segment: the channels of the joints that drive it (+) and,
 *  in joint mode, of those it is the parent of (their reaction, −). */
interface DrivenSegment {
  segment: Segment;
  own: number[];
  reaction: number[];
}

/** One world with one humanoid. Create, step, read, then `destroy()`: it owns every ammo object. */
export class HumanoidWorld {
  readonly reference: TraceReference;
  /** The body as built: its description, and where its bodies and shapes sit. */
  readonly layout: BodyLayout;
  private readonly owner: AmmoOwner;
  private readonly world: InstanceType<Ammo['btDiscreteDynamicsWorld']>;
  private readonly scratch: InstanceType<Ammo['btVector3']>;
  private readonly context: BuildContext;
  private readonly root: Segment;
  /** The bodies in pose order (the description's). */
  private readonly segments: Segment[];
  private readonly joints: Joint[];
  private readonly feet: [SampledFoot, SampledFoot];
  private readonly bodies: RigidBody[] = [];
  /** The torque channels' names (the description's actuators, in joint order) and values for the coming step. */
  private readonly channels: string[];
  private readonly channelValues: Float64Array;
  /** The segments the actuators turn, in the order their torques are applied (a planar body's). */
  private readonly driven: DrivenSegment[];
  /** A spatial body's actuated joints (isSpatial), and each segment's torque for the coming
   *  (sub)step as a world vector, N·m (x, y, z per segment, in pose order). */
  private readonly spatialJoints: { joint: Joint; child: number; parent: number }[] = [];
  private readonly spatialTorques: Float64Array;
  private readonly spatialTorque: Point = [0, 0, 0];
  private readonly jointLimits: JointLimits;
  /** A spatial body's limits, armed before every (sub)step; null for a planar body. */
  private readonly spatialLimits: SpatialLimits | null = null;
  private readonly terrain: Ground;
  private readonly sampler: TraceSampler;
  private readonly reader = new SegmentReader();
  private readonly pushList: Push[];
  /** Rebuilt by setSlope, which replaces the ground. */
  private contacts: FootContactReader | null = null;
  /** Simulated time, s. */
  private elapsed = 0;
  private destroyed = false;
  /** Set when the humanoid lives in a world it shares (a race), which it then neither owns nor steps. */
  private readonly shared: SharedPlacement | null;

  constructor(
    private readonly ammo: Ammo,
    private readonly options: HumanoidOptions,
    shared?: SharedPlacement,
  ) {
    // The body is laid out and checked before any ammo object exists: a bad description leaves nothing behind.
    const description = options.body ?? thesisHumanoid(options);
    const problem = unbuildable(description);
    if (problem) throw new Error(problem);
    this.layout = layoutBody(description);
    const A = ammo;
    const owner = new AmmoOwner(ammo);
    this.owner = owner;
    this.shared = shared ?? null;
    const world = shared?.world ?? createWorld(A, owner);
    this.world = world;
    this.scratch = owner.own(new A.btVector3(0, -(options.gravity ?? GRAVITY), 0));
    if (!shared) {
      world.setGravity(this.scratch);
      world.getSolverInfo().set_m_numIterations(options.solverIterations);
    }
    this.context = { ammo, owner, world, scratch: this.scratch, shared: this.shared, bodies: this.bodies };

    this.pushList = options.pushes.map((push) => ({ ...push }));
    this.terrain = new Ground(
      this.context,
      options.slope,
      (options.ground ?? true) && !shared,
      options.contactForces ?? 'bullet',
    );

    this.segments = buildSegments(this.context, this.layout);
    this.root = this.segments[description.segments.indexOf(segmentNamed(description, description.root))]!;
    const foot = (i: 0 | 1): SampledFoot => {
      const { segment, ends, radius, twinEnds } = this.layout.feet[i];
      // The foot segment's origin, its ankle, from its centre of mass in its body frame.
      const { centre, rotation } = this.layout.segments[segment]!;
      const ankle = rotate(conjugate(rotation), [-centre[0], -centre[1], -centre[2]]);
      const sampled: SampledFoot = { segment: this.segments[segment]!, ends, radius, ankle };
      if (twinEnds) sampled.twinEnds = twinEnds;
      return sampled;
    };
    this.feet = [foot(0), foot(1)];
    this.channels = actuatorChannels(description);
    this.channelValues = new Float64Array(this.channels.length);
    const spatial = isSpatial(description);
    this.driven = spatial ? [] : this.drivenSegments(description);
    this.spatialTorques = new Float64Array(spatial ? 3 * this.segments.length : 0);
    if (spatial) enableGyroscopicForce(this.segments);
    if (description.plane === 'sagittal') keepInSagittalPlane(this.context, this.segments);
    // In a shared world (a race) the ground is the race's: contacts are not read there.
    if (options.readContacts && !shared) this.contacts = this.contactReader();

    this.joints = buildJoints(this.context, this.layout, this.segments, this.channels);
    for (const joint of this.joints)
      if (joint.spatial?.channels.some((c) => c >= 0)) {
        // Where each end's torque goes in spatialTorques; a locked parent takes none.
        const parent = joint.parent.rotationLocked ? -1 : 3 * this.segments.indexOf(joint.parent);
        this.spatialJoints.push({ joint, child: 3 * this.segments.indexOf(joint.child), parent });
      }
    this.jointLimits = new JointLimits(this.joints, options.limits, options.dt, this.reader);
    if (spatial)
      this.spatialLimits = new SpatialLimits(
        ammo,
        this.joints,
        this.reader,
        [owner.own(new A.btVector3(0, 0, 0)), owner.own(new A.btVector3(0, 0, 0))],
        (joint, axis) => this.startAxisInertia(joint, axis),
      );
    if (shared) this.translate(shared.offset);
    this.sampler = new TraceSampler(
      description,
      this.reader,
      this.root,
      this.joints,
      this.feet,
      this.terrain,
      this.channels,
      this.segments,
    );

    const start = this.emptySample();
    this.sample(start, 0);
    this.reference = {
      pelvisHeight: start.pelvisHeight,
      leftFootHeight: start.leftFoot[1],
      rightFootHeight: start.rightFoot[1],
      pelvisStartZ: start.pelvis[2],
    };
  }

  /** The child's moment of inertia about a joint's axis through the joint at the start pose,
   *  kg·m²: its own about its centre (its principal moments turned into the world) plus m·r². */
  private startAxisInertia(joint: Joint, axis: number): number {
    const a = joint.description.axes[axis]!.axis;
    const child = this.layout.segments[this.segments.indexOf(joint.child)]!;
    const local = rotate(conjugate(child.rotation), [a[0], a[1], a[2]]);
    const own = child.inertia[0] * local[0] ** 2 + child.inertia[1] * local[1] ** 2 + child.inertia[2] * local[2] ** 2;
    const origin = child.description.origin;
    const anchor = joint.description.anchor;
    const d = [0, 1, 2].map((i) => child.position[i]! - origin[i]! - anchor[i]!);
    const along = d[0]! * a[0] + d[1]! * a[1] + d[2]! * a[2];
    const squared = d[0]! ** 2 + d[1]! ** 2 + d[2]! ** 2 - along * along;
    return own + child.mass * squared;
  }

  /** Which segments the actuators turn: each joint's child by its channel, and in joint mode each
   *  parent that can turn by the reaction. The children first, in joint order, as always applied. */
  private drivenSegments(description: BodyDescription): DrivenSegment[] {
    const jointMode = this.options.torqueMode === 'joint';
    const driven = new Map<Segment, DrivenSegment>();
    const entry = (segment: Segment): DrivenSegment => {
      const found = driven.get(segment);
      if (found) return found;
      const d: DrivenSegment = { segment, own: [], reaction: [] };
      driven.set(segment, d);
      return d;
    };
    const byName = (name: string): Segment => this.segments[description.segments.indexOf(segmentNamed(description, name))]!;
    const actuated = description.joints.flatMap((joint) =>
      joint.axes.flatMap((axis) => (axis.actuator === null ? [] : [{ joint, channel: this.channels.indexOf(axis.actuator) }])),
    );
    for (const { joint, channel } of actuated) entry(byName(joint.child)).own.push(channel);
    if (jointMode)
      for (const { joint, channel } of actuated) {
        const parent = byName(joint.parent);
        // A segment that cannot turn feels no torque (a locked pelvis).
        if (driven.has(parent) || !parent.rotationLocked) entry(parent).reaction.push(channel);
      }
    return [...driven.values()];
  }

  /** Sets the actuator torques for the coming step (N·m, positive = forward swing), by torque
   *  channel (the thesis's: SegmentTorques); they act over the whole step, with the reaction on the
   *  parent in "joint" mode. */
  applyTorques(torques: SegmentTorques | Readonly<Record<string, number>>): void {
    const values = this.channelValues;
    const byChannel = torques as Readonly<Record<string, number>>;
    for (let i = 0; i < values.length; i++) values[i] = byChannel[this.channels[i]!]!;
    // Read several times a step (each substep, and the limits' reach): computed once.
    for (const d of this.driven) d.segment.actuatorTorque = this.actuatorTorqueOn(d);
  }

  /** The actuators' net torque on a segment, N·m about the pitch axis: its own actuators', less
   *  (in joint mode) the reaction of its children's; a root only feels the reaction. */
  private actuatorTorqueOn({ own, reaction }: DrivenSegment): number {
    const v = this.channelValues;
    let reactionSum = 0;
    if (reaction.length > 0) {
      reactionSum = v[reaction[0]!]!;
      for (let i = 1; i < reaction.length; i++) reactionSum += v[reaction[i]!]!;
    }
    if (own.length === 0) return reaction.length > 0 ? -reactionSum : 0;
    let torque = v[own[0]!]!;
    for (let i = 1; i < own.length; i++) torque += v[own[i]!]!;
    return reaction.length > 0 ? torque - reactionSum : torque;
  }

  /** Advances exactly one step of dt (docs/MODEL.md §11: the default arguments would step 1/60 s). When a
   *  limited joint may reach its limit, the step is split into substeps, each guarded (joint-limits.ts). */
  step(): number {
    const substeps = this.substepsWanted();
    const subDt = this.options.dt / substeps;
    for (let k = 0; k < substeps; k++) {
      this.beforeSubstep(k, subDt);
      this.world.stepSimulation(subDt, 0);
      this.afterSubstep(k, substeps, subDt);
    }
    return substeps;
  }

  // A step's phases, which a race (src/physics/race.ts: several humanoids in one world) calls for
  // each humanoid around its one world step per substep; step() calls them for a world of its own.

  /** Reads the limited joints, as a step begins; returns the substeps this humanoid wants. */
  substepsWanted(): number {
    return this.jointLimits.substepsWanted(this.ammo.HEAPF32, this.elapsed);
  }

  /** Before substep k (of `subDt` s): the actuator torques, and the limits armed or guarded. */
  beforeSubstep(k: number, subDt: number): void {
    this.applyActuatorTorques(subDt);
    this.jointLimits.beforeSubstep(k, subDt, this.ammo.HEAPF32, this.elapsed, this.channelValues);
    this.spatialLimits?.beforeSubstep(this.ammo.HEAPF32, this.elapsed, subDt, this.channelValues);
  }

  /** After the world stepped substep k of `substeps` of `subDt` s: the clock, the state's version,
   *  and with speculative limits the joints read for the next substep. */
  afterSubstep(k: number, substeps: number, subDt: number): void {
    this.reader.stateVersion++;
    this.elapsed += subDt;
    this.jointLimits.afterSubstep(k, substeps, this.ammo.HEAPF32, this.elapsed);
  }

  /** The actuators' torques for the coming (sub)step of `dt` s; through ammo.js's bindings, as a
   *  plain ammo.js loop applies them, or (the same numbers) written to the heap. */
  private applyActuatorTorques(dt: number, throughBindings = false): void {
    for (const d of this.driven) this.torque(d.segment, dt, throughBindings);
    if (this.spatialJoints.length > 0) this.applySpatialTorques(dt);
    for (const push of this.pushList) {
      // A (sub)step that starts within the push feels it for its whole length.
      if (this.elapsed >= push.time - 1e-9 && this.elapsed < push.time + push.duration - 1e-9) {
        this.scratch.setValue(0, 0, push.force);
        this.root.body.applyCentralForce(this.scratch);
      }
    }
  }

  /** The segment's actuator torque about the pitch axis over the coming (sub)step of `dt` s: as
   *  an angular impulse now with actuation "impulse", else as a torque (ActuationMode). */
  private torque(segment: Segment, dt: number, throughBindings: boolean): void {
    const { body, actuatorTorque: torque } = segment;
    if (this.options.actuation === 'impulse') {
      this.scratch.setValue(PITCH_AXIS[0] * torque * dt, 0, 0);
      body.applyTorqueImpulse(this.scratch);
      return;
    }
    // Two calls into wasm fewer per body and step (docs/speed.md "The remainder, every bit kept"); the same float32s.
    if (throughBindings) {
      this.scratch.setValue(PITCH_AXIS[0] * torque, 0, 0);
      body.applyTorque(this.scratch);
    } else addTorqueX(this.ammo.HEAPF32, segment.torqueView, PITCH_AXIS[0] * torque);
  }

  /** A spatial body's actuator torques over the coming (sub)step of `dt` s: each joint's about its
   *  axes as they lie now, on the child and (in joint mode) the opposite on the parent, so that
   *  they are internal (docs/MODEL.md §2.6). */
  private applySpatialTorques(dt: number): void {
    const heap = this.ammo.HEAPF32;
    const out = this.spatialTorques;
    out.fill(0);
    const jointMode = this.options.torqueMode === 'joint';
    const vector = this.spatialTorque;
    for (const { joint, child, parent } of this.spatialJoints) {
      vector[0] = 0;
      vector[1] = 0;
      vector[2] = 0;
      const parentRotation = this.reader.rotation(heap, joint.parent);
      const childRotation = this.reader.rotation(heap, joint.child);
      addSpatialTorque(joint.spatial!, parentRotation, childRotation, this.channelValues, vector);
      for (let i = 0; i < 3; i++) out[child + i]! += vector[i]!;
      if (jointMode && parent >= 0) for (let i = 0; i < 3; i++) out[parent + i]! -= vector[i]!;
    }
    const impulse = this.options.actuation === 'impulse';
    for (let s = 0; s < this.segments.length; s++) {
      const x = out[3 * s]!;
      const y = out[3 * s + 1]!;
      const z = out[3 * s + 2]!;
      if (x === 0 && y === 0 && z === 0) continue;
      const segment = this.segments[s]!;
      if (impulse) {
        this.scratch.setValue(x * dt, y * dt, z * dt);
        segment.body.applyTorqueImpulse(this.scratch);
      } else addTorqueVector(heap, segment.torqueView, x, y, z);
    }
  }

  /** Simulated time, s (the substeps' sum). */
  get time(): number {
    return this.elapsed;
  }

  /** A push starting now (the coming step): `force` N along +Z (− backward) on the pelvis centre for
   *  `duration` s, as a settings push at this time would be (the page's push buttons). */
  pushNow(force: number, duration: number): void {
    this.pushList.push({ time: this.elapsed, force, duration });
  }

  /** Tilts the ground now, degrees about X (+ rises along +Z, as the slope setting; the page's live
   *  tilt). The plane is rebuilt to touch the lowest foot, so that no body starts inside it: the
   *  stance foot stays on the ground and the other falls to it. Each call keeps the old plane's
   *  ammo objects until destroy (a few per call). */
  setSlope(degrees: number): void {
    if (!this.terrain.body) return;
    this.terrain.tilt(
      this.context,
      degrees,
      this.feet.map((foot) => ({ body: foot.segment.body, ends: foot.ends, radius: foot.radius })),
    );
    if (this.contacts) this.contacts = this.contactReader();
  }

  /** The feet's contact reader, with the ground as it is now. */
  private contactReader(): FootContactReader {
    const feet = this.feet.map(({ segment, ends, radius }) => ({ body: segment.body, ends, radius }));
    return new FootContactReader(
      this.ammo,
      this.world.getDispatcher(),
      this.terrain.body,
      this.terrain.normal ?? [0, 1, 0],
      feet,
    );
  }

  /** The ground plane n·x = offset (n unit, offset m): for drawing it where the physics has it. */
  ground(): { normal: Point; offset: number } {
    return { normal: this.terrain.normal ?? [0, 1, 0], offset: this.terrain.offset };
  }

  /** One step of dt with the torques set and nothing else: no limit guard, no substeps, no reads,
   *  the torques through ammo.js's bindings. The floor the evaluator is measured against (npm run
   *  bench): a plain ammo.js loop; the hips may overrun their limits. */
  stepUnguarded(): void {
    this.applyActuatorTorques(this.options.dt, true);
    this.world.stepSimulation(this.options.dt, 0);
    this.afterSubstep(0, 1, this.options.dt);
  }

  /** Fills `out` with the current state at time t (reuses its arrays: no allocation). */
  sample(out: TraceSample, t: number): void {
    this.sampler.sample(this.ammo.HEAPF32, out, t, this.contacts);
  }

  /** `withSegments`: a recorded trace's sample, with every segment's pose and the ankles. */
  emptySample(withSegments = false): TraceSample {
    return this.sampler.emptySample(this.contacts !== null, withSegments);
  }

  /** Rigid bodies per pose frame (the description's segments). */
  get bodyCount(): number {
    return this.segments.length;
  }

  /** Poses for drawing: position and rotation [x,y,z,w] of each body, in the description's order
   *  (bodyCount × POSE_STRIDE floats). */
  bodyPoses(out: Float64Array): void {
    const heap = this.ammo.HEAPF32;
    for (let i = 0; i < this.segments.length; i++) {
      const segment = this.segments[i]!;
      const state = segment.state;
      const q = this.reader.rotation(heap, segment);
      const at = i * POSE_STRIDE;
      for (const axis of AXES) out[at + axis] = originOf(heap, state, axis);
      for (let c = 0; c < 4; c++) out[at + 3 + c] = q[c]!;
    }
  }

  /** Total angular momentum about the pitch axis (+ forward, as the joint angles) through the
   *  humanoid's centre of mass, kg·m²/s (momentum.ts). */
  pitchAngularMomentum(): number {
    return momentum.pitchAngularMomentum(this.segments);
  }

  /** Linear momentum, kg·m/s, and angular momentum about the centre of mass, kg·m²/s, in 3D, and
   *  the latter's scale (momentum.ts momenta). */
  momenta(): { linear: Point; angular: Point; angularScale: number } {
    return momentum.momenta(this.segments);
  }

  /** The humanoid's mass, kg. */
  get totalMass(): number {
    return momentum.totalMass(this.segments);
  }

  /** The least distance between the ground and any of the humanoid's bodies in Bullet's contact
   *  manifolds after a step, m (Infinity when none is near); needs readContacts. */
  groundClearance(): number {
    return this.contacts?.groundClearance() ?? Infinity;
  }

  /** Total linear momentum along Z (forward), kg·m/s. */
  linearMomentumZ(): number {
    return momentum.linearMomentumZ(this.segments);
  }

  /** For tests of conservation laws: sets the whole humanoid turning rigidly in pitch at `rate`
   *  rad/s (+ forward) about its centre of mass. */
  setRigidPitchRate(rate: number): void {
    momentum.setRigidPitchRate(this.segments, rate, this.scratch);
  }

  /** Moves every body rigidly by `offset`, m (the joints' frames are in the bodies' own frames). */
  private translate(offset: Point): void {
    for (const { body } of this.segments) {
      const transform = body.getWorldTransform();
      const o = transform.getOrigin();
      o.setValue(o.x() + offset[0], o.y() + offset[1], o.z() + offset[2]);
      body.setCenterOfMassTransform(transform);
      body.getMotionState().setWorldTransform(transform);
    }
    this.reader.stateVersion++;
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    // Constraints and bodies leave the world before anything is freed.
    for (const joint of this.joints) this.world.removeConstraint(joint.constraint);
    for (let i = this.bodies.length - 1; i >= 0; i--) this.world.removeRigidBody(this.bodies[i]!);
    this.owner.release();
  }
}

/** A world of its own: collision configuration, dispatcher, broadphase, solver, in this order
 *  (a race's world too, src/physics/race.ts). */
export function createWorld(A: Ammo, owner: AmmoOwner): InstanceType<Ammo['btDiscreteDynamicsWorld']> {
  const config = owner.own(new A.btDefaultCollisionConfiguration());
  const dispatcher = owner.own(new A.btCollisionDispatcher(config));
  const broadphase = owner.own(new A.btDbvtBroadphase());
  const solver = owner.own(new A.btSequentialImpulseConstraintSolver());
  return owner.own(new A.btDiscreteDynamicsWorld(dispatcher, broadphase, solver, config));
}
