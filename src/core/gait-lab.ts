// The gait lab: a walk judged as a biomechanist would, from its trace (docs/MODEL.md §12.1). Every
// figure is read from each step's contacts, joint angles and torques: duty factor, double support,
// flight, cadence, step length, speed, the centre of pressure's travel, heel or toe first, the
// torques' smoothness and time at their caps, the cost of transport, and each joint's angle over the
// normalised gait cycle against a published adult curve. Pure: data in, figures out.
import { CONTACT_POINTS, FLIGHT_TOLERANCE, GRAVITY } from './constants.ts';
import { legLengthOf, type BodyDescription } from './body.ts';
import type { FootContact, TraceSample, Vec3 } from './types.ts';

/** What the lab reads of one leg: its joints' names in the trace's `joints` and `torques`. */
export interface LegNames {
  hip: string;
  knee: string;
  /** Absent for a body whose ankle is rigid (the thesis's). */
  ankle?: string;
}

/** A joint's actuator: the trace's torque channel and the joint angle it drives (power τ·dθ/dt). */
export interface ActuatedJoint {
  channel: string;
  joint: string;
  /** The largest torque the channel may give, N·m (for the time at the cap). */
  cap: number;
}

export interface GaitLabInput {
  samples: readonly TraceSample[];
  /** Total mass, kg, and leg length (the hip's height at the start pose), m. */
  mass: number;
  legLength: number;
  legs: { left: LegNames; right: LegNames };
  actuators: readonly ActuatedJoint[];
  /** Each limited joint's limits, rad (for the time at a limit). */
  limits: Readonly<Record<string, { low: number; high: number }>>;
  /** Per sample, each foot's ankle (left, right), m: for heel or toe first. Absent: not read. */
  ankles?: readonly (readonly [Vec3, Vec3])[];
  /** The part of the walk read, s: from `from` (the start's transient left out) to its end. */
  from?: number;
}

/** A joint's mean angle over the normalised gait cycle (0, 2, …, 100 %), degrees, in the
 *  clinical sense: hip flexion, knee flexion, ankle dorsiflexion positive. */
export type CycleCurve = number[];

export interface GaitLabReport {
  /** The span of the walk read, s. */
  from: number;
  to: number;
  /** Touch-downs in the span read, both feet; strides (left touch-down to the next) measured. */
  steps: number;
  strides: number;
  /** Pelvis travel along +Z over the span read, m, and its mean speed, m/s. */
  distance: number;
  speed: number;
  /** Touch-downs per second and step length, m and leg lengths, from the first touch-down in the
   *  span read to the last: (touch-downs − 1) over the time and over the pelvis's travel between them. */
  cadence: number;
  stepLength: number;
  stepLengthLegs: number;
  /** Each foot's stance time over its stride time, both feet's mean. */
  dutyFactor: number;
  /** Share of the span read with both feet down, with neither down, and the longest such flight, s. */
  doubleSupport: number;
  flight: number;
  longestFlight: number;
  /** Strides with some double support, and with a flight longer than FLIGHT_TOLERANCE. */
  stridesWithDoubleSupport: number;
  stridesWithFlight: number;
  /** The centre of pressure's travel along the walk over one stance (mean of stances), m. */
  copTravel: number;
  /** Share of touch-downs whose first contact is behind the ankle; null without ankles. */
  heelFirst: number | null;
  /** The stance knee's flexion at mid-stance (mean over stances) and the swing knee's peak, degrees. */
  midStanceKnee: number;
  swingKneePeak: number;
  /** RMS change of each actuator's torque from one step to the next, N·m (all actuators' RMS), and
   *  the largest share of the time any actuator spends at its cap. */
  torqueChangeRms: number;
  timeAtTorqueCap: number;
  /** The largest share of the time any limited joint spends within LIMIT_TOLERANCE of a limit. */
  timeAtJointLimit: number;
  /** Positive joint work over m·g·distance. */
  costOfTransport: number;
  /** Mean curves over the left leg's strides, degrees (null where the body has no such joint). */
  curves: { hip: CycleCurve | null; knee: CycleCurve | null; ankle: CycleCurve | null };
}

