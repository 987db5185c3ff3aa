// The individual types, each described by data: its genes, its controller and its defaults. Types 1–5
// are the thesis's Table 6 (phase sync on for all); type 6 is beyond it (docs/MODEL.md §8). A new type
// is one entry here, and its number in IndividualType and INDIVIDUAL_TYPES (src/core/types.ts; the
// compiler and tests/core/genome.test.ts check that they agree): the genome, the page, the CLI and
// the optimisers read everything else from this table.
import type { BodyDescription } from './body.ts';
import { personBody, personBody3d, thesisHumanoid } from './bodies.ts';
import { PERSON } from './constants.ts';
import { BALANCE_GENES, BALANCE_TORQUE_LIMIT, createBalanceController, decodeBalance } from './controllers/balance.ts';
import { createPersonController, decodePerson, PERSON_GENES } from './controllers/person.ts';
import { createPerson3dController, decodePerson3d, PERSON_3D_GENES } from './controllers/person-3d.ts';
import type { GeneSpec, RetunableController } from './controllers/controller.ts';
import { createPeriodicController, decodePeriodic, periodicGenes } from './controllers/periodic.ts';
import {
  createStateMachineController,
  decodeStateMachine,
  STATE_MACHINE_GENES,
  STATE_MACHINE_TORQUE_LIMIT,
} from './controllers/state-machine.ts';
import type { OptimizerKind } from './optimizers/optimizer.ts';
import type { JointPdMode, PelvisPdMode, PhaseMode } from './modes.ts';
import { NEW_RUN_SETTINGS, resolveSettings, type SimulationSettings } from './settings.ts';
import type { ActuatorKind, ControllerKind, IndividualType } from './types.ts';

/** The settings a controller reads: the thesis's phase offset (types 1–5), the pelvis's PD (type 7). */
export interface ControllerSettings {
  phaseMode: PhaseMode;
  pelvisPd: PelvisPdMode;
  jointPd: JointPdMode;
}

export interface IndividualTypeSpec {
  readonly type: IndividualType;
  /** E.g. "Type 3: double cosine, with start function". */
  readonly label: string;
  /** The type's colour in every chart, the page's and the report's ('#rrggbb'). */
  readonly colour: string;
  /** How the genes become torques: one of the thesis's periodic actuators, or type 6's state machine. */
  readonly controller: ControllerKind;
  /** The thesis's start function (the first 0.7 s, a generic actuator per segment). */
  readonly hasStartFunction: boolean;
  /** In genome order. */
  readonly genes: readonly GeneSpec[];
  readonly geneCount: number;
  /** The optimiser that found the type's gallery walkers, which the page sets up when one is shown:
   *  the GA for the thesis's types, CMA-ES for type 6 (the GA found no gait there; docs/RESULTS.md). */
  readonly optimizer: OptimizerKind;
  /** What a new run of the type simulates, over the thesis's settings (see settingsForType). dt:
   *  the largest step at which the hips stay within 0.05 rad of their limits over whole evaluations
   *  of random genomes at the largest torques, with speculative limits (32 per type and knee;
   *  docs/MODEL.md, "Joint limits": worst 0.034 rad at 1/100 s, 0.058 at 1/80 s; the limits armed near them
   *  hold there too, tested); 1/120 s for the PD controllers, tuned there. */
  readonly simulation: Readonly<Partial<SimulationSettings>>;
  /** Each torque channel's largest torque, N·m, where the controller caps its torques (the gait
   *  lab's time at the cap); absent: the thesis's actuators, which have none. */
  readonly torqueCaps?: Readonly<Record<string, number>>;
  /** The body it walks (src/core/bodies.ts); the thesis's humanoid, as the settings' knee and
   *  pelvis make it, when absent. */
  readonly body?: () => BodyDescription;
  /** The controller for genes already checked against `genes` (see validateGenes); it takes new
   *  genes of the type mid-walk (`retune`) without restarting. */
  createController(genes: readonly number[], settings: ControllerSettings): RetunableController;
}

const ACTUATOR_LABELS: Record<ActuatorKind, string> = {
  generic: 'generic',
  doubleCosine: 'double cosine',
  fourier2: 'Fourier order 2',
  fourier9: 'Fourier order 9',
};

