// One evaluation: genes → actuators → torques → physics → trace → fitness and diagnostics.
// A fresh world per call, so the same input gives the same result bit for bit (docs/MODEL.md §7.3).
import { ownBody } from '../core/individual-types.ts';
import { FALL_HEIGHT_FRACTION, GRAVITY } from '../core/constants.ts';
import { thesisHumanoid } from '../core/bodies.ts';
import { GaitAccumulator } from '../core/diagnostics.ts';
import { LIMIT_TOLERANCE } from '../core/gait-lab.ts';
import { FitnessAccumulator, evaluationFitness, sampleIsFinite } from '../core/fitness.ts';
import { createWalkerController } from '../core/genome.ts';
import { type SimulationSettings, stepsPerRun } from '../core/settings.ts';
import type {
  FitnessModules,
  GaitDiagnostics,
  IndividualType,
  SegmentTorques,
  TraceReference,
  TraceSample,
} from '../core/types.ts';
import { legLengthOf, type BodyDescription } from '../core/body.ts';
import type { AmmoModule } from './ammo.ts';
import { POSE_BODIES, POSE_STRIDE } from './body-layout.ts';
import { HumanoidWorld } from './humanoid.ts';

export { POSE_BODIES, POSE_STRIDE };

export interface SimulationOptions {
  /** Keep every step's sample (one per physics step: the samples the fitness reads). */
  trace?: boolean;
  /** Record body poses every this many steps, for drawing. */
  posesEvery?: number;
  /** The body simulated (its own trials too); the thesis's humanoid of the settings when absent. */
  body?: BodyDescription;
}

export interface SimulationResult {
  type: IndividualType;
  genes: number[];
  settings: SimulationSettings;
  /** F = H·V·D·S·PA (eq. 15); 0 when the physics went non-finite; scaled by the fraction of
   *  the evaluation survived when `stopAtFall` ended it early, and by the gait term with `gaitReward`. */
  fitness: number;
  modules: FitnessModules;
  diagnostics: GaitDiagnostics;
  reference: TraceReference;
  trace?: TraceSample[];
  /** Frames of (the body's bodies: POSE_BODIES for the thesis's) × POSE_STRIDE floats; frame k is at time k·posesEvery·dt. */
  poses?: Float32Array;
  /** With `trials`: each trial's F, in order (the evaluation's own F is combined with them). */
  trialFitness?: number[];
}

/** Runs one evaluation, and its trials if the settings have any (F is then the mean, the least, or
 *  the mean of those two, of the evaluation's F and theirs, as `trialScore` says; the rest is the
 *  evaluation's own). Genes and settings must be valid
 *  (see validateGenes, resolveSettings). */
export function simulate(
  ammo: AmmoModule,
  type: IndividualType,
  genes: readonly number[],
  settings: SimulationSettings,
  options: SimulationOptions = {},
): SimulationResult {
  const result = simulateOnce(ammo, type, genes, settings, options);
  if (settings.trials.length === 0) return result;
  const trialFitness = settings.trials.map(
    (trial) =>
      simulateOnce(
        ammo,
        type,
        genes,
        { ...settings, pushes: trial.pushes, slope: trial.slope, trials: [] },
        { body: options.body },
      ).fitness,
  );
  result.trialFitness = trialFitness;
  const mean = trialFitness.reduce((sum, f) => sum + f, result.fitness) / (trialFitness.length + 1);
  const worst = Math.min(result.fitness, ...trialFitness);
  result.fitness = settings.trialScore === 'mean' ? mean : settings.trialScore === 'worst' ? worst : (mean + worst) / 2;
  return result;
}

