// Type 9, beyond the thesis: a first walker for the person body in 3D (src/core/bodies.ts
// personBody3d; docs/MODEL.md §8) — SIMBICON's 3D balance (Yin, Loken & van de Panne 2007):
//  - the trunk is held by a PD in the heading frame in pitch, roll and yaw (toward the heading, +Z),
//    applied through the stance hip's three axes: the torques are internal, so the hips' reaction
//    is what turns the trunk;
//  - the swing thigh tracks targets in the world in the sagittal plane (its pitch) and the coronal
//    plane (its lean out to its own side), each moved by the trunk's distance from the stance foot
//    and its speed in that plane (SIMBICON's feedback: further off, faster, the foot goes further);
//  - the knees and the ankles' flexion as type 8's; the ankles' inversion keeps each sole flat in
//    the world; the swing hip's rotation held at 0;
//  - every PD a stable PD (stablePd) with the load its axis turns, its target through the 40 ms lag
//    of type 8's stable mode, each torque within its joint's strength (PERSON.torqueLimits).
// Small angles are taken where the hip's axes meet the world's: flexion turns about the trunk's
// pitch axis, abduction about the heading's forward axis, rotation about the vertical.
import { personBody3d } from '../bodies.ts';
import { FOOT_CONTACT, PERSON, PERSON_3D } from '../constants.ts';
import { capsuleInertia } from '../inertia.ts';
import { atan2, cos, sin } from '../math.ts';
import { jointCentre, jointPitchLoads, pitchInertiaAbout } from '../joint-inertia.ts';
import type { SegmentTorques, TraceSample } from '../types.ts';
import { clampTo, rate, stablePd } from './balance-parts.ts';
import { geneBuilder, type GeneSpec, type WalkerController } from './controller.ts';
import { ACTIVATION_TIME, TARGET_MARGIN } from './person.ts';
import { createStanceSwitch, type StancePhase } from './stance-switch.ts';

const gene = geneBuilder('person3d');

/** Gene layout and ranges (chosen; type 8's where the two share a meaning). Angles in rad: thigh
 *  pitch + = forward in the world, its lean + = out to its own side, knee − = flexion, ankle + = toe
 *  up; the trunk's pitch target in the planar reading's sense (type 8's). */
