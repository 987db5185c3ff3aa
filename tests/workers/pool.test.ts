import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import {
  createRun,
  evolveGeneration,
  generationSimulation,
  pendingGenomes,
  remeasureSimulation,
  type EvolutionRun,
  type EvolutionSettings,
} from '../../src/core/evolution.ts';
import { evolveTo } from '../../src/cli/run-file.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { POSE_BODIES, POSE_STRIDE } from '../../src/physics/body-layout.ts';
import { chunkSizes, EvaluatorPool, type WorkerHandle } from '../../workers/pool.ts';
import { respond } from '../../workers/evaluator.ts';
import type { EvaluateRequest, EvaluateResponse } from '../../workers/protocol.ts';
import { spawnNodeWorker } from '../../workers/node/spawn.ts';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';

const pools: EvaluatorPool[] = [];
afterEach(() => {
  for (const pool of pools.splice(0)) pool.terminate();
});

function settings(overrides: Partial<EvolutionSettings> = {}): EvolutionSettings {
  return {
    type: 3,
    optimizer: 'ga',
    optimizerSettings: { populationSize: 12 },
    simulation: resolveSettings({ seconds: 1 }),
    seed: 42,
    ...overrides,
  };
}

async function evolve(
  pool: EvaluatorPool,
  s: EvolutionSettings,
  generations: number,
  onGeneration?: (run: EvolutionRun) => void,
) {
  let run = createRun(s);
  for (let g = 0; g < generations; g++) {
    run = await evolveGeneration(run, (genomes) => pool.evaluate(s.type, s.simulation, genomes));
    onGeneration?.(run);
  }
  return run;
}

function pool(size: number, spawn: () => WorkerHandle = spawnNodeWorker, options = {}) {
  const p = new EvaluatorPool(spawn, { size, ...options });
  pools.push(p);
  return p;
}

/** When the last of `sizes` is done, each request taken by whichever of `workers` is free first
 *  and every genome taking one unit of time. */
function finishTime(sizes: readonly number[], workers: number): number {
  const free = new Array<number>(workers).fill(0);
  for (const size of sizes) {
    const soonest = free.indexOf(Math.min(...free));
    free[soonest]! += size;
  }
  return Math.max(...free);
}

describe('how a batch is cut into requests', () => {
  it('covers the batch, largest requests first, and the workers finish together', () => {
    for (let workers = 1; workers <= 8; workers++) {
      for (let count = 1; count <= 300; count++) {
        const sizes = chunkSizes(count, workers);
        expect(sizes.reduce((sum, size) => sum + size, 0)).toBe(count);
        expect(sizes.every((size, i) => size >= 1 && (i === 0 || size <= sizes[i - 1]!))).toBe(true);
        // Genomes alike in cost: no worker is left waiting on another's last request.
        expect(finishTime(sizes, workers)).toBe(Math.ceil(count / workers));
        // Few messages: about one request per worker for each halving of the batch.
        expect(sizes.length).toBeLessThanOrEqual(workers * (Math.ceil(Math.log2(count)) + 1));
      }
    }
    // A thesis-sized generation on 2 workers: 49 new genomes.
    expect(chunkSizes(49, 2)).toEqual([13, 13, 6, 6, 3, 3, 2, 2, 1]);
    // Cut in equal requests of 7 instead, one worker would wait for 7 of the other's genomes at the end.
    expect(finishTime(new Array<number>(7).fill(7), 2)).toBe(28);
    expect(() => chunkSizes(10, 0)).toThrow(/workers must be a positive integer/);
  });

  it('sends the genomes in order in those requests, and gives each its own result whatever order the answers come in', async () => {
    const ammo = loadAmmoNode();
    const posted: EvaluateRequest[] = [];
    // In-process workers: the first answers each request 40 ms late, the second at once, so that
    // the second's later requests are answered before the first's earlier ones.
    let spawned = 0;
    const spawnInProcess = (): WorkerHandle => {
      const delay = spawned++ === 0 ? 40 : 0;
      let listener: (response: unknown) => void = () => {};
      return {
        post: (request) => {
          posted.push(request as EvaluateRequest);
          void respond(ammo, request).then(({ response }) => setTimeout(() => listener(response), delay));
        },
        onResponse: (l) => {
          listener = l;
        },
        onFailure: () => {},
        terminate: () => {},
      };
    };
    const s = settings({ simulation: resolveSettings({ seconds: 0.25 }) });
    const genomes = pendingGenomes(createRun(settings({ optimizerSettings: { populationSize: 19 } })));
    const evaluations = await pool(2, spawnInProcess).evaluate(3, s.simulation, genomes);
    expect(posted.map((r) => r.genomes.length)).toEqual(chunkSizes(genomes.length, 2));
    expect(posted.flatMap((r) => r.genomes)).toEqual(genomes);
    const alone = await respond(ammo, { op: 'evaluate', id: 0, type: 3, settings: s.simulation, genomes });
    expect(alone.response.op).toBe('evaluated');
    expect(evaluations).toEqual((alone.response as EvaluateResponse).evaluations);
  });
});

