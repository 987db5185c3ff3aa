// CMA-ES against the classic benchmarks, up to 300,000 evaluations: too slow for the unit suite, so
// run on demand with `npm run test:slow` (after a change to src/core/optimizers/cmaes.ts).
import { describe, expect, it } from 'vitest';
import { median } from '../../../src/core/statistics.ts';
import { box, evaluationsToTarget, rastrigin, rosenbrock, sphere } from './cmaes-fixtures.ts';

const seeds = (count: number) => Array.from({ length: count }, (_, i) => i + 1);

// Evaluations to target, measured with this implementation over seeds 1..100 (Rastrigin 1..50):
//   sphere 10-D to f < 1e-8:       median 1,580, max 2,820
//   sphere 30-D to f < 1e-8:       median 4,480, max 4,914 (seeds 1..20)
//   Rosenbrock 10-D to f < 1e-8:   median 5,570, max 24,490 (7 runs in 100 restart from the local optimum)
//   Rastrigin 10-D to f < 1e-5:    median 88,000, max 160,000, 3–6 IPOP restarts
// For reference, Hansen reports ~1,500 (sphere 10-D, λ = 10) and ~6,000 (Rosenbrock 10-D) for CMA-ES.
describe('benchmarks, F = −f, genes in [−5, 5] (Rastrigin [−5.12, 5.12])', () => {
  it('sphere 10-D reaches 1e-8 in under 3,500 evaluations (median under 1,800)', () => {
    const evaluations = seeds(10).map((seed) => evaluationsToTarget(sphere, box(10, 5), 1e-8, seed, 10_000));
    evaluations.forEach((e) => expect(e).toBeLessThan(3500));
    expect(median(evaluations)).toBeLessThan(1800);
  });

  it('sphere 30-D reaches 1e-8 in under 6,000 evaluations', () => {
    const evaluations = seeds(2).map((seed) => evaluationsToTarget(sphere, box(30, 5), 1e-8, seed, 10_000));
    evaluations.forEach((e) => expect(e).toBeLessThan(6000));
  });

  it('Rosenbrock 10-D reaches 1e-8 in under 30,000 evaluations (median under 7,000)', () => {
    const evaluations = seeds(10).map((seed) => evaluationsToTarget(rosenbrock, box(10, 5), 1e-8, seed, 40_000));
    evaluations.forEach((e) => expect(e).toBeLessThan(30_000));
    expect(median(evaluations)).toBeLessThan(7000);
  });

  it('Rastrigin 10-D reaches 1e-5 (the global optimum) with IPOP restarts in under 250,000 evaluations', () => {
    const evaluations = seeds(2).map((seed) => evaluationsToTarget(rastrigin, box(10, 5.12), 1e-5, seed, 300_000));
    evaluations.forEach((e) => expect(e).toBeLessThan(250_000));
  });
});
