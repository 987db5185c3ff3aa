// Named experiment configurations (issue "make it walk"): each is one measured change from another,
// the thesis's values the default. Plain data, so the runner and the report read the same thing.
import type { DrawnPushes, EvolutionSettings, GeneRanges } from './evolution.ts';
import { resolveSettings, type SimulationSettings, type Trial } from './settings.ts';
import { settingsForType } from './individual-types.ts';
import { type IndividualType, THESIS_TYPES } from './types.ts';

export interface ExperimentConfig {
  name: string;
  description: string;
  types: readonly IndividualType[];
  seeds: number[];
  optimizer: EvolutionSettings['optimizer'];
  optimizerSettings: EvolutionSettings['optimizerSettings'];
  simulation: SimulationSettings;
  /** Stop each run after this many evaluations (the same budget for every optimiser). */
  evaluations: number;
  /** A config for the tests only: the report leaves it out unless it is named with --configs. */
  forTests?: boolean;
  /** Pushed trials drawn afresh for each generation (EvolutionSettings.drawnPushes). */
  drawnPushes?: DrawnPushes;
  /** The search's own ranges for some genes (EvolutionSettings.geneRanges). */
  geneRanges?: GeneRanges;
}

const ALL_TYPES: IndividualType[] = [1, 2, 3, 4, 5, 6];

/** A trial of pushes of 0.2 s, each [start s, force N]. */
function pushedTrial(...pushes: [number, number][]): Trial {
  return { pushes: pushes.map(([time, force]) => ({ time, force, duration: 0.2 })), slope: 0 };
}

/** The same trials with every push of `force` N, each in its own direction. */
function withForce(trials: readonly Trial[], force: number): Trial[] {
  return trials.map((trial) => ({
    ...trial,
    pushes: trial.pushes.map((push) => ({ ...push, force: Math.sign(push.force) * force })),
  }));
}

/** The robust training's slope trials: ±5°, alone for searches whose pushed trials are all drawn. */
const SLOPE_TRIALS: Trial[] = [
  { pushes: [], slope: 5 },
  { pushes: [], slope: -5 },
];

/** Type 7's robust training (walk-robust and the searches after it): 10 s evaluations that stop at
 *  a fall, the gait term, V aiming at 0.9 m/s, and four trials besides — pushed three times forward
 *  and back at two sets of staggered times, and on ±5°. Speculative limits armed every step and the
 *  explicit pelvis PD, as their runs were made (before "near" and the stable PD were new runs'). */
const ROBUST_TRAINING = {
  limits: 'speculative',
  pelvisPd: 'explicit',
  stopAtFall: true,
  gaitReward: true,
  seconds: 10,
  targetSpeed: 0.9,
  trials: [pushedTrial([2.5, 150], [5, -150], [7.5, 150]), pushedTrial([3.7, -150], [6.2, 150], [8.7, -150]), ...SLOPE_TRIALS],
};

/** walk-balance's training: the robust one with same-foot touch-downs charged (a = 4) and the pelvis
 *  held by the stable PD. */
const BALANCE_TRAINING = { ...ROBUST_TRAINING, alternationWeight: 4, pelvisPd: 'stable' } as const;

/** The robust training's trials and two more pushed ones, at other phases of the gait. */
const PUSHED_TRIALS: Trial[] = [
  ...ROBUST_TRAINING.trials,
  pushedTrial([3.1, 150], [5.6, -150], [8.1, 150]),
  pushedTrial([4.3, -150], [6.8, 150], [9.3, -150]),
];

/** walk-balance's training with V aiming at 0.925 m/s, between 0.9 and walk-balance-steady's 0.95. */
const BETWEEN_TRAINING = { ...BALANCE_TRAINING, targetSpeed: 0.925 } as const;

/** Two pushed trials drawn afresh each generation, as the robust training's: three pushes of 150 N
 *  for 0.2 s each, forward or back, at times drawn in 2–9.5 s. */
const DRAWN_PUSHED_TRIALS: DrawnPushes = { trials: 2, pushes: 3, force: 150, duration: 0.2, first: 2, last: 9.5 };

