// The parts types 7 and 8 share (SIMBICON's scheme): finite-difference rates, the swing thigh's
// target in the world with its balance feedback, and the two hips' torques around what the root
// (pelvis or trunk) needs. Plain arithmetic in a fixed order, so that each walk replays bit for bit.
import type { TraceSample } from '../types.ts';

/** (now − before)/dt, rad/s; 0 on the first step. */
export function rate(now: number, before: number, dt: number): number {
  return dt > 0 ? (now - before) / dt : 0;
}

/** `torque` within ±limit, N·m. */
export function clampTo(torque: number, limit: number): number {
  return Math.max(-limit, Math.min(limit, torque));
}

/** A PD's torque on the state at the step's end, N·m (in the manner of Tan, Liu & Turk 2011's
 *  stable PD): τ = kp·(e − Δt·ω′) − kd·ω′ with ω′ = ω + Δt·τ/I, solved for τ; `error` is the target
 *  less the angle, `rate` the angle's rate as the step of `dt` s begins, `inertia` the load the
 *  torque turns, kg·m². Integrated as Bullet does (the rate first, then the angle), a lone load
 *  settles for any kp > 0 and kd ≥ 0 at any step, where the explicit PD diverges once kd·Δt/I > 2. */
export function stablePd(kp: number, kd: number, error: number, rate: number, dt: number, inertia: number): number {
  const damping = kp * dt + kd;
  return (kp * error - damping * rate) / (1 + (damping * dt) / inertia);
}

/** The swing thigh's target pitch in the world, rad: `target` moved by the root's distance ahead of
 *  the stance foot (m) and its forward speed (m/s), times the feedback gains. */
export function swingThighTarget(
  target: number,
  distanceGain: number,
  velocityGain: number,
  state: TraceSample,
  leftStance: boolean,
): number {
  const stanceFoot = leftStance ? state.leftFoot : state.rightFoot;
  const distance = state.pelvis[2] - stanceFoot[2];
  return target + distanceGain * distance + velocityGain * state.pelvisVelocity[2];
}

/** The hips' torques, N·m: the root's torque comes first (the hips apply −(stance + swing) to it),
 *  so the swing hip gets what is left within the stance hip's limit. */
export function hipTorques(rootTorque: number, swingWanted: number, limit: number): { swing: number; stance: number } {
  const swing = Math.max(-limit - rootTorque, Math.min(limit - rootTorque, clampTo(swingWanted, limit)));
  return { swing, stance: -rootTorque - swing };
}

/** The angles the scheme reads each step, with their rates by finite differences: the root's pitch
 *  (the pelvis's or the trunk's), each thigh's pitch in the world (the root's plus the hip angle),
 *  the knees and, for a body with ankles, the ankles. `read` allocates nothing: it runs every step. */
export class LegAngles {
  /** Time since the last read, s (0 on the first). */
  dt = 0;
  root = 0;
  leftThigh = 0;
  rightThigh = 0;
  /** rad/s, as of the last read. */
  readonly rates = { root: 0, leftThigh: 0, rightThigh: 0, leftKnee: 0, rightKnee: 0, leftAnkle: 0, rightAnkle: 0 };
  private readonly last = { root: 0, leftThigh: 0, rightThigh: 0, leftKnee: 0, rightKnee: 0, leftAnkle: 0, rightAnkle: 0 };
  private lastT: number | null = null;

  constructor(private readonly withAnkles: boolean) {}

  /** Reads the state at the start of the step at t, s. */
  read(t: number, state: TraceSample): void {
    const dt = this.lastT === null ? 0 : t - this.lastT;
    const j = state.joints;
    const root = state.pelvisPitch;
    const leftThigh = root + j.leftHip;
    const rightThigh = root + j.rightHip;
    const { rates, last } = this;
    rates.root = rate(root, last.root, dt);
    rates.leftThigh = rate(leftThigh, last.leftThigh, dt);
    rates.rightThigh = rate(rightThigh, last.rightThigh, dt);
    rates.leftKnee = rate(j.leftKnee, last.leftKnee, dt);
    rates.rightKnee = rate(j.rightKnee, last.rightKnee, dt);
    last.root = root;
    last.leftThigh = leftThigh;
    last.rightThigh = rightThigh;
    last.leftKnee = j.leftKnee;
    last.rightKnee = j.rightKnee;
    if (this.withAnkles) {
      rates.leftAnkle = rate(j.leftAnkle, last.leftAnkle, dt);
      rates.rightAnkle = rate(j.rightAnkle, last.rightAnkle, dt);
      last.leftAnkle = j.leftAnkle;
      last.rightAnkle = j.rightAnkle;
    }
    this.lastT = t;
    this.dt = dt;
    this.root = root;
    this.leftThigh = leftThigh;
    this.rightThigh = rightThigh;
  }
}
