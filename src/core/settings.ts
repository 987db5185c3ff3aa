// Simulation settings: plain data shared by the CLI, the workers and the page.
import { FITNESS } from './constants.ts';
import { INDIVIDUAL_TYPE_TABLE } from './individual-types.ts';
import type { IndividualType, PhaseMode, TorqueMode } from './types.ts';

export type KneeMode = 'thesis' | 'anatomical';

/** How the joint limits are held (README "Joint limits"). "motor": the hinge motor brakes a joint
 *  predicted to pass its limit, and a step that may reach a limit is split in three (the first
 *  method; every run, link and preset made before "speculative" uses it). "speculative": each step,
 *  each limited joint's nearer limit is armed ahead of time as a one-sided bound on its rate, so it
 *  lands on the limit and never pulls towards it; only steps where a joint moves fast are split
 *  (every run, link and preset made before "near"). "near": the same bound, armed only in a step
 *  in which the joint may reach its limit, and a step split only when such a joint moves fast; new
 *  runs use it (the solver then carries no limit rows far from the limits). */
export type LimitMode = 'motor' | 'speculative' | 'near';

/** "locked": the thesis's pelvis, which cannot rotate (an external torque holds it upright).
 *  "free": the pelvis turns freely in pitch and the whole humanoid moves in its sagittal plane
 *  (README "Free pelvis"); then nothing outside acts on it but gravity and the ground. */
export type PelvisMode = 'locked' | 'free';

/** How the gait diagnostics, the gait term and the gait class read a foot's ground contact.
 *  "height": the foot is down while its lowest point is within a few millimetres of the ground, with
 *  hysteresis (FOOT_CONTACT), and slip is the foot centre's travel while down (`stanceSlip`); every
 *  run, link and preset made before "manifold" uses it. "manifold": the foot is down while Bullet's
 *  contact manifolds hold a point of its capsule on the ground, and slip is the tangential speed of
 *  the foot's material point at the contact, integrated over contact time (`contactSlip`;
 *  docs/MODEL.md §6.1). */
export type ContactMode = 'height' | 'manifold';

/** How the actuators' torques reach Bullet. "force": as torques (applyTorque), which Bullet's
 *  solver leaves out when it solves the contacts and joints — it adds their change of velocity
 *  after — so a torqued body slides on its contact at a speed that grows with the torque, whatever
 *  the friction (docs/MODEL.md §2.3); every run, link and preset made before "impulse" uses it.
 *  "impulse": each torque × the (sub)step as an angular impulse before it, which the solver sees,
 *  so a foot holds where friction allows; new runs use it. */
export type ActuationMode = 'force' | 'impulse';

/** How type 7 computes the torque that holds its pelvis upright (docs/MODEL.md §8). "explicit":
 *  a PD on the pitch and rate as the step begins; the pelvis, a sphere turning about the hip axis
 *  through its centre, has so little inertia (0.03 kg·m²) that at kd·Δt/I > 2 this overshoots each
 *  step and chatters between the torque caps; every walk made before "stable" uses it. "stable":
 *  the gains applied to the state at the step's end, solved with the pelvis's own inertia (nothing
 *  else turns it; after Tan, Liu & Turk's stable PD, 2011); stable for any gains and step
 *  (pelvisPdTorque); new type-7 runs use it. */
export type PelvisPdMode = 'explicit' | 'stable';

/** How an evaluation's F is made from its own and its trials' (docs/MODEL.md §6). "mean": their
 *  mean, so a genome may give up one trial (fall at once on a slope) and keep most of its F; every
 *  run, link and preset made before the setting uses it. "worst": the least of them, so the walker
 *  must do well in every trial. "mean-worst": the mean of those two, so a walker giving up one trial
 *  loses more than half its F, while genomes that all fall early are still told apart by the mean. */
export type TrialScoreMode = 'mean' | 'worst' | 'mean-worst';

/** A horizontal push on the pelvis centre: `force` N along +Z (forward; negative pushes back) from
 *  `time` s for `duration` s. */
export interface Push {
  time: number;
  force: number;
  duration: number;
}

/** One more run of an evaluation under other conditions (a robust walker's): its pushes and slope
 *  replace the settings' own. */
export interface Trial {
  pushes: string;
  slope: number;
}

