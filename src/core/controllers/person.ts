// Type 8, beyond the thesis: a walker for the body that walks like a person (src/core/bodies.ts,
// docs/MODEL.md §8.1) — a heavy trunk on the hips, feet on ankles. Type 7's balancing state machine
// (SIMBICON's, Yin, Loken & van de Panne 2007), carried over to that body:
//  - the trunk is held upright by a PD on its pitch in the world, which the stance hip applies (the
//    torques are internal: the hips' reaction is what turns the trunk);
//  - the swing thigh tracks a target in the world moved by the trunk's distance ahead of the
//    stance foot and its speed (SIMBICON's feedback, with its signs: further ahead, faster, the
//    swing foot goes further forward);
//  - the knees bend one way; the swing ankle lifts the toe for the heel to land, the stance ankle
//    holds the shin early and pushes off late;
//  - jointPd "activated": every torque reaches its joint through a first-order activation
//    (ACTIVATION_TIME), as a muscle's force follows its excitation; "stable": each PD acts on the
//    state at the step's end (stablePd, with the load its joint turns) and its target, not its
//    torque, moves through that lag; either within the joint's own strength (PERSON.torqueLimits).
import { personBody } from '../bodies.ts';
import { PERSON } from '../constants.ts';
import { jointCentre, jointPitchLoads, pitchInertiaAbout } from '../joint-inertia.ts';
import type { JointPdMode } from '../modes.ts';
import type { SegmentTorques, TraceSample } from '../types.ts';
import { geneBuilder, type GeneSpec, type WalkerController } from './controller.ts';
import { clampTo, hipTorques, LegAngles, stablePd, swingThighTarget } from './balance-parts.ts';
import { createStanceSwitch, type StancePhase } from './stance-switch.ts';

/** How fast a torque follows what the controller asks, s (chosen: a muscle's activation, 30–50 ms). */
export const ACTIVATION_TIME = 0.04;

const gene = geneBuilder('person');

/** Gene layout and ranges (chosen). Angles in rad: thigh + = forward in the world, knee − = flexion,
 *  ankle + = toe up (dorsiflexion); the trunk's target is its pitch in the world (+ = leaning forward). */
export const PERSON_GENES: readonly GeneSpec[] = [
  gene(
    'earlyDuration',
    'Timing',
    'thigh',
    0.1,
    0.5,
    's',
    "how long each step's early part lasts before its late targets take over",
  ),
  gene('swingThigh.early', 'Swing leg', 'thigh', -0.2, 1, 'rad', "the swing thigh's target in the world, early in the step"),
  gene('swingThigh.late', 'Swing leg', 'thigh', -0.2, 1, 'rad', "the swing thigh's target in the world, late in the step"),
  gene('swingKnee.early', 'Swing leg', 'shin', -1.6, 0, 'rad', "the swing knee's target early in the step (− bends it)"),
  gene(
    'swingKnee.late',
    'Swing leg',
    'shin',
    -1,
    0,
    'rad',
    "the swing knee's target late in the step, as it reaches for the ground",
  ),
  gene(
    'swingAnkle',
    'Swing leg',
    'foot',
    -0.3,
    0.35,
    'rad',
    "the swing ankle's target (+ lifts the toe, so the heel lands first)",
  ),
  gene('stanceKnee', 'Stance leg', 'shin', -0.5, 0, 'rad', "the stance knee's target (− bends it)"),
  gene('stanceAnkle.early', 'Stance leg', 'foot', -0.3, 0.3, 'rad', "the stance ankle's target early in the step"),
  gene('stanceAnkle.late', 'Stance leg', 'foot', -0.6, 0.1, 'rad', "the stance ankle's target late in the step (− pushes off)"),
  gene(
    'feedback.distance',
    'Balance',
    'thigh',
    0,
    2,
    'rad/m',
    'how much further forward the swing foot goes per metre the trunk is ahead of the stance foot',
  ),
  gene(
    'feedback.velocity',
    'Balance',
    'thigh',
    0,
    1,
    'rad·s/m',
    'how much further forward the swing foot goes per m/s of the trunk',
  ),
  gene('trunk.target', 'Trunk', 'trunk', -0.2, 0.3, 'rad', "the trunk's target pitch in the world (+ leans forward)"),
  gene('trunk.kp', 'Trunk', 'trunk', 200, 3000, 'N·m/rad', "the trunk's stiffness: torque per radian off its target"),
  gene('trunk.kd', 'Trunk', 'trunk', 0, 300, 'N·m·s/rad', "the trunk's damping: torque per rad/s it turns"),
  gene('hip.kp', 'Gains', 'thigh', 100, 2000, 'N·m/rad', "the swing hip's stiffness"),
  gene('hip.kd', 'Gains', 'thigh', 0, 150, 'N·m·s/rad', "the swing hip's damping"),
  gene('knee.kp', 'Gains', 'shin', 50, 1000, 'N·m/rad', "the knees' stiffness"),
  gene('knee.kd', 'Gains', 'shin', 0, 80, 'N·m·s/rad', "the knees' damping"),
  gene('ankle.kp', 'Gains', 'foot', 20, 800, 'N·m/rad', "the ankles' stiffness"),
  gene('ankle.kd', 'Gains', 'foot', 0, 50, 'N·m·s/rad', "the ankles' damping"),
];

