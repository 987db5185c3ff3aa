// F composed in the core (src/core/fitness.ts evaluationFitness, with its gaitTerm) is the F that
// simulate() reports, bit for bit, for every combination of the settings that change it.
import { beforeAll, describe, expect, it } from 'vitest';
import { evaluationFitness, fitnessFromTrace } from '../../src/core/fitness.ts';
import { randomGenes } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { INDIVIDUAL_TYPES } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

describe('F composed in the core', () => {
  it("equals simulate()'s F for every type, with and without stop-at-fall and the gait term", () => {
    const rng = new Random(12);
    let scaled = 0;
    for (const type of INDIVIDUAL_TYPES) {
      const genes = randomGenes(type, rng);
      for (const stopAtFall of [false, true]) {
        for (const gaitReward of [false, true]) {
          const settings = resolveSettings({ seconds: 3, stopAtFall, gaitReward, knee: 'anatomical' });
          const result = simulate(ammo, type, genes, settings, { trace: true });
          const thesis = fitnessFromTrace(result.trace!, result.reference).fitness;
          const survived = result.diagnostics.samples / Math.round(settings.seconds / settings.dt);
          expect(evaluationFitness(thesis, survived, result.diagnostics, settings)).toBe(result.fitness);
          if (result.fitness !== thesis) scaled++;
        }
      }
    }
    // The settings did change F somewhere (falls and gait terms below 1 happen with random genes).
    expect(scaled).toBeGreaterThan(0);
  });
});