function frozen(spec: Omit<IndividualTypeSpec, 'geneCount'>): IndividualTypeSpec {
  const genes = Object.freeze(spec.genes.map((gene) => Object.freeze({ ...gene })));
  return Object.freeze({ ...spec, genes, geneCount: genes.length });
}

/** A thesis type: one periodic actuator for the thighs and one for the shins (Table 6). */
function periodicType(
  type: IndividualType,
  actuator: ActuatorKind,
  hasStartFunction: boolean,
  colour: string,
): IndividualTypeSpec {
  return frozen({
    type,
    colour,
    label: `Type ${type}: ${ACTUATOR_LABELS[actuator]}, ${hasStartFunction ? 'with' : 'without'} start function`,
    controller: actuator,
    hasStartFunction,
    genes: periodicGenes(actuator, hasStartFunction),
    optimizer: 'ga',
    // Their controllers sense nothing and F reads no contact: the height contact, which costs nothing,
    // where reading Bullet's manifolds each step costs up to 6 % of an evaluation (`npm run bench`).
    simulation: { dt: 1 / 100, contact: 'height' },
    createController: (genes, settings) => {
      const controller = createPeriodicController(decodePeriodic(type, actuator, hasStartFunction, genes), settings.phaseMode);
      return Object.assign(controller, {
        retune: (next: readonly number[]) => controller.setGenome(decodePeriodic(type, actuator, hasStartFunction, next)),
      });
    },
  });
}

/** The torque caps of the hips' (thighs'), knees' (shins') and ankles' (feet's) channels, N·m. */
function capsOf(hip: number, knee: number, ankle?: number): Readonly<Record<string, number>> {
  const caps: Record<string, number> = { leftThigh: hip, rightThigh: hip, leftShin: knee, rightShin: knee };
  if (ankle !== undefined) Object.assign(caps, { leftFoot: ankle, rightFoot: ankle });
  return Object.freeze(caps);
}

/** The 3D person's torque caps by its channels (each hip axis the hip's, …), N·m. */
function caps3d(hip: number, knee: number, ankle: number): Readonly<Record<string, number>> {
  const caps: Record<string, number> = {};
  for (const side of ['left', 'right']) {
    for (const axis of ['HipFlexion', 'HipAbduction', 'HipRotation']) caps[`${side}${axis}`] = hip;
    caps[`${side}Knee`] = knee;
    for (const axis of ['AnkleFlexion', 'AnkleInversion']) caps[`${side}${axis}`] = ankle;
  }
  return Object.freeze(caps);
}