export interface PersonParams {
  earlyDuration: number;
  swingThigh: [number, number];
  swingKnee: [number, number];
  swingAnkle: number;
  stanceKnee: number;
  stanceAnkle: [number, number];
  feedbackDistance: number;
  feedbackVelocity: number;
  trunkTarget: number;
  trunkKp: number;
  trunkKd: number;
  hipKp: number;
  hipKd: number;
  kneeKp: number;
  kneeKd: number;
  ankleKp: number;
  ankleKd: number;
}

export function decodePerson(genes: readonly number[]): PersonParams {
  const g = (i: number) => genes[i]!;
  return {
    earlyDuration: g(0),
    swingThigh: [g(1), g(2)],
    swingKnee: [g(3), g(4)],
    swingAnkle: g(5),
    stanceKnee: g(6),
    stanceAnkle: [g(7), g(8)],
    feedbackDistance: g(9),
    feedbackVelocity: g(10),
    trunkTarget: g(11),
    trunkKp: g(12),
    trunkKd: g(13),
    hipKp: g(14),
    hipKd: g(15),
    kneeKp: g(16),
    kneeKd: g(17),
    ankleKp: g(18),
    ankleKd: g(19),
  };
}

/** In the stable mode, the knees' and ankles' targets stay this far inside their joints' ranges, rad
 *  (chosen): a target on the limit leans the joint on it. */
export const TARGET_MARGIN = 0.1;
const within = (target: number, limits: { low: number; high: number }) =>
  Math.max(limits.low + TARGET_MARGIN, Math.min(limits.high - TARGET_MARGIN, target));
/** The knee's range as the joint reads it: 0 straight, − flexed. */
const KNEE_RANGE = { low: -PERSON.kneeLimits.high, high: -PERSON.kneeLimits.low };

/** The loads the stable PDs divide by, kg·m², from the body (src/core/joint-inertia.ts): a
 *  swinging leg's joints turn what hangs below them, a stance leg's the body above; the trunk turns
 *  about the hips. */
const PERSON_LOADS = (() => {
  const body = personBody();
  const loads = jointPitchLoads(body);
  return {
    trunk: pitchInertiaAbout(body, body.root, jointCentre(body, 'leftHip')),
    swingHip: loads.leftHip!.child,
    swingKnee: loads.leftKnee!.child,
    stanceKnee: loads.leftKnee!.parent,
    swingAnkle: loads.leftAnkle!.child,
    stanceAnkle: loads.leftAnkle!.parent,
  };
})();

