// npm run report [-- --runs runs --out docs/results] [--configs thesis,walk] [--include-partial]
//   [--no-replay] [--chromium /usr/bin/chromium]
// Turns the experiment run files (runs/<config>/type<T>-seed<S>.json and summary.json, written by
// `npm run experiment`) into PNG charts drawn by chart.js in headless Chromium, and the results
// tables, printed and written to OUT/summary.md. Missing, partial and unreadable runs are skipped
// (and listed); --include-partial draws partial runs too, marked so.
import { ownEntry } from '../core/lookup.ts';
import { writeAtomically } from './file-io.ts';
import { existsSync, mkdirSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { FITNESS } from '../core/constants.ts';
import { EXPERIMENTS } from '../core/experiments.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import type { AmmoModule } from '../physics/ammo.ts';
import {
  balanceFigure,
  compareFigure,
  fitnessFigure,
  pelvisFigure,
  type FigureSpec,
  type PelvisReplay,
} from '../report/charts.ts';
import { LARGEST_PUSH, PUSH_TEST } from '../physics/robustness.ts';
import { loadConfig } from '../report/load.ts';
import { FigureRenderer } from '../report/render.ts';
import { REPLAY_SECONDS, pushedReplays, replayBest, startHeight } from '../report/replay.ts';
import { bestRunPerType, usable, type ConfigRuns, type ReplaySummary } from '../report/runs.ts';
import {
  compareTables,
  configTable,
  hasSeedSpread,
  OLD_RULE_MARK,
  replayLookup,
  runKey,
  seedSpreadTable,
  statusLine,
  thesisRankingTest,
} from '../report/tables.ts';
import { UsageError, parseCommand, runMain } from './cli.ts';

runMain('report', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run report --',
    summary: 'Charts (PNG, drawn in headless Chromium) and tables (summary.md) of the experiment runs.',
    flags: {
      runs: { type: 'string', value: 'DIR', help: 'the experiment runs', defaultText: 'runs' },
      out: { type: 'string', value: 'DIR', help: 'where charts and summary.md go', defaultText: 'docs/results' },
      configs: { type: 'string', value: 'A,B', help: 'configurations to report', defaultText: 'all' },
      'include-partial': { type: 'boolean', help: 'draw partial runs too, marked so' },
      'no-replay': { type: 'boolean', help: 'skip the 30 s replays (no pelvis charts)' },
      chromium: { type: 'string', value: 'PATH', help: 'the Chromium to draw with', defaultText: '/usr/bin/chromium' },
    },
  });
  const runsDirectory = args.runs ?? 'runs';
  const outDirectory = args.out ?? 'docs/results';
  const includePartial = args['include-partial'] ?? false;
  const names =
    args.configs?.split(',').map((s) => s.trim()) ?? Object.keys(EXPERIMENTS).filter((n) => !EXPERIMENTS[n]!.forTests);
  for (const name of names) {
    if (!ownEntry(EXPERIMENTS, name))
      throw new UsageError(`unknown config '${name}'; one of ${Object.keys(EXPERIMENTS).join(', ')}`);
  }
  if (!existsSync(runsDirectory)) throw new UsageError(`no runs directory ${runsDirectory}`);
  const log = (line: string) => process.stdout.write(`${line}\n`);

  const configs = names.map((name) => loadConfig(runsDirectory, EXPERIMENTS[name]!));
  const notes: string[] = [];
  const unknown = readdirSync(runsDirectory).filter(
    (n) => statSync(join(runsDirectory, n)).isDirectory() && !ownEntry(EXPERIMENTS, n),
  );
  if (unknown.length > 0) notes.push(`Ignored directories that are not a named config: ${unknown.join(', ')}.`);
  for (const c of configs) {
    const skipped = c.runs.filter((r) => r.status === 'invalid' || (r.status === 'partial' && !includePartial));
    for (const r of skipped) log(`skip ${c.config} type ${r.type} seed ${r.seed}: ${r.status} (${r.note})`);
  }

  // Replays: one per type per config (its best run), for the pelvis figures; they also fill the
  // tables' replay columns where summary.json has no entry yet.
  const ownReplays = new Map<string, ReplaySummary>();
  const pelvis = new Map<string, PelvisReplay[]>();
  let ammo: AmmoModule | null = null;
  if (!args['no-replay']) {
    for (const c of configs) {
      for (const entry of bestRunPerType(c, includePartial)) {
        ammo ??= await loadAmmoNode();
        const { pelvis: trace, replay } = replayBest(ammo, entry);
        ownReplays.set(runKey(entry), replay);
        pelvis.set(c.config, [...(pelvis.get(c.config) ?? []), trace]);
        log(
          `replayed ${c.config} type ${entry.type} seed ${entry.seed} for ${REPLAY_SECONDS} s: ${replay.gait}, ${replay.distance.toFixed(2)} m`,
        );
        const recorded = entry.summary?.replay;
        if (recorded && Math.abs(recorded.fitness - replay.fitness) > 1e-9) {
          notes.push(
            `${c.config} type ${entry.type} seed ${entry.seed}: the report's replay gives F ${replay.fitness.toFixed(4)} (${replay.gait}, ${replay.distance.toFixed(2)} m), ` +
              `summary.json ${recorded.fitness.toFixed(4)} (${recorded.gait}, ${recorded.distance.toFixed(2)} m): the simulation code changed since summary.json was written; ` +
              `the table shows summary.json, the pelvis chart today's code. \`npm run experiment -- --config ${c.config}\` rewrites the summary (finished runs are not rerun).`,
          );
        }
      }
    }
  }
  const lookup = replayLookup(ownReplays);
  // h0 under each compare config's settings, to classify the gait recorded per generation.
  const startHeights: { ga?: number; cmaes?: number } = {};
  for (const [key, name] of [
    ['ga', 'compare-ga'],
    ['cmaes', 'compare-cmaes'],
  ] as const) {
    const c = configs.find((x) => x.config === name);
    if (!c?.runs.some((r) => usable(r, includePartial))) continue;
    ammo ??= await loadAmmoNode();
    startHeights[key] = startHeight(ammo, EXPERIMENTS[name]!.simulation);
  }

  // Figures.
  const figures: { figure: FigureSpec; config: string }[] = [];
  for (const c of configs) {
    const entries = c.runs.filter((r) => usable(r, includePartial));
    if (entries.length === 0) continue;
    figures.push({ config: c.config, figure: fitnessFigure(c.config, c.description, entries) });
    const replays = pelvis.get(c.config);
    if (replays && replays.length > 0)
      figures.push({ config: c.config, figure: pelvisFigure(c.config, replays, FITNESS.targetSpeed) });
    // A walker on a free pelvis balances itself: its pitch, and how it takes a push; for every seed,
    // since the highest F need not be the walker that holds up best.
    if (EXPERIMENTS[c.config]!.simulation.pelvis === 'free') {
      ammo ??= await loadAmmoNode();
      const { force, duration } = PUSH_TEST;
      for (const entry of entries) {
        if (!entry.run?.best) continue;
        // The best run's replay is made above already.
        const replay = replays?.find((r) => r.entry === entry) ?? replayBest(ammo, entry).pelvis;
        const pushed = pushedReplays(ammo, entry, replay, [force, -force], LARGEST_PUSH.time, duration);
        figures.push({ config: c.config, figure: balanceFigure(`${c.config}-seed${entry.seed}`, replay, pushed) });
      }
    }
  }
  const ga = configs.find((c) => c.config === 'compare-ga');
  const cmaes = configs.find((c) => c.config === 'compare-cmaes');
  const compareRuns = (c: ConfigRuns | undefined) => c?.runs.filter((r) => usable(r, includePartial)) ?? [];
  if (compareRuns(ga).length + compareRuns(cmaes).length > 0) {
    const byOptimizer = { ga: compareRuns(ga), cmaes: compareRuns(cmaes) };
    const labels = { ga: 'GA', cmaes: 'CMA-ES' };
    const h0 = startHeights.cmaes ?? startHeights.ga;
    figures.push({ config: 'compare', figure: compareFigure('evaluations', byOptimizer, labels, h0) });
    figures.push({ config: 'compare', figure: compareFigure('elapsed', byOptimizer, labels, h0) });
  }

  // Tables.
  const sections: string[] = [];
  const images = (config: string) =>
    figures.filter((f) => f.config === config).map((f) => `![${f.figure.title}](${f.figure.file})`);
  for (const c of configs) {
    const ranking = thesisRankingTest(c);
    const spread = hasSeedSpread(c)
      ? ['', '**Over seeds** (complete runs):', '', seedSpreadTable(c), ...(ranking ? ['', ranking] : [])]
      : [];
    const body = c.runs.every((r) => r.status === 'missing')
      ? '_Not run yet._'
      : [`${statusLine(c)}.`, '', configTable(c, lookup), ...spread].join('\n');
    sections.push(
      [
        `## ${c.config}`,
        '',
        `${c.description} Budget: ${c.budget} evaluations per run.`,
        '',
        body,
        ...images(c.config).flatMap((i) => ['', i]),
      ].join('\n'),
    );
  }
  if (ga && cmaes) {
    sections.push(
      [
        '## GA vs CMA-ES (compare-ga, compare-cmaes)',
        '',
        'Same walk fitness, same budget. "First walking": the first generation whose best so far walks ' +
          '(classifyGait) over its own evaluation, from `history[].bestDiagnostics` (runs written before it ' +
          'recorded the strides\' phases show ?). "Walks at 30 s": whether the best walker the run ends with walks in its 30 s replay; ' +
          '"to final best": the evaluations and wall time at which that walker was found.',
        '',
        compareTables(ga, cmaes, lookup, startHeights),
        ...images('compare').flatMap((i) => ['', i]),
      ].join('\n'),
    );
  }
  const document = [
    '# Results: summary',
    '',
    `Written by \`npm run report\` from \`${runsDirectory}\` on ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC. ` +
      'Regenerate with `npm run report` once more runs have finished.',
    '',
    `- best F: the best fitness the run found (eq. 15, with that config's settings); wall time: \`history[].elapsed\` of the last generation, ` +
      'which depends on the number of workers and on the load of the machine.',
    `- 30 s replay: the best genome replayed for ${REPLAY_SECONDS} s without stopping at a fall (from summary.json; ` +
      '† marks the report’s own replay, made where summary.json has no entry yet). Distance along +Z; steps: touch-downs; ' +
      'alternating: touch-downs on the other foot than the previous; fall: first time the pelvis is below 0.5·h0; ' +
      'slip: horizontal travel of the feet while down; gait: classifyGait (src/core/diagnostics.ts); ' +
      `${OLD_RULE_MARK} marks a gait summary.json classified before the strides' phases were measured (the old rule, whose ` +
      '"walking" may be a run: `npm run experiment -- --config NAME` rewrites the summary).',
    `- Runs that are still being written (partial) or missing are listed but ${includePartial ? 'drawn marked "(partial)"' : 'left out of the charts'}.`,
    ...notes.map((n) => `- ${n}`),
    '',
    ...sections.flatMap((s) => [s, '']),
  ].join('\n');
  log('');
  log(document);

  mkdirSync(outDirectory, { recursive: true });
  const summaryPath = join(outDirectory, 'summary.md');
  writeAtomically(summaryPath, document);
  log(`wrote ${summaryPath}`);
  if (figures.length === 0) {
    log('no complete runs to chart yet');
    return;
  }
  const renderer = await FigureRenderer.launch(args.chromium ? { executablePath: args.chromium } : {});
  try {
    for (const { figure } of figures) {
      const path = resolve(outDirectory, figure.file);
      await renderer.render(figure, path);
      log(`wrote ${join(outDirectory, figure.file)}`);
    }
  } finally {
    await renderer.close();
  }
});
