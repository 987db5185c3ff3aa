import { describe, expect, it } from 'vitest';
import { Random } from '../../../src/core/random.ts';
import {
  breedPair,
  eliteIndices,
  geneticAlgorithm,
  GA_DEFAULTS,
  mutate,
  rouletteSelect,
  tournamentSelect,
  uniformCrossover,
} from '../../../src/core/optimizers/ga.ts';
import type { GaSettings, GaState } from '../../../src/core/optimizers/ga.ts';
import type { Bounds } from '../../../src/core/optimizers/optimizer.ts';

const DRAWS = 100_000;

/** |observed − expected| within 5 binomial standard deviations: a false alarm about once in 3 million. */
function expectFrequency(count: number, trials: number, probability: number): void {
  const tolerance = 5 * Math.sqrt((probability * (1 - probability)) / trials);
  expect(Math.abs(count / trials - probability)).toBeLessThanOrEqual(tolerance);
}

/** Genes of very different scales, as the walker's (amplitude ±60, frequency 0.01..10, phase ±π). */
const MIXED_BOUNDS: Bounds = { min: [-60, 0.01, -Math.PI, -10, 0], max: [60, 10, Math.PI, 10, 0] };

/** A smooth F ≥ 0 with its peak inside MIXED_BOUNDS. */
function peak(genes: readonly number[]): number {
  const target = [20, 3, 1, -4, 0];
  const scale = [60, 10, Math.PI, 10, 1];
  return Math.exp(-genes.reduce((s, g, i) => s + ((g - target[i]!) / scale[i]!) ** 2, 0));
}

function deepFreeze<T>(value: T): T {
  if (value && typeof value === 'object') {
    Object.values(value).forEach(deepFreeze);
    Object.freeze(value);
  }
  return value;
}

/** `generations` of ask/tell with F = `fitness`; states are frozen to prove that nothing is mutated. */
function run(state: GaState, generations: number, fitness: (genes: number[]) => number = peak): GaState {
  let current = deepFreeze(state);
  for (let g = 0; g < generations; g++) {
    const asked = geneticAlgorithm.ask(current);
    current = deepFreeze(geneticAlgorithm.tell(asked.state, asked.genomes.map(fitness)));
  }
  return current;
}

const init = (seed: number, settings: Partial<GaSettings> = {}) => geneticAlgorithm.init(MIXED_BOUNDS, settings, seed);

describe('rouletteSelect', () => {
  it('picks each index with probability F_i / ΣF, never one with F = 0', () => {
    const fitness = [0.1, 0, 0.4, 0.2, 0.3];
    const rng = new Random(1);
    const counts = new Array<number>(fitness.length).fill(0);
    for (let draw = 0; draw < DRAWS; draw++) counts[rouletteSelect(fitness, rng)]!++;
    expect(counts[1]).toBe(0);
    fitness.forEach((f, i) => expectFrequency(counts[i]!, DRAWS, f));
  });

  it('picks uniformly when every F is 0', () => {
    const fitness = [0, 0, 0, 0];
    const rng = new Random(2);
    const counts = new Array<number>(fitness.length).fill(0);
    for (let draw = 0; draw < DRAWS; draw++) counts[rouletteSelect(fitness, rng)]!++;
    counts.forEach((count) => expectFrequency(count, DRAWS, 1 / fitness.length));
  });

  it('refuses a negative F', () => {
    expect(() => rouletteSelect([1, -0.5], new Random(3))).toThrow(RangeError);
  });
});

describe('tournamentSelect', () => {
  it('picks the k-th worst of n with probability ((k+1)^s − k^s)/n^s', () => {
    const fitness = [3, 1, 4, 0, 2]; // ranks from worst: index 3, 1, 4, 0, 2
    const size = 2;
    const rng = new Random(4);
    const counts = new Array<number>(fitness.length).fill(0);
    for (let draw = 0; draw < DRAWS; draw++) counts[tournamentSelect(fitness, size, rng)]!++;
    const n = fitness.length;
    fitness.forEach((f, i) => expectFrequency(counts[i]!, DRAWS, ((f + 1) ** size - f ** size) / n ** size));
  });
});

