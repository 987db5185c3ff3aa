// Every simulation setting, declared once: what it means (help, with its unit), its value for new
// walks and runs, what its absence means in a link, file or saved run made before it existed, its
// command-line flag, its share-link key, its words (for a choice), and its kind (how it is checked
// and written as text). src/core/settings.ts derives the rest: the SimulationSettings type,
// resolveSettings; src/cli/simulation-flags.ts the flags and --help; src/app/share.ts the links;
// src/app/controls.ts the page's model options. A new setting is one entry here and its use.
import { FITNESS } from './constants.ts';
import {
  ACTUATION_MODES,
  CONTACT_MODES,
  KNEE_MODES,
  LIMIT_MODES,
  PELVIS_MODES,
  PELVIS_PD_MODES,
  PHASE_MODES,
  TORQUE_MODES,
  TRIAL_SCORE_MODES,
  CONTACT_FORCE_MODES,
  JOINT_PD_MODES,
} from './modes.ts';
import {
  ALTERNATION_WEIGHT_RANGE,
  booleanSetting,
  choiceSetting,
  declared,
  EFFORT_WEIGHT_RANGE,
  SMOOTHNESS_WEIGHT_RANGE,
  LIMIT_WEIGHT_RANGE,
  exactDecimal,
  MAX_DT,
  numberFromText,
  numberSetting,
  type Push,
  pushList,
  pushText,
  SLIP_WEIGHT_RANGE,
  slopeOf,
  TARGET_SPEED_RANGE,
  thrown,
  type Trial,
  trialList,
  trialsText,
} from './setting-kinds.ts';

