// Gait diagnostics beside the fitness (docs/MODEL.md §6, beyond the thesis): distance, speed, steps, falls.
// They tell a walk from a slide or a fall, which F alone does not (docs/MODEL.md §12).

import { CONTACT_POINTS, FALL_HEIGHT_FRACTION, FLIGHT_TOLERANCE, FOOT_CONTACT } from './constants.ts';
import { gaitSlip, sampleIsFinite } from './fitness.ts';
import { atan2, hypot } from './math.ts';
import type { ContactMode } from './settings.ts';
import type { FootContact, GaitDiagnostics, TraceReference, TraceSample } from './types.ts';

type Foot = 'left' | 'right';

/**
 * Diagnostics of one evaluation, fed one sample per physics step (no allocation per sample).
 * Each foot starts in contact. By its height (always, for stanceSlip; for the touch-downs with
 * contact "height"), it lifts off when its clearance rises above FOOT_CONTACT.liftOffClearance and
 * touches down when it falls below FOOT_CONTACT.touchDownClearance. With contact "manifold" the
 * touch-downs, airborne and flight fractions read the samples' manifold contacts instead (a foot
 * is down while it has a contact point; it touches down when it comes back after
 * CONTACT_POINTS.minAirTime without one), and the contact-point slip is integrated.
 * Strides run from a left touch-down to the next (both touch-down samples in it, as the gait lab
 * reads them); each notes whether both feet were down at some sample, and whether both were off
 * for longer than FLIGHT_TOLERANCE at a stretch, by the same contact as the flight fraction.
 * Non-finite samples set `nonFinite` and count in `samples` but are otherwise ignored.
 */
export class GaitAccumulator {
  private readonly startHeight: number;
  private readonly fallHeight: number;
  private startZ: number | undefined;
  private lastZ = 0;
  private lastT = 0;
  private sampleCount = 0;
  private finiteSampleCount = 0;
  private airborneSampleCount = 0;
  private leftInContact = true;
  private rightInContact = true;
  private leftTouchdowns = 0;
  private rightTouchdowns = 0;
  private alternatingSteps = 0;
  private lastTouchdownFoot: Foot | null = null;
  private fallTime: number | null = null;
  private minPelvisHeight = Infinity;
  private nonFinite = false;
  private flightSampleCount = 0;
  private stanceSlip = 0;
  private readonly leftLast = { x: 0, z: 0, contact: false };
  private readonly rightLast = { x: 0, z: 0, contact: false };
  private readonly manifold: boolean;
  /** With contact "manifold": each foot's time out of contact so far, s, and its slip, m. */
  private leftAir = 0;
  private rightAir = 0;
  private leftContactSlip = 0;
  private rightContactSlip = 0;
  /** Strides: whether one is open (a left touch-down seen), this sample's left touch-down, and the
   *  open stride's double support and flight so far. */
  private strideOpen = false;
  private leftTouchdownNow = false;
  private strideDoubleSupport = false;
  private strideFlight = false;
  private strides = 0;
  private stridesWithDoubleSupport = 0;
  private stridesWithFlight = 0;
  private flightRun = 0;
  private longestFlight = 0;
  /** A spatial body's (samples with pelvisRotation): the pelvis's sideways start and end, m, and the
   *  root's largest tilt from upright, rad. */
  private spatial = false;
  private startX = 0;
  private lastX = 0;
  private largestTilt = 0;

  /** The distance counts from ref.pelvisStartZ, or from the first sample's pelvis z when it is absent. */
  constructor(ref: TraceReference, contact: ContactMode = 'height') {
    this.manifold = contact === 'manifold';
    this.startHeight = ref.pelvisHeight;
    this.fallHeight = FALL_HEIGHT_FRACTION * ref.pelvisHeight;
    this.startZ = ref.pelvisStartZ;
  }