describe('uniformCrossover', () => {
  it('sends each gene to one child or the other with probability ½', () => {
    const genes = 20;
    const a = new Array<number>(genes).fill(0);
    const b = new Array<number>(genes).fill(1);
    const rng = new Random(5);
    const perGene = new Array<number>(genes).fill(0);
    const pairs = DRAWS / 10;
    let sharedOut = true; // the two children share out the parents' genes
    for (let draw = 0; draw < pairs; draw++) {
      const [first, second] = uniformCrossover(a, b, rng);
      first.forEach((gene, i) => {
        sharedOut &&= gene + second[i]! === 1;
        perGene[i]! += gene;
      });
    }
    expect(sharedOut).toBe(true);
    perGene.forEach((count) => expectFrequency(count, pairs, 0.5));
  });
});

describe('breedPair', () => {
  it('crosses a pair with probability crossoverRate, else copies it', () => {
    const genes = 30; // a cross that reproduces a parent has probability 2·2^-30
    const a = new Array<number>(genes).fill(0);
    const b = new Array<number>(genes).fill(1);
    const bounds: Bounds = { min: a, max: b };
    const rng = new Random(6);
    let crossed = 0;
    for (let draw = 0; draw < DRAWS; draw++) {
      const [first, second] = breedPair(a, b, bounds, { crossoverRate: 0.9, mutationRate: 0 }, rng);
      const copied = first.every((g) => g === 0) && second.every((g) => g === 1);
      if (!copied) crossed++;
    }
    expectFrequency(crossed, DRAWS, 0.9);
  });
});

describe('mutate', () => {
  it('replaces each gene with probability mutationRate by a uniform value in its range', () => {
    const bounds: Bounds = { min: [-1, 0, 10], max: [1, 0.001, 1000] };
    const genes = [...bounds.max]; // a uniform draw in [min, max) never equals max
    const rng = new Random(7);
    const mutated = [0, 0, 0];
    const sums = [0, 0, 0];
    let outOfRange = 0;
    for (let draw = 0; draw < DRAWS; draw++) {
      mutate(genes, bounds, 0.3, rng).forEach((gene, i) => {
        if (gene < bounds.min[i]! || gene > bounds.max[i]!) outOfRange++;
        if (gene !== genes[i]) {
          mutated[i]!++;
          sums[i]! += gene;
        }
      });
    }
    expect(outOfRange).toBe(0);
    mutated.forEach((count, i) => {
      expectFrequency(count, DRAWS, 0.3);
      const centre = (bounds.min[i]! + bounds.max[i]!) / 2;
      const halfWidth = (bounds.max[i]! - bounds.min[i]!) / 2;
      // The mean of a uniform draw: standard error halfWidth/√(3·count).
      expect(Math.abs(sums[i]! / count - centre)).toBeLessThan((5 * halfWidth) / Math.sqrt(3 * count));
    });
  });
});

describe('eliteIndices', () => {
  it('lists the fittest first, the lower index on a tie', () => {
    expect(eliteIndices([0.2, 0.5, 0.1, 0.5], 3)).toEqual([1, 3, 0]);
  });
});

