// Type 7, beyond the thesis (its §8: with one more degree of freedom "a control system to manage
// balance" is needed): a walker for the free pelvis, in the manner of SIMBICON's planar biped (Yin,
// Loken, van de Panne 2007). A stance/swing state machine switched by foot contact, as type 6, with
// three changes that let it balance a pelvis that turns:
//  - the pelvis is held upright by a PD on its pitch in the world, and the stance hip applies the
//    opposite of that torque and of the swing hip's (the only joint that can: the torques are
//    internal, so the hips' reaction is what turns the pelvis);
//  - the swing hip tracks a target angle of the thigh in the world, not relative to the pelvis,
//    moved by the pelvis's distance from the stance foot and its speed (balance feedback);
//  - the knees' targets are flexion only (the anatomical knee).
import { PELVIS_INERTIA } from '../constants.ts';
import type { PelvisPdMode } from '../modes.ts';
import type { SegmentTorques, TraceSample } from '../types.ts';
import type { GeneSpec, WalkerController } from './controller.ts';
import { clampTo, hipTorques, LegAngles, stablePd, swingThighTarget } from './balance-parts.ts';
import { createStanceSwitch, type StancePhase } from './stance-switch.ts';

/** Largest torque at any joint, N·m: the thesis's largest actuator torque (its Table 4, 50 + 30). */
export const BALANCE_TORQUE_LIMIT = 80;

/** Gene layout and ranges (chosen). Angles in rad: thigh + = forward, knee − = flexion; the
 *  pelvis target is its pitch in the world (+ = leaning forward). */
export const BALANCE_GENES: readonly GeneSpec[] = [
  {
    actuator: 'balance',
    name: 'bal.earlyDuration',
    group: 'Timing',
    segment: 'thigh',
    min: 0.05,
    max: 0.5,
    description: "how long each step's early part lasts before its late targets take over",
    unit: 's',
  },
  {
    actuator: 'balance',
    name: 'bal.swingThigh.early',
    group: 'Swing leg',
    segment: 'thigh',
    min: -0.3,
    max: 0.9,
    description: "swing thigh's target angle in the world, early in the step (+ = forward)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.swingThigh.late',
    group: 'Swing leg',
    segment: 'thigh',
    min: -0.3,
    max: 0.9,
    description: "swing thigh's target angle in the world, late in the step (+ = forward)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.swingKnee.early',
    group: 'Swing leg',
    segment: 'shin',
    min: -2,
    max: 0,
    description: "swing knee's target angle early in the step (− = bent)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.swingKnee.late',
    group: 'Swing leg',
    segment: 'shin',
    min: -2,
    max: 0,
    description: "swing knee's target angle late in the step (− = bent)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.stanceKnee.early',
    group: 'Stance leg',
    segment: 'shin',
    min: -1,
    max: 0,
    description: "stance knee's target angle early in the step (− = bent)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.stanceKnee.late',
    group: 'Stance leg',
    segment: 'shin',
    min: -1,
    max: 0,
    description: "stance knee's target angle late in the step (− = bent)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.feedback.distance',
    group: 'Balance',
    segment: 'thigh',
    min: -3,
    max: 3,
    description: 'balance: how far the swing foot reaches ahead per metre the pelvis is ahead of the stance foot',
    unit: 'rad/m',
  },
  {
    actuator: 'balance',
    name: 'bal.feedback.velocity',
    group: 'Balance',
    segment: 'thigh',
    min: -1.5,
    max: 1.5,
    description: 'balance: how far the swing foot reaches ahead per m/s of forward pelvis speed',
    unit: 'rad·s/m',
  },
  {
    actuator: 'balance',
    name: 'bal.pelvis.target',
    group: 'Pelvis',
    segment: 'thigh',
    min: -0.3,
    max: 0.3,
    description: "the pelvis's target pitch in the world (+ = leaning forward)",
    unit: 'rad',
  },
  {
    actuator: 'balance',
    name: 'bal.pelvis.kp',
    group: 'Pelvis',
    segment: 'thigh',
    min: 20,
    max: 800,
    description: 'stiffness holding the pelvis upright: torque per radian off its target',
    unit: 'N·m/rad',
  },
  {
    actuator: 'balance',
    name: 'bal.pelvis.kd',
    group: 'Pelvis',
    segment: 'thigh',
    min: 0,
    max: 80,
    description: "damping of the pelvis's pitch: torque per rad/s of its turning",
    unit: 'N·m·s/rad',
  },
  {
    actuator: 'balance',
    name: 'bal.hip.kp',
    group: 'Gains',
    segment: 'thigh',
    min: 20,
    max: 600,
    description: 'hip stiffness: torque per radian off the target angle',
    unit: 'N·m/rad',
  },
  {
    actuator: 'balance',
    name: 'bal.hip.kd',
    group: 'Gains',
    segment: 'thigh',
    min: 0,
    max: 60,
    description: "hip damping: torque per rad/s of the joint's speed",
    unit: 'N·m·s/rad',
  },
  {
    actuator: 'balance',
    name: 'bal.knee.kp',
    group: 'Gains',
    segment: 'shin',
    min: 20,
    max: 400,
    description: 'knee stiffness: torque per radian off the target angle',
    unit: 'N·m/rad',
  },
  {
    actuator: 'balance',
    name: 'bal.knee.kd',
    group: 'Gains',
    segment: 'shin',
    min: 0,
    max: 40,
    description: "knee damping: torque per rad/s of the joint's speed",
    unit: 'N·m·s/rad',
  },
];