  /** `finite`: whether sampleIsFinite(sample), when the caller has checked it already. */
  add(sample: TraceSample, finite = sampleIsFinite(sample)): void {
    this.sampleCount++;
    if (!finite) {
      this.nonFinite = true;
      return;
    }
    this.finiteSampleCount++;
    const dt = sample.t - this.lastT;
    const pelvisY = sample.pelvisHeight;
    const pelvisZ = sample.pelvis[2];
    this.startZ ??= pelvisZ;
    this.lastZ = pelvisZ;
    this.lastT = sample.t;
    if (pelvisY < this.minPelvisHeight) this.minPelvisHeight = pelvisY;
    if (this.fallTime === null && pelvisY < this.fallHeight) this.fallTime = sample.t;
    if (sample.pelvisRotation) this.addSpatial(sample, sample.pelvisRotation);

    // Left before right: when both touch down in one step, the order between them is a convention.
    const left = sample.leftFootClearance;
    if (this.leftInContact) {
      if (left > FOOT_CONTACT.liftOffClearance) this.leftInContact = false;
    } else if (left < FOOT_CONTACT.touchDownClearance) {
      this.leftInContact = true;
      if (!this.manifold) this.touchdown('left');
    }
    const right = sample.rightFootClearance;
    if (this.rightInContact) {
      if (right > FOOT_CONTACT.liftOffClearance) this.rightInContact = false;
    } else if (right < FOOT_CONTACT.touchDownClearance) {
      this.rightInContact = true;
      if (!this.manifold) this.touchdown('right');
    }
    let leftDown = this.leftInContact;
    let rightDown = this.rightInContact;
    if (this.manifold) {
      leftDown = this.manifoldContact('left', sample.leftContact, dt);
      rightDown = this.manifoldContact('right', sample.rightContact, dt);
    }
    if (!leftDown || !rightDown) this.airborneSampleCount++;
    if (!leftDown && !rightDown) this.flightSampleCount++;
    this.phases(leftDown, rightDown, dt);
    this.slip(sample.leftFoot, this.leftInContact, this.leftLast);
    this.slip(sample.rightFoot, this.rightInContact, this.rightLast);
  }

  /** Follows the strides' double support and flight through one sample (its contacts, its dt). */
  private phases(leftDown: boolean, rightDown: boolean, dt: number): void {
    const both = leftDown && rightDown;
    this.flightRun = !leftDown && !rightDown ? this.flightRun + dt : 0;
    if (this.flightRun > this.longestFlight) this.longestFlight = this.flightRun;
    if (both) this.strideDoubleSupport = true;
    if (this.flightRun > FLIGHT_TOLERANCE) this.strideFlight = true;
    if (!this.leftTouchdownNow) return;
    // The touch-down's sample ends one stride and begins the next.
    this.leftTouchdownNow = false;
    if (this.strideOpen) {
      this.strides++;
      if (this.strideDoubleSupport) this.stridesWithDoubleSupport++;
      if (this.strideFlight) this.stridesWithFlight++;
    }
    this.strideOpen = true;
    this.strideDoubleSupport = both;
    this.strideFlight = false;
  }

  /** Adds the horizontal travel of a foot that stays in contact (sliding rather than stepping). */
  private slip(foot: readonly number[], inContact: boolean, last: { x: number; z: number; contact: boolean }): void {
    const x = foot[0]!;
    const z = foot[2]!;
    if (inContact && last.contact) this.stanceSlip += hypot(x - last.x, z - last.z);
    last.x = x;
    last.z = z;
    last.contact = inContact;
  }

  /** Follows a foot's manifold contact over dt s: a touch-down when it comes back after at least
   *  CONTACT_POINTS.minAirTime out of contact; adds its slip. */
  private manifoldContact(foot: Foot, contact: FootContact | undefined, dt: number): boolean {
    if (!contact) throw new Error('contact "manifold" needs samples with leftContact and rightContact');
    const air = foot === 'left' ? this.leftAir : this.rightAir;
    // The tolerance keeps an air time of exactly minAirTime (a whole number of steps) in.
    if (contact.inContact && air >= CONTACT_POINTS.minAirTime - 1e-9) this.touchdown(foot);
    const airNow = contact.inContact ? 0 : air + dt;
    // A non-finite speed is flagged, not added: the slip (and the gait term) stay finite.
    const finite = Number.isFinite(contact.slipSpeed);
    if (!finite) this.nonFinite = true;
    const slip = finite ? contact.slipSpeed * dt : 0;
    if (foot === 'left') {
      this.leftAir = airNow;
      this.leftContactSlip += slip;
    } else {
      this.rightAir = airNow;
      this.rightContactSlip += slip;
    }
    return contact.inContact;
  }