export const PERSON_3D_GENES: readonly GeneSpec[] = [
  gene(
    'earlyDuration',
    'Timing',
    'thigh',
    0.1,
    0.5,
    's',
    "how long each step's early part lasts before its late targets take over",
  ),
  gene('swingThigh.early', 'Swing leg', 'thigh', -0.2, 1, 'rad', "the swing thigh's pitch in the world, early in the step"),
  gene('swingThigh.late', 'Swing leg', 'thigh', -0.2, 1, 'rad', "the swing thigh's pitch in the world, late in the step"),
  gene('swingLean', 'Swing leg', 'thigh', -0.2, 0.3, 'rad', 'how far the swing thigh leans out to its own side in the world'),
  gene('swingKnee.early', 'Swing leg', 'shin', -1.6, 0, 'rad', "the swing knee's target early in the step (− bends it)"),
  gene('swingKnee.late', 'Swing leg', 'shin', -1, 0, 'rad', "the swing knee's target late in the step"),
  gene('swingAnkle', 'Swing leg', 'foot', -0.3, 0.35, 'rad', "the swing ankle's target (+ lifts the toe)"),
  gene('stanceKnee', 'Stance leg', 'shin', -0.5, 0, 'rad', "the stance knee's target (− bends it)"),
  gene('stanceAnkle.early', 'Stance leg', 'foot', -0.3, 0.3, 'rad', "the stance ankle's target early in the step"),
  gene('stanceAnkle.late', 'Stance leg', 'foot', -0.6, 0.1, 'rad', "the stance ankle's target late in the step (− pushes off)"),
  gene(
    'sagittal.distance',
    'Balance',
    'thigh',
    0,
    2,
    'rad/m',
    'how much further forward the swing foot goes per metre the trunk is ahead of the stance foot',
  ),
  gene('sagittal.velocity', 'Balance', 'thigh', 0, 1, 'rad·s/m', 'how much further forward the swing foot goes per m/s forward'),
  gene(
    'coronal.distance',
    'Balance',
    'thigh',
    0,
    2,
    'rad/m',
    'how much further to the side the swing foot goes per metre the trunk is to that side of the stance foot',
  ),
  gene(
    'coronal.velocity',
    'Balance',
    'thigh',
    0,
    1,
    'rad·s/m',
    'how much further to the side the swing foot goes per m/s sideways',
  ),
  gene('trunk.target', 'Trunk', 'trunk', -0.2, 0.3, 'rad', "the trunk's target pitch in the world"),
  gene('trunk.kp', 'Trunk', 'trunk', 200, 3000, 'N·m/rad', "the trunk's stiffness in pitch"),
  gene('trunk.kd', 'Trunk', 'trunk', 0, 300, 'N·m·s/rad', "the trunk's damping in pitch"),
  gene('trunkRoll.kp', 'Trunk', 'trunk', 200, 3000, 'N·m/rad', "the trunk's stiffness in roll (upright sideways)"),
  gene('trunkRoll.kd', 'Trunk', 'trunk', 0, 300, 'N·m·s/rad', "the trunk's damping in roll"),
  gene('trunkYaw.kp', 'Trunk', 'trunk', 10, 500, 'N·m/rad', "the trunk's stiffness in yaw, toward the heading"),
  gene('trunkYaw.kd', 'Trunk', 'trunk', 0, 50, 'N·m·s/rad', "the trunk's damping in yaw"),
  gene('hip.kp', 'Gains', 'thigh', 100, 2000, 'N·m/rad', "the swing hip's stiffness (every axis)"),
  gene('hip.kd', 'Gains', 'thigh', 0, 150, 'N·m·s/rad', "the swing hip's damping (every axis)"),
  gene('knee.kp', 'Gains', 'shin', 50, 1000, 'N·m/rad', "the knees' stiffness"),
  gene('knee.kd', 'Gains', 'shin', 0, 80, 'N·m·s/rad', "the knees' damping"),
  gene('ankle.kp', 'Gains', 'foot', 20, 800, 'N·m/rad', "the ankles' stiffness in flexion"),
  gene('ankle.kd', 'Gains', 'foot', 0, 50, 'N·m·s/rad', "the ankles' damping in flexion"),
  gene('inversion.kp', 'Gains', 'foot', 5, 400, 'N·m/rad', "the ankles' stiffness in inversion (each sole held flat)"),
  // Damping within 1: the stance ankle's PD takes the leg as its load, and more would kick a foot
  // rolled onto one edge, which turns alone (kd·Δt/I > 2 at 1/240 s for a foot's 0.003 kg·m²).
  gene('inversion.kd', 'Gains', 'foot', 0, 1, 'N·m·s/rad', "the ankles' damping in inversion"),
];

export interface Person3dParams {
  earlyDuration: number;
  swingThigh: [number, number];
  swingLean: number;
  swingKnee: [number, number];
  swingAnkle: number;
  stanceKnee: number;
  stanceAnkle: [number, number];
  sagittal: { distance: number; velocity: number };
  coronal: { distance: number; velocity: number };
  trunkTarget: number;
  trunkPitch: { kp: number; kd: number };
  trunkRoll: { kp: number; kd: number };
  trunkYaw: { kp: number; kd: number };
  hip: { kp: number; kd: number };
  knee: { kp: number; kd: number };
  ankle: { kp: number; kd: number };
  inversion: { kp: number; kd: number };
}

export function decodePerson3d(genes: readonly number[]): Person3dParams {
  const g = (i: number) => genes[i]!;
  const pd = (i: number) => ({ kp: g(i), kd: g(i + 1) });
  return {
    earlyDuration: g(0),
    swingThigh: [g(1), g(2)],
    swingLean: g(3),
    swingKnee: [g(4), g(5)],
    swingAnkle: g(6),
    stanceKnee: g(7),
    stanceAnkle: [g(8), g(9)],
    sagittal: { distance: g(10), velocity: g(11) },
    coronal: { distance: g(12), velocity: g(13) },
    trunkTarget: g(14),
    trunkPitch: pd(15),
    trunkRoll: pd(17),
    trunkYaw: pd(19),
    hip: pd(21),
    knee: pd(23),
    ankle: pd(25),
    inversion: pd(27),
  };
}

/** The trunk's pitch, roll and yaw in the world from its rotation [x, y, z, w], rad: yaw about +Y
 *  (its forward axis's heading, 0 facing +Z), then pitch about −X (the planar reading's sense) and
 *  roll about +Z (+ tips its top toward −X) in the frame turned by that yaw. Written into `out`. */
