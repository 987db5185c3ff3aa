// npm run bench [-- --json] [--repeats N] [--evaluations N] [--workers W]
// Speed figures (medians of several repeats; the machine is shared and noisy, so read ratios):
// single-thread evaluations/s and µs per physics step per type, the cost of building and freeing
// one world, and evaluations/s with 1 worker and with all workers, with the parallel efficiency.
import { JOINT_LIMITS } from '../core/constants.ts';
import { randomGenes, typeInfo } from '../core/genome.ts';
import { Random } from '../core/random.ts';
import { DEFAULT_SETTINGS, resolveSettings } from '../core/settings.ts';
import { INDIVIDUAL_TYPES } from '../core/types.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { HumanoidWorld } from '../physics/humanoid.ts';
import { simulate } from '../physics/simulate.ts';
import { EvaluatorPool } from '../../workers/pool.ts';
import { defaultWorkerCount, spawnNodeWorker } from '../../workers/spawn-node.ts';
import { numberOption, parseCommand, runMain } from './cli.ts';

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

runMain('bench', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run bench --',
    summary: 'Speed figures: evaluations/s per type on one thread, the joint limits, world build cost, the worker pool.',
    flags: {
      json: { type: 'boolean', help: 'print the figures as JSON too' },
      repeats: { type: 'string', value: 'N', help: 'repeats per figure (medians)', defaultText: '5' },
      evaluations: { type: 'string', value: 'N', help: 'evaluations per repeat', defaultText: '20' },
      workers: { type: 'string', value: 'W', help: 'workers of the pool figure', defaultText: 'max(2, logical cores − 1)' },
    },
  });
  const repeats = numberOption(args.repeats, 'repeats', (n) => Number.isInteger(n) && n > 0) ?? 5;
  const perRepeat = numberOption(args.evaluations, 'evaluations', (n) => Number.isInteger(n) && n > 0) ?? 20;
  const workers = numberOption(args.workers, 'workers', (n) => Number.isInteger(n) && n > 0) ?? Math.max(2, defaultWorkerCount());
  const log = (line: string) => {
    if (!args.json) process.stdout.write(`${line}\n`);
  };
  const ammo = await loadAmmoNode();
  const settings = DEFAULT_SETTINGS;
  const steps = Math.round(settings.seconds / settings.dt);
  const rng = new Random(1);
  log(`settings: ${settings.seconds} s evaluations at dt ${settings.dt.toPrecision(4)} s (${steps} steps), ${repeats} repeats of ${perRepeat}`);

  const single: Record<string, { evaluationsPerSecond: number; microsecondsPerStep: number }> = {};
  for (const type of INDIVIDUAL_TYPES) {
    const genomes = Array.from({ length: perRepeat }, () => randomGenes(type, rng));
    simulate(ammo, type, genomes[0]!, settings);
    const times: number[] = [];
    for (let r = 0; r < repeats; r++) {
      const start = performance.now();
      for (const genes of genomes) simulate(ammo, type, genes, settings);
      times.push((performance.now() - start) / perRepeat);
    }
    const ms = median(times);
    single[type] = { evaluationsPerSecond: 1000 / ms, microsecondsPerStep: (ms * 1000) / steps };
    log(`type ${type}: ${(1000 / ms).toFixed(1)} evaluations/s on one thread, ${((ms * 1000) / steps).toFixed(1)} µs per step`);
  }

  // Joint limits (SPEC §2): the worst overrun over whole evaluations of random genomes of every type,
  // half of them with every amplitude and constant at its range's edge (the largest torques).
  let hipOverrun = 0;
  let kneeOverrun = 0;
  for (const knee of ['thesis', 'anatomical'] as const) {
    const limitSettings = resolveSettings({ knee });
    for (const type of INDIVIDUAL_TYPES) {
      const specs = typeInfo(type).genes;
      for (let k = 0; k < 8; k++) {
        const genes = randomGenes(type, rng).map((g, i) =>
          k % 2 === 1 && /\.(a\d*|b\d*|amplitude|constant)$/.test(specs[i]!.name) ? (rng.next() < 0.5 ? specs[i]!.min : specs[i]!.max) : g,
        );
        for (const s of simulate(ammo, type, genes, limitSettings, { trace: true }).trace!) {
          const j = s.joints;
          hipOverrun = Math.max(hipOverrun, Math.abs(j.leftHip) - JOINT_LIMITS.hip.high, Math.abs(j.rightHip) - JOINT_LIMITS.hip.high);
          if (knee === 'anatomical') {
            const flexionLimit = -JOINT_LIMITS.anatomicalKnee.high;
            kneeOverrun = Math.max(kneeOverrun, j.leftKnee, j.rightKnee, flexionLimit - j.leftKnee, flexionLimit - j.rightKnee);
          }
        }
      }
    }
  }
  log(`joint limits: worst hip overrun ${hipOverrun.toFixed(3)} rad (limit ±π/4), anatomical knee ${kneeOverrun.toFixed(3)} rad; ankles rigid (one body)`);

  const worldTimes: number[] = [];
  for (let r = 0; r < repeats; r++) {
    const start = performance.now();
    for (let i = 0; i < 100; i++) new HumanoidWorld(ammo, settings).destroy();
    worldTimes.push((performance.now() - start) / 100);
  }
  const worldMs = median(worldTimes);
  log(`build and free one world: ${(worldMs * 1000).toFixed(0)} µs`);

  // Parallel: the same generation-sized batches of type 3 through the pool.
  const batch = Array.from({ length: 50 }, () => randomGenes(3, rng));
  const poolRate = async (size: number) => {
    const pool = new EvaluatorPool(spawnNodeWorker, { size });
    try {
      await pool.evaluate(3, settings, batch.slice(0, size * 2));
      const rates: number[] = [];
      for (let r = 0; r < repeats; r++) {
        const start = performance.now();
        await pool.evaluate(3, settings, batch);
        rates.push(batch.length / ((performance.now() - start) / 1000));
      }
      return median(rates);
    } finally {
      pool.terminate();
    }
  };
  const one = await poolRate(1);
  log(`pool, 1 worker: ${one.toFixed(1)} evaluations/s`);
  const all = await poolRate(workers);
  const efficiency = all / (one * workers);
  log(`pool, ${workers} workers: ${all.toFixed(1)} evaluations/s, parallel efficiency ${efficiency.toFixed(2)}`);
  const thesisRun = (50 * 1000 - 1000) / all;
  log(`a thesis-sized run (1000 generations of 50, 4 s each) would take about ${(thesisRun / 60).toFixed(1)} min at this rate`);
  if (args.json) {
    process.stdout.write(
      `${JSON.stringify({ settings, repeats, single, limits: { hipOverrun, kneeOverrun }, worldMicroseconds: worldMs * 1000, pool: { oneWorker: one, workers, allWorkers: all, efficiency } })}\n`,
    );
  }
});