/** Most trials an evaluation may have (chosen: each one is a whole evaluation more). */
export const MAX_TRIALS = 8;
/** V's target speed may range over this, m/s (chosen: a slow walk to a run). */
export const TARGET_SPEED_RANGE = { min: 0.1, max: 3 } as const;

/** The gait term's slip weight a run may have (chosen: at 100 a slip of 1 % of the distance costs
 *  a factor e). */
export const SLIP_WEIGHT_RANGE = { min: 0, max: 100 } as const;
/** The gait term's alternation weight a run may have (chosen: at 10 a gait with one same-foot
 *  touch-down in ten keeps a third of its F). */
export const ALTERNATION_WEIGHT_RANGE = { min: 0, max: 10 } as const;

/** The steepest slope a run may have, degrees (chosen: steeper than any walker here manages). */
export const MAX_SLOPE_DEGREES = 30;
/** The largest push force, N (chosen: ten times the body's weight). */
export const MAX_PUSH_FORCE = 3000;

export interface SimulationSettings {
  /** Physics time step, s. */
  dt: number;
  /** Constraint solver iterations per step. */
  solverIterations: number;
  /** Simulated time of one evaluation, s. */
  seconds: number;
  torqueMode: TorqueMode;
  phaseMode: PhaseMode;
  /** "thesis": knee free over −π..π; "anatomical": flexion only (beyond the thesis, docs/MODEL.md §2.3). */
  knee: KneeMode;
  /** End the evaluation at the first fall; fitness modules then average over the time survived
   *  and are scaled by the fraction of the evaluation survived (beyond the thesis, docs/MODEL.md §6). */
  stopAtFall: boolean;
  /** Multiply F by the gait term: alternating touch-downs against a target cadence, capped at 1
   *  (beyond the thesis, docs/MODEL.md §6). */
  gaitReward: boolean;
  limits: LimitMode;
  pelvis: PelvisMode;
  contact: ContactMode;
  actuation: ActuationMode;
  pelvisPd: PelvisPdMode;
  /** Pushes during the evaluation, written "T:F:D" (s, N, s), comma-separated; "" for none. */
  pushes: string;
  /** The ground's tilt about X, degrees: + is uphill along +Z. Heights are measured from the
   *  ground under the pelvis. */
  slope: number;
  /** V's target speed along +Z, m/s (eq. 17: the thesis's 0.7). */
  targetSpeed: number;
  /** The gait term's weight w on the feet's slip: it multiplies F by exp(−w · slip / distance)
   *  (FITNESS.slipWeight's 1 unless the settings say otherwise). */
  slipWeight: number;
  /** The gait term's weight a on alternation: it multiplies F by s^a, s the share of touch-downs on
   *  the other foot than the one before (0, FITNESS.alternationWeight, unless the settings say
   *  otherwise: a same-foot touch-down then costs nothing). */
  alternationWeight: number;
  /** Further trials of each evaluation, ";"-separated, each "push=T:F:D+T:F:D…,slope=DEG" (either
   *  part may be left out); "" for none. F combines the evaluation's F and each trial's (trialScore); what
   *  else it reports is the evaluation's own (docs/MODEL.md §6). */
  trials: string;
  /** How F combines the evaluation's own and its trials': their mean, their worst, or the mean of those two. */
  trialScore: TrialScoreMode;
}

/** The thesis's configuration, and what any setting missing from a link, file or saved run means:
 *  dt is 1/120 s, the default before per-type steps, so that everything made before replays exactly. */
export const DEFAULT_SETTINGS: Readonly<SimulationSettings> = Object.freeze({
  dt: 1 / 120,
  solverIterations: 10,
  seconds: 4,
  torqueMode: 'segment',
  phaseMode: 'seed',
  knee: 'thesis',
  stopAtFall: false,
  gaitReward: false,
  limits: 'motor',
  pelvis: 'locked',
  contact: 'height',
  actuation: 'force',
  pelvisPd: 'explicit',
  pushes: '',
  slope: 0,
  targetSpeed: FITNESS.targetSpeed,
  slipWeight: FITNESS.slipWeight,
  alternationWeight: FITNESS.alternationWeight,
  trials: '',
  trialScore: 'mean',
});

/** What every new walk and run takes over DEFAULT_SETTINGS, whatever its type. */
export const NEW_RUN_SETTINGS: Readonly<Partial<SimulationSettings>> = Object.freeze({
  limits: 'near',
  contact: 'manifold',
  actuation: 'impulse',
});

