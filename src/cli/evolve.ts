// npm run evolve -- --type T [--generations N] [--population P] [--seed S] [--workers W] [--seconds S]
//   [--optimizer ga|cmaes] [--dt D] [--knee thesis|anatomical] [--torque segment|joint]
//   [--phase seed|half-period] [--stop-at-fall] [--gait-reward] [--resume FILE.json] --out FILE.json
// One progress line per generation; the output file is rewritten as the run goes, and on Ctrl-C.
import { createRun, generationsDone, type EvolutionRun, type EvolutionSettings } from '../core/evolution.ts';
import { parseIndividualType } from '../core/genome.ts';
import { OPTIMIZER_KINDS } from '../core/optimizers/registry.ts';
import type { OptimizerKind } from '../core/optimizers/optimizer.ts';
import { settingsForType } from '../core/settings.ts';
import { EvaluatorPool } from '../../workers/pool.ts';
import { defaultWorkerCount, spawnNodeWorker } from '../../workers/spawn-node.ts';
import { UsageError, numberOption, parseOptions, runMain } from './cli.ts';
import { evolveTo, formatDuration, progressLine, readRun, writeRun } from './run-file.ts';

/** Rewrite the output file every this many generations (and at the end or on Ctrl-C). */
const SAVE_EVERY = 10;

runMain('evolve', async () => {
  const args = parseOptions(process.argv.slice(2), {
    type: { type: 'string' },
    generations: { type: 'string' },
    population: { type: 'string' },
    seed: { type: 'string' },
    workers: { type: 'string' },
    seconds: { type: 'string' },
    dt: { type: 'string' },
    knee: { type: 'string' },
    torque: { type: 'string' },
    phase: { type: 'string' },
    'stop-at-fall': { type: 'boolean' },
    'gait-reward': { type: 'boolean' },
    optimizer: { type: 'string' },
    'mutation-rate': { type: 'string' },
    'crossover-rate': { type: 'string' },
    elitism: { type: 'string' },
    sigma: { type: 'string' },
    resume: { type: 'string' },
    out: { type: 'string' },
    quiet: { type: 'boolean' },
  });
  if (!args.out) throw new UsageError('--out FILE.json is required');
  const integer = (n: number) => Number.isInteger(n) && n >= 0;
  const generations = numberOption(args.generations, 'generations', (n) => integer(n) && n > 0) ?? 1000;
  const workers = numberOption(args.workers, 'workers', (n) => integer(n) && n > 0) ?? defaultWorkerCount();

  let run: EvolutionRun;
  if (args.resume) {
    run = readRun(args.resume);
  } else {
    if (args.type === undefined) throw new UsageError('--type is required (1..5)');
    const optimizer = (args.optimizer ?? 'ga') as OptimizerKind;
    if (!OPTIMIZER_KINDS.includes(optimizer)) throw new UsageError(`--optimizer must be one of ${OPTIMIZER_KINDS.join(', ')}`);
    const population = numberOption(args.population, 'population', (n) => integer(n) && n >= 2);
    const optimizerSettings: Record<string, unknown> = {};
    if (optimizer === 'ga') {
      if (population !== undefined) optimizerSettings.populationSize = population;
      const mutation = numberOption(args['mutation-rate'], 'mutation-rate', (n) => n >= 0 && n <= 1);
      const crossover = numberOption(args['crossover-rate'], 'crossover-rate', (n) => n >= 0 && n <= 1);
      const elitism = numberOption(args.elitism, 'elitism', integer);
      if (mutation !== undefined) optimizerSettings.mutationRate = mutation;
      if (crossover !== undefined) optimizerSettings.crossoverRate = crossover;
      if (elitism !== undefined) optimizerSettings.elitism = elitism;
    } else {
      if (population !== undefined) optimizerSettings.populationSize = population;
      const sigma = numberOption(args.sigma, 'sigma', (n) => n > 0 && n <= 1);
      if (sigma !== undefined) optimizerSettings.initialSigma = sigma;
    }
    const type = parseIndividualType(Number(args.type));
    const settings: EvolutionSettings = {
      type,
      optimizer,
      optimizerSettings,
      simulation: settingsForType(type, {
        seconds: args.seconds,
        dt: args.dt,
        knee: args.knee,
        torqueMode: args.torque,
        phaseMode: args.phase,
        stopAtFall: args['stop-at-fall'],
        gaitReward: args['gait-reward'],
      }),
      seed: numberOption(args.seed, 'seed', integer) ?? 1,
    };
    try {
      run = createRun(settings);
    } catch (error) {
      throw new UsageError(error instanceof Error ? error.message : String(error));
    }
  }

  const out = args.out;
  const target = generationsDone(run) + generations;
  const pool = new EvaluatorPool(spawnNodeWorker, {
    size: workers,
    onEvent: (event) => {
      if (event.kind === 'worker-failed') process.stderr.write(`evolve: worker ${event.worker} failed (${event.reason}); ${event.retrying ? 'retrying its genomes' : 'giving up'}\n`);
    },
  });
  let interrupted = false;
  const save = () => writeRun(out, run, workers);
  process.once('SIGINT', () => {
    interrupted = true;
    save();
    process.stderr.write(`\nevolve: interrupted; ${generationsDone(run)} generations written to ${out}\n`);
    pool.terminate();
    process.exit(130);
  });
  const started = performance.now();
  try {
    run = await evolveTo(
      run,
      pool,
      target,
      (progress) => {
        run = progress.run;
        if (!args.quiet) process.stdout.write(`${progressLine(progress)}\n`);
        if (generationsDone(run) % SAVE_EVERY === 0) save();
      },
      () => interrupted,
    );
  } finally {
    pool.terminate();
  }
  save();
  const best = run.best;
  process.stdout.write(
    `done: ${generationsDone(run)} generations in ${formatDuration((performance.now() - started) / 1000)} with ${workers} worker(s); best F ${best?.fitness ?? 0}; written to ${out}\n`,
  );
});