export const INDIVIDUAL_TYPE_TABLE: Readonly<Record<IndividualType, IndividualTypeSpec>> = Object.freeze({
  1: periodicType(1, 'generic', false, '#1f6fb2'),
  2: periodicType(2, 'generic', true, '#d9730d'),
  3: periodicType(3, 'doubleCosine', true, '#2e8540'),
  4: periodicType(4, 'fourier2', true, '#8e44ad'),
  5: periodicType(5, 'fourier9', true, '#b3261e'),
  6: frozen({
    type: 6,
    colour: '#00838f',
    label: 'Type 6: stance/swing state machine with foot contact (beyond the thesis)',
    controller: 'stateMachine',
    hasStartFunction: false,
    genes: STATE_MACHINE_GENES,
    optimizer: 'cmaes',
    simulation: { dt: 1 / 120 },
    torqueCaps: capsOf(STATE_MACHINE_TORQUE_LIMIT, STATE_MACHINE_TORQUE_LIMIT),
    // The phase offset is the thesis's periodic notion: the state machine switches legs at touch-down.
    createController: (genes) => {
      const controller = createStateMachineController(decodeStateMachine(genes));
      return Object.assign(controller, { retune: (next: readonly number[]) => controller.setParams(decodeStateMachine(next)) });
    },
  }),
  7: frozen({
    type: 7,
    colour: '#b7950b',
    label: 'Type 7: balancing state machine for a free pelvis (beyond the thesis)',
    controller: 'balance',
    hasStartFunction: false,
    genes: BALANCE_GENES,
    optimizer: 'cmaes',
    // Made for a pelvis that turns, internal torques and knees that bend one way; the pelvis held by
    // the stable PD, which does not chatter at the dampings the genes allow (docs/MODEL.md §8).
    simulation: { dt: 1 / 120, pelvis: 'free', torqueMode: 'joint', knee: 'anatomical', pelvisPd: 'stable' },
    torqueCaps: capsOf(BALANCE_TORQUE_LIMIT, BALANCE_TORQUE_LIMIT),
    createController: (genes, settings) => {
      const controller = createBalanceController(decodeBalance(genes), settings.pelvisPd);
      return Object.assign(controller, { retune: (next: readonly number[]) => controller.setParams(decodeBalance(next)) });
    },
  }),
  8: frozen({
    type: 8,
    colour: '#6d4c41',
    label: 'Type 8: a body with a trunk and ankles (beyond the thesis)',
    controller: 'person',
    hasStartFunction: false,
    genes: PERSON_GENES,
    optimizer: 'cmaes',
    // The body decides its own joints (flexion-only knees, ankles) and plane; its torques are
    // internal, its contacts push only where they touch, and effort counts in F.
    simulation: { dt: 1 / 120, torqueMode: 'joint', pelvis: 'free', knee: 'anatomical', contactForces: 'touching' },
    body: personBody,
    torqueCaps: capsOf(PERSON.torqueLimits.hip, PERSON.torqueLimits.knee, PERSON.torqueLimits.ankle),
    createController: (genes, settings) => {
      const controller = createPersonController(decodePerson(genes), settings.jointPd);
      return Object.assign(controller, { retune: (next: readonly number[]) => controller.setParams(decodePerson(next)) });
    },
  }),
  9: frozen({
    type: 9,
    colour: '#00695c',
    label: 'Type 9: the person body in 3D (beyond the thesis)',
    controller: 'person3d',
    hasStartFunction: false,
    genes: PERSON_3D_GENES,
    optimizer: 'cmaes',
    // Type 8's settings on the body in 3D, at 1/240 s: at 1/120 s its light feet on stiff ankles
    // are kicked and its contacts let a falling body sink (docs/MODEL.md §8); its PDs are all
    // stable PDs. Bullet's own contacts: with only the touching points a flat foot is held at one
    // point, which resists no turn about the vertical (§2.6).
    simulation: {
      dt: 1 / 240,
      torqueMode: 'joint',
      pelvis: 'free',
      knee: 'anatomical',
      contactForces: 'bullet',
      jointPd: 'stable',
    },
    body: personBody3d,
    torqueCaps: caps3d(PERSON.torqueLimits.hip, PERSON.torqueLimits.knee, PERSON.torqueLimits.ankle),
    createController: (genes) => {
      const controller = createPerson3dController(decodePerson3d(genes));
      return Object.assign(controller, { retune: (next: readonly number[]) => controller.setParams(decodePerson3d(next)) });
    },
  }),
});

/** Settings for a new run of `type`: every setting's value for new runs (src/core/settings.ts), the
 *  type's own defaults over them (its step; for types 1–5 the height contact, for type 7 a free pelvis
 *  with internal torques and anatomical knees), then `partial`. */
export function settingsForType(type: IndividualType, partial: Partial<Record<string, unknown>> = {}): SimulationSettings {
  const given = Object.fromEntries(Object.entries(partial).filter(([, value]) => value !== undefined));
  return resolveSettings({ ...NEW_RUN_SETTINGS, ...INDIVIDUAL_TYPE_TABLE[type].simulation, ...given });
}

/** The body of its own that `type` walks, if it has one; undefined for the thesis's humanoid
 *  (which the world builds from the settings' knee and pelvis, as it always has). */
export function ownBody(type: IndividualType): BodyDescription | undefined {
  return INDIVIDUAL_TYPE_TABLE[type].body?.();
}

/** The body a walk of `type` walks: its type's own, or the thesis's humanoid as the settings' knee
 *  and pelvis make it. */
export function bodyOf(type: IndividualType, settings: Pick<SimulationSettings, 'knee' | 'pelvis'>): BodyDescription {
  return ownBody(type) ?? thesisHumanoid(settings);
}
