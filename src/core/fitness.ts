// The fitness of thesis §6.2 (docs/MODEL.md §6): five modules, each the mean over the evaluation's
// physics steps of a term in [0, 1], multiplied into F (eq. 15). Each term is one function of one
// sample. Beyond the thesis, and only when the settings ask: F scaled by the fraction of the
// evaluation survived, and by a gait term (evaluationFitness).

import { FITNESS } from './constants.ts';
import type { SimulationSettings } from './settings.ts';
import type { FitnessModules, GaitDiagnostics, TraceReference, TraceSample, Vec3 } from './types.ts';
import { exp, hypot, pow } from './math.ts';

const C = FITNESS.sharpness;

/** H, eq. 16: exp(−C·(h − h0)²), h the pelvis height, m; 1 while the pelvis keeps its start height. */
export function heightTerm(sample: TraceSample, ref: TraceReference): number {
  const dh = sample.pelvisHeight - ref.pelvisHeight;
  return exp(-C * dh * dh);
}

/** V, eq. 17: exp(−C·(v_z − 0.7)²), v_z the pelvis velocity along +Z, m/s; 1 at the target speed. */
export function speedTerm(sample: TraceSample, targetSpeed: number = FITNESS.targetSpeed): number {
  const dv = sample.pelvisVelocity[2] - targetSpeed;
  return exp(-C * dv * dv);
}

/**
 * D, eq. 18: exp(−C·(d·ẑ − 1)²), d the unit vector of the pelvis's horizontal (x, z) velocity; 1 when
 * heading straight along +Z. Below FITNESS.minDirectionSpeed there is no heading: d·ẑ counts as 0.
 */
export function directionTerm(sample: TraceSample): number {
  const [vx, , vz] = sample.pelvisVelocity;
  const speed = hypot(vx, vz);
  const heading = speed < FITNESS.minDirectionSpeed ? 0 : vz / speed;
  const dd = heading - 1;
  return exp(-C * dd * dd);
}

/**
 * S, eq. 19: ½[exp(−C·(lf_z + rf_z)²) + exp(−C·(lf_x + rf_x)²)], lf and rf each foot's position minus
 * the pelvis's, m; 1 when the feet sit mirror-symmetric about the pelvis in Z and in X.
 */
export function symmetryTerm(sample: TraceSample): number {
  const { pelvis, leftFoot, rightFoot } = sample;
  const sumZ = leftFoot[2] - pelvis[2] + (rightFoot[2] - pelvis[2]);
  const sumX = leftFoot[0] - pelvis[0] + (rightFoot[0] - pelvis[0]);
  return 0.5 * (exp(-C * sumZ * sumZ) + exp(-C * sumX * sumX));
}

/**
 * PA, eq. 20: ½·α·[exp(−C·ldf²) + exp(−C·rdf²)], ldf and rdf each foot's height minus its start
 * height, m; α = 0 when either foot is above the pelvis, else 1 (the text's meaning of the garbled α).
 */
export function feetDownTerm(sample: TraceSample, ref: TraceReference): number {
  const { pelvis, leftFoot, rightFoot } = sample;
  if (leftFoot[1] > pelvis[1] || rightFoot[1] > pelvis[1]) return 0;
  const ldf = leftFoot[1] - ref.leftFootHeight;
  const rdf = rightFoot[1] - ref.rightFootHeight;
  return 0.5 * (exp(-C * ldf * ldf) + exp(-C * rdf * rdf));
}

function vecIsFinite(v: Vec3): boolean {
  return Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]);
}

/** True when every number the physics put in the sample is finite (otherwise F = 0; docs/MODEL.md §6). */
export function sampleIsFinite(sample: TraceSample): boolean {
  const { torques: q, joints: j } = sample;
  if (sample.pelvisRotation) return spatialSampleIsFinite(sample, sample.pelvisRotation);
  return (
    Number.isFinite(sample.t) &&
    vecIsFinite(sample.pelvis) &&
    vecIsFinite(sample.pelvisVelocity) &&
    vecIsFinite(sample.leftFoot) &&
    vecIsFinite(sample.rightFoot) &&
    Number.isFinite(sample.leftFootClearance) &&
    Number.isFinite(sample.rightFootClearance) &&
    Number.isFinite(q.leftThigh) &&
    Number.isFinite(q.rightThigh) &&
    Number.isFinite(q.leftShin) &&
    Number.isFinite(q.rightShin) &&
    Number.isFinite(j.leftHip) &&
    Number.isFinite(j.rightHip) &&
    Number.isFinite(j.leftKnee) &&
    Number.isFinite(j.rightKnee) &&
    Number.isFinite(j.leftAnkle) &&
    Number.isFinite(j.rightAnkle)
  );
}