export interface BalanceParams {
  earlyDuration: number;
  swingThigh: [number, number];
  swingKnee: [number, number];
  stanceKnee: [number, number];
  feedbackDistance: number;
  feedbackVelocity: number;
  pelvisTarget: number;
  pelvisKp: number;
  pelvisKd: number;
  hipKp: number;
  hipKd: number;
  kneeKp: number;
  kneeKd: number;
}

export function decodeBalance(genes: readonly number[]): BalanceParams {
  const g = (i: number) => genes[i]!;
  return {
    earlyDuration: g(0),
    swingThigh: [g(1), g(2)],
    swingKnee: [g(3), g(4)],
    stanceKnee: [g(5), g(6)],
    feedbackDistance: g(7),
    feedbackVelocity: g(8),
    pelvisTarget: g(9),
    pelvisKp: g(10),
    pelvisKd: g(11),
    hipKp: g(12),
    hipKd: g(13),
    kneeKp: g(14),
    kneeKd: g(15),
  };
}

/**
 * The torque that turns the pelvis towards its target pitch (rad), N·m before the cap, from its
 * pitch and rate as the step of `dt` s begins. "explicit": kp·e − kd·ω. "stable": the same gains on the state
 * at the step's end, as the torque itself makes it (stablePd), I the pelvis's own inertia.
 */
export function pelvisPdTorque(params: BalanceParams, mode: PelvisPdMode, pitch: number, pitchRate: number, dt: number): number {
  const error = params.pelvisTarget - pitch;
  if (mode === 'explicit') return params.pelvisKp * error - params.pelvisKd * pitchRate;
  return stablePd(params.pelvisKp, params.pelvisKd, error, pitchRate, dt, PELVIS_INERTIA);
}

const clamp = (torque: number) => clampTo(torque, BALANCE_TORQUE_LIMIT);

/** A knee's PD torque towards `target`, within the cap, N·m. */
function kneeTorque(params: BalanceParams, target: number, angle: number, kneeRate: number): number {
  return clamp(params.kneeKp * (target - angle) - params.kneeKd * kneeRate);
}

/**
 * The controller: call torquesAt once per physics step, in order, with the state at the step's
 * start. Its torques are meant for joint mode (each acts on the child, its opposite on the parent).
 * `setParams` swaps the parameters and keeps the stance leg, the time into the half-cycle, the
 * feet's contact and the previous angles (for the rates).
 */
export function createBalanceController(
  params: BalanceParams,
  pelvisPd: PelvisPdMode = 'explicit',
): WalkerController & { readonly phase: StancePhase; setParams(next: BalanceParams): void } {
  const torques: SegmentTorques = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0 };
  const stanceSwitch = createStanceSwitch(params.earlyDuration);
  const phase = stanceSwitch.phase;
  const angles = new LegAngles(false);

  return {
    phase,
    setParams(next: BalanceParams): void {
      params = next;
      stanceSwitch.setEarlyDuration(next.earlyDuration);
    },
    torquesAt(t: number, state?: TraceSample): SegmentTorques {
      if (!state) return torques;
      // No closures or objects made here: this runs every step.
      angles.read(t, state);
      const { dt, root: pelvis, leftThigh, rightThigh, rates } = angles;
      const j = state.joints;

      const k = stanceSwitch.update(dt, state);
      const left = phase.stance === 'left';
      const swingTarget = swingThighTarget(params.swingThigh[k], params.feedbackDistance, params.feedbackVelocity, state, left);
      const pelvisTorque = clamp(pelvisPdTorque(params, pelvisPd, pelvis, rates.root, dt));
      const swingWanted =
        params.hipKp * (swingTarget - (left ? rightThigh : leftThigh)) -
        params.hipKd * (left ? rates.rightThigh : rates.leftThigh);
      const hips = hipTorques(pelvisTorque, swingWanted, BALANCE_TORQUE_LIMIT);
      torques.leftThigh = left ? hips.stance : hips.swing;
      torques.rightThigh = left ? hips.swing : hips.stance;
      torques.leftShin = kneeTorque(params, left ? params.stanceKnee[k] : params.swingKnee[k], j.leftKnee, rates.leftKnee);
      torques.rightShin = kneeTorque(params, left ? params.swingKnee[k] : params.stanceKnee[k], j.rightKnee, rates.rightKnee);
      return torques;
    },
  };
}
