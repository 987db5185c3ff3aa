// Plain data shared by the core, the physics and the hosts.

export type Vec3 = [number, number, number];

/** Individual types: 1–5 of thesis Table 6; 6 and 7 are beyond the thesis (stance/swing state
 *  machines that sense their feet; 7 balances a free pelvis). Each is one entry of
 *  src/core/individual-types.ts. */
export type IndividualType = 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9;
/** The thesis's five types (Table 6). */
export type ThesisType = 1 | 2 | 3 | 4 | 5;
export const THESIS_TYPES: readonly ThesisType[] = [1, 2, 3, 4, 5];
export const INDIVIDUAL_TYPES: readonly IndividualType[] = [1, 2, 3, 4, 5, 6, 7, 8, 9];

export type ActuatorKind = 'generic' | 'doubleCosine' | 'fourier2' | 'fourier9';
/** How a type turns its genes into torques: a periodic actuator of the thesis, type 6's state
 *  machine, or type 7's balancing state machine. */
export type ControllerKind = ActuatorKind | 'stateMachine' | 'balance' | 'person' | 'person3d';

/** "seed": Δ = π/2 s as eq. 14 writes; "half-period": half the actuator's fundamental period. */
export type PhaseMode = 'seed' | 'half-period';

/** "segment": torque on the segment alone (thesis); "joint": and its opposite on the parent body. */
export type TorqueMode = 'segment' | 'joint';

/** The torques of one step by channel, N·m: the thesis's four segments, and the ankles' of a body
 *  that has them (src/core/bodies.ts). */
export interface SegmentTorques {
  leftThigh: number;
  rightThigh: number;
  leftShin: number;
  rightShin: number;
  leftFoot?: number;
  rightFoot?: number;
}

/** Relative joint angles, rad. */
export interface JointAngles {
  leftHip: number;
  rightHip: number;
  leftKnee: number;
  rightKnee: number;
  leftAnkle: number;
  rightAnkle: number;
}

/** A foot's ground contact as Bullet's contact manifolds hold it after a step (docs/MODEL.md §6.1). */
export interface FootContact {
  /** Some point of the foot's capsule is on the ground: a manifold point with the ground within
   *  CONTACT_POINTS.distance. */
  inContact: boolean;
  /** Contact points counted. */
  points: number;
  /** Where they are now, m: the mean of the foot capsule's surface points nearest the ground at
   *  each contact's place along the foot, in the pose at the step's end ([0, 0, 0] out of contact). */
  point: Vec3;
  /** Mean over the points of the tangential speed of the foot's material point there, m/s:
   *  |v + ω × r| less its component along the ground normal, r from the foot body's centre of mass
   *  to the point. 0 out of contact. */
  slipSpeed: number;
}

/** One physics step's state: what fitness and diagnostics read. */
export interface TraceSample {
  /** Simulated time at the end of the step, s. */
  t: number;
  /** Pelvis centre, m. */
  pelvis: Vec3;
  /** Pelvis linear velocity, m/s. */
  pelvisVelocity: Vec3;
  /** Height of the pelvis centre above the ground under it, m: pelvis[1] on level ground. */
  pelvisHeight: number;
  /** Pelvis pitch in the world, rad, in the joint angles' sense (positive tips it forward, +Z):
   *  a segment's pitch is the pelvis's plus the joint angles down its chain. 0 with a locked pelvis. */
  pelvisPitch: number;
  /** A spatial body's root (src/core/body.ts isSpatial): its rotation in the world [x, y, z, w], in
   *  every sample (a 3D controller reads its roll and yaw); absent for a planar body. */
  pelvisRotation?: [number, number, number, number];
  /** Foot centres, m. */
  leftFoot: Vec3;
  rightFoot: Vec3;
  /** Height of each foot's lowest point above the ground, m (contact detection). */
  leftFootClearance: number;
  rightFootClearance: number;
  /** Each foot's contact from the manifolds: present when the world reads them (a recorded trace,
   *  or settings with contact "manifold"), absent otherwise. */
  leftContact?: FootContact;
  rightContact?: FootContact;
  /** Torques applied during this step, N·m. */
  torques: SegmentTorques;
  /** In a recorded trace: each segment's centre of mass, m, and pitch in the world, rad (+ forward,
   *  0 at the start pose), by the body's segment names; and each foot's ankle (its segment's origin
   *  in the body description), m. A spatial body's (src/core/body.ts isSpatial) also carry each
   *  segment's rotation in the world [x, y, z, w] (its pitch is then that of a planar reading). */
  segments?: Record<string, { position: Vec3; pitch: number; rotation?: [number, number, number, number] }>;
  leftAnklePosition?: Vec3;
  rightAnklePosition?: Vec3;
  /** By the body's angle names: a planar body's joints' (JointAngles), a spatial body's every
   *  axis's (e.g. leftHipAbduction), rad. */
  joints: JointAngles;
}