/** A spatial body's sample (its channels and angles are the axes', not the thesis's four): every
 *  torque, every angle and the root's rotation checked. */
function spatialSampleIsFinite(sample: TraceSample, rotation: readonly number[]): boolean {
  if (
    !Number.isFinite(sample.t) ||
    !vecIsFinite(sample.pelvis) ||
    !vecIsFinite(sample.pelvisVelocity) ||
    !vecIsFinite(sample.leftFoot) ||
    !vecIsFinite(sample.rightFoot) ||
    !Number.isFinite(sample.leftFootClearance) ||
    !Number.isFinite(sample.rightFootClearance)
  )
    return false;
  for (const value of rotation) if (!Number.isFinite(value)) return false;
  for (const key in sample.torques)
    if (!Number.isFinite((sample.torques as unknown as Record<string, number>)[key])) return false;
  for (const key in sample.joints) if (!Number.isFinite((sample.joints as unknown as Record<string, number>)[key])) return false;
  return true;
}

/**
 * The fitness of one evaluation, fed one sample per physics step (no allocation per sample).
 * From the first non-finite sample on (or markNonFinite()) F is 0 and further samples are ignored;
 * modules() then still gives the means over the finite samples before it, for diagnosis.
 */
export class FitnessAccumulator {
  private readonly ref: TraceReference;
  private readonly targetSpeed: number;
  private count = 0;
  private sumH = 0;
  private sumV = 0;
  private sumD = 0;
  private sumS = 0;
  private sumPA = 0;
  private nonFinite = false;

  /** `targetSpeed`, m/s: V's target (eq. 17's 0.7 unless the settings say otherwise). */
  constructor(ref: TraceReference, targetSpeed: number = FITNESS.targetSpeed) {
    this.ref = ref;
    this.targetSpeed = targetSpeed;
  }

  /** `finite`: whether sampleIsFinite(sample), when the caller has checked it already. */
  add(sample: TraceSample, finite = sampleIsFinite(sample)): void {
    if (this.nonFinite) return;
    if (!finite) {
      this.nonFinite = true;
      return;
    }
    this.count++;
    this.sumH += heightTerm(sample, this.ref);
    this.sumV += speedTerm(sample, this.targetSpeed);
    this.sumD += directionTerm(sample);
    this.sumS += symmetryTerm(sample);
    this.sumPA += feetDownTerm(sample, this.ref);
  }

  /** The simulation produced a non-finite number somewhere the trace does not show: F = 0. */
  markNonFinite(): void {
    this.nonFinite = true;
  }

  /** True once a non-finite number was seen or marked. */
  get hasNonFinite(): boolean {
    return this.nonFinite;
  }

  /** Finite samples accumulated. */
  get sampleCount(): number {
    return this.count;
  }

  /** Each module's mean, in [0, 1]; all 0 before the first sample. */
  modules(): FitnessModules {
    const n = this.count;
    if (n === 0) return { H: 0, V: 0, D: 0, S: 0, PA: 0 };
    return { H: this.sumH / n, V: this.sumV / n, D: this.sumD / n, S: this.sumS / n, PA: this.sumPA / n };
  }

  /** F = H·V·D·S·PA (eq. 15), in [0, 1]; 0 with no samples or after a non-finite number. */
  fitness(): number {
    if (this.nonFinite || this.count === 0) return 0;
    const m = this.modules();
    return m.H * m.V * m.D * m.S * m.PA;
  }
}

/** The fitness of a recorded trace; bit-identical to streaming the same samples (the same accumulator). */
export function fitnessFromTrace(
  trace: readonly TraceSample[],
  ref: TraceReference,
  targetSpeed: number = FITNESS.targetSpeed,
): { modules: FitnessModules; fitness: number } {
  const accumulator = new FitnessAccumulator(ref, targetSpeed);
  for (const sample of trace) accumulator.add(sample);
  return { modules: accumulator.modules(), fitness: accumulator.fitness() };
}

