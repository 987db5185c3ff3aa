// Type 8's joints alone: a swinging shin on its knee, driven by the controller and integrated as
// Bullet does (the rate first, then the angle), with the load the stable PD assumes.
import { describe, expect, it } from 'vitest';
import { personBody } from '../../../src/core/bodies.ts';
import { PERSON } from '../../../src/core/constants.ts';
import { createPersonController, decodePerson, PERSON_GENES } from '../../../src/core/controllers/person.ts';
import type { JointPdMode } from '../../../src/core/modes.ts';
import { jointPitchLoads } from '../../../src/core/joint-inertia.ts';

import { sample } from '../trace-fixtures.ts';

const DT = 1 / 120;
const SWING_KNEE_LOAD = jointPitchLoads(personBody()).rightKnee!.child;

/** Mid-range genes, with the knee's gains and its swing targets as given. */
function genesWith(kneeKp: number, kneeKd: number, swingKnee: number): number[] {
  const genes = PERSON_GENES.map((g) => (g.min + g.max) / 2);
  const set = (name: string, value: number) => {
    genes[PERSON_GENES.findIndex((g) => g.name === `person.${name}`)] = value;
  };
  set('knee.kp', kneeKp);
  set('knee.kd', kneeKd);
  set('swingKnee.early', swingKnee);
  set('swingKnee.late', swingKnee);
  return genes;
}

/** 1 s (within one half-cycle: no touch-down, the right leg swings) of the right knee turning its
 *  shin and foot from straight; every other joint held. The torques by step and the last angle. */
function swingKnee(mode: JointPdMode, kneeKp: number, kneeKd: number, target: number) {
  const controller = createPersonController(decodePerson(genesWith(kneeKp, kneeKd, target)), mode);
  let angle = 0;
  let rate = 0;
  const torques: number[] = [];
  for (let i = 0; i < 120; i++) {
    const state = sample({ t: i * DT, leftFootClearance: 0, rightFootClearance: 0.1 });
    state.joints.rightKnee = angle;
    const torque = controller.torquesAt(i * DT, state).rightShin!;
    torques.push(torque);
    rate += (DT * torque) / SWING_KNEE_LOAD;
    angle += DT * rate;
  }
  return { torques, angle };
}

const steps = (torques: readonly number[]) => torques.slice(1).map((t, i) => t - torques[i]!);
const rms = (values: readonly number[]) => Math.sqrt(values.reduce((s, v) => s + v * v, 0) / values.length);

describe("type 8's joints", () => {
  const kp = PERSON_GENES.find((g) => g.name === 'person.knee.kp')!.max;
  const kd = PERSON_GENES.find((g) => g.name === 'person.knee.kd')!.max;

  it('stable: at the largest knee gains the swinging shin settles on its target, its torque changing smoothly', () => {
    const { torques, angle } = swingKnee('stable', kp, kd, -1);
    expect(Math.abs(angle - -1)).toBeLessThan(1e-3);
    // The 1 rad step in the target reaches the torque through the 40 ms lag: within the knee's strength
    // and never reversing its direction from one step to the next more than twice.
    expect(Math.max(...torques.map(Math.abs))).toBeLessThanOrEqual(PERSON.torqueLimits.knee);
    const changes = steps(torques);
    const reversals = changes.slice(1).filter((c, i) => c * changes[i]! < 0 && Math.abs(c) > 1e-6).length;
    expect(reversals).toBeLessThanOrEqual(2);
    expect(rms(changes)).toBeLessThan(20);
  });

  it('activated: at the same gains the explicit PD behind the lag swings the torque to and fro', () => {
    // Not the explicit PD's own bound (kd·Δt/I below 2 here): the 40 ms lag in its loop.
    expect((kd * DT) / SWING_KNEE_LOAD).toBeLessThan(2);
    const { torques } = swingKnee('activated', kp, kd, -1);
    const changes = steps(torques);
    const reversals = changes.slice(1).filter((c, i) => c * changes[i]! < 0).length;
    expect(reversals).toBeGreaterThan(10);
    expect(rms(changes)).toBeGreaterThan(2 * rms(steps(swingKnee('stable', kp, kd, -1).torques)));
  });
});