export function trunkAngles(q: readonly number[], out: { pitch: number; roll: number; yaw: number }): void {
  const [x, y, z, w] = q as [number, number, number, number];
  // The rotated forward (0, 0, 1) and up (0, 1, 0) axes.
  const fx = 2 * (x * z + w * y);
  const fz = 1 - 2 * (x * x + y * y);
  const ux = 2 * (x * y - w * z);
  const uy = 1 - 2 * (x * x + z * z);
  const uz = 2 * (y * z + w * x);
  const yaw = atan2(fx, fz);
  const c = cos(yaw);
  const s = sin(yaw);
  // The up axis in the heading frame (turned back by the yaw).
  const hx = ux * c - uz * s;
  const hz = ux * s + uz * c;
  out.yaw = yaw;
  out.pitch = atan2(-hz, uy);
  out.roll = atan2(-hx, uy);
}

/** How much a hip axis's torque turns the trunk about the matching world axis (pitch about −X,
 *  roll about +Z, yaw about +Y), per N·m, for a leg on the side `out` (+1 left, −1 right): the
 *  channel turns its child along the axis and the trunk the opposite way (personBody3d's axes). */
export function hipOnTrunk(axis: 'flexion' | 'abduction' | 'rotation', out: 1 | -1): 1 | -1 {
  if (axis === 'flexion') return -1;
  return axis === 'abduction' ? (-out as 1 | -1) : out;
}

/** One hip axis's torques, N·m: the trunk's torque `trunk` (about the world axis) comes first, so
 *  the swing hip gets what the stance hip's strength leaves; `stanceOn`, `swingOn` are hipOnTrunk's
 *  factors. Together they turn the trunk by `trunk` (clamped to the strength). */
export function splitHip(
  trunk: number,
  swingWanted: number,
  stanceOn: 1 | -1,
  swingOn: 1 | -1,
  limit: number,
): { stance: number; swing: number } {
  const wanted = clampTo(trunk, limit);
  // The swing hip's turn of the trunk, kept where the stance hip can make up the rest.
  const swingEffect = Math.max(wanted - limit, Math.min(wanted + limit, swingOn * clampTo(swingWanted, limit)));
  return { swing: swingOn * swingEffect, stance: stanceOn * (wanted - swingEffect) };
}

/** The swing thigh's targets in the world, rad: its pitch (sagittal) and its lean out to its own
 *  side (coronal), each moved by the trunk's offset from the stance foot and its velocity in the
 *  heading frame (x toward the left, z forward); `out` the swing leg's side (+1 left, −1 right). */
export function swingTargets(
  params: Person3dParams,
  k: 0 | 1,
  offset: { x: number; z: number },
  velocity: { x: number; z: number },
  out: 1 | -1,
): { pitch: number; lean: number } {
  const { sagittal, coronal } = params;
  const pitch = params.swingThigh[k] + sagittal.distance * offset.z + sagittal.velocity * velocity.z;
  // Toward the swing leg's side (out · x) the foot goes further out.
  const lean = params.swingLean + out * (coronal.distance * offset.x + coronal.velocity * velocity.x);
  return { pitch, lean };
}

/** The swing foot's share of the body's weight while both feet are down, 0..1: where the trunk
 *  lies between the two feet sideways in the heading frame (yaw's cosine `c` and sine `s`), as a
 *  body at rest shares its weight between two supports. */
export function swingLoadShare(
  trunk: readonly number[],
  stanceFoot: readonly number[],
  swingFoot: readonly number[],
  c: number,
  s: number,
): number {
  const sideways = (p: readonly number[]) => p[0]! * c - p[2]! * s;
  const span = sideways(swingFoot) - sideways(stanceFoot);
  if (Math.abs(span) < 1e-6) return 0.5;
  return Math.max(0, Math.min(1, (sideways(trunk) - sideways(stanceFoot)) / span));
}

/** The loads the stable PDs divide by, kg·m², from the body (src/core/joint-inertia.ts): a swinging
 *  leg's axes turn what hangs below them, a stance leg's the body above; the trunk turns about the
 *  hips (in roll as in pitch, as the body's trunk inertia is taken). */