/** The slip the gait reads: the contact-point slip where it was measured (contact "manifold"),
 *  else the foot centres' travel while down (stanceSlip), m. */
export function gaitSlip(d: GaitDiagnostics): number {
  return d.contactSlip ?? d.stanceSlip;
}

/** The share of touch-downs after the first that land on the other foot than the one before, in
 *  [0, 1]; 1 with fewer than two touch-downs (nothing to alternate yet). */
export function alternatingShare(d: GaitDiagnostics): number {
  return d.steps > 1 ? d.alternatingSteps / (d.steps - 1) : 1;
}

/**
 * The gait term (beyond the thesis; docs/MODEL.md §6): alternating touch-downs against
 * FITNESS.targetCadence over the whole evaluation of `seconds` s (capped at 1), times
 * exp(−w · slip / distance) for feet that slide while down (w the settings' slipWeight, 1 unless
 * set; slip, distance in m; the distance counts at least 1 m; the slip is gaitSlip's: at the contact
 * points with contact "manifold"), times alternatingShare^a (a the settings' alternationWeight, 0
 * unless set: past the target cadence a same-foot touch-down would otherwise cost nothing). In [0, 1].
 */
export function gaitTerm(
  diagnostics: GaitDiagnostics,
  seconds: number,
  slipWeight: number = FITNESS.slipWeight,
  alternationWeight: number = FITNESS.alternationWeight,
): number {
  const cadence = Math.min(1, diagnostics.alternatingSteps / (FITNESS.targetCadence * seconds));
  const grip = exp((-slipWeight * gaitSlip(diagnostics)) / Math.max(1, Math.abs(diagnostics.distance)));
  // Without the weight, nothing is multiplied: old walks keep their last bit.
  return alternationWeight > 0 ? cadence * grip * pow(alternatingShare(diagnostics), alternationWeight) : cadence * grip;
}

/**
 * The F an evaluation reports: the thesis's F (eq. 15, `thesisFitness`), times the fraction of its
 * steps taken (`survived`, in [0, 1]) when `stopAtFall` ended it at a fall, times the gait term with
 * `gaitReward`. With neither setting it is the thesis's F unchanged.
 */
export function evaluationFitness(
  thesisFitness: number,
  survived: number,
  diagnostics: GaitDiagnostics,
  settings: Pick<
    SimulationSettings,
    | 'seconds'
    | 'stopAtFall'
    | 'gaitReward'
    | 'slipWeight'
    | 'alternationWeight'
    | 'effortWeight'
    | 'smoothnessWeight'
    | 'limitWeight'
  >,
): number {
  const gait = settings.gaitReward ? gaitTerm(diagnostics, settings.seconds, settings.slipWeight, settings.alternationWeight) : 1;
  const effort = settings.effortWeight > 0 ? effortTerm(diagnostics.costOfTransport ?? 0, settings.effortWeight) : 1;
  const smoothness =
    settings.smoothnessWeight > 0 ? smoothnessTerm(diagnostics.relativeTorqueRate ?? 0, settings.smoothnessWeight) : 1;
  const limits = settings.limitWeight > 0 ? exp(-settings.limitWeight * (diagnostics.timeAtJointLimit ?? 0)) : 1;
  return thesisFitness * (settings.stopAtFall ? survived : 1) * gait * effort * smoothness * limits;
}

/** The smoothness term (beyond the thesis, docs/MODEL.md §6): exp(−s · R), R the joints' RMS rate
 *  of torque change over m·g·ℓ per second (dimensionless). People move so as to change their joint
 *  torques least (Uno, Kawato & Suzuki 1989's minimum torque-change model); a PD that reverses its
 *  torque each step pays the most. */
export function smoothnessTerm(relativeTorqueRate: number, weight: number): number {
  return exp(-weight * relativeTorqueRate);
}

/** The effort term (beyond the thesis, docs/MODEL.md §6): exp(−w · CoT), CoT the positive mechanical
 *  work of the joints over m·g·distance (a walker's cost of transport, dimensionless; a person's is
 *  about 0.05–0.1 mechanically). Positive work rather than Σ τ²·dt: it is what a body pays for,
 *  and it does not charge a torque that holds a joint still. */
export function effortTerm(costOfTransport: number, weight: number): number {
  return exp(-weight * costOfTransport);
}