/** As many drawn pushed trials as the robust training and walk-balance-drawn have pushed ones. */
const ALL_DRAWN_PUSHED_TRIALS: DrawnPushes = { ...DRAWN_PUSHED_TRIALS, trials: 4 };

/** Type 7's balance feedback searched with SIMBICON's signs only (Yin et al. 2007: the swing foot
 *  placed further ahead the further ahead and the faster the pelvis goes): the genes' ranges allow
 *  either sign, and the searches that settle on negative gains walk but cannot catch a fall back. */
const SIMBICON_SIGNS: GeneRanges = { 'bal.feedback.distance': [0, 3], 'bal.feedback.velocity': [0, 1.5] };

/** CMA-ES restarting (IPOP) once 40 generations in a row improve the best F by less than 0.005. */
/** Type 8's searches: 10 s that stop at a fall, the gait term with same-foot steps charged, V at
 *  1 m/s and the effort term; no pushed or sloped trials (with the robust training's, F stayed below
 *  0.001 for 2,500 evaluations). */
const PERSON_TRAINING = {
  stopAtFall: true,
  gaitReward: true,
  seconds: 10,
  alternationWeight: 4,
  targetSpeed: 1,
  effortWeight: 1,
} as const;
/** With the joints on a stable PD and the torque changes charged (docs/RESULTS.md §6.1). */
const SMOOTH_PERSON_TRAINING = { ...PERSON_TRAINING, jointPd: 'stable', smoothnessWeight: 1 } as const;

const QUICK_RESTARTS = { stallGenerations: 40, fitnessTolerance: 0.005 };

/** A CMA-ES search of `type` on seeds 1–3, `simulation` over the type's new-run settings. */
function cmaesSearch(
  type: IndividualType,
  name: string,
  description: string,
  simulation: Partial<Record<keyof SimulationSettings, unknown>>,
  optimizerSettings: ExperimentConfig['optimizerSettings'],
  evaluations: number,
): ExperimentConfig {
  return {
    name,
    description,
    types: [type],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings,
    simulation: settingsForType(type, simulation),
    evaluations,
  };
}

/** A type-7 search (3,500 evaluations unless told). */
function balanceSearch(
  name: string,
  description: string,
  simulation: Partial<Record<keyof SimulationSettings, unknown>>,
  optimizerSettings: ExperimentConfig['optimizerSettings'] = {},
  evaluations = 3_500,
): ExperimentConfig {
  return cmaesSearch(7, name, description, simulation, optimizerSettings, evaluations);
}

/** A type-8 search of 4,800 evaluations. */
function personSearch(
  name: string,
  description: string,
  training: Partial<Record<keyof SimulationSettings, unknown>>,
): ExperimentConfig {
  return cmaesSearch(8, name, description, training, {}, 4_800);
}

/** A search as walk-balance-between's (CMA-ES with quick restarts, 6,000 evaluations) with its two
 *  more pushed trials drawn afresh each generation, `simulation` over its training. */
function drawnSearch(
  name: string,
  description: string,
  simulation: Partial<Record<keyof SimulationSettings, unknown>>,
  drawnPushes: DrawnPushes = DRAWN_PUSHED_TRIALS,
): ExperimentConfig {
  return {
    ...balanceSearch(name, description, { ...BETWEEN_TRAINING, ...simulation }, QUICK_RESTARTS, 6_000),
    drawnPushes,
  };
}

/** What makes walking emerge (measured in docs/RESULTS.md): feet sensed by type 6's state machine,
 *  an anatomical knee, evaluations that stop at a fall, a gait term in F, 10 s evaluations. */
const WALK_SIMULATION = resolveSettings({ knee: 'anatomical', stopAtFall: true, gaitReward: true, seconds: 10 });

/** walk-balance-drawn-mean-worst with its feedback gains searched with SIMBICON's signs. */
const SIGNED_SEARCH: ExperimentConfig = {
  ...drawnSearch(
    'walk-balance-drawn-mean-worst-signed',
    "walk-balance-drawn-mean-worst with the balance feedback's two gains searched with SIMBICON's signs only (bal.feedback.distance in [0, 3], bal.feedback.velocity in [0, 1.5]), against the walkers whose negative gains fall back on +5°.",
    { trialScore: 'mean-worst' },
  ),
  geneRanges: SIMBICON_SIGNS,
};

