import { describe, expect, it } from 'vitest';
// The CMA-ES's parameters, bounds, restarts and ask/tell contract; its convergence on the benchmarks is
// in cmaes-benchmarks.slow.test.ts (`npm run test:slow`).
import {
  candidateGenome,
  cmaes,
  CMAES_DEFAULTS,
  defaultPopulationSize,
  reflectIntoUnit,
  strategyParameters,
} from '../../../src/core/optimizers/cmaes.ts';
import type { CmaesSettings, CmaesState } from '../../../src/core/optimizers/cmaes.ts';
import type { Bounds } from '../../../src/core/optimizers/optimizer.ts';
import { box, rastrigin, run, sphere } from './cmaes-fixtures.ts';

describe('strategy parameters (tutorial Table 1)', () => {
  it('match the known values for n = 10: λ = 10, μ = 5, w_1 ≈ 0.456, μ_eff ≈ 3.17', () => {
    expect(defaultPopulationSize(10)).toBe(10);
    expect(defaultPopulationSize(36)).toBe(14);
    const p = strategyParameters(10, 10);
    expect(p.mu).toBe(5);
    expect(p.weights[0]).toBeCloseTo(0.456, 3); // ln 5.5 / Σ_{i≤5} ln(5.5/i)
    expect(p.mueff).toBeCloseTo(3.167, 3);
    const positive = p.weights.slice(0, p.mu);
    const negative = p.weights.slice(p.mu);
    expect(positive.reduce((s, w) => s + w, 0)).toBeCloseTo(1, 14);
    expect(negative.every((w) => w < 0)).toBe(true);
    for (let i = 1; i < p.weights.length; i++) expect(p.weights[i]!).toBeLessThan(p.weights[i - 1]!);
    expect(p.c1 + p.cmu).toBeLessThan(1);
    expect(p.cSigma).toBeGreaterThan(0);
    expect(p.dSigma).toBeGreaterThan(1);
  });
});

describe('bounds', () => {
  it('reflects a normalised coordinate into [0, 1] with period 2', () => {
    expect(reflectIntoUnit(0.25)).toBe(0.25);
    expect(reflectIntoUnit(1.25)).toBe(0.75);
    expect(reflectIntoUnit(-0.25)).toBe(0.25);
    expect(reflectIntoUnit(2.25)).toBe(0.25);
    expect(reflectIntoUnit(-1.75)).toBe(0.25);
    expect(reflectIntoUnit(3)).toBe(1);
  });

  it('maps any candidate into the gene ranges', () => {
    const bounds: Bounds = { min: [-60, 0.01, -Math.PI], max: [60, 10, Math.PI] };
    for (const u of [-1e6, -3.7, -1, 0, 0.5, 1, 1 + 1e-16, 2.9, 1e9]) {
      candidateGenome([u, u, u], bounds).forEach((gene, i) => {
        expect(gene).toBeGreaterThanOrEqual(bounds.min[i]!);
        expect(gene).toBeLessThanOrEqual(bounds.max[i]!);
      });
    }
    expect(candidateGenome([0, 0.5, 1], bounds)).toEqual([-60, 5.005, Math.PI]);
  });

  it('keeps every gene in range and finds an optimum that lies outside the box on its boundary', () => {
    const centre = [2, -3, 0.5, 2, 0.2, -0.7, 1.5, -1.2]; // six coordinates beyond [−1, 1]
    const f = (x: readonly number[]) => x.reduce((s, v, i) => s + (v - centre[i]!) ** 2, 0);
    const clamped = centre.map((c) => Math.min(1, Math.max(-1, c)));
    let outOfRange = 0;
    const end = run(
      cmaes.init(box(8, 1), {}, 1),
      (g) => -f(g),
      { maxEvaluations: 8000 },
      (genomes) => {
        for (const genes of genomes) for (const gene of genes) if (gene < -1 || gene > 1) outOfRange++;
      },
    );
    expect(outOfRange).toBe(0);
    // Measured: f within 1e-10 of the optimum after ~5,000 evaluations (5 seeds, 4,720–5,650).
    expect(-end.best!.fitness - f(clamped)).toBeLessThan(1e-10);
    end.best!.genes.forEach((gene, i) => expect(Math.abs(gene - clamped[i]!)).toBeLessThan(1e-5));
  });
});