/** A joint this close to a limit, rad, is at it (chosen). */
export const LIMIT_TOLERANCE = 0.01;
/** The gait cycle's points: 0, 2, …, 100 %. */
export const CYCLE_POINTS = 51;

const DEG = 180 / Math.PI;

function inContact(contact: FootContact | undefined): boolean {
  return contact?.inContact === true;
}

/** A foot's touch-down sample indices: contact after at least CONTACT_POINTS.minAirTime without
 *  one (shorter gaps are bounces, as the gait diagnostics read them). */
export function touchDowns(samples: readonly TraceSample[], side: 'left' | 'right'): number[] {
  const key = side === 'left' ? 'leftContact' : 'rightContact';
  const indices: number[] = [];
  let airSince: number | null = null;
  let down = inContact(samples[0]?.[key]);
  for (let i = 1; i < samples.length; i++) {
    const now = inContact(samples[i]![key]);
    if (!now && down) airSince = samples[i]!.t;
    if (now && !down && airSince !== null && samples[i]!.t - airSince >= CONTACT_POINTS.minAirTime) indices.push(i);
    down = now;
  }
  return indices;
}

/** Pearson's correlation of two curves of one length; NaN when either is constant. */
export function correlation(a: readonly number[], b: readonly number[]): number {
  const n = Math.min(a.length, b.length);
  const mean = (x: readonly number[]) => x.slice(0, n).reduce((s, v) => s + v, 0) / n;
  const ma = mean(a);
  const mb = mean(b);
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < n; i++) {
    ab += (a[i]! - ma) * (b[i]! - mb);
    aa += (a[i]! - ma) ** 2;
    bb += (b[i]! - mb) ** 2;
  }
  return ab / Math.sqrt(aa * bb);
}

/** `values` (one per sample of [start, end)) resampled at CYCLE_POINTS even points of the cycle. */
function resampled(values: readonly number[]): number[] {
  const last = values.length - 1;
  return Array.from({ length: CYCLE_POINTS }, (_, k) => {
    const x = (k / (CYCLE_POINTS - 1)) * last;
    const i = Math.min(last - 1, Math.floor(x));
    const f = x - i;
    return values[i]! * (1 - f) + values[i + 1]! * f;
  });
}

function meanCurve(curves: readonly number[][]): number[] | null {
  if (curves.length === 0) return null;
  return Array.from({ length: CYCLE_POINTS }, (_, k) => curves.reduce((s, c) => s + c[k]!, 0) / curves.length);
}

const angleOf = (sample: TraceSample, name: string): number => (sample.joints as unknown as Record<string, number>)[name]!;
const torqueOf = (sample: TraceSample, name: string): number => (sample.torques as unknown as Record<string, number>)[name]!;