const LOADS = (() => {
  const body = personBody3d();
  const loads = jointPitchLoads(body);
  const thigh = body.segments.find((s) => s.name === 'leftThigh')!.parts[0]!;
  const shin = body.segments.find((s) => s.name === 'leftShin')!.parts[0]!;
  const axial = (part: typeof thigh) =>
    part.shape.kind === 'capsule' ? capsuleInertia(part.mass, part.shape.radius, part.shape.length).axial : 0;
  const foot = body.segments.find((s) => s.name === 'leftFoot')!;
  const footMass = foot.parts.reduce((m, p) => m + p.mass, 0);
  const footCentreZ = foot.parts[0]!.offset[2];
  const footRoll = foot.parts.reduce((sum, p) => {
    const own = p.shape.kind === 'capsule' ? capsuleInertia(p.mass, p.shape.radius, p.shape.length).axial : 0;
    return sum + own + p.mass * (p.offset[0] ** 2 + p.offset[1] ** 2);
  }, 0);
  return {
    trunk: pitchInertiaAbout(body, body.root, jointCentre(body, 'leftHip')),
    swingHip: loads.leftHip!.child,
    // The leg about its own long axis: thigh and shin, and the foot ahead of it.
    swingHipRotation: axial(thigh) + axial(shin) + footMass * footCentreZ ** 2,
    swingKnee: loads.leftKnee!.child,
    stanceKnee: loads.leftKnee!.parent,
    swingAnkle: loads.leftAnkle!.child,
    stanceAnkle: loads.leftAnkle!.parent,
    // A foot in the air turns alone; one on the ground turns the leg above it (taken as the leg's
    // pitch about the ankle, not the whole body: a sole on one edge turns nearly as the light foot
    // does, and a PD that took the body above as its load kicked it, chattering between its caps).
    inversion: footRoll,
    stanceInversion:
      pitchInertiaAbout(body, 'leftShin', jointCentre(body, 'leftAnkle')) +
      pitchInertiaAbout(body, 'leftThigh', jointCentre(body, 'leftAnkle')),
  };
})();

const KNEE_RANGE = { low: -PERSON.kneeLimits.high, high: -PERSON.kneeLimits.low };
const within = (target: number, limits: { low: number; high: number }) =>
  Math.max(limits.low + TARGET_MARGIN, Math.min(limits.high - TARGET_MARGIN, target));

type Side = 'left' | 'right';
const SIDES: readonly Side[] = ['left', 'right'];
const OUT: Record<Side, 1 | -1> = { left: 1, right: -1 };

/** The angles read each step, with their rates by finite differences (no allocation per step). */
const ANGLE_NAMES = [
  'pitch',
  'roll',
  'yaw',
  'leftHipFlexion',
  'rightHipFlexion',
  'leftHipAbduction',
  'rightHipAbduction',
  'leftHipRotation',
  'rightHipRotation',
  'leftKnee',
  'rightKnee',
  'leftAnkleFlexion',
  'rightAnkleFlexion',
  'leftAnkleInversion',
  'rightAnkleInversion',
] as const;
type AngleName = (typeof ANGLE_NAMES)[number];

/** One side's names in the angles, the targets and the torques. */
function sideKeys<S extends Side>(side: S) {
  return {
    hipFlexion: `${side}HipFlexion` as const,
    hipAbduction: `${side}HipAbduction` as const,
    hipRotation: `${side}HipRotation` as const,
    knee: `${side}Knee` as const,
    ankleFlexion: `${side}AnkleFlexion` as const,
    ankleInversion: `${side}AnkleInversion` as const,
    pitch: `${side}Pitch` as const,
    lean: `${side}Lean` as const,
    ankle: `${side}Ankle` as const,
  };
}
/** Made once, so that no step builds a name. */
const KEYS = { left: sideKeys('left'), right: sideKeys('right') };
const HIP_CHANNELS = { flexion: 'hipFlexion', abduction: 'hipAbduction', rotation: 'hipRotation' } as const;

/**
 * The controller: call torquesAt once per physics step, in order, with the state at the step's start
 * (a spatial body's sample: it needs `pelvisRotation`); its torques are for joint mode, by the 3D
 * body's channels (leftHipFlexion, …). `setParams` swaps the parameters and keeps the stance, the
 * time into the half-cycle, the previous angles and the targets under way.
 */