  private touchdown(foot: Foot): void {
    if (foot === 'left') {
      this.leftTouchdowns++;
      this.leftTouchdownNow = true;
    } else this.rightTouchdowns++;
    this.countTouchdown(foot);
  }

  private countTouchdown(foot: Foot): void {
    if (this.lastTouchdownFoot !== null && this.lastTouchdownFoot !== foot) this.alternatingSteps++;
    this.lastTouchdownFoot = foot;
  }

  /** Sideways drift and tilt of a spatial body: the root's up axis from the world's, by its rotation. */
  private addSpatial(sample: TraceSample, q: readonly number[]): void {
    if (!this.spatial) {
      this.spatial = true;
      this.startX = sample.pelvis[0];
    }
    this.lastX = sample.pelvis[0];
    const [x, y, z, w] = q as [number, number, number, number];
    // The root's up axis (its rotated +Y) against the world's.
    const tilt = atan2(hypot(2 * (x * y - w * z), 2 * (y * z + w * x)), 1 - 2 * (x * x + z * z));
    if (tilt > this.largestTilt) this.largestTilt = tilt;
  }

  /** The simulation produced a non-finite number somewhere the trace does not show. */
  markNonFinite(): void {
    this.nonFinite = true;
  }

  result(): GaitDiagnostics {
    const distance = this.startZ === undefined ? 0 : this.lastZ - this.startZ;
    const duration = this.lastT;
    const contactSlip = this.manifold
      ? {
          leftContactSlip: this.leftContactSlip,
          rightContactSlip: this.rightContactSlip,
          contactSlip: this.leftContactSlip + this.rightContactSlip,
        }
      : {};
    return {
      distance,
      meanSpeed: duration > 0 ? distance / duration : 0,
      steps: this.leftTouchdowns + this.rightTouchdowns,
      leftTouchdowns: this.leftTouchdowns,
      rightTouchdowns: this.rightTouchdowns,
      alternatingSteps: this.alternatingSteps,
      airborneFootFraction: this.finiteSampleCount > 0 ? this.airborneSampleCount / this.finiteSampleCount : 0,
      flightFraction: this.finiteSampleCount > 0 ? this.flightSampleCount / this.finiteSampleCount : 0,
      stanceSlip: this.stanceSlip,
      strides: this.strides,
      stridesWithDoubleSupport: this.stridesWithDoubleSupport,
      stridesWithFlight: this.stridesWithFlight,
      longestFlight: this.longestFlight,
      fallTime: this.fallTime,
      // With no finite sample, the start pose is all there is.
      minPelvisHeight: this.finiteSampleCount > 0 ? this.minPelvisHeight : this.startHeight,
      duration,
      samples: this.sampleCount,
      nonFinite: this.nonFinite,
      ...contactSlip,
      ...(this.spatial ? { lateralDrift: this.lastX - this.startX, largestTilt: this.largestTilt } : {}),
    };
  }
}

/** The diagnostics of no evaluation (a genome that could not be evaluated): every measure 0, no fall. */
export function emptyGaitDiagnostics(): GaitDiagnostics {
  return {
    distance: 0,
    meanSpeed: 0,
    steps: 0,
    leftTouchdowns: 0,
    rightTouchdowns: 0,
    alternatingSteps: 0,
    airborneFootFraction: 0,
    flightFraction: 0,
    stanceSlip: 0,
    strides: 0,
    stridesWithDoubleSupport: 0,
    stridesWithFlight: 0,
    longestFlight: 0,
    fallTime: null,
    minPelvisHeight: 0,
    duration: 0,
    samples: 0,
    nonFinite: false,
  };
}

/** The diagnostics of a recorded trace; identical to streaming the same samples. */
export function gaitFromTrace(
  trace: readonly TraceSample[],
  ref: TraceReference,
  contact: ContactMode = 'height',
): GaitDiagnostics {
  const accumulator = new GaitAccumulator(ref, contact);
  for (const sample of trace) accumulator.add(sample);
  return accumulator.result();
}

/** What kind of motion an evaluation was (classifyGait; docs/MODEL.md §6). */
export type GaitClass =
  | 'walking'
  | 'walk-run'
  | 'running'
  | 'stepping'
  | 'backwards'
  | 'sliding'
  | 'shuffling'
  | 'hopping'
  | 'kneeling'
  | 'standing'
  | 'fallen';

