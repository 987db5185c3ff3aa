import { beforeAll, describe, expect, it } from 'vitest';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { FRICTION_THESIS_CASES, runFrictionCase, type FrictionResult } from '../../src/verification/friction.ts';

let results: FrictionResult[];
beforeAll(async () => {
  const ammo: AmmoModule = await loadAmmoNode();
  results = FRICTION_THESIS_CASES.map((frictionCase) => runFrictionCase(ammo, frictionCase));
});

const resultsAt = (speed: number): FrictionResult[] => results.filter((result) => result.frictionCase.initialSpeed === speed);

/**
 * Tolerance on the stop distance, m: one step of travel v_i·Δt, plus 1 % of the distance.
 * The step: semi-implicit Euler stops v_i·Δt/2 short of eq. 4 and the stop falls anywhere within
 * a step. The 1 %: while sliding, the friction torque pitches the cube and sinks its leading edge
 * up to ~3.5 cm into the ground, which modulates the normal force (measured: ±0.6·v_i·Δt overall).
 */
const stopTolerance = (result: FrictionResult): number =>
  result.frictionCase.initialSpeed * result.settings.timeStep + 0.01 * result.analyticStopDistance;

describe('friction experiment (thesis Figs. 2–3)', () => {
  it.each([3, 10])('stops within v_i·Δt + 1 %% of v_i²/(2·μ_d·g) at v_i = %s m/s for every μ_d', (speed) => {
    const atSpeed = resultsAt(speed);
    expect(atSpeed).toHaveLength(3);
    for (const result of atSpeed) {
      expect(result.settled).toBe(true);
      expect(Math.abs(result.stopDistance - result.analyticStopDistance)).toBeLessThan(stopTolerance(result));
      // The same bound holds for every sample of the trajectory, not only for the end.
      expect(result.maxGap).toBeLessThan(stopTolerance(result));
    }
  });

  it('stops within six steps (0.1 s) of v_i/(μ_d·g) for every case', () => {
    for (const result of results) {
      expect(result.stopTime).toBeDefined();
      expect(Math.abs((result.stopTime ?? Infinity) - result.analyticStopTime)).toBeLessThanOrEqual(0.1 + 1e-9);
    }
  });

  it("reproduces the thesis's finding that v_i = 1 m/s agrees worst, relative to the distance", () => {
    const worstRelative = (speed: number): number =>
      Math.max(...resultsAt(speed).map((result) => result.maxGap / result.analyticStopDistance));
    expect(worstRelative(1)).toBeGreaterThan(worstRelative(3));
    expect(worstRelative(1)).toBeGreaterThan(worstRelative(10));
  });

  it('samples every 0.1 s from t = 0', () => {
    for (const result of results) {
      result.samples.forEach((sample, index) => expect(sample.time).toBeCloseTo(index * 0.1, 9));
    }
  });
});