/** The lab's figures for one walk; see GaitLabReport for what each means. */
export function gaitLab(input: GaitLabInput): GaitLabReport {
  const all = input.samples;
  const from = input.from ?? 3;
  const first = Math.max(
    1,
    all.findIndex((s) => s.t >= from),
  );
  const samples = all.slice(first);
  const offset = first;
  const n = samples.length;
  const t0 = samples[0]?.t ?? 0;
  const t1 = samples[n - 1]?.t ?? 0;
  const span = Math.max(t1 - t0, Number.EPSILON);
  const dtOf = (i: number) => all[offset + i]!.t - all[offset + i - 1]!.t;

  const left = touchDowns(all, 'left').filter((i) => i >= offset);
  const right = touchDowns(all, 'right').filter((i) => i >= offset);
  const steps = left.length + right.length;
  const distance = samples.length > 0 ? samples[n - 1]!.pelvis[2] - samples[0]!.pelvis[2] : 0;

  // Time fractions, from the raw contacts of every step.
  let both = 0;
  let neither = 0;
  let flightRun = 0;
  let longestFlight = 0;
  const stanceTime = [0, 0];
  for (let i = 0; i < n; i++) {
    const s = samples[i]!;
    const dt = dtOf(i);
    const l = inContact(s.leftContact);
    const r = inContact(s.rightContact);
    if (l) stanceTime[0]! += dt;
    if (r) stanceTime[1]! += dt;
    if (l && r) both += dt;
    if (!l && !r) {
      neither += dt;
      flightRun += dt;
      longestFlight = Math.max(longestFlight, flightRun);
    } else flightRun = 0;
  }

  // Strides: left touch-down to the next.
  let stridesWithDoubleSupport = 0;
  let stridesWithFlight = 0;
  const hipCurves: number[][] = [];
  const kneeCurves: number[][] = [];
  const ankleCurves: number[][] = [];
  const names = input.legs.left;
  for (let k = 0; k + 1 < left.length; k++) {
    const [start, end] = [left[k]!, left[k + 1]!];
    let doubleSupport = false;
    let run = 0;
    let flight = false;
    const hip: number[] = [];
    const knee: number[] = [];
    const ankle: number[] = [];
    for (let i = start; i <= end; i++) {
      const s = all[i]!;
      const l = inContact(s.leftContact);
      const r = inContact(s.rightContact);
      if (l && r) doubleSupport = true;
      run = !l && !r ? run + (s.t - all[i - 1]!.t) : 0;
      if (run > FLIGHT_TOLERANCE) flight = true;
      hip.push(angleOf(s, names.hip) * DEG);
      knee.push(-angleOf(s, names.knee) * DEG);
      if (names.ankle) ankle.push(angleOf(s, names.ankle) * DEG);
    }
    if (doubleSupport) stridesWithDoubleSupport++;
    if (flight) stridesWithFlight++;
    hipCurves.push(resampled(hip));
    kneeCurves.push(resampled(knee));
    if (names.ankle) ankleCurves.push(resampled(ankle));
  }
  const strides = Math.max(0, left.length - 1);

  // Stances: centre of pressure's travel, mid-stance knee, heel or toe first.
  const copTravels: number[] = [];
  const midKnees: number[] = [];
  let heel = 0;
  let touches = 0;
  const swingPeaks: number[] = [];
  for (const [side, downs] of [
    ['left', left],
    ['right', right],
  ] as const) {
    const key = side === 'left' ? 'leftContact' : 'rightContact';
    const kneeName = input.legs[side].knee;
    for (const start of downs) {
      let end = start;
      let low = Infinity;
      let high = -Infinity;
      while (end < all.length && inContact(all[end]![key])) {
        const z = all[end]![key]!.point[2];
        low = Math.min(low, z);
        high = Math.max(high, z);
        end++;
      }
      if (end >= all.length) continue;
      copTravels.push(high - low);
      midKnees.push(-angleOf(all[Math.floor((start + end) / 2)]!, kneeName) * DEG);
      if (input.ankles) {
        touches++;
        const ankle = input.ankles[start]![side === 'left' ? 0 : 1];
        if (all[start]![key]!.point[2] < ankle[2]) heel++;
      }
      // The swing after this stance, to the foot's next touch-down.
      const next = downs.find((d) => d > end);
      if (next !== undefined) {
        let peak = -Infinity;
        for (let i = end; i < next; i++) peak = Math.max(peak, -angleOf(all[i]!, kneeName) * DEG);
        swingPeaks.push(peak);
      }
    }
  }

  // Torques: smoothness, time at the caps, positive work.
  let changeSquares = 0;
  let changes = 0;
  let work = 0;
  let timeAtCap = 0;
  for (const actuator of input.actuators) {
    let atCap = 0;
    for (let i = 0; i < n; i++) {
      const s = samples[i]!;
      const before = all[offset + i - 1]!;
      const torque = torqueOf(s, actuator.channel);
      const change = torque - torqueOf(before, actuator.channel);
      changeSquares += change * change;
      changes++;
      const power = torque * (angleOf(s, actuator.joint) - angleOf(before, actuator.joint));
      if (power > 0) work += power;
      if (Math.abs(torque) >= actuator.cap * (1 - 1e-9)) atCap += dtOf(i);
    }
    timeAtCap = Math.max(timeAtCap, atCap / span);
  }
  let timeAtLimit = 0;
  for (const [joint, { low, high }] of Object.entries(input.limits)) {
    let at = 0;
    for (let i = 0; i < n; i++) {
      const angle = angleOf(samples[i]!, joint);
      if (angle <= low + LIMIT_TOLERANCE || angle >= high - LIMIT_TOLERANCE) at += dtOf(i);
    }
    timeAtLimit = Math.max(timeAtLimit, at / span);
  }

  const mean = (x: readonly number[]) => (x.length === 0 ? Number.NaN : x.reduce((s, v) => s + v, 0) / x.length);
  const events = [...left, ...right].sort((a, b) => a - b);
  const [firstStep, lastStep] = [all[events[0] ?? 0]!, all[events.at(-1) ?? 0]!];
  const stepTime = lastStep.t - firstStep.t;
  const cadence = events.length > 1 ? (events.length - 1) / stepTime : 0;
  const stepLength = events.length > 1 ? Math.abs(lastStep.pelvis[2] - firstStep.pelvis[2]) / (events.length - 1) : 0;
  return {
    from: t0,
    to: t1,
    steps,
    strides,
    distance,
    speed: distance / span,
    cadence,
    stepLength,
    stepLengthLegs: stepLength / input.legLength,
    dutyFactor: (stanceTime[0]! + stanceTime[1]!) / (2 * span),
    doubleSupport: both / span,
    flight: neither / span,
    longestFlight,
    stridesWithDoubleSupport,
    stridesWithFlight,
    copTravel: mean(copTravels),
    heelFirst: input.ankles && touches > 0 ? heel / touches : null,
    midStanceKnee: mean(midKnees),
    swingKneePeak: mean(swingPeaks),
    torqueChangeRms: changes > 0 ? Math.sqrt(changeSquares / changes) : 0,
    timeAtTorqueCap: timeAtCap,
    timeAtJointLimit: timeAtLimit,
    costOfTransport: Math.abs(distance) > 0 ? work / (input.mass * GRAVITY * Math.abs(distance)) : Number.NaN,
    curves: { hip: meanCurve(hipCurves), knee: meanCurve(kneeCurves), ankle: names.ankle ? meanCurve(ankleCurves) : null },
  };
}

