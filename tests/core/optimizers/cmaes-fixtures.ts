// Benchmark functions and an ask/tell loop for the CMA-ES tests (tests/core/optimizers/cmaes.test.ts)
// and its on-demand benchmarks (cmaes-benchmarks.slow.test.ts, `npm run test:slow`).
import { cmaes, type CmaesState } from '../../../src/core/optimizers/cmaes.ts';
import type { Bounds } from '../../../src/core/optimizers/optimizer.ts';

// Benchmarks are minimised; the optimiser maximises F = −f.
export const sphere = (x: readonly number[]) => x.reduce((s, v, i) => s + (v - 0.1 * (i + 1)) ** 2, 0); // optimum off-centre
export const rosenbrock = (x: readonly number[]) => {
  let s = 0;
  for (let i = 0; i < x.length - 1; i++) s += 100 * (x[i + 1]! - x[i]! ** 2) ** 2 + (1 - x[i]!) ** 2;
  return s;
};
export const rastrigin = (x: readonly number[]) =>
  10 * x.length + x.reduce((s, v) => s + v * v - 10 * Math.cos(2 * Math.PI * v), 0);

export const box = (n: number, half: number): Bounds => ({ min: new Array(n).fill(-half), max: new Array(n).fill(half) });

function deepFreeze<T>(value: T): T {
  if (value && typeof value === 'object') {
    Object.values(value).forEach(deepFreeze);
    Object.freeze(value);
  }
  return value;
}

/** ask/tell until `done` or `maxEvaluations`; states are frozen to prove that nothing is mutated. */
export function run(
  state: CmaesState,
  fitness: (genes: number[]) => number,
  until: { generations?: number; maxEvaluations?: number; done?: (s: CmaesState) => boolean },
  onAsk?: (genomes: number[][]) => void,
): CmaesState {
  let current = deepFreeze(state);
  const stopAt = current.generation + (until.generations ?? Infinity);
  while (current.generation < stopAt && current.evaluations < (until.maxEvaluations ?? Infinity)) {
    if (until.done?.(current)) break;
    const asked = cmaes.ask(current);
    onAsk?.(asked.genomes);
    current = deepFreeze(cmaes.tell(asked.state, asked.genomes.map(fitness)));
  }
  return current;
}

/** Evaluations until the best f falls below `target`, or Infinity. */
export function evaluationsToTarget(
  f: (x: number[]) => number,
  bounds: Bounds,
  target: number,
  seed: number,
  maxEvaluations: number,
): number {
  const end = run(cmaes.init(bounds, {}, seed), (g) => -f(g), {
    maxEvaluations,
    done: (s) => s.best !== null && -s.best.fitness < target,
  });
  return end.best !== null && -end.best.fitness < target ? end.evaluations : Infinity;
}
