// One step's state read into a TraceSample (what fitness and diagnostics read): the root segment
// ("pelvis"), the feet, the joint angles by the description's joint names. Reads only.
import { axisNames, isSpatial, type BodyDescription } from '../core/body.ts';
import type { JointAngles, SegmentTorques, TraceSample, Vec3 } from '../core/types.ts';
import type { Joint, Segment, SegmentReader } from './body-builder.ts';
import { originOf } from './body-state.ts';
import { emptyFootContact, type FootContactReader } from './foot-contact.ts';
import type { Ground } from './ground.ts';
import { rotateInto, wrapAngle, type Point } from './rotation.ts';
import { readAngles } from './spatial-joints.ts';

const AXES = [0, 1, 2] as const;

/** A foot on its body: the capsule's end-sphere centres in the body frame, m, and its radius. */
export interface SampledFoot {
  segment: Segment;
  ends: readonly [Point, Point];
  radius: number;
  /** The foot segment's origin (its ankle) in its body frame, m. */
  ankle: Point;
  /** A foot of two capsules: the other's end-sphere centres in the body frame, m. */
  twinEnds?: readonly [Point, Point];
}

export class TraceSampler {
  private readonly footBack: Point = [0, 0, 0];
  private readonly footFront: Point = [0, 0, 0];
  /** Scratch for the contact reader: the sample's two feet. */
  private readonly contactPair = [emptyFootContact(), emptyFootContact()];
  /** The trace's joint angle names: the joints', then the rigid joints' (always 0). */
  private readonly angleNames: string[];
  private readonly rigidJoints: readonly string[];
  /** A spatial body's joints with axes (their angles by axis name), and scratch for one joint's. */
  private readonly spatial: boolean;
  private readonly axisAngles = [0, 0, 0];

  constructor(
    description: BodyDescription,
    private readonly reader: SegmentReader,
    private readonly root: Segment,
    private readonly joints: readonly Joint[],
    private readonly feet: readonly [SampledFoot, SampledFoot],
    private readonly ground: Ground,
    /** The torque channels, in the order a sample lists them. */
    private readonly channels: readonly string[],
    /** Every segment, in the description's order (for the trace's poses). */
    private readonly allSegments: readonly Segment[] = [],
  ) {
    this.spatial = isSpatial(description);
    // A spatial body's fixed joints are reported with its rigid ones (0): their angle has no axis.
    const fixed = joints.filter((j) => j.spatial === null).map((j) => j.description.name);
    this.rigidJoints = this.spatial ? [...fixed, ...description.rigidJoints] : description.rigidJoints;
    this.angleNames = this.spatial
      ? [...joints.flatMap((j) => (j.spatial ? axisNames(j.description) : [])), ...this.rigidJoints]
      : [...joints.map((j) => j.description.name), ...description.rigidJoints];
  }

  /** Fills `out` with the state now at time t (reuses its arrays: no allocation). */
  sample(heap: Float32Array, out: TraceSample, t: number, contacts: FootContactReader | null): void {
    out.t = t;
    const root = this.root.state;
    for (const axis of AXES) {
      out.pelvis[axis] = originOf(heap, root, axis);
      out.pelvisVelocity[axis] = heap[root.linearVelocity + axis]!;
    }
    out.pelvisHeight = this.ground.normal ? this.ground.heightAbove(out.pelvis) : out.pelvis[1];
    out.leftFootClearance = this.readFoot(heap, this.feet[0], out.leftFoot);
    out.rightFootClearance = this.readFoot(heap, this.feet[1], out.rightFoot);
    out.pelvisPitch = this.reader.pitch(heap, this.root);
    if (out.pelvisRotation) {
      const q = this.reader.rotation(heap, this.root);
      for (let c = 0; c < 4; c++) out.pelvisRotation[c] = q[c]!;
    }
    // The description's joint names (the thesis's: JointAngles); a rigid joint stays at 0.
    const angles = out.joints as unknown as Record<string, number>;
    if (this.spatial) this.sampleAxes(heap, angles);
    else
      for (const joint of this.joints)
        angles[joint.description.name] = wrapAngle(this.reader.pitch(heap, joint.child) - this.reader.pitch(heap, joint.parent));
    for (const name of this.rigidJoints) angles[name] = 0;
    if (out.segments) this.sampleSegments(heap, out.segments);
    if (out.leftAnklePosition) this.readAnkle(heap, this.feet[0], out.leftAnklePosition);
    if (out.rightAnklePosition) this.readAnkle(heap, this.feet[1], out.rightAnklePosition);
    if (contacts) {
      this.contactPair[0] = out.leftContact ??= emptyFootContact();
      this.contactPair[1] = out.rightContact ??= emptyFootContact();
      contacts.read(this.contactPair);
    }
  }