describe('the evaluator pool', () => {
  // Node workers shared by the tests that need no special ones (a worker's start costs about a
  // second of loading): the pool keeps nothing from one batch to the next.
  let singleWorker: EvaluatorPool;
  let twoWorkers: EvaluatorPool;
  beforeAll(() => {
    singleWorker = new EvaluatorPool(spawnNodeWorker, { size: 1 });
    twoWorkers = new EvaluatorPool(spawnNodeWorker, { size: 2, chunkSize: 1 });
  });
  afterAll(() => {
    singleWorker.terminate();
    twoWorkers.terminate();
  });

  it('gives the same history bit for bit with 1 worker and with 2', async () => {
    const s = settings();
    const one = await evolve(singleWorker, s, 3);
    const two = await evolve(twoWorkers, s, 3);
    expect(two.history).toEqual(one.history);
    expect(two.best).toEqual(one.best);
    expect(two.state).toEqual(one.state);
  });

  it('with drawn pushes: each generation meets its own, the same with 1 worker and 2, and resumed', async () => {
    const drawn = settings({
      optimizerSettings: { populationSize: 6 },
      simulation: resolveSettings({ seconds: 1, stopAtFall: true }),
      drawnPushes: { trials: 2, pushes: 2, force: 400, duration: 0.2, first: 0.1, last: 0.9 },
    });
    const noop = () => {};
    // The history less its wall times.
    const timeless = (run: EvolutionRun) => run.history.map(({ elapsed: _, ...record }) => record);
    const one = await evolveTo(createRun(drawn), singleWorker, 3, noop);
    const two = await evolveTo(createRun(drawn), twoWorkers, 3, noop);
    expect(timeless(two)).toEqual(timeless(one));
    expect(two.best).toEqual(one.best);
    const halfway = await evolveTo(createRun(drawn), singleWorker, 2, noop);
    const resumed = await evolveTo(halfway, twoWorkers, 3, noop);
    expect(timeless(resumed)).toEqual(timeless(one));
    expect(resumed.state).toEqual(one.state);
    // The pushes count, and so does drawing them afresh: without them every generation's mean F is
    // another, and with generation 0's pushes in every generation each later one's is.
    const means = (run: EvolutionRun) => run.history.map((r) => r.mean);
    const undrawn = await evolveTo(createRun({ ...drawn, drawnPushes: undefined }), singleWorker, 3, noop);
    for (const [g, mean] of means(undrawn).entries()) expect(mean).not.toBe(means(one)[g]);
    let fixed = createRun(drawn);
    const firstDraw = generationSimulation(fixed);
    for (let g = 0; g < 3; g++) fixed = await evolveGeneration(fixed, (genomes) => singleWorker.evaluate(3, firstDraw, genomes));
    expect(means(fixed)[0]).toBe(means(one)[0]);
    for (const g of [1, 2]) expect(means(fixed)[g]).not.toBe(means(one)[g]);
  });

  it('remeasuring the best: the same search, the best the leader with the highest F on the fixed draw', async () => {
    const drawnPushes = { trials: 2, pushes: 2, force: 400, duration: 0.2, first: 0.1, last: 0.9 };
    const base = settings({
      optimizerSettings: { populationSize: 6 },
      simulation: resolveSettings({ seconds: 1, stopAtFall: true }),
      drawnPushes,
    });
    const remeasuring = { ...base, drawnPushes: { ...drawnPushes, remeasureBest: true } };
    const noop = () => {};
    const timeless = (run: EvolutionRun) =>
      run.history.map(({ elapsed: _, bestModules: __, bestDiagnostics: ___, newBest: ____, ...r }) => r);
    const one = await evolveTo(createRun(remeasuring), singleWorker, 4, noop);
    const two = await evolveTo(createRun(remeasuring), twoWorkers, 4, noop);
    expect(two.best).toEqual(one.best);
    const resumed = await evolveTo(await evolveTo(createRun(remeasuring), singleWorker, 2, noop), twoWorkers, 4, noop);
    expect(resumed.best).toEqual(one.best);
    expect(resumed.state).toEqual(one.state);
    // Only which walker is kept changes: the optimiser's path is the drawn run's own.
    const drawn = await evolveTo(createRun(base), singleWorker, 4, noop);
    expect(one.state).toEqual(drawn.state);
    expect(timeless(one)).toEqual(timeless(drawn));
    // And the best's F is its F on the fixed draw, measured again from its genes.
    const [again] = await singleWorker.evaluate(3, remeasureSimulation(one)!, [one.best!.genes]);
    expect(again!.fitness).toBe(one.best!.fitness);
  });

  it('a worker killed in the middle of a generation does not change the run', async () => {
    const s = settings();
    const reference = await evolve(twoWorkers, s, 2);
    // Spawn workers we can reach, and kill one just after it was handed a request of generation 1
    // (generation 0 is 6 requests of 2 genomes; each takes longer than 5 ms).
    const spawned: { handle: WorkerHandle; kill: () => void }[] = [];
    let posts = 0;
    const failures: string[] = [];
    const spawnTracked = (): WorkerHandle => {
      const handle = spawnNodeWorker();
      let failure: ((reason: string) => void) | undefined;
      const kill = () => {
        handle.terminate();
        failure?.('killed by the test');
      };
      const tracked: WorkerHandle = {
        post: (request) => {
          handle.post(request);
          if (++posts === 8) setTimeout(kill, 5);
        },
        onResponse: (listener) => handle.onResponse(listener),
        onFailure: (listener) => {
          failure = listener;
          handle.onFailure(listener);
        },
        terminate: () => handle.terminate(),
      };
      spawned.push({ handle, kill });
      return tracked;
    };
    const faulty = pool(2, spawnTracked, {
      chunkSize: 2,
      onEvent: (event: { kind: string; reason?: string }) => {
        if (event.kind === 'worker-failed') failures.push(event.reason!);
      },
    });
    let generation = 0;
    const s2 = s;
    let run = createRun(s2);
    for (; generation < 2; generation++) {
      const evaluation = evolveGeneration(run, (genomes) => faulty.evaluate(s2.type, s2.simulation, genomes));
      run = await evaluation;
    }
    expect(posts).toBeGreaterThan(8);
    expect(failures).toEqual(['killed by the test']);
    expect(spawned.length).toBe(3);
    expect(run.history).toEqual(reference.history);
    expect(run.best).toEqual(reference.best);
  });

  it('retries a request that takes far too long on a fresh worker', async () => {
    let spawnedCount = 0;
    const failures: string[] = [];
    // The first worker never answers. Its replacement starts loading now, while the first hangs, so
    // that on a loaded machine its start-up (the TypeScript loader, ammo.js) is not charged to its
    // own answer's time limit.
    const replacement = spawnNodeWorker();
    const spawnHanging = (): WorkerHandle => {
      spawnedCount++;
      if (spawnedCount === 2) return replacement;
      if (spawnedCount > 2) return spawnNodeWorker();
      return { post: () => {}, onResponse: () => {}, onFailure: () => {}, terminate: () => {} };
    };
    const p = pool(1, spawnHanging, {
      timeoutMs: 3000,
      onEvent: (event: { kind: string; reason?: string }) => {
        if (event.kind === 'worker-failed') failures.push(event.reason!);
      },
    });
    const s = settings();
    const evaluations = await p.evaluate(3, s.simulation, [
      createRun(s).state.bounds.min.map((m, i) => (m + createRun(s).state.bounds.max[i]!) / 2),
    ]);
    expect(evaluations).toHaveLength(1);
    expect(Number.isFinite(evaluations[0]!.fitness)).toBe(true);
    expect(failures).toEqual(['no answer within 3 s']);
  });

  it('evaluates with poses (the population view) to the same F, bit for bit, each with its frames', async () => {
    const s = settings({ simulation: resolveSettings({ seconds: 1, stopAtFall: true }) });
    const genomes = pendingGenomes(createRun(s));
    const p = twoWorkers;
    const plain = await p.evaluate(3, s.simulation, genomes);
    const posed = await p.evaluateWithPoses(3, s.simulation, genomes, 4);
    expect(posed.evaluations).toEqual(plain);
    expect(posed.poses).toHaveLength(genomes.length);
    const frame = POSE_BODIES * POSE_STRIDE;
    const fullFrames = Math.floor(Math.round(1 / s.simulation.dt) / 4) + 1;
    for (const [i, poses] of posed.poses.entries()) {
      const survived = posed.evaluations[i]!.diagnostics.fallTime === null;
      expect(poses.length % frame).toBe(0);
      if (survived) expect(poses.length).toBe(fullFrames * frame);
      else expect(poses.length).toBeLessThanOrEqual(fullFrames * frame);
      expect(poses.every(Number.isFinite)).toBe(true);
    }
  });

  it('evolution works: on type 3 the best F of generation 11 is well above that of generation 0', async () => {
    // A small run (the long one is in pool.slow.test.ts): 12 genomes, 1 s evaluations.
    const run = await evolve(twoWorkers, settings({ seed: 7 }), 12);
    expect(run.history[11]!.best).toBeGreaterThan(2 * run.history[0]!.best);
  });
});