export const EXPERIMENTS: Record<string, ExperimentConfig> = {
  thesis: {
    name: 'thesis',
    description:
      "The thesis's own configuration: GA (roulette, elitism 1, crossover 0.9, mutation 0.3), population 50, 1000 generations, 4 s evaluations, thesis fitness.",
    types: THESIS_TYPES,
    seeds: [1],
    optimizer: 'ga',
    optimizerSettings: {},
    simulation: resolveSettings({}),
    evaluations: 49_001,
  },
  'thesis-30-seeds': {
    name: 'thesis-30-seeds',
    description:
      "The thesis's configuration with 30 seeds per type (150 runs): a sweep for a cluster (deploy/slurm, deploy/kubernetes).",
    types: THESIS_TYPES,
    seeds: Array.from({ length: 30 }, (_, i) => i + 1),
    optimizer: 'ga',
    optimizerSettings: {},
    simulation: resolveSettings({}),
    evaluations: 49_001,
  },
  'thesis-3-seeds': {
    name: 'thesis-3-seeds',
    description:
      "The thesis's configuration, 3 seeds per type (15 runs), at the new runs' settings (types 1–5: Δt 1/100 s, speculative joint limits): the baseline of docs/RESULTS.md §1.",
    types: THESIS_TYPES,
    seeds: [1, 2, 3],
    optimizer: 'ga',
    optimizerSettings: {},
    // Types 1–5 share one simulation default in the type table, so the first stands for all.
    // As its runs were made: torques as forces, limits armed every step (the settings came after them).
    simulation: settingsForType(1, { actuation: 'force', limits: 'speculative' }),
    evaluations: 49_001,
  },
  walk: {
    name: 'walk',
    description:
      'Type 6 (stance/swing state machine), CMA-ES, anatomical knee, stop at a fall, gait term in F, 10 s evaluations.',
    types: [6],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: WALK_SIMULATION,
    evaluations: 2_400,
  },
  'walk-no-gait-term': {
    name: 'walk-no-gait-term',
    description: 'As walk, without the gait term: the thesis fitness with stop-at-fall.',
    types: [6],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: { ...WALK_SIMULATION, gaitReward: false },
    evaluations: 2_400,
  },
  'walk-thesis-knee': {
    name: 'walk-thesis-knee',
    description: "As walk, with the thesis's free knee (−π..π) instead of the anatomical one.",
    types: [6],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: { ...WALK_SIMULATION, knee: 'thesis' },
    evaluations: 2_400,
  },
  'walk-joint-torques': {
    name: 'walk-joint-torques',
    description: 'As walk, with internal (joint-mode) torques: each actuator pushes its parent back.',
    types: [6],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: { ...WALK_SIMULATION, torqueMode: 'joint' },
    evaluations: 2_400,
  },
  'walk-free-pelvis': {
    name: 'walk-free-pelvis',
    description:
      'Type 7 on a free pelvis with internal torques and anatomical knees (nothing external holds it up), CMA-ES, stop at a fall, gait term in F, 10 s evaluations.',
    types: [7],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    // Found with contact read by height (before the manifolds): kept so, so that its runs reproduce.
    simulation: settingsForType(7, {
      stopAtFall: true,
      gaitReward: true,
      seconds: 10,
      contact: 'height',
      actuation: 'force',
      limits: 'speculative',
      pelvisPd: 'explicit',
    }),
    evaluations: 6_000,
  },
  'walk-robust': balanceSearch(
    'walk-robust',
    'walk-free-pelvis made robust: each evaluation also walks pushed twice (150 N for 0.2 s, three pushes each, forward and back, at staggered times) and on ±5° slopes, F the mean of the five; V aims at 0.9 m/s.',
    // As walk-free-pelvis: the gait term's slip and touch-downs by foot height, and torques as
    // forces, as its runs were made.
    { ...ROBUST_TRAINING, contact: 'height', actuation: 'force' },
  ),
  'walk-grip': balanceSearch(
    'walk-grip',
    'walk-robust with the torques reaching Bullet as impulses its solver sees (actuation "impulse": the feet hold where friction allows) and the gait term reading the feet from the contact manifolds.',
    ROBUST_TRAINING,
  ),
  'walk-alternate': balanceSearch(
    'walk-alternate',
    'walk-grip with same-foot touch-downs charged: the gait term times (share of touch-downs on the other foot)^4, so a skipping gait no longer scores as a walk.',
    { ...ROBUST_TRAINING, alternationWeight: 4 },
  ),
  'walk-balance': balanceSearch(
    'walk-balance',
    'walk-alternate with the pelvis held by a stable PD (pelvisPd "stable"): the explicit PD\'s damping overshoots the pelvis\'s small inertia each step and chatters between the torque caps.',
    BALANCE_TRAINING,
  ),
  'walk-balance-wide': balanceSearch(
    'walk-balance-wide',
    'walk-balance with twice the CMA-ES population (24 a generation), against the seeds that settle on a fall.',
    BALANCE_TRAINING,
    { populationSize: 24 },
  ),
  'walk-balance-a2': balanceSearch(
    'walk-balance-a2',
    'walk-balance with half the charge on same-foot touch-downs (alternation weight 2), against the seeds that settle on a fall.',
    { ...BALANCE_TRAINING, alternationWeight: 2 },
  ),
  'walk-balance-pushed': balanceSearch(
    'walk-balance-pushed',
    'walk-balance-a2 pushed at twice as many phases of the gait: two more trials of three staggered 150 N pushes (six trials and the unpushed walk in each evaluation).',
    {
      ...BALANCE_TRAINING,
      alternationWeight: 2,
      trials: PUSHED_TRIALS,
    },
  ),
  'walk-balance-restarts': balanceSearch(
    'walk-balance-restarts',
    'walk-balance with CMA-ES restarting (IPOP: a new random mean, twice the population) once 40 generations in a row improve the best F by less than 0.005, against the seeds that settle on standing or falling.',
    BALANCE_TRAINING,
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-long': balanceSearch(
    'walk-balance-long',
    'walk-balance-restarts with twice the evaluations (12,000): its runs to the last bit up to 6,000, then further restarts.',
    BALANCE_TRAINING,
    QUICK_RESTARTS,
    12_000,
  ),
  'walk-balance-brisk': balanceSearch(
    'walk-balance-brisk',
    'walk-balance-restarts with V aiming at 1.0 m/s instead of 0.9 (30 m in 30 s).',
    { ...BALANCE_TRAINING, targetSpeed: 1 },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-brisk-grip': balanceSearch(
    'walk-balance-brisk-grip',
    "walk-balance-brisk with the feet's slip weighed five times as much (slip weight 5: a slip of 8 % of the distance costs a third of F), against the brisk walkers' 6–9.5 % slip.",
    { ...BALANCE_TRAINING, targetSpeed: 1, slipWeight: 5 },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-steady': balanceSearch(
    'walk-balance-steady',
    "walk-balance-restarts with V aiming at 0.95 m/s, between its 0.9 (walkers 0.7 m short of 25 m in 30 s) and walk-balance-brisk's 1.0 (slip and pushes lost).",
    { ...BALANCE_TRAINING, targetSpeed: 0.95 },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-between': balanceSearch(
    'walk-balance-between',
    "walk-balance-restarts with V aiming at 0.925 m/s, between its 0.9 (walkers that survive 9–10 pushes but walk 24.3–24.9 m in 30 s) and walk-balance-steady's 0.95 (25.5–30.8 m, but 4–7 pushes).",
    BETWEEN_TRAINING,
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-between-pushed': balanceSearch(
    'walk-balance-between-pushed',
    "walk-balance-between pushed at twice as many phases of the gait: walk-balance-steady-pushed's six trials at V 0.925 m/s instead of 0.95.",
    { ...BETWEEN_TRAINING, trials: PUSHED_TRIALS },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-drawn': drawnSearch(
    'walk-balance-drawn',
    "walk-balance-between-pushed with its two more pushed trials drawn afresh each generation (three pushes of 150 N for 0.2 s each, forward or back, at times drawn in 2–9.5 s) instead of at fixed times, against walkers that learn the trials' push times.",
    {},
  ),
  'walk-balance-drawn-grip': drawnSearch(
    'walk-balance-drawn-grip',
    "walk-balance-drawn with the feet's slip weighed twice (slip weight 2), against its walkers' 5.4–8.5 % slip.",
    { slipWeight: 2 },
  ),
  'walk-balance-drawn-grip4': drawnSearch(
    'walk-balance-drawn-grip4',
    'walk-balance-drawn-grip with the slip weighed four times (slip weight 4: a slip of 6 % of the distance costs a fifth of F).',
    { slipWeight: 4 },
  ),
  'walk-balance-drawn-all': drawnSearch(
    'walk-balance-drawn-all',
    "walk-balance-drawn with every pushed trial drawn: four trials of three drawn pushes and the two slopes, where it kept the robust training's two pushed trials at fixed times.",
    { trials: SLOPE_TRIALS },
    ALL_DRAWN_PUSHED_TRIALS,
  ),
  'walk-balance-drawn-all-grip': drawnSearch(
    'walk-balance-drawn-all-grip',
    "walk-balance-drawn-all with the feet's slip weighed twice (slip weight 2).",
    { trials: SLOPE_TRIALS, slipWeight: 2 },
    ALL_DRAWN_PUSHED_TRIALS,
  ),
  'walk-balance-drawn-remeasured': drawnSearch(
    'walk-balance-drawn-remeasured',
    "walk-balance-drawn keeping as its best the walker that scores highest when each generation's best is measured again on one draw fixed for the run (remeasureBest), not on its own generation's draw.",
    {},
    { ...DRAWN_PUSHED_TRIALS, remeasureBest: true },
  ),
  'walk-balance-drawn-mean-worst': drawnSearch(
    'walk-balance-drawn-mean-worst',
    'walk-balance-drawn with F the mean of the trials\' mean and their worst (trialScore "mean-worst"), so that a push lost costs more than a seventh of F.',
    { trialScore: 'mean-worst' },
  ),
  'walk-balance-drawn4-mean-worst': drawnSearch(
    'walk-balance-drawn4-mean-worst',
    'walk-balance-drawn-mean-worst with four pushes in each drawn trial instead of three (the same trials, more pushes in them), against the pushes its seed 2 loses.',
    { trialScore: 'mean-worst' },
    { ...DRAWN_PUSHED_TRIALS, pushes: 4 },
  ),
  'walk-balance-drawn-mean-worst-remeasured': drawnSearch(
    'walk-balance-drawn-mean-worst-remeasured',
    'walk-balance-drawn-mean-worst keeping its best as walk-balance-drawn-remeasured does: the same searches, another walker kept.',
    { trialScore: 'mean-worst' },
    { ...DRAWN_PUSHED_TRIALS, remeasureBest: true },
  ),
  'walk-balance-drawn-all-mean-worst': drawnSearch(
    'walk-balance-drawn-all-mean-worst',
    'walk-balance-drawn-all with the mean-worst trial score, as walk-balance-drawn-mean-worst.',
    { trials: SLOPE_TRIALS, trialScore: 'mean-worst' },
    ALL_DRAWN_PUSHED_TRIALS,
  ),
  'walk-balance-drawn-mean-worst-signed': SIGNED_SEARCH,
  'walk-balance-signed': {
    ...SIGNED_SEARCH,
    name: 'walk-balance-signed',
    description:
      "walk-balance-drawn-mean-worst-signed with a budget that fits the issue's 10 minutes: 5,000 evaluations (8 min 52 s at its slowest seed's 9.4 evaluations/s with 2 workers), where it ran 6,000.",
    evaluations: 5_000,
  },
  'walk-balance-steady-mean-worst': balanceSearch(
    'walk-balance-steady-mean-worst',
    'walk-balance-steady with F the mean of the trials\' mean and their worst (trialScore "mean-worst"), against the steady walkers\' forward pushes lost (4 and 6 of 10 survived).',
    { ...BALANCE_TRAINING, targetSpeed: 0.95, trialScore: 'mean-worst' },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-uphill': balanceSearch(
    'walk-balance-uphill',
    'walk-balance-steady-mean-worst with one more trial on +2.5°, a step towards the +5° that its walkers gave up (they fall within 1.5 s of starting uphill).',
    {
      ...BALANCE_TRAINING,
      targetSpeed: 0.95,
      trialScore: 'mean-worst',
      trials: [...ROBUST_TRAINING.trials, { pushes: [], slope: 2.5 }],
    },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-steady-pushed': balanceSearch(
    'walk-balance-steady-pushed',
    'walk-balance-steady pushed at twice as many phases of the gait: the two more trials of walk-balance-pushed (six trials and the unpushed walk in each evaluation).',
    { ...BALANCE_TRAINING, targetSpeed: 0.95, trials: PUSHED_TRIALS },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-steady-forward': balanceSearch(
    'walk-balance-steady-forward',
    'walk-balance-steady-pushed with one more trial of three pushes forward (at 2.8, 5.3 and 7.8 s), against the forward pushes its walkers lose.',
    { ...BALANCE_TRAINING, targetSpeed: 0.95, trials: [...PUSHED_TRIALS, pushedTrial([2.8, 150], [5.3, 150], [7.8, 150])] },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-steady-strong': balanceSearch(
    'walk-balance-steady-strong',
    "walk-balance-steady-pushed with its pushes a third stronger (200 N for 0.2 s) than the test's 150 N, against walkers that survive 150 N only at some phases of the gait.",
    { ...BALANCE_TRAINING, targetSpeed: 0.95, trials: withForce(PUSHED_TRIALS, 200) },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-steady-pushed-long': balanceSearch(
    'walk-balance-steady-pushed-long',
    'walk-balance-steady-pushed with twice the evaluations (12,000): its runs to the last bit up to 6,000, then further restarts.',
    { ...BALANCE_TRAINING, targetSpeed: 0.95, trials: PUSHED_TRIALS },
    QUICK_RESTARTS,
    12_000,
  ),
  'walk-balance-worst': balanceSearch(
    'walk-balance-worst',
    'walk-balance-restarts with F the worst of the evaluation\'s and its trials\' (trialScore "worst") instead of their mean, which let a genome give up the +5° trial (fall at once) and keep four fifths of its F.',
    { ...BALANCE_TRAINING, trialScore: 'worst' },
    QUICK_RESTARTS,
    6_000,
  ),
  'walk-balance-mean-worst': balanceSearch(
    'walk-balance-mean-worst',
    'walk-balance-worst with F the mean of the trials\' mean and their worst (trialScore "mean-worst"): giving up a trial still costs more than half of F, but genomes that all fall early are told apart by the mean, where the worst alone left them at F ≈ 0.003 and restarted them.',
    { ...BALANCE_TRAINING, trialScore: 'mean-worst' },
    QUICK_RESTARTS,
    6_000,
  ),
  'compare-ga': {
    name: 'compare-ga',
    description: 'GA (thesis settings) on every type under the walk fitness, for the GA / CMA-ES comparison.',
    types: ALL_TYPES,
    seeds: [1, 2, 3],
    optimizer: 'ga',
    optimizerSettings: {},
    simulation: WALK_SIMULATION,
    evaluations: 2_400,
  },
  smoke: {
    name: 'smoke',
    description:
      'A few seconds per run, for the sharding and cluster tests: GA, population 8, 25 generations, 2 s evaluations, thesis fitness.',
    types: [1, 3],
    seeds: [1, 2],
    optimizer: 'ga',
    optimizerSettings: { populationSize: 8 },
    simulation: resolveSettings({ seconds: 2 }),
    // 8 in the first generation, then 7 a generation (the elite is not evaluated again): 25 generations.
    evaluations: 176,
    forTests: true,
  },
  'walk-person': personSearch(
    'walk-person',
    "Type 8, the body with a trunk and ankles: CMA-ES, 10 s evaluations that stop at a fall, the gait term with same-foot steps charged (a = 4), V aiming at 1 m/s and the effort term (w = 1); no pushed or sloped trials (with the robust training's, F stayed below 0.001 for 2,500 evaluations).",
    PERSON_TRAINING,
  ),
  'walk-person-smooth': personSearch(
    'walk-person-smooth',
    "walk-person with smooth joints: every PD on the state at the step's end, its targets (kept 0.1 rad inside the knees' and ankles' ranges) through the 40 ms lag (jointPd 'stable'); the smoothness term (s = 1) beside the effort term.",
    SMOOTH_PERSON_TRAINING,
  ),
  'walk-person-smoother': personSearch(
    'walk-person-smoother',
    'walk-person-smooth with the torque changes charged twice as much (s = 2).',
    { ...SMOOTH_PERSON_TRAINING, smoothnessWeight: 2 },
  ),
  'walk-person-smooth-limits': personSearch(
    'walk-person-smooth-limits',
    'walk-person-smooth with the joint-limit term (l = 5): its walkers rest their ankles on the dorsiflexion stop 19–42 % of the time.',
    { ...SMOOTH_PERSON_TRAINING, limitWeight: 5 },
  ),
  'walk-person-3d': {
    name: 'walk-person-3d',
    description:
      "Type 9, the person body in 3D (SIMBICON's balance in both planes): CMA-ES, 10 s evaluations at 1/240 s that stop at a fall, V aiming at 1 m/s, as walk-person but without the gait term or the effort term: every random genome falls within 1.4 s with at most 4 alternating touch-downs, where the gait term makes F 0 and leaves the search nothing to climb.",
    types: [9],
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: settingsForType(9, { stopAtFall: true, seconds: 10, targetSpeed: 1 }),
    evaluations: 12_000,
  },
  'smoke-quick': {
    name: 'smoke-quick',
    description: "smoke in 8 generations (50 evaluations a run), for the unit suite's sharding test.",
    types: [1, 3],
    seeds: [1, 2],
    optimizer: 'ga',
    optimizerSettings: { populationSize: 8 },
    simulation: resolveSettings({ seconds: 1 }),
    evaluations: 50,
    forTests: true,
  },
  'compare-cmaes': {
    name: 'compare-cmaes',
    description: 'CMA-ES on every type under the walk fitness, for the GA / CMA-ES comparison.',
    types: ALL_TYPES,
    seeds: [1, 2, 3],
    optimizer: 'cmaes',
    optimizerSettings: {},
    simulation: WALK_SIMULATION,
    evaluations: 2_400,
  },
};