  /** A spatial body's every joint axis's angle, by its name. */
  private sampleAxes(heap: Float32Array, angles: Record<string, number>): void {
    const read = this.axisAngles;
    for (const joint of this.joints) {
      const spatial = joint.spatial;
      if (!spatial) continue;
      readAngles(spatial, this.reader.rotation(heap, joint.parent), this.reader.rotation(heap, joint.child), read);
      for (let i = 0; i < spatial.names.length; i++) angles[spatial.names[i]!] = read[i]!;
    }
  }

  /** Each segment's centre of mass and pitch into `out` (a spatial body's rotation too). */
  private sampleSegments(heap: Float32Array, out: NonNullable<TraceSample['segments']>): void {
    for (const segment of this.allSegments) {
      const entry = out[segment.name]!;
      for (const axis of AXES) entry.position[axis] = originOf(heap, segment.state, axis);
      entry.pitch = this.reader.pitch(heap, segment);
      if (entry.rotation) {
        const q = this.reader.rotation(heap, segment);
        for (let c = 0; c < 4; c++) entry.rotation[c] = q[c]!;
      }
    }
  }

  private readAnkle(heap: Float32Array, foot: SampledFoot, out: Vec3): void {
    const at = rotateInto(this.reader.rotation(heap, foot.segment), foot.ankle, this.footBack);
    for (const axis of AXES) out[axis] = originOf(heap, foot.segment.state, axis) + at[axis]!;
  }

  /** A sample to fill; `withSegments` (a recorded trace) adds every segment's pose and the ankles. */
  emptySample(withContacts: boolean, withSegments = false): TraceSample {
    const sample: TraceSample = {
      t: 0,
      pelvis: [0, 0, 0],
      pelvisVelocity: [0, 0, 0],
      pelvisPitch: 0,
      pelvisHeight: 0,
      leftFoot: [0, 0, 0],
      rightFoot: [0, 0, 0],
      leftFootClearance: 0,
      rightFootClearance: 0,
      torques: Object.fromEntries(this.channels.map((c) => [c, 0])) as unknown as SegmentTorques,
      joints: Object.fromEntries(this.angleNames.map((name) => [name, 0])) as unknown as JointAngles,
    };
    if (this.spatial) sample.pelvisRotation = [0, 0, 0, 1];
    if (withContacts) {
      sample.leftContact = emptyFootContact();
      sample.rightContact = emptyFootContact();
    }
    if (withSegments) {
      sample.segments = Object.fromEntries(
        this.allSegments.map((s) => [
          s.name,
          this.spatial
            ? { position: [0, 0, 0] as Vec3, pitch: 0, rotation: [0, 0, 0, 1] as [number, number, number, number] }
            : { position: [0, 0, 0] as Vec3, pitch: 0 },
        ]),
      );
      sample.leftAnklePosition = [0, 0, 0];
      sample.rightAnklePosition = [0, 0, 0];
    }
    return sample;
  }

  /** Foot centre into `out`; returns the height of the foot's lowest point above the ground, m. */
  private readFoot(heap: Float32Array, foot: SampledFoot, out: Vec3): number {
    if (foot.twinEnds) return this.readTwinFoot(heap, foot, foot.twinEnds, out);
    return this.readCapsule(heap, foot, foot.ends, out);
  }

  /** One capsule of a foot: its centre into `out`; returns its lowest point's height above the ground, m. */
  private readCapsule(heap: Float32Array, foot: SampledFoot, ends: readonly [Point, Point], out: Vec3): number {
    const q = this.reader.rotation(heap, foot.segment);
    const state = foot.segment.state;
    const back = rotateInto(q, ends[0], this.footBack);
    const front = rotateInto(q, ends[1], this.footFront);
    const ox = originOf(heap, state, 0);
    const oy = originOf(heap, state, 1);
    const oz = originOf(heap, state, 2);
    out[0] = ox + (back[0] + front[0]) / 2;
    out[1] = oy + (back[1] + front[1]) / 2;
    out[2] = oz + (back[2] + front[2]) / 2;
    if (!this.ground.normal) return oy + Math.min(back[1], front[1]) - foot.radius;
    const end = (r: Point): Point => [ox + r[0], oy + r[1], oz + r[2]];
    return Math.min(this.ground.distance(end(back)), this.ground.distance(end(front))) - foot.radius;
  }

  /** A foot of two capsules: its centre the midpoint of both, its clearance the lower one's. */
  private readTwinFoot(heap: Float32Array, foot: SampledFoot, twinEnds: readonly [Point, Point], out: Vec3): number {
    const first = this.readCapsule(heap, foot, foot.ends, out);
    const x = out[0];
    const y = out[1];
    const z = out[2];
    const second = this.readCapsule(heap, foot, twinEnds, out);
    out[0] = (out[0] + x) / 2;
    out[1] = (out[1] + y) / 2;
    out[2] = (out[2] + z) / 2;
    return Math.min(first, second);
  }
}