/** Settings for a new run of `type`: limits armed near them, contact from the manifolds, the type's
 *  own defaults (its step; for types 1–5 the height contact, for type 7 a free pelvis with internal
 *  torques and anatomical knees), the thesis's values for the rest, then `partial`. */
export function settingsForType(
  type: IndividualType,
  partial: Partial<Record<keyof SimulationSettings, unknown>> = {},
): SimulationSettings {
  return resolveSettings({ ...NEW_RUN_SETTINGS, ...INDIVIDUAL_TYPE_TABLE[type].simulation, ...stripUndefined(partial) });
}

export class SettingsError extends Error {
  override name = 'SettingsError';
}

const CHOICES = {
  torqueMode: ['segment', 'joint'],
  phaseMode: ['seed', 'half-period'],
  knee: ['thesis', 'anatomical'],
  limits: ['motor', 'speculative', 'near'],
  pelvis: ['locked', 'free'],
  contact: ['height', 'manifold'],
  actuation: ['force', 'impulse'],
  pelvisPd: ['explicit', 'stable'],
  trialScore: ['mean', 'worst', 'mean-worst'],
} as const;

/** Fills defaults and checks every field; throws SettingsError with a one-line message. */
export function resolveSettings(partial: Partial<Record<keyof SimulationSettings, unknown>> = {}): SimulationSettings {
  const known = new Set(Object.keys(DEFAULT_SETTINGS));
  for (const key of Object.keys(partial)) {
    if (!known.has(key)) throw new SettingsError(`unknown setting '${key}'`);
  }
  const merged = { ...DEFAULT_SETTINGS, ...stripUndefined(partial) } as Record<string, unknown>;
  const dt = positiveNumber(merged.dt, 'dt');
  if (dt > 0.05) throw new SettingsError(`dt = ${dt} s is too large (at most 0.05 s)`);
  const seconds = positiveNumber(merged.seconds, 'seconds');
  if (seconds / dt > 10_000_000) throw new SettingsError('seconds / dt is too many steps');
  const solverIterations = positiveNumber(merged.solverIterations, 'solverIterations');
  if (!Number.isInteger(solverIterations) || solverIterations > 1000) {
    throw new SettingsError(`solverIterations must be an integer 1..1000, got ${solverIterations}`);
  }
  return {
    dt,
    seconds,
    solverIterations,
    torqueMode: choice(merged.torqueMode, 'torqueMode', CHOICES.torqueMode),
    phaseMode: choice(merged.phaseMode, 'phaseMode', CHOICES.phaseMode),
    knee: choice(merged.knee, 'knee', CHOICES.knee),
    stopAtFall: boolean(merged.stopAtFall, 'stopAtFall'),
    gaitReward: boolean(merged.gaitReward, 'gaitReward'),
    limits: choice(merged.limits, 'limits', CHOICES.limits),
    pelvis: choice(merged.pelvis, 'pelvis', CHOICES.pelvis),
    contact: choice(merged.contact, 'contact', CHOICES.contact),
    actuation: choice(merged.actuation, 'actuation', CHOICES.actuation),
    pelvisPd: choice(merged.pelvisPd, 'pelvisPd', CHOICES.pelvisPd),
    pushes: pushText(merged.pushes),
    slope: slopeDegrees(merged.slope),
    targetSpeed: numberIn(merged.targetSpeed, 'targetSpeed', TARGET_SPEED_RANGE, 'a number of m/s'),
    slipWeight: numberIn(merged.slipWeight, 'slipWeight', SLIP_WEIGHT_RANGE, 'a number'),
    alternationWeight: numberIn(merged.alternationWeight, 'alternationWeight', ALTERNATION_WEIGHT_RANGE, 'a number'),
    trials: trialsText(merged.trials),
    trialScore: choice(merged.trialScore, 'trialScore', CHOICES.trialScore),
  };
}

