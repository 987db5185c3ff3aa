// retune: every type's controller takes new genes mid-walk and carries its state on (the page's
// live mode). Fed the same states, a controller retuned at step k gives, from step k on, exactly
// the torques of one that had the new genes all along, when the state it keeps does not depend on
// the genes changed; and a state machine keeps its stance leg and switches across a retune.
import { describe, expect, it } from 'vitest';
import { createWalkerController, typeInfo, type RetunableController } from '../../../src/core/genome.ts';
import { ABSENT_SETTINGS } from '../../../src/core/settings.ts';
import type { SegmentTorques, TraceSample } from '../../../src/core/types.ts';
import { INDIVIDUAL_TYPES } from '../../../src/core/types.ts';
import { sample } from '../trace-fixtures.ts';

const DT = 1 / 120;
const STEPS = 360;
const RETUNE_AT = 150;

/** A made-up walk: joints swinging, feet lifting in turn (so that the state machines switch). */
function stateAt(step: number): TraceSample {
  const t = step * DT;
  const s = sample({
    t,
    pelvis: [0, 0.9, 0.4 * t],
    pelvisVelocity: [0, 0, 0.4 + 0.1 * Math.sin(3 * t)],
    leftFootClearance: Math.max(0, 0.05 * Math.sin((2 * Math.PI * t) / 0.8)),
    rightFootClearance: Math.max(0, 0.05 * Math.sin((2 * Math.PI * t) / 0.8 + Math.PI)),
    leftFoot: [0.1, 0.04, 0.4 * t - 0.1],
    rightFoot: [-0.1, 0.04, 0.4 * t + 0.1],
  });
  s.pelvisPitch = 0.05 * Math.sin(2 * t);
  s.joints.leftHip = 0.4 * Math.sin(5 * t);
  s.joints.rightHip = -0.4 * Math.sin(5 * t);
  s.joints.leftKnee = -0.3 * (1 + Math.sin(5 * t));
  s.joints.rightKnee = -0.3 * (1 - Math.sin(5 * t));
  return s;
}

/** Genes at a fraction of each gene's range. */
function genesAt(type: (typeof INDIVIDUAL_TYPES)[number], fraction: number): number[] {
  return typeInfo(type).genes.map((g) => g.min + fraction * (g.max - g.min));
}

/** The made-up walk for a body in 3D (type 9): the trunk's rotation, every axis's angle. */
function spatialStateAt(step: number): TraceSample {
  const s = stateAt(step);
  const t = step * DT;
  const yaw = 0.1 * Math.sin(1.5 * t);
  s.pelvisRotation = [0.02 * Math.sin(2 * t), Math.sin(yaw / 2), 0.03 * Math.sin(3 * t), Math.cos(yaw / 2)];
  const j = s.joints as unknown as Record<string, number>;
  for (const side of ['left', 'right']) {
    const sign = side === 'left' ? 1 : -1;
    j[`${side}HipFlexion`] = sign * 0.4 * Math.sin(5 * t);
    j[`${side}HipAbduction`] = 0.05 * Math.sin(3 * t);
    j[`${side}HipRotation`] = 0.02 * Math.sin(4 * t);
    j[`${side}AnkleFlexion`] = 0.1 * Math.sin(5 * t);
    j[`${side}AnkleInversion`] = 0.03 * Math.sin(6 * t);
  }
  return s;
}

function drive(controller: RetunableController, from: number, to: number, spatial = false): SegmentTorques[] {
  const out: SegmentTorques[] = [];
  for (let step = from; step < to; step++)
    out.push({ ...controller.torquesAt(step * DT, spatial ? spatialStateAt(step) : stateAt(step)) });
  return out;
}

describe('a controller retuned mid-walk', () => {
  for (const type of INDIVIDUAL_TYPES) {
    it(`type ${type}: from the retune on, the torques of the new genes, the state carried on`, () => {
      const before = genesAt(type, 0.5);
      const after = genesAt(type, 0.3);
      // The state machines' switching depends on the early part's length alone: keep it.
      const { controller } = typeInfo(type);
      if (controller === 'stateMachine' || controller === 'balance' || controller === 'person' || controller === 'person3d')
        after[0] = before[0]!;
      const spatial = controller === 'person3d';
      const retuned = createWalkerController(type, before, ABSENT_SETTINGS);
      const old = createWalkerController(type, before, ABSENT_SETTINGS);
      const fresh = createWalkerController(type, after, ABSENT_SETTINGS);
      drive(retuned, 0, RETUNE_AT, spatial);
      drive(old, 0, RETUNE_AT, spatial);
      drive(fresh, 0, RETUNE_AT, spatial);
      retuned.retune(after);
      const got = drive(retuned, RETUNE_AT, STEPS, spatial);
      const expected = drive(fresh, RETUNE_AT, STEPS, spatial);
      if (controller === 'person' || controller === 'person3d') {
        // Its torques follow through an activation: the retuned one starts from the torques under
        // way and reaches the fresh one's as the activation settles, (1 − dt/(T + dt))^n, 1e-8 after 100 steps.
        expect(got[0]).not.toEqual(expected[0]);
        got.slice(100).forEach((torques, i) => {
          for (const [channel, value] of Object.entries(torques))
            expect(value).toBeCloseTo(expected[100 + i]![channel as keyof SegmentTorques]!, 4);
        });
      } else expect(got).toEqual(expected);
      // And not what the old genes would have given.
      expect(got).not.toEqual(drive(old, RETUNE_AT, STEPS, controller === 'person3d'));
    });
  }

  for (const type of [6, 7] as const) {
    it(`type ${type}: a new early part keeps the stance leg, its switches and the time into the half-cycle`, () => {
      const before = genesAt(type, 0.5);
      const controller = createWalkerController(type, before, ABSENT_SETTINGS) as RetunableController & {
        phase: { stance: string; elapsed: number; switches: number };
      };
      drive(controller, 0, RETUNE_AT);
      const phase = { ...controller.phase };
      expect(phase.switches).toBeGreaterThan(0);
      const after = [...before];
      after[0] = typeInfo(type).genes[0]!.max;
      controller.retune(after);
      expect({ ...controller.phase }).toEqual(phase);
      // A longer early part: the next half-cycles wait longer before switching.
      drive(controller, RETUNE_AT, STEPS);
      const longer = createWalkerController(type, before, ABSENT_SETTINGS) as typeof controller;
      drive(longer, 0, STEPS);
      expect(controller.phase.switches).toBeLessThanOrEqual(longer.phase.switches);
    });
  }
});