function simulateOnce(
  ammo: AmmoModule,
  type: IndividualType,
  genes: readonly number[],
  settings: SimulationSettings,
  options: SimulationOptions,
): SimulationResult {
  const controller = createWalkerController(type, genes, settings);
  const { dt } = settings;
  const steps = stepsPerRun(settings);
  // The manifold contacts cost a pass over Bullet's manifolds per step: read only when the gait or the trace needs them.
  const readContacts = settings.contact === 'manifold' || options.trace === true;
  const body = options.body ?? ownBody(type);
  const world = new HumanoidWorld(ammo, { ...settings, readContacts, ...(body ? { body } : {}) });
  try {
    const reference = world.reference;
    const fitness = new FitnessAccumulator(reference, settings.targetSpeed);
    const gait = new GaitAccumulator(reference, settings.contact);
    const trace: TraceSample[] | undefined = options.trace ? [] : undefined;
    const posesEvery = options.posesEvery;
    const poseFrame = new Float64Array(world.bodyCount * POSE_STRIDE);
    const poses = posesEvery ? new Float32Array((Math.floor(steps / posesEvery) + 1) * poseFrame.length) : undefined;
    if (poses) {
      world.bodyPoses(poseFrame);
      poses.set(poseFrame, 0);
    }
    const fallHeight = FALL_HEIGHT_FRACTION * reference.pelvisHeight;
    let sample = world.emptySample(trace !== undefined);
    world.sample(sample, 0);
    let taken = 0;
    /** The controller's torque channels (the thesis's four, and a body's ankles), read once. */
    let channels: string[] | undefined;
    // With an effort weight, each actuated joint's positive work, τ·Δθ a step when it is positive.
    const work = settings.effortWeight > 0 ? new WorkMeter(body ?? thesisHumanoid(settings), sample) : null;
    // With a smoothness weight, the torques' change from step to step.
    const torqueRate = settings.smoothnessWeight > 0 ? new TorqueRateMeter(dt) : null;
    // With a joint-limit weight, the time each limited joint spends on a limit.
    const limits = settings.limitWeight > 0 ? new LimitMeter(body ?? thesisHumanoid(settings)) : null;
    for (let step = 0; step < steps; step++) {
      // Torques are evaluated at the step's start, from the state then, and act over the step;
      // the sample is the state at its end.
      const t = step * dt;
      const torques = controller.torquesAt(t, sample);
      world.applyTorques(torques);
      world.step();
      if (trace && step > 0) sample = world.emptySample(true);
      world.sample(sample, (step + 1) * dt);
      channels ??= Object.keys(torques);
      copyTorques(channels, torques, sample.torques);
      work?.add(sample);
      torqueRate?.add(channels, sample.torques);
      limits?.add(sample);
      const finite = sampleIsFinite(sample);
      fitness.add(sample, finite);
      gait.add(sample, finite);
      trace?.push(sample);
      taken++;
      if (poses && posesEvery && (step + 1) % posesEvery === 0) {
        world.bodyPoses(poseFrame);
        poses.set(poseFrame, ((step + 1) / posesEvery) * poseFrame.length);
      }
      if (fitness.hasNonFinite) break;
      if (settings.stopAtFall && sample.pelvisHeight < fallHeight) break;
    }
    const survived = taken / steps;
    const diagnostics = gait.result();
    if (work) {
      diagnostics.positiveWork = work.total;
      diagnostics.costOfTransport = work.total / (world.totalMass * GRAVITY * Math.max(1, Math.abs(diagnostics.distance)));
    }
    if (limits) diagnostics.timeAtJointLimit = limits.largestShare();
    if (torqueRate) {
      diagnostics.torqueRateRms = torqueRate.rms();
      diagnostics.relativeTorqueRate =
        diagnostics.torqueRateRms / (world.totalMass * GRAVITY * legLengthOf(body ?? thesisHumanoid(settings)));
    }
    const result: SimulationResult = {
      type,
      genes: [...genes],
      settings,
      fitness: evaluationFitness(fitness.fitness(), survived, diagnostics, settings),
      modules: fitness.modules(),
      diagnostics,
      reference,
    };
    if (trace) result.trace = trace;
    if (poses)
      result.poses = taken === steps ? poses : poses.subarray(0, (Math.floor(taken / posesEvery!) + 1) * poseFrame.length);
    return result;
  } finally {
    world.destroy();
  }
}

/** The four torques of `from` into `to` (Object.assign's lookup of every key, each step, costs more). */
/** Every channel the controller gives into the sample's torques. */
function copyTorques(channels: readonly string[], from: SegmentTorques, to: SegmentTorques): void {
  const source = from as unknown as Record<string, number>;
  const target = to as unknown as Record<string, number>;
  for (const channel of channels) target[channel] = source[channel]!;
}

/** The RMS rate of change of every torque channel, N·m/s, over the steps after the first. */
class TorqueRateMeter {
  private sumOfSquares = 0;
  private count = 0;
  private last: number[] | null = null;

  constructor(private readonly dt: number) {}

  add(channels: readonly string[], torques: SegmentTorques): void {
    const values = torques as unknown as Record<string, number>;
    if (this.last === null) {
      this.last = channels.map((c) => values[c]!);
      return;
    }
    for (let i = 0; i < channels.length; i++) {
      const value = values[channels[i]!]!;
      const rate = (value - this.last[i]!) / this.dt;
      this.sumOfSquares += rate * rate;
      this.count++;
      this.last[i] = value;
    }
  }

  rms(): number {
    return this.count > 0 ? Math.sqrt(this.sumOfSquares / this.count) : 0;
  }
}

/** Per hinge with limits, the steps it spends within LIMIT_TOLERANCE of one (as the gait lab reads it). */
class LimitMeter {
  private readonly joints: { name: string; low: number; high: number }[];
  private readonly atLimit: number[];
  private steps = 0;

  constructor(body: BodyDescription) {
    this.joints = body.joints.flatMap((joint) => {
      const limits = joint.axes.length === 1 ? joint.axes[0]!.limits : null;
      return limits ? [{ name: joint.name, low: limits.low, high: limits.high }] : [];
    });
    this.atLimit = this.joints.map(() => 0);
  }

  add(sample: TraceSample): void {
    const angles = sample.joints as unknown as Record<string, number>;
    for (let i = 0; i < this.joints.length; i++) {
      const { name, low, high } = this.joints[i]!;
      const angle = angles[name]!;
      if (angle <= low + LIMIT_TOLERANCE || angle >= high - LIMIT_TOLERANCE) this.atLimit[i]!++;
    }
    this.steps++;
  }

  largestShare(): number {
    return this.steps > 0 ? Math.max(0, ...this.atLimit) / this.steps : 0;
  }
}

/** The joints' positive mechanical work: for each actuated axis, its channel's torque times its
 *  joint's change of angle over the step, summed where positive, J. */
class WorkMeter {
  total = 0;
  private readonly pairs: { channel: string; joint: string }[];
  private readonly last: number[];

  constructor(body: BodyDescription, start: TraceSample) {
    this.pairs = body.joints.flatMap((joint) =>
      joint.axes.flatMap((axis) => (axis.actuator === null ? [] : [{ channel: axis.actuator, joint: joint.name }])),
    );
    const angles = start.joints as unknown as Record<string, number>;
    this.last = this.pairs.map((p) => angles[p.joint]!);
  }

  add(sample: TraceSample): void {
    const angles = sample.joints as unknown as Record<string, number>;
    const torques = sample.torques as unknown as Record<string, number>;
    for (let i = 0; i < this.pairs.length; i++) {
      const pair = this.pairs[i]!;
      const angle = angles[pair.joint]!;
      const power = torques[pair.channel]! * (angle - this.last[i]!);
      if (power > 0) this.total += power;
      this.last[i] = angle;
    }
  }
}