type Channel = 'leftThigh' | 'rightThigh' | 'leftShin' | 'rightShin' | 'leftFoot' | 'rightFoot';
const CHANNELS: readonly Channel[] = ['leftThigh', 'rightThigh', 'leftShin', 'rightShin', 'leftFoot', 'rightFoot'];

/**
 * The controller: call torquesAt once per physics step, in order, with the state at the step's start;
 * its torques are for joint mode (each on the child, its opposite on the parent). `setParams` swaps
 * the parameters and keeps the stance, the time into the half-cycle, the previous angles and the
 * torques under way (the activation carries on from them).
 */
export function createPersonController(
  params: PersonParams,
  jointPd: JointPdMode = 'activated',
): WalkerController & { readonly phase: StancePhase; setParams(next: PersonParams): void } {
  const torques: Required<SegmentTorques> = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0, leftFoot: 0, rightFoot: 0 };
  const wanted: Required<SegmentTorques> = { ...torques };
  const stanceSwitch = createStanceSwitch(params.earlyDuration);
  const phase = stanceSwitch.phase;
  const { hip: hipLimit, knee: kneeLimit, ankle: ankleLimit } = PERSON.torqueLimits;
  const angles = new LegAngles(true);
  const knee = (target: number, angle: number, kneeRate: number) =>
    clampTo(params.kneeKp * (target - angle) - params.kneeKd * kneeRate, kneeLimit);
  const ankle = (target: number, angle: number, ankleRate: number) =>
    clampTo(params.ankleKp * (target - angle) - params.ankleKd * ankleRate, ankleLimit);
  // The stable mode's targets as they move through the lag (rad), per leg; set from the pose at the first step.
  const targets = { leftThigh: 0, rightThigh: 0, leftKnee: 0, rightKnee: 0, leftAnkle: 0, rightAnkle: 0 };
  let lastStance: StancePhase['stance'] | null = null;

  // The stable mode's step: its helpers are made once, and read the step's lag and time from here.
  let follow = 0;
  let stepDt = 0;
  const ease = (channel: keyof typeof targets, target: number) => {
    targets[channel] += follow * (target - targets[channel]);
    return targets[channel];
  };
  const kneePd = (target: number, angle: number, rate: number, stance: boolean) =>
    clampTo(
      stablePd(
        params.kneeKp,
        params.kneeKd,
        target - angle,
        rate,
        stepDt,
        stance ? PERSON_LOADS.stanceKnee : PERSON_LOADS.swingKnee,
      ),
      kneeLimit,
    );
  const anklePd = (target: number, angle: number, rate: number, stance: boolean) =>
    clampTo(
      stablePd(
        params.ankleKp,
        params.ankleKd,
        target - angle,
        rate,
        stepDt,
        stance ? PERSON_LOADS.stanceAnkle : PERSON_LOADS.swingAnkle,
      ),
      ankleLimit,
    );

  return {
    phase,
    setParams(next: PersonParams): void {
      params = next;
      stanceSwitch.setEarlyDuration(next.earlyDuration);
    },
    torquesAt(t: number, state?: TraceSample): SegmentTorques {
      if (!state) return torques;
      angles.read(t, state);
      const { dt, root: trunk, leftThigh, rightThigh, rates } = angles;
      const j = state.joints;

      const k = stanceSwitch.update(dt, state);
      if (jointPd === 'stable') return stableTorques(k, dt, state);
      const left = phase.stance === 'left';
      const swingTarget = swingThighTarget(params.swingThigh[k], params.feedbackDistance, params.feedbackVelocity, state, left);
      const trunkTorque = clampTo(params.trunkKp * (params.trunkTarget - trunk) - params.trunkKd * rates.root, hipLimit);
      const swingWanted =
        params.hipKp * (swingTarget - (left ? rightThigh : leftThigh)) -
        params.hipKd * (left ? rates.rightThigh : rates.leftThigh);
      const hips = hipTorques(trunkTorque, swingWanted, hipLimit);
      wanted.leftThigh = left ? hips.stance : hips.swing;
      wanted.rightThigh = left ? hips.swing : hips.stance;
      wanted.leftShin = knee(left ? params.stanceKnee : params.swingKnee[k], j.leftKnee, rates.leftKnee);
      wanted.rightShin = knee(left ? params.swingKnee[k] : params.stanceKnee, j.rightKnee, rates.rightKnee);
      wanted.leftFoot = ankle(left ? params.stanceAnkle[k] : params.swingAnkle, j.leftAnkle, rates.leftAnkle);
      wanted.rightFoot = ankle(left ? params.swingAnkle : params.stanceAnkle[k], j.rightAnkle, rates.rightAnkle);
      // Activation: each torque moves towards what is wanted by dt/(T + dt) of the gap a step.
      const follow = dt / (ACTIVATION_TIME + dt);
      for (const channel of CHANNELS) torques[channel] += follow * (wanted[channel] - torques[channel]);
      return torques;
    },
  };

  function stableTorques(k: 0 | 1, dt: number, state: TraceSample): SegmentTorques {
    const { root: trunk, leftThigh, rightThigh, rates } = angles;
    const j = state.joints;
    const left = phase.stance === 'left';
    // A leg that has just begun to swing aims from where its thigh is; the first step starts from the pose.
    if (lastStance === null) {
      Object.assign(targets, { leftThigh, rightThigh, leftKnee: j.leftKnee, rightKnee: j.rightKnee });
      Object.assign(targets, { leftAnkle: j.leftAnkle, rightAnkle: j.rightAnkle });
    } else if (lastStance !== phase.stance) {
      if (left) targets.rightThigh = rightThigh;
      else targets.leftThigh = leftThigh;
    }
    lastStance = phase.stance;
    follow = dt / (ACTIVATION_TIME + dt);
    stepDt = dt;
    const swingTarget = ease(
      left ? 'rightThigh' : 'leftThigh',
      swingThighTarget(params.swingThigh[k], params.feedbackDistance, params.feedbackVelocity, state, left),
    );
    const swingKnee = params.swingKnee[k];
    const stanceAnkle = params.stanceAnkle[k];
    const trunkTorque = clampTo(
      stablePd(params.trunkKp, params.trunkKd, params.trunkTarget - trunk, rates.root, dt, PERSON_LOADS.trunk),
      hipLimit,
    );
    const swingAngle = left ? rightThigh : leftThigh;
    const swingRate = left ? rates.rightThigh : rates.leftThigh;
    const swingWanted = stablePd(params.hipKp, params.hipKd, swingTarget - swingAngle, swingRate, dt, PERSON_LOADS.swingHip);
    const hips = hipTorques(trunkTorque, swingWanted, hipLimit);
    torques.leftThigh = left ? hips.stance : hips.swing;
    torques.rightThigh = left ? hips.swing : hips.stance;
    const leftKnee = ease('leftKnee', within(left ? params.stanceKnee : swingKnee, KNEE_RANGE));
    const rightKnee = ease('rightKnee', within(left ? swingKnee : params.stanceKnee, KNEE_RANGE));
    const leftAnkle = ease('leftAnkle', within(left ? stanceAnkle : params.swingAnkle, PERSON.ankleLimits));
    const rightAnkle = ease('rightAnkle', within(left ? params.swingAnkle : stanceAnkle, PERSON.ankleLimits));
    torques.leftShin = kneePd(leftKnee, j.leftKnee, rates.leftKnee, left);
    torques.rightShin = kneePd(rightKnee, j.rightKnee, rates.rightKnee, !left);
    torques.leftFoot = anklePd(leftAnkle, j.leftAnkle, rates.leftAnkle, left);
    torques.rightFoot = anklePd(rightAnkle, j.rightAnkle, rates.rightAnkle, !left);
    return torques;
  }
}
