// Holding the hinges' limits (docs/MODEL.md §2.1; the setting `limits`): Bullet turns a limit on
// only once the joint is past it, so a fast joint overshoots. Three ways, each a phase of the step:
// Motor guard: every limited joint is read as the step begins, the step is split in LIMIT_SUBSTEPS
// when one may reach a limit, and before each substep the guard predicts and brakes. Speculative:
// the step is split when a joint moves fast, and before each substep each limited joint's nearer
// limit is armed as a bound on its rate (see armSpeculativeLimit). Near: as speculative, for the
// joints that may reach a limit within the step only; the others keep Bullet's plain limit, which
// adds no row to the solver while the joint is inside it.
import type { LimitMode } from '../core/modes.ts';
import { PITCH_AXIS } from '../core/body.ts';
import {
  LIMIT_BIAS,
  LIMIT_RELAXATION,
  LIMIT_SOFTNESS,
  type Hinge,
  type Joint,
  type Segment,
  type SegmentReader,
} from './body-builder.ts';
import { wrapAngle } from './rotation.ts';

/** Largest impulse the limit guard motor may apply in one step, N·m·s (chosen: far above any need). */
const GUARD_MAX_IMPULSE = 100;
/** Substeps of a step in which a limited joint may reach its limit, and the margin (rad) that counts as near
 *  (chosen, measured: docs/MODEL.md, "Joint limits"). */
const LIMIT_SUBSTEPS = 3;
const LIMIT_SUBSTEP_MARGIN = 0.05;
/** Speculative limits: the small distance (rad) past the joint's angle at which Bullet's limit is
 *  set so that it is active now, and the solver's error reduction that scales its target rate
 *  (Bullet's default ERP, 0.2). */
export const SPECULATIVE_OFFSET = 1e-3;
export const SOLVER_ERP = 0.2;
/** Speculative limits: a step in which a limited joint may move more than this (rad) is split in
 *  LIMIT_SUBSTEPS (chosen, measured: docs/MODEL.md, "Joint limits"). */
const FAST_STEP = 0.2;

/** A hinge with limits that the guard keeps: its state as last read. */
interface LimitedJoint {
  hinge: Hinge;
  parent: Segment;
  child: Segment;
  low: number;
  high: number;
  /** The child's inertia about the joint, kg·m²: how fast a torque turns it, as the guard estimates. */
  inertia: number;
  /** The torque channel that drives the child (−1: none). */
  channel: number;
  /** Relative angle (rad), rate (rad/s), last observed acceleration (rad/s²), time of reading (s). */
  angle: number;
  velocity: number;
  acceleration: number;
  time: number;
  /** With limits "near": whether its limit is armed for the coming (sub)step. */
  armed: boolean;
  /** With limits "near": whether it may reach a limit within the whole step, as read when the step began. */
  nearInStep: boolean;
}

/** The limited hinges of a body and the mode that holds them. */
export class JointLimits {
  private readonly limited: LimitedJoint[] = [];

  constructor(
    joints: readonly Joint[],
    private readonly mode: LimitMode,
    /** The physics step, s. */
    private readonly dt: number,
    private readonly reader: SegmentReader,
  ) {
    for (const joint of joints) {
      // A spatial body's joints keep Bullet's own limits (docs/MODEL.md §2.6): the guards read pitch.
      if (!joint.hinge || !joint.limits || joint.spatial) continue;
      this.limited.push({
        hinge: joint.hinge,
        parent: joint.parent,
        child: joint.child,
        ...joint.limits,
        inertia: joint.childInertia,
        channel: joint.channel,
        angle: 0,
        velocity: 0,
        acceleration: 0,
        time: 0,
        armed: false,
        nearInStep: false,
      });
    }
  }

  /** Reads the limited joints, as a step begins at `elapsed` s; returns the substeps wanted. */
  substepsWanted(heap: Float32Array, elapsed: number): number {
    const dt = this.dt;
    const mode = this.mode;
    let split = false;
    for (const joint of this.limited) {
      this.read(heap, joint, elapsed);
      if (mode === 'motor') split ||= nearLimit(joint, dt);
      else if (mode === 'speculative') split ||= fastStep(joint, dt);
      else {
        joint.nearInStep = mayReachLimit(joint, dt);
        if (joint.nearInStep) split ||= fastStep(joint, dt);
      }
    }
    return split ? LIMIT_SUBSTEPS : 1;
  }

  /** Before substep k (of `subDt` s, at `elapsed` s), with the torque channels' values: the limits
   *  armed or guarded. */
  beforeSubstep(k: number, subDt: number, heap: Float32Array, elapsed: number, channels: Float64Array): void {
    if (this.mode === 'speculative') {
      for (const joint of this.limited) armSpeculativeLimit(joint);
      return;
    }
    if (this.mode === 'near') {
      // An unsplit step's first substep is the step as substepsWanted read it.
      const asRead = k === 0 && subDt === this.dt;
      for (const joint of this.limited) {
        const near = asRead ? joint.nearInStep : mayReachLimit(joint, subDt);
        if (near) armSpeculativeLimit(joint);
        else if (joint.armed) joint.hinge.setLimit(joint.low, joint.high, LIMIT_SOFTNESS, LIMIT_BIAS, LIMIT_RELAXATION);
        joint.armed = near;
      }
      return;
    }
    for (const joint of this.limited) {
      if (k > 0) this.read(heap, joint, elapsed);
      limitGuard(joint, joint.channel < 0 ? 0 : channels[joint.channel]!, subDt);
    }
  }