/** "push=T:F:D+T:F:D,slope=DEG;…" read into trials; @throws SettingsError naming the bad part. */
export function parseTrials(text: string): Trial[] {
  if (text.trim() === '') return [];
  const trials = text.split(';').map((part) => {
    const trial: Trial = { pushes: '', slope: 0 };
    const fields = part
      .split(',')
      .map((f) => f.trim())
      .filter((f) => f !== '');
    if (fields.length === 0) throw new SettingsError(`trial '${part.trim()}' is empty: write push=T:F:D and/or slope=DEG`);
    for (const field of fields) {
      const [key, value, extra] = field.split('=');
      if (extra !== undefined || value === undefined) throw new SettingsError(`trial part '${field}' must be key=value`);
      if (key === 'push') trial.pushes = pushText(value.split('+').join(','));
      else if (key === 'slope') trial.slope = slopeDegrees(value);
      else throw new SettingsError(`trial part '${field}': unknown key '${key}' (push or slope)`);
    }
    return trial;
  });
  if (trials.length > MAX_TRIALS) throw new SettingsError(`at most ${MAX_TRIALS} trials, got ${trials.length}`);
  return trials;
}

function trialsText(value: unknown): string {
  if (typeof value !== 'string') throw new SettingsError(`trials must be text, got '${String(value)}'`);
  parseTrials(value);
  return value.trim();
}

/** A number (or its text) within `range`; @throws SettingsError saying what `name` must be. */
function numberIn(value: unknown, name: string, range: { min: number; max: number }, what: string): number {
  const n = typeof value === 'string' && value.trim() !== '' ? Number(value) : value;
  const { min, max } = range;
  if (typeof n !== 'number' || !Number.isFinite(n) || n < min || n > max)
    throw new SettingsError(`${name} must be ${what} in ${min}..${max}, got '${String(value)}'`);
  return n;
}

/** "T:F:D[,T:F:D…]" read into pushes, in time order; @throws SettingsError naming the bad part. */
export function parsePushes(text: string): Push[] {
  if (text.trim() === '') return [];
  return text.split(',').map((part) => {
    const fields = part.trim().split(':');
    const numbers = fields.map((f) => (f.trim() === '' ? Number.NaN : Number(f)));
    if (fields.length !== 3 || !numbers.every(Number.isFinite)) {
      throw new SettingsError(`push '${part.trim()}' must be T:F:D (start s, force N, duration s), e.g. 5:150:0.2`);
    }
    const [time, force, duration] = numbers as [number, number, number];
    if (time < 0) throw new SettingsError(`push '${part.trim()}' starts before 0 s`);
    if (duration <= 0) throw new SettingsError(`push '${part.trim()}' must last more than 0 s`);
    if (Math.abs(force) > MAX_PUSH_FORCE) throw new SettingsError(`push '${part.trim()}' is beyond ±${MAX_PUSH_FORCE} N`);
    return { time, force, duration };
  });
}

function pushText(value: unknown): string {
  if (typeof value !== 'string') throw new SettingsError(`pushes must be text T:F:D[,T:F:D…], got '${String(value)}'`);
  parsePushes(value);
  return value.trim();
}

function slopeDegrees(value: unknown): number {
  const n = typeof value === 'string' && value.trim() !== '' ? Number(value) : value;
  if (typeof n !== 'number' || !Number.isFinite(n))
    throw new SettingsError(`slope must be a number of degrees, got '${String(value)}'`);
  if (Math.abs(n) > MAX_SLOPE_DEGREES) throw new SettingsError(`slope ${n}° is beyond ±${MAX_SLOPE_DEGREES}°`);
  return n;
}

function stripUndefined<T extends object>(value: T): Partial<T> {
  return Object.fromEntries(Object.entries(value).filter(([, v]) => v !== undefined)) as Partial<T>;
}

function positiveNumber(value: unknown, name: string): number {
  const n = typeof value === 'string' && value.trim() !== '' ? Number(value) : value;
  if (typeof n !== 'number' || !Number.isFinite(n) || n <= 0) {
    throw new SettingsError(`${name} must be a positive number, got '${String(value)}'`);
  }
  return n;
}

function choice<T extends string>(value: unknown, name: string, options: readonly T[]): T {
  if (typeof value === 'string' && (options as readonly string[]).includes(value)) return value as T;
  throw new SettingsError(`${name} must be one of ${options.join(', ')}, got '${String(value)}'`);
}

function boolean(value: unknown, name: string): boolean {
  if (typeof value === 'boolean') return value;
  if (value === 'true') return true;
  if (value === 'false') return false;
  throw new SettingsError(`${name} must be true or false, got '${String(value)}'`);
}
