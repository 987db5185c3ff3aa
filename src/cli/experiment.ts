// npm run experiment -- --config NAME [--types 1,2] [--seeds 1,2] [--evaluations N] [--workers W]
//   [--out-dir runs] [--list]
// Runs every type × seed of a named configuration (src/core/experiments.ts), one evolve file each in
// OUT/NAME/; resumable: a finished run is skipped, an interrupted one continues from its file.
// Then replays each best walker for 30 s and writes OUT/NAME/summary.json.
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { createRun, generationsDone, type EvolutionRun } from '../core/evolution.ts';
import { EXPERIMENTS, runFileName } from '../core/experiments.ts';
import { parseIndividualType } from '../core/genome.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { REPLAY_SECONDS, replayWalker } from '../physics/replay.ts';
import { EvaluatorPool } from '../../workers/pool.ts';
import { defaultWorkerCount, spawnNodeWorker } from '../../workers/spawn-node.ts';
import { UsageError, numberOption, parseCommand, runMain } from './cli.ts';
import { evolveTo, formatDuration, readRun, writeRun } from './run-file.ts';

runMain('experiment', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run experiment --',
    summary: 'Runs every type × seed of a named configuration (resumable), then replays each best walker and writes summary.json.',
    flags: {
      config: { type: 'string', value: 'NAME', help: `the configuration: ${Object.keys(EXPERIMENTS).join(', ')}` },
      types: { type: 'string', value: 'T,T', help: 'types to run', defaultText: "the config's" },
      seeds: { type: 'string', value: 'S,S', help: 'seeds to run', defaultText: "the config's" },
      evaluations: { type: 'string', value: 'N', help: 'evaluations per run', defaultText: "the config's" },
      workers: { type: 'string', value: 'W', help: 'evaluator threads', defaultText: 'logical cores − 1' },
      'out-dir': { type: 'string', value: 'DIR', help: 'where the run files go (DIR/NAME/)', defaultText: 'runs' },
      list: { type: 'boolean', help: 'list the configurations' },
    },
  });
  if (args.list || !args.config) {
    const lines = Object.values(EXPERIMENTS).map((e) => `  ${e.name.padEnd(20)} ${e.description}`);
    if (!args.list) throw new UsageError(`--config is required; one of:\n${lines.join('\n')}`);
    process.stdout.write(`${lines.join('\n')}\n`);
    return;
  }
  const config = EXPERIMENTS[args.config];
  if (!config) throw new UsageError(`unknown config '${args.config}'; one of ${Object.keys(EXPERIMENTS).join(', ')}`);
  const list = (value: string | undefined, name: string) =>
    value?.split(',').map((v) => numberOption(v, name, (n) => Number.isInteger(n) && n >= 0)!);
  const types = list(args.types, 'types')?.map((t) => parseIndividualType(t)) ?? config.types;
  const seeds = list(args.seeds, 'seeds') ?? config.seeds;
  const budget = numberOption(args.evaluations, 'evaluations', (n) => Number.isInteger(n) && n > 0) ?? config.evaluations;
  const workers = numberOption(args.workers, 'workers', (n) => Number.isInteger(n) && n > 0) ?? defaultWorkerCount();
  const directory = join(args['out-dir'] ?? 'runs', config.name);
  mkdirSync(directory, { recursive: true });

  const pool = new EvaluatorPool(spawnNodeWorker, { size: workers });
  let current: { path: string; run: EvolutionRun } | null = null;
  process.once('SIGINT', () => {
    if (current) writeRun(current.path, current.run, workers);
    process.stderr.write(`\nexperiment: interrupted; progress saved in ${directory} (run again to resume)\n`);
    pool.terminate();
    process.exit(130);
  });
  try {
    for (const type of types) {
      for (const seed of seeds) {
        const path = join(directory, runFileName(type, seed));
        let run = existsSync(path)
          ? readRun(path)
          : createRun({ type, seed, optimizer: config.optimizer, optimizerSettings: config.optimizerSettings, simulation: config.simulation });
        if (run.state.evaluations >= budget) {
          process.stdout.write(`${config.name} type ${type} seed ${seed}: done (${run.state.evaluations} evaluations)\n`);
          continue;
        }
        current = { path, run };
        run = await evolveTo(
          run,
          pool,
          Number.MAX_SAFE_INTEGER,
          (progress) => {
            current = { path, run: progress.run };
            if (generationsDone(progress.run) % 10 === 0) writeRun(path, progress.run, workers);
          },
          () => current!.run.state.evaluations >= budget,
        );
        writeRun(path, run, workers);
        const record = run.history.at(-1)!;
        process.stdout.write(
          `${config.name} type ${type} seed ${seed}: best F ${record.best.toFixed(4)} after ${run.state.evaluations} evaluations, ` +
            `${generationsDone(run)} generations, ${formatDuration(record.elapsed ?? 0)} with ${workers} worker(s)\n`,
        );
      }
    }
  } finally {
    pool.terminate();
  }

  const ammo = await loadAmmoNode();
  const summary = [];
  for (const type of types) {
    for (const seed of seeds) {
      const run = readRun(join(directory, runFileName(type, seed)));
      if (!run.best) continue;
      const { summary: replay } = replayWalker(ammo, type, run.best.genes, run.settings.simulation);
      summary.push({
        type,
        seed,
        fitness: run.best.fitness,
        evaluations: run.state.evaluations,
        generations: generationsDone(run),
        wallSeconds: run.history.at(-1)?.elapsed ?? null,
        workers,
        replay,
      });
      process.stdout.write(
        `type ${type} seed ${seed}: F ${run.best.fitness.toFixed(4)}; ${REPLAY_SECONDS} s replay: ${replay.distance.toFixed(1)} m, ${replay.steps} steps ` +
          `(${replay.alternatingSteps} alternating), ${replay.fallTime === null ? 'no fall' : `fell at ${replay.fallTime.toFixed(1)} s`}, ${replay.gait}\n`,
      );
    }
  }
  writeFileSync(join(directory, 'summary.json'), `${JSON.stringify({ config, summary }, null, 2)}\n`);
});