describe('restarts (IPOP)', () => {
  it('doubles λ at each restart and records why', () => {
    const end = run(cmaes.init(box(10, 5.12), {}, 3), (g) => -rastrigin(g), { maxEvaluations: 30_000 });
    expect(end.restart).toBeGreaterThanOrEqual(2);
    const restarts = end.history.filter((record) => record.restartReason !== undefined);
    expect(restarts).toHaveLength(end.restart);
    restarts.forEach((record, i) => {
      expect(record.restart).toBe(i);
      expect(record.populationSize).toBe(10 * 2 ** i);
    });
    expect(end.populationSize).toBe(10 * 2 ** end.restart);
    const firstOfNextRun = end.history[restarts[0]!.generation + 1]!;
    expect(firstOfNextRun.sigma).toBe(CMAES_DEFAULTS.initialSigma);
  });
});

describe('cmaes ask/tell', () => {
  const settings: Partial<CmaesSettings> = {};
  const init = (seed: number) => cmaes.init(box(6, 5.12), settings, seed);
  const F = (g: number[]) => -rastrigin(g);

  it('ranks a non-finite F worst and counts it as failed', () => {
    // F undefined where the first gene is negative: the optimum lies on that region's edge.
    const end = run(cmaes.init(box(4, 5), {}, 4), (g) => (g[0]! < 0 ? Number.NaN : -sphere(g) + 0.01), {
      maxEvaluations: 4000,
    });
    expect(end.history.some((record) => record.failed > 0)).toBe(true);
    expect(Number.isFinite(end.best!.fitness)).toBe(true);
    expect(end.best!.genes[0]).toBeGreaterThanOrEqual(0);
    expect(-end.best!.fitness + 0.01).toBeLessThan(1e-6);
  });

  it('asks the same genomes again until told', () => {
    const first = cmaes.ask(init(1));
    expect(first.genomes).toHaveLength(defaultPopulationSize(6));
    expect(cmaes.ask(first.state).genomes).toEqual(first.genomes);
    expect(() => cmaes.tell(init(1), first.genomes.map(F))).toThrow(/without a pending ask/);
    expect(() => cmaes.tell(first.state, [1])).toThrow(RangeError);
  });

  it('gives the same history for the same seed and another for another seed', () => {
    expect(JSON.stringify(run(init(5), F, { generations: 60 }))).toBe(JSON.stringify(run(init(5), F, { generations: 60 })));
    expect(run(init(6), F, { generations: 60 }).history).not.toEqual(run(init(5), F, { generations: 60 }).history);
  });

  it('resumes exactly from a JSON round trip, across restarts and between ask and tell', () => {
    const uninterrupted = run(init(7), F, { generations: 400 });
    expect(uninterrupted.restart).toBeGreaterThan(0); // the resumed part spans restarts too
    const halfway = run(init(7), F, { generations: 150 });
    const saved = JSON.parse(JSON.stringify(halfway)) as CmaesState;
    expect(JSON.stringify(run(saved, F, { generations: 250 }))).toBe(JSON.stringify(uninterrupted));

    const asked = cmaes.ask(halfway);
    const restored = JSON.parse(JSON.stringify(asked.state)) as CmaesState;
    expect(cmaes.ask(restored).genomes).toEqual(asked.genomes);
    const told = cmaes.tell(restored, asked.genomes.map(F));
    expect(JSON.stringify(run(told, F, { generations: 249 }))).toBe(JSON.stringify(uninterrupted));
  });

  it('starts at the centre of the ranges when asked to', () => {
    expect(cmaes.init(box(3, 1), { initialMean: 'centre' }, 1).mean).toEqual([0.5, 0.5, 0.5]);
  });

  it('rejects unknown or invalid settings', () => {
    expect(() => cmaes.init(box(3, 1), { initialSigma: 0 }, 1)).toThrow(RangeError);
    expect(() => cmaes.init(box(3, 1), { populationSize: 1 }, 1)).toThrow(RangeError);
    expect(() => cmaes.init(box(3, 1), { sigma: 0.3 } as never, 1)).toThrow(/unknown setting 'sigma'/);
  });
});