describe('geneticAlgorithm', () => {
  it('has the thesis defaults (docs/MODEL.md §7.1)', () => {
    expect(GA_DEFAULTS).toEqual({
      populationSize: 50,
      crossoverRate: 0.9,
      mutationRate: 0.3,
      elitism: 1,
      selection: 'roulette',
      tournamentSize: 2,
    });
  });

  it('asks the whole initial population, then only the members that are not elites', () => {
    const first = geneticAlgorithm.ask(init(1));
    expect(first.genomes).toHaveLength(50);
    const next = geneticAlgorithm.tell(first.state, first.genomes.map(peak));
    expect(geneticAlgorithm.ask(next).genomes).toHaveLength(49);
    expect(next.evaluations).toBe(50);
    expect(geneticAlgorithm.ask(init(1, { elitism: 3 })).genomes).toHaveLength(50);
  });

  it('keeps the best individual unchanged from one generation to the next (elitism)', () => {
    let state = init(2);
    for (let g = 0; g < 30; g++) {
      const asked = geneticAlgorithm.ask(state);
      state = geneticAlgorithm.tell(asked.state, asked.genomes.map(peak));
      expect(state.population[0]).toEqual(state.best);
      const history = state.history.map((record) => record.best!);
      if (g > 0) expect(history[g]).toBeGreaterThanOrEqual(history[g - 1]!);
    }
    expect(state.best!.fitness).toBe(Math.max(...state.history.map((record) => record.best!)));
    expect(state.best!.fitness).toBe(peak(state.best!.genes));
  });

  it('improves F on a smooth peak and keeps every gene in its range', () => {
    const state = run(init(3), 40);
    const history = state.history;
    expect(history).toHaveLength(40);
    expect(history[39]!.best!).toBeGreaterThan(history[0]!.best!);
    expect(history[39]!.best!).toBeGreaterThan(0.9);
    for (const member of state.population) {
      member.genes.forEach((gene, i) => {
        expect(gene).toBeGreaterThanOrEqual(MIXED_BOUNDS.min[i]!);
        expect(gene).toBeLessThanOrEqual(MIXED_BOUNDS.max[i]!);
      });
    }
  });

  it('counts a non-finite F as a failed evaluation with F = 0', () => {
    const asked = geneticAlgorithm.ask(init(4, { populationSize: 4 }));
    const next = geneticAlgorithm.tell(asked.state, [Number.NaN, 0.5, Number.POSITIVE_INFINITY, 0.25]);
    expect(next.history[0]).toEqual({ generation: 0, evaluations: 4, best: 0.5, mean: 0.1875, failed: 2 });
    expect(next.best!.fitness).toBe(0.5);
  });

  it('runs with tournament selection, which also accepts negative F', () => {
    const state = run(init(5, { selection: 'tournament', tournamentSize: 3 }), 20, (g) => peak(g) - 1);
    expect(state.history[19]!.best!).toBeGreaterThan(state.history[0]!.best!);
  });

  it('gives the same history for the same seed and another for another seed', () => {
    expect(JSON.stringify(run(init(6), 10))).toBe(JSON.stringify(run(init(6), 10)));
    expect(run(init(7), 10).history).not.toEqual(run(init(6), 10).history);
  });

  it('resumes exactly from a JSON round trip, between generations and between ask and tell', () => {
    const uninterrupted = run(init(8), 20);
    const saved = JSON.parse(JSON.stringify(run(init(8), 7))) as GaState;
    expect(JSON.stringify(run(saved, 13))).toBe(JSON.stringify(uninterrupted));

    const asked = geneticAlgorithm.ask(run(init(8), 7));
    const restored = JSON.parse(JSON.stringify(asked.state)) as GaState;
    expect(geneticAlgorithm.ask(restored).genomes).toEqual(asked.genomes);
    const told = geneticAlgorithm.tell(restored, asked.genomes.map(peak));
    expect(JSON.stringify(run(told, 12))).toBe(JSON.stringify(uninterrupted));
  });

  it('rejects unknown or invalid settings and bounds', () => {
    expect(() => init(1, { elitism: 50 })).toThrow(RangeError);
    expect(() => init(1, { mutationRate: 1.5 })).toThrow(RangeError);
    expect(() => init(1, { populationSize: 2.5 })).toThrow(RangeError);
    expect(() => init(1, { selection: 'rank' as never })).toThrow(RangeError);
    expect(() => init(1, { mutation: 0.3 } as never)).toThrow(/unknown setting 'mutation'/);
    expect(() => geneticAlgorithm.init({ min: [0, 1], max: [1, 0] }, {}, 1)).toThrow(RangeError);
  });

  it('rejects a tell whose fitness count does not match the ask', () => {
    const asked = geneticAlgorithm.ask(init(9));
    expect(() => geneticAlgorithm.tell(asked.state, [1, 2, 3])).toThrow(RangeError);
  });
});