/** The start pose, which the fitness measures against. */
export interface TraceReference {
  /** Pelvis height at start, m (h0). */
  pelvisHeight: number;
  /** Foot centre heights at start, m. */
  leftFootHeight: number;
  rightFootHeight: number;
  /** Pelvis z at start, m: the origin of the distance walked (when absent, the first sample's z). */
  pelvisStartZ?: number;
}

/** The five fitness modules' means, each in [0, 1] (thesis eqs. 16–20). */
export interface FitnessModules {
  H: number;
  V: number;
  D: number;
  S: number;
  PA: number;
}

export interface GaitDiagnostics {
  /** Pelvis displacement along +Z from start to end, m. */
  distance: number;
  /** distance / simulated time, m/s. */
  meanSpeed: number;
  /** Foot touch-downs, both feet. */
  steps: number;
  leftTouchdowns: number;
  rightTouchdowns: number;
  /** Touch-downs whose foot differs from the previous touch-down's foot. */
  alternatingSteps: number;
  /** Fraction of the time with at least one foot in the air. */
  airborneFootFraction: number;
  /** Fraction of the time with both feet in the air (hopping, running). */
  flightFraction: number;
  /** Strides (a left touch-down to the next; the time before the first and after the last is no
   *  stride), those with both feet down at some sample, and those with a flight (both feet off
   *  longer than FLIGHT_TOLERANCE); the longest flight anywhere, s. Contact as `contact` reads it.
   *  Absent in runs saved before them: unknown, not none. */
  strides?: number;
  stridesWithDoubleSupport?: number;
  stridesWithFlight?: number;
  longestFlight?: number;
  /** Horizontal travel of the feet's centres while down by the height measure (FOOT_CONTACT), both
   *  feet, m: sliding, but also rolling on the capsule and the start and end of each swing. */
  stanceSlip: number;
  /** How touch-downs, airborne and flight fractions were read: "height" (absent in runs saved
   *  before the manifold contact) or "manifold". */
  contact?: 'height' | 'manifold';
  /** With contact "manifold": the tangential travel of each foot's material point at its contact
   *  points, integrated over contact time, m (FootContact.slipSpeed × time), and both feet's sum. */
  leftContactSlip?: number;
  rightContactSlip?: number;
  contactSlip?: number;
  /** With an effort weight: the joints' positive mechanical work over the evaluation, J, and over
   *  m·g·max(1 m, |distance|) (the cost of transport). */
  positiveWork?: number;
  costOfTransport?: number;
  /** With a smoothness weight: the actuated joints' RMS rate of torque change, N·m/s (every
   *  channel, every step after the first), and that over m·g·leg length per second. */
  torqueRateRms?: number;
  relativeTorqueRate?: number;
  /** With a joint-limit weight: the largest share of the steps any limited joint spent within
   *  LIMIT_TOLERANCE of a limit (the gait lab's "time at a joint limit"). */
  timeAtJointLimit?: number;
  /** A body in 3D only (its samples carry pelvisRotation): the pelvis's sideways travel, start to
   *  end, m (+ toward the left, +X), and its root's largest tilt from upright, rad. */
  lateralDrift?: number;
  largestTilt?: number;
  /** First time the pelvis was below FALL_HEIGHT_FRACTION·h0, s; null if never. */
  fallTime: number | null;
  minPelvisHeight: number;
  /** Simulated time covered, s. */
  duration: number;
  /** Physics steps taken. */
  samples: number;
  /** True when the physics produced a non-finite number (then F = 0). */
  nonFinite: boolean;
}

/** What an evaluation reports back to the optimiser's host. */
export interface Evaluation {
  fitness: number;
  modules: FitnessModules;
  diagnostics: GaitDiagnostics;
  /** Set when this genome could not be evaluated (then fitness is 0). */
  error?: string;
}