export function runFileName(type: IndividualType, seed: number): string {
  return `type${type}-seed${seed}.json`;
}

/** The finished run's 30 s replay entry, kept beside its run file for summary.json. */
export function runEntryFileName(type: IndividualType, seed: number): string {
  return `type${type}-seed${seed}.summary.json`;
}

/** One run of a sweep: a type and a seed of a configuration. */
export interface SweepRun {
  type: IndividualType;
  seed: number;
}

/**
 * The runs of a sweep in their stated order, the one every shard and `--status` use: type by type
 * in the order given, and within a type its seeds in the order given. Duplicates are dropped.
 */
export function sweepRuns(types: readonly IndividualType[], seeds: readonly number[]): SweepRun[] {
  const runs: SweepRun[] = [];
  for (const type of new Set(types)) for (const seed of new Set(seeds)) runs.push({ type, seed });
  return runs;
}

/** The I-th of N shards of a sweep, 0 <= index < count (as Slurm's array task id and Kubernetes' completion index count). */
export interface Shard {
  index: number;
  count: number;
}

/** Parses "I/N"; throws a RangeError with a one-line message for anything else. */
export function parseShard(text: string): Shard {
  const match = /^\s*(\d+)\s*\/\s*(\d+)\s*$/.exec(text);
  if (!match) throw new RangeError(`--shard must be I/N with whole numbers, 0 <= I < N (e.g. 0/4), got '${text}'`);
  const index = Number(match[1]);
  const count = Number(match[2]);
  if (count < 1 || !Number.isSafeInteger(count)) throw new RangeError(`--shard ${text}: the shard count N must be at least 1`);
  if (index >= count) throw new RangeError(`--shard ${text}: the shard index I must be below N (0 to ${count - 1})`);
  return { index, count };
}

/** The runs of one shard: dealt round-robin, run k of the stated order to shard k mod N. */
export function shardRuns<T>(runs: readonly T[], shard: Shard): T[] {
  return runs.filter((_, k) => k % shard.count === shard.index);
}