/** Every simulation setting, in the order files, links and --help write them. */
export const SETTINGS = {
  dt: numberSetting(
    {
      help: 'physics time step, s',
      label: 'physics step (s)',
      // 1/120 s, the step before each type had its own, so that everything made before replays.
      newRun: 1 / 120,
      flag: 'dt',
      linkKey: 'dt',
      inFirstLinks: true,
      placeholder: 'S',
    },
    { expects: 'a positive number', above: 0, max: MAX_DT, tooLarge: `must be at most ${MAX_DT} s` },
  ),
  solverIterations: numberSetting(
    { help: 'constraint solver iterations per step', label: 'solver iterations', newRun: 10, flag: 'iterations', linkKey: 'it' },
    { expects: 'a whole number in 1..1000', min: 1, max: 1000, integer: true },
  ),
  seconds: numberSetting(
    {
      help: 'simulated time of one evaluation, s',
      label: 'evaluation (s)',
      newRun: 4,
      flag: 'seconds',
      linkKey: 's',
      inFirstLinks: true,
      placeholder: 'S',
    },
    { expects: 'a positive number', above: 0 },
  ),
  torqueMode: choiceSetting(TORQUE_MODES, {
    help: 'where an actuator torque acts',
    label: 'torque',
    newRun: 'segment',
    flag: 'torque',
    linkKey: 'tq',
    inFirstLinks: true,
    words: { segment: "on the segment alone (the thesis's)", joint: 'on the segment, and its opposite on the parent' },
  }),
  phaseMode: choiceSetting(PHASE_MODES, {
    help: "the right leg's phase offset from the left",
    label: 'phase offset',
    newRun: 'seed',
    flag: 'phase',
    linkKey: 'ph',
    inFirstLinks: true,
    words: { seed: 'π/2 s, as eq. 14 writes (the thesis)', 'half-period': "half the actuator's period" },
  }),
  knee: choiceSetting(KNEE_MODES, {
    help: "the knee's range",
    label: 'knee',
    newRun: 'thesis',
    flag: 'knee',
    linkKey: 'kn',
    inFirstLinks: true,
    words: { thesis: "free over −π..π (the thesis's)", anatomical: 'flexion only (docs/MODEL.md §2.3)' },
  }),
  // Ends at the first fall; the modules then average over the time survived, scaled by its share
  // of the evaluation (docs/MODEL.md §6).
  stopAtFall: booleanSetting({
    help: 'end an evaluation at the first fall',
    label: 'stop at the first fall',
    newRun: false,
    flag: 'stop-at-fall',
    linkKey: 'fall',
    inFirstLinks: true,
  }),
  gaitReward: booleanSetting({
    help: 'multiply F by the gait term: alternating touch-downs at a walking cadence (docs/MODEL.md §6)',
    label: 'reward a gait',
    newRun: false,
    flag: 'gait-reward',
    linkKey: 'gr',
  }),
  // "motor": the hinge motor brakes a joint predicted to pass its limit, and a step that may reach a
  // limit is split in three. "speculative": each limited joint's nearer limit armed every step as a
  // one-sided bound on its rate. "near": the same bound, armed only in a step in which the joint may
  // reach its limit (docs/MODEL.md §2.1).
  limits: choiceSetting(LIMIT_MODES, {
    help: 'how the joint limits are held',
    label: 'joint limits',
    newRun: 'near',
    absent: 'motor',
    flag: 'limits',
    linkKey: 'lim',
    words: {
      motor: 'a motor brakes a joint about to pass its limit (old walks)',
      speculative: 'a bound on the rate, armed every step',
      near: 'a bound on the rate, armed near the limit',
    },
  }),
  pelvis: choiceSetting(PELVIS_MODES, {
    help: 'whether the pelvis may turn',
    label: 'pelvis',
    newRun: 'locked',
    flag: 'pelvis',
    linkKey: 'pv',
    words: {
      locked: "cannot rotate: an outside torque holds it upright (the thesis's)",
      free: 'turns in pitch; only gravity and the ground act from outside',
    },
  }),
  // Both contacts: docs/MODEL.md §6.1.
  contact: choiceSetting(CONTACT_MODES, {
    help: 'how the gait reads foot contact and slip',
    label: 'foot contact',
    newRun: 'manifold',
    absent: 'height',
    flag: 'contact',
    linkKey: 'ct',
    words: {
      height: 'a foot within millimetres of the ground is down (old walks)',
      manifold: "Bullet's contact points; slip at the contact",
    },
  }),
  // "force": applyTorque, which Bullet's solver leaves out when it solves the contacts and joints, so a
  // torqued body slides on its contact at a speed that grows with the torque (docs/MODEL.md §2.3).
  actuation: choiceSetting(ACTUATION_MODES, {
    help: 'how the torques reach Bullet',
    label: 'actuation',
    newRun: 'impulse',
    absent: 'force',
    flag: 'actuation',
    linkKey: 'ac',
    words: {
      force: 'applyTorque, whose effect Bullet adds after the solve (old walks)',
      impulse: 'an angular impulse before each step, which contacts and joints see',
    },
  }),
  // "explicit": a PD on the pitch and rate as the step begins, which at kd·Δt/I > 2 overshoots each
  // step and chatters; "stable": the gains on the state at the step's end (Tan, Liu & Turk 2011;
  // docs/MODEL.md §8).
  pelvisPd: choiceSetting(PELVIS_PD_MODES, {
    help: 'how type 7 holds its pelvis upright',
    label: 'pelvis PD',
    newRun: 'explicit',
    flag: 'pelvis-pd',
    linkKey: 'pp',
    words: {
      explicit: 'a PD on the state as the step begins, which chatters at high damping (old walks)',
      stable: "a PD on the state at the step's end",
    },
  }),
  // "activated": the explicit PD's torque through a 40 ms activation, which with the gains the search
  // finds rings at about 10 Hz after every touch-down; "stable": the PD on the state at the step's end
  // with the load its joint turns, its targets moving through the 40 ms lag (docs/MODEL.md §8.1).
  jointPd: choiceSetting(JOINT_PD_MODES, {
    help: "how type 8's joints follow their targets",
    label: 'joint PD',
    newRun: 'activated',
    flag: 'joint-pd',
    linkKey: 'jp',
    words: {
      activated: "an explicit PD's torque through a 40 ms activation (old walks)",
      stable: "a PD on the state at the step's end, its targets through the 40 ms lag",
    },
  }),
  pushes: declared<Push[]>({
    namesItself: true,
    help: "pushes on the pelvis, 'T:F:D,…' (start s, force N along the walk, duration s)",
    label: 'pushes',
    newRun: [],
    absent: [],
    flag: 'push',
    linkKey: 'push',
    inFirstLinks: false,
    placeholder: 'LIST',
    check: thrown(pushList),
    toText: (pushes) => pushes.map(pushText).join(','),
    fromText: (text) => text,
  }),
  slope: declared<number>({
    namesItself: true,
    help: 'ground slope, degrees (+ uphill along the walk); heights are read from the ground under the pelvis',
    label: 'slope (°)',
    newRun: 0,
    absent: 0,
    flag: 'slope',
    linkKey: 'sl',
    inFirstLinks: false,
    placeholder: 'DEG',
    check: thrown(slopeOf),
    toText: exactDecimal,
    fromText: numberFromText,
  }),
  targetSpeed: numberSetting(
    {
      help: "V's target speed along the walk, m/s (eq. 17)",
      label: 'target speed (m/s)',
      newRun: FITNESS.targetSpeed,
      flag: 'target-speed',
      linkKey: 'vt',
      placeholder: 'M/S',
    },
    { expects: `a number of m/s in ${TARGET_SPEED_RANGE.min}..${TARGET_SPEED_RANGE.max}`, ...TARGET_SPEED_RANGE },
  ),
  slipWeight: numberSetting(
    {
      help: "the gait term's weight w on the feet's slip: F × exp(−w · slip / distance)",
      label: 'slip weight',
      newRun: FITNESS.slipWeight,
      flag: 'slip-weight',
      linkKey: 'sw',
      placeholder: 'W',
    },
    { expects: `a number in ${SLIP_WEIGHT_RANGE.min}..${SLIP_WEIGHT_RANGE.max}`, ...SLIP_WEIGHT_RANGE },
  ),
  alternationWeight: numberSetting(
    {
      help: "the gait term's weight a on alternation: F × (share of touch-downs on the other foot)^a",
      label: 'alternation weight',
      newRun: FITNESS.alternationWeight,
      flag: 'alternation-weight',
      linkKey: 'aw',
      placeholder: 'A',
    },
    { expects: `a number in ${ALTERNATION_WEIGHT_RANGE.min}..${ALTERNATION_WEIGHT_RANGE.max}`, ...ALTERNATION_WEIGHT_RANGE },
  ),
  trials: declared<Trial[]>({
    namesItself: true,
    help: "more runs of each evaluation, 'push=T:F:D+…,slope=DEG;…'; F combines them (trialScore)",
    label: 'trials',
    newRun: [],
    absent: [],
    flag: 'trials',
    linkKey: 'tr',
    inFirstLinks: false,
    placeholder: 'LIST',
    check: thrown(trialList),
    toText: trialsText,
    fromText: (text) => text,
  }),
  trialScore: choiceSetting(TRIAL_SCORE_MODES, {
    help: "how F combines the evaluation's own and its trials' (docs/MODEL.md §6)",
    label: 'trial score',
    newRun: 'mean',
    flag: 'trial-score',
    linkKey: 'ts',
    words: {
      mean: 'their mean',
      worst: 'the least of them',
      'mean-worst': 'the mean of those two',
    },
  }),
  // Bullet's solver acts on every manifold point within its 2 cm threshold, touching or not: a foot
  // a few millimetres up still pushes and rubs the body along (0.25 m/s² with both feet off the
  // ground), and its friction can outlast its normal impulse. "touching" lets only points at or
  // inside the ground act: the centre of mass is then ballistic to float error while no foot
  // touches (docs/MODEL.md §11, tests/physics/ballistic.test.ts).
  contactForces: choiceSetting(CONTACT_FORCE_MODES, {
    help: 'which contact points the solver lets push',
    label: 'contact forces',
    newRun: 'touching',
    absent: 'bullet',
    flag: 'contact-forces',
    linkKey: 'cf',
    words: {
      bullet: "Bullet's: any point within 2 cm, touching or not (old walks)",
      touching: 'only points that touch: no force without contact',
    },
  }),
  effortWeight: numberSetting(
    {
      help: "the effort term's weight w: F × exp(−w · cost of transport), the joints' positive work over m·g·distance",
      label: 'effort weight',
      newRun: 0,
      flag: 'effort-weight',
      linkKey: 'ew',
      placeholder: 'W',
    },
    { expects: `a number in ${EFFORT_WEIGHT_RANGE.min}..${EFFORT_WEIGHT_RANGE.max}`, ...EFFORT_WEIGHT_RANGE },
  ),
  // Uno, Kawato & Suzuki (1989): people move so as to change their joint torques least.
  smoothnessWeight: numberSetting(
    {
      help: "the smoothness term's weight s: F × exp(−s · the joints' RMS torque rate over m·g·leg length per second)",
      label: 'smoothness weight',
      newRun: 0,
      flag: 'smoothness-weight',
      linkKey: 'sm',
      placeholder: 'S',
    },
    { expects: `a number in ${SMOOTHNESS_WEIGHT_RANGE.min}..${SMOOTHNESS_WEIGHT_RANGE.max}`, ...SMOOTHNESS_WEIGHT_RANGE },
  ),
  // A joint on its end stop bears the body on what stops it (in a person, ligaments and bone);
  // legged robots' searches charge it too (legged_gym's joint-limit penalty, Rudin et al. 2022).
  limitWeight: numberSetting(
    {
      help: "the joint-limit term's weight l: F × exp(−l · the largest share of the time any joint spends on a limit)",
      label: 'joint-limit weight',
      newRun: 0,
      flag: 'limit-weight',
      linkKey: 'lw',
      placeholder: 'L',
    },
    { expects: `a number in ${LIMIT_WEIGHT_RANGE.min}..${LIMIT_WEIGHT_RANGE.max}`, ...LIMIT_WEIGHT_RANGE },
  ),
} as const;