/** The lab's input for a walk of `body` (src/core/body.ts), from its recorded trace: the mass from
 *  its parts, the leg length from its left hip's height at the start pose, each actuated axis with
 *  its cap (Infinity where the controller caps nothing), its limits, and the ankles the trace keeps. */
export function gaitLabInput(
  body: BodyDescription,
  samples: readonly TraceSample[],
  caps: Readonly<Record<string, number>> = {},
): GaitLabInput {
  const mass = body.segments.reduce((total, s) => total + s.parts.reduce((m, p) => m + p.mass, 0), 0);
  const legLength = legLengthOf(body);
  const actuators = body.joints.flatMap((joint) =>
    joint.axes.flatMap((axis) =>
      axis.actuator === null ? [] : [{ channel: axis.actuator, joint: joint.name, cap: caps[axis.actuator] ?? Infinity }],
    ),
  );
  const limits: Record<string, { low: number; high: number }> = {};
  for (const joint of body.joints) if (joint.axes[0]?.limits) limits[joint.name] = joint.axes[0].limits;
  const hasAnkles = body.joints.some((j) => j.name === 'leftAnkle');
  const ankles = samples.every((s) => s.leftAnklePosition && s.rightAnklePosition)
    ? samples.map((s) => [s.leftAnklePosition!, s.rightAnklePosition!] as const)
    : undefined;
  return {
    samples,
    mass,
    legLength,
    legs: {
      left: { hip: 'leftHip', knee: 'leftKnee', ...(hasAnkles ? { ankle: 'leftAnkle' } : {}) },
      right: { hip: 'rightHip', knee: 'rightKnee', ...(hasAnkles ? { ankle: 'rightAnkle' } : {}) },
    },
    actuators,
    limits,
    ...(ankles ? { ankles } : {}),
  };
}