  /** After the world stepped substep k of `substeps` (now at `elapsed` s): with speculative limits
   *  the joints read for the next substep. */
  afterSubstep(k: number, substeps: number, heap: Float32Array, elapsed: number): void {
    if (this.mode !== 'motor' && k + 1 < substeps) for (const joint of this.limited) this.read(heap, joint, elapsed);
  }

  /** Reads a limited joint's angle and rate, and its acceleration since the last reading. */
  private read(heap: Float32Array, joint: LimitedJoint, elapsed: number): void {
    const angle = wrapAngle(this.reader.pitch(heap, joint.child) - this.reader.pitch(heap, joint.parent));
    // Rates about the pitch axis (−X).
    const velocity = PITCH_AXIS[0] * (heap[joint.child.state.angularVelocity]! - heap[joint.parent.state.angularVelocity]!);
    const since = elapsed - joint.time;
    joint.acceleration = since > 0 ? (velocity - joint.velocity) / since : 0;
    joint.angle = angle;
    joint.velocity = velocity;
    joint.time = elapsed;
  }
}

/** Could the joint reach a limit within this step, with a margin? Its rate, and the larger of its
 *  observed acceleration and the one the actuators' torques give it: the child's about the joint
 *  and the parent's about its own centre (a free pelvis has so little inertia that its turn
 *  dominates the hips'; a locked one cannot turn). */
function mayReachLimit(joint: LimitedJoint, dt: number): boolean {
  const { parent, child } = joint;
  const driven =
    Math.abs(child.actuatorTorque) / joint.inertia +
    (parent.pitchInertia > 0 ? Math.abs(parent.actuatorTorque) / parent.pitchInertia : 0);
  const reach = Math.abs(joint.velocity) * dt + Math.max(Math.abs(joint.acceleration), driven) * dt * dt + LIMIT_SUBSTEP_MARGIN;
  return joint.angle + reach > joint.high || joint.angle - reach < joint.low;
}

/** Could the joint pass a limit within this step, moving as it does now, with a margin? */
function nearLimit(joint: LimitedJoint, dt: number): boolean {
  const reach = Math.abs(joint.velocity) * dt + Math.abs(joint.acceleration) * dt * dt + LIMIT_SUBSTEP_MARGIN;
  return joint.angle + reach > joint.high || joint.angle - reach < joint.low;
}

/** Could the joint move more than FAST_STEP within this step? Then speculative limits split it. */
function fastStep(joint: LimitedJoint, dt: number): boolean {
  return Math.abs(joint.velocity) * dt + Math.abs(joint.acceleration) * dt * dt > FAST_STEP;
}

/** Bullet turns a limit on only once the joint is past it, so a fast joint overshoots by about one
 *  step of its angular velocity (docs/MODEL.md §2.1). The guard predicts the coming (sub)step's angle from its
 *  rate and the larger of the accelerations observed and due to the actuator torque; when it would
 *  pass a limit, the hinge's motor drives it to arrive exactly at the limit instead. */
function limitGuard(joint: LimitedJoint, torque: number, dt: number): void {
  const fromTorque = torque / joint.inertia;
  const acceleration = Math.abs(joint.acceleration) > Math.abs(fromTorque) ? joint.acceleration : fromTorque;
  const predicted = joint.angle + dt * (joint.velocity + dt * acceleration);
  if (predicted > joint.high) joint.hinge.enableAngularMotor(true, (joint.high - joint.angle) / dt, GUARD_MAX_IMPULSE);
  else if (predicted < joint.low) joint.hinge.enableAngularMotor(true, (joint.low - joint.angle) / dt, GUARD_MAX_IMPULSE);
  else joint.hinge.enableAngularMotor(false, 0, 0);
}

/** Arms the joint's nearer limit for the coming (sub)step as a one-sided bound on its rate:
 *  at most (limit − angle)/dt towards the limit, so that it lands on the limit and no further.
 *  Bullet solves a hinge limit only once the joint is past it, with the target rate
 *  ERP/dt · (limit − angle) · bias; so the limit is set a hair past the current angle, which makes
 *  it active now, and the bias is chosen to make that target the wanted rate (negative while the
 *  joint is inside: it may still approach). Never pulls: the limit's impulse is one-sided. */
function armSpeculativeLimit(joint: LimitedJoint): void {
  const angle = joint.hinge.getHingeAngle();
  if (angle > (joint.low + joint.high) / 2) {
    const bias = (joint.high - angle) / (SOLVER_ERP * -SPECULATIVE_OFFSET);
    joint.hinge.setLimit(joint.low, angle - SPECULATIVE_OFFSET, LIMIT_SOFTNESS, bias, 0);
  } else {
    const bias = (joint.low - angle) / (SOLVER_ERP * SPECULATIVE_OFFSET);
    joint.hinge.setLimit(angle + SPECULATIVE_OFFSET, joint.high, LIMIT_SOFTNESS, bias, 0);
  }
}