/** Each class in the page's words. */
export const GAIT_WORDS: Readonly<Record<GaitClass, string>> = {
  walking: 'walking',
  'walk-run': 'between walking and running',
  running: 'running',
  stepping: 'stepping (phases not measured)',
  backwards: 'backwards',
  sliding: 'sliding',
  shuffling: 'shuffling',
  hopping: 'hopping',
  kneeling: 'kneeling',
  standing: 'standing',
  fallen: 'fallen',
};

/** Whether `name` is a gait class's name (as the page's data attributes carry it). */
export function isGaitClass(name: string): name is GaitClass {
  return Object.hasOwn(GAIT_WORDS, name);
}

/** Thresholds that tell gaits apart (chosen; docs/MODEL.md §6, docs/RESULTS.md). */
export const GAIT_CLASSES = {
  /** Below this distance, m, over the evaluation the walker stands (or rocks) in place. */
  standingDistance: 0.5,
  /** A pelvis lower than this fraction of h0 at any time is kneeling (unless it fell). */
  kneelingHeight: 0.75,
  /** With both feet in the air more than this fraction of the time, a gait whose touch-downs do
   *  not alternate, or are too few for its distance, hops. */
  hoppingFlight: 0.2,
  /** Stepping: at least this fraction of the touch-downs alternate feet... */
  alternatingFraction: 0.8,
  /** ...at least one touch-down per this many metres... */
  metresPerStep: 1,
  /** ...and the feet slide less, while in contact, than this fraction of the distance. */
  slipFraction: 0.5,
  /** Of such a gait, one with a flight in more than this share of its strides runs... */
  runningStrides: 0.5,
  /** ...and one with a flight in none and double support in at least this share walks: at one
   *  sample per physics step, a hand-over of support within one step shows as neither double
   *  support nor a flight, and a few such strides in a walk are a walk's. */
  walkingDoubleSupport: 0.9,
} as const;

/**
 * What kind of motion the diagnostics describe. A gait steps when its touch-downs alternate (each
 * foot lifts off between its touch-downs, by the hysteresis that counts them), are enough for the
 * distance, and its feet do not slide much while down (gaitSlip). Of those, walking has no
 * flight (both feet off longer than FLIGHT_TOLERANCE) in any stride and double support in at least
 * 90 % of them (the rest handed over within one step); running has a flight in more than half its
 * strides; "walk-run" is between them: flights in some strides, or too little double support. Without the stride figures (a record saved before them, or no whole stride) it is only
 * "stepping". Sliding moves with few steps; shuffling steps but slides or does not alternate;
 * hopping spends more than a fifth of the time in the air without alternating steps. These are
 * forward progress (+Z): the same gaits going the other way are "backwards".
 */
export function classifyGait(d: GaitDiagnostics, startHeight: number): GaitClass {
  const c = GAIT_CLASSES;
  if (d.fallTime !== null || d.nonFinite) return 'fallen';
  if (d.minPelvisHeight < c.kneelingHeight * startHeight) return 'kneeling';
  if (Math.abs(d.distance) < c.standingDistance) return 'standing';
  const enoughSteps = d.steps >= Math.abs(d.distance) / c.metresPerStep;
  const alternating = d.steps > 0 && (d.alternatingSteps + 1) / d.steps >= c.alternatingFraction;
  if (d.flightFraction > c.hoppingFlight && (!alternating || !enoughSteps)) return 'hopping';
  if (!enoughSteps) return 'sliding';
  if (!alternating || gaitSlip(d) > c.slipFraction * Math.abs(d.distance)) return 'shuffling';
  if (d.distance < 0) return 'backwards';
  return stridePhases(d);
}

/** A forward stepping gait by its strides' phases: walking, between walking and running, running, or
 *  stepping when the strides were not measured. */
function stridePhases(d: GaitDiagnostics): GaitClass {
  const { strides, stridesWithDoubleSupport, stridesWithFlight } = d;
  if (strides === undefined || stridesWithDoubleSupport === undefined || stridesWithFlight === undefined || strides === 0)
    return 'stepping';
  if (stridesWithFlight > GAIT_CLASSES.runningStrides * strides) return 'running';
  if (stridesWithFlight === 0 && stridesWithDoubleSupport >= GAIT_CLASSES.walkingDoubleSupport * strides) return 'walking';
  return 'walk-run';
}
