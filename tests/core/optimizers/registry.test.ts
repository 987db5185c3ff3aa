import { describe, expect, it } from 'vitest';
import { anyOptimizer, createOptimizer, initOptimizer, OPTIMIZER_KINDS } from '../../../src/core/optimizers/registry.ts';
import type { AnyOptimizerState } from '../../../src/core/optimizers/registry.ts';
import { geneticAlgorithm } from '../../../src/core/optimizers/ga.ts';
import { cmaes } from '../../../src/core/optimizers/cmaes.ts';
import { runOptimizer } from '../../../src/core/optimizers/optimizer.ts';
import type { Bounds, GenerationRecord } from '../../../src/core/optimizers/optimizer.ts';

const bounds: Bounds = { min: [-1, 0, -10], max: [1, 2, 10] };
const peak = (g: readonly number[]) => Math.exp(-((g[0]! - 0.3) ** 2 + (g[1]! - 1.5) ** 2 + ((g[2]! + 2) / 10) ** 2));

/** Evaluates each genome after a random delay, so results arrive out of order; returns them in ask order. */
const evaluateOutOfOrder = (genomes: number[][]) =>
  Promise.all(genomes.map((genes, i) => new Promise<number>((resolve) => setTimeout(() => resolve(peak(genes)), (i * 7) % 5))));

describe('registry', () => {
  it('gives each kind its optimiser', () => {
    expect(OPTIMIZER_KINDS).toEqual(['ga', 'cmaes']);
    expect(createOptimizer('ga')).toBe(geneticAlgorithm);
    expect(createOptimizer('cmaes')).toBe(cmaes);
    expect(() => createOptimizer('pso' as never)).toThrow(/unknown optimizer 'pso'/);
    expect(initOptimizer('cmaes', bounds, { populationSize: 8 }, 1).populationSize).toBe(8);
  });
});

describe('runOptimizer', () => {
  for (const kind of OPTIMIZER_KINDS) {
    it(`${kind}: the same history as a plain loop, whatever order results arrive in; saved states resume`, async () => {
      const records: GenerationRecord[] = [];
      const saved: string[] = [];
      const start: AnyOptimizerState = initOptimizer(kind, bounds, {}, 11);
      const viaRun = await runOptimizer(anyOptimizer, start, evaluateOutOfOrder, 8, (state, record) => {
        records.push(record);
        saved.push(JSON.stringify(state));
      });

      let plain = start;
      for (let g = 0; g < 8; g++) {
        const asked = anyOptimizer.ask(plain);
        plain = anyOptimizer.tell(asked.state, asked.genomes.map(peak));
      }
      expect(JSON.stringify(viaRun)).toBe(JSON.stringify(plain));
      expect(records).toEqual(plain.history);
      // Each F went to its own genome: the best's F is its genes' F, the largest of every generation.
      expect(viaRun.best!.fitness).toBe(peak(viaRun.best!.genes));
      expect(viaRun.best!.fitness).toBe(Math.max(...records.map((record) => record.best!)));

      const resumed = await runOptimizer(anyOptimizer, JSON.parse(saved[2]!) as AnyOptimizerState, evaluateOutOfOrder, 5);
      expect(JSON.stringify(resumed)).toBe(JSON.stringify(viaRun));
    });
  }
});