export function createPerson3dController(
  params: Person3dParams,
): WalkerController & { readonly phase: StancePhase; setParams(next: Person3dParams): void } {
  const torques: Record<string, number> = {};
  for (const side of SIDES)
    for (const axis of ['HipFlexion', 'HipAbduction', 'HipRotation', 'Knee', 'AnkleFlexion', 'AnkleInversion'])
      torques[`${side}${axis}`] = 0;
  const stanceSwitch = createStanceSwitch(params.earlyDuration);
  const phase = stanceSwitch.phase;
  const { hip: hipLimit, knee: kneeLimit, ankle: ankleLimit } = PERSON.torqueLimits;
  const angles = {} as Record<AngleName, number>;
  const last = {} as Record<AngleName, number>;
  const rates = {} as Record<AngleName, number>;
  for (const name of ANGLE_NAMES) {
    angles[name] = 0;
    last[name] = 0;
    rates[name] = 0;
  }
  const trunk = { pitch: 0, roll: 0, yaw: 0 };
  // The targets as they move through the lag (rad); set from the pose at the first step.
  const targets = {
    leftPitch: 0,
    rightPitch: 0,
    leftLean: 0,
    rightLean: 0,
    leftKnee: 0,
    rightKnee: 0,
    leftAnkle: 0,
    rightAnkle: 0,
  };
  let lastStance: Side | null = null;
  let lastT: number | null = null;
  const offset = { x: 0, z: 0 };
  const velocity = { x: 0, z: 0 };

  /** The thigh's pitch and lean out to its side in the world (small angles: trunk plus hip). */
  const thighPitch = (side: Side) => angles.pitch + angles[KEYS[side].hipFlexion];
  const thighLean = (side: Side) => OUT[side] * angles.roll + angles[KEYS[side].hipAbduction];

  return {
    phase,
    setParams(next: Person3dParams): void {
      params = next;
      stanceSwitch.setEarlyDuration(next.earlyDuration);
    },
    torquesAt(t: number, state?: TraceSample): SegmentTorques {
      const result = torques as unknown as SegmentTorques;
      const rotation = state?.pelvisRotation;
      if (!state || !rotation) return result;
      const dt = lastT === null ? 0 : t - lastT;
      lastT = t;
      trunkAngles(rotation, trunk);
      const j = state.joints as unknown as Record<string, number>;
      for (const name of ANGLE_NAMES) {
        const value = name === 'pitch' || name === 'roll' || name === 'yaw' ? trunk[name] : j[name]!;
        rates[name] = rate(value, last[name], dt);
        last[name] = value;
        angles[name] = value;
      }
      const k = stanceSwitch.update(dt, state);
      const stance: Side = phase.stance;
      const swing: Side = stance === 'left' ? 'right' : 'left';
      if (lastStance === null) {
        for (const side of SIDES) {
          targets[KEYS[side].pitch] = thighPitch(side);
          targets[KEYS[side].lean] = thighLean(side);
          targets[KEYS[side].knee] = angles[KEYS[side].knee];
          targets[KEYS[side].ankle] = angles[KEYS[side].ankleFlexion];
        }
      } else if (lastStance !== stance) {
        // A leg that has just begun to swing aims from where its thigh is.
        targets[KEYS[swing].pitch] = thighPitch(swing);
        targets[KEYS[swing].lean] = thighLean(swing);
      }
      lastStance = stance;
      const follow = dt / (ACTIVATION_TIME + dt);
      const ease = (name: keyof typeof targets, target: number) => {
        targets[name] += follow * (target - targets[name]);
        return targets[name];
      };

      // The trunk's offset from the stance foot and its velocity, in the heading frame.
      const foot = stance === 'left' ? state.leftFoot : state.rightFoot;
      const c = cos(trunk.yaw);
      const s = sin(trunk.yaw);
      const dx = state.pelvis[0] - foot[0];
      const dz = state.pelvis[2] - foot[2];
      offset.x = dx * c - dz * s;
      offset.z = dx * s + dz * c;
      const [vx, , vz] = state.pelvisVelocity;
      velocity.x = vx * c - vz * s;
      velocity.z = vx * s + vz * c;

      const L = LOADS;
      // The trunk's PDs in the world: pitch (about −X), roll about +Z toward 0, yaw toward the heading.
      const trunkPitch = stablePd(
        params.trunkPitch.kp,
        params.trunkPitch.kd,
        params.trunkTarget - trunk.pitch,
        rates.pitch,
        dt,
        L.trunk,
      );
      const trunkRoll = stablePd(params.trunkRoll.kp, params.trunkRoll.kd, -trunk.roll, rates.roll, dt, L.trunk);
      // Its load the stance leg's about its own axis, not the trunk's: a foot on few contact points
      // spins under it, and the smaller load keeps the PD stable either way (docs/MODEL.md §8).
      const trunkYaw = stablePd(params.trunkYaw.kp, params.trunkYaw.kd, -trunk.yaw, rates.yaw, dt, L.swingHipRotation);

      // The swing hip: its thigh's targets in the world, less the trunk's angles, as hip angles.
      const wanted = swingTargets(params, k, offset, velocity, OUT[swing]);
      const pitchTarget = ease(KEYS[swing].pitch, wanted.pitch);
      const leanTarget = ease(KEYS[swing].lean, wanted.lean);
      const hipPd = (target: number, name: AngleName, load: number) =>
        stablePd(params.hip.kp, params.hip.kd, target - angles[name], rates[name], dt, load);
      const flexionWanted = hipPd(pitchTarget - angles.pitch, KEYS[swing].hipFlexion, L.swingHip);
      const abductionWanted = hipPd(leanTarget - OUT[swing] * angles.roll, KEYS[swing].hipAbduction, L.swingHip);
      // The swing foot turned to the heading in the world, so that it lands pointing where the
      // walk goes and the trunk can be turned against it: the thigh's yaw is the trunk's less
      // out · rotation.
      const rotationTarget = within(OUT[swing] * trunk.yaw, PERSON_3D.hipRotation);
      const rotationWanted = hipPd(rotationTarget, KEYS[swing].hipRotation, L.swingHipRotation);
      // While the swing foot is still down, its hip bears its share of the trunk's torque
      // (SIMBICON's split by the feet's vertical loads, the loads estimated from where the trunk
      // lies between the feet sideways) instead of tracking its targets: else the stance hip turns
      // a leg that carries little weight, and the leg moves rather than the trunk; its knee lifts it.
      const swingFoot = swing === 'left' ? state.leftFoot : state.rightFoot;
      const swingDown = (swing === 'left' ? state.leftFootClearance : state.rightFootClearance) < FOOT_CONTACT.touchDownClearance;
      const swingShare = swingDown ? swingLoadShare(state.pelvis, foot, swingFoot, c, s) : 0;
      const split = (axis: 'flexion' | 'abduction' | 'rotation', trunkTorque: number, swingPd: number) => {
        const swingOn = hipOnTrunk(axis, OUT[swing]);
        const swingWanted = swingDown ? swingOn * swingShare * trunkTorque : swingPd;
        const hips = splitHip(trunkTorque, swingWanted, hipOnTrunk(axis, OUT[stance]), swingOn, hipLimit);
        const channel = HIP_CHANNELS[axis];
        torques[KEYS[stance][channel]] = hips.stance;
        torques[KEYS[swing][channel]] = hips.swing;
      };
      split('flexion', trunkPitch, flexionWanted);
      split('abduction', trunkRoll, abductionWanted);
      split('rotation', trunkYaw, rotationWanted);

      for (const side of SIDES) {
        const inStance = side === stance;
        const kneeTarget = ease(KEYS[side].knee, within(inStance ? params.stanceKnee : params.swingKnee[k], KNEE_RANGE));
        torques[KEYS[side].knee] = clampTo(
          stablePd(
            params.knee.kp,
            params.knee.kd,
            kneeTarget - angles[KEYS[side].knee],
            rates[KEYS[side].knee],
            dt,
            inStance ? L.stanceKnee : L.swingKnee,
          ),
          kneeLimit,
        );
        const ankleTarget = ease(
          KEYS[side].ankle,
          within(inStance ? params.stanceAnkle[k] : params.swingAnkle, PERSON.ankleLimits),
        );
        torques[KEYS[side].ankleFlexion] = clampTo(
          stablePd(
            params.ankle.kp,
            params.ankle.kd,
            ankleTarget - angles[KEYS[side].ankleFlexion],
            rates[KEYS[side].ankleFlexion],
            dt,
            inStance ? L.stanceAnkle : L.swingAnkle,
          ),
          ankleLimit,
        );
        // The swing sole flat in the world (inverted by as much as the leg leans out), to land flat;
        // the stance ankle holds the leg square on its foot, whose width then resists the body's
        // sway sideways (with the sole kept flat, nothing held the hips' and ankles' parallelogram
        // in double support: the body swayed over and fell within 1 s).
        const down = (side === 'left' ? state.leftFootClearance : state.rightFootClearance) < FOOT_CONTACT.touchDownClearance;
        const inversionTarget = inStance ? 0 : within(thighLean(side), PERSON_3D.ankleInversion);
        torques[KEYS[side].ankleInversion] = clampTo(
          stablePd(
            params.inversion.kp,
            params.inversion.kd,
            inversionTarget - angles[KEYS[side].ankleInversion],
            rates[KEYS[side].ankleInversion],
            dt,
            inStance && down ? L.stanceInversion : L.inversion,
          ),
          ankleLimit,
        );
      }
      return result;
    },
  };
}
