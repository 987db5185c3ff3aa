// The results tables as Markdown. Pure.
import { finalFitness, type ConfigRuns, type ReplaySummary, type RunEntry, type RunFile } from './runs.ts';
import { formatDuration } from '../core/format.ts';
import { mannWhitneyGreater, mean, median, midranks, standardDeviation } from '../core/statistics.ts';
import { firstWalkingGait, whenFinalBestFound } from './series.ts';

/** Where a row's 30 s replay comes from: summary.json, or the report's own replay (pelvis figure). */
export type ReplayLookup = (entry: RunEntry) => { replay: ReplaySummary; source: 'summary' | 'report' } | undefined;

export const runKey = (entry: { config: string; type: number; seed: number }): string =>
  `${entry.config}/${entry.type}/${entry.seed}`;

/** Replays from summary.json first, then from the report's own replays (keyed by runKey); the
 *  report's own first where summary.json's was classified before the strides' figures. */
export function replayLookup(own: ReadonlyMap<string, ReplaySummary>): ReplayLookup {
  return (entry) => {
    const replay = own.get(runKey(entry));
    const summary = entry.summary?.replay;
    if (summary && (!oldRule(summary) || !replay)) return { replay: summary, source: 'summary' };
    return replay ? { replay, source: 'report' } : undefined;
  };
}

/** A replay classified before the strides' figures: its "walking" may be a run (classifyGait). */
const oldRule = (replay: ReplaySummary): boolean => replay.strides === undefined;

/** Marks a gait classified by the old rule (before the strides' figures). */
export const OLD_RULE_MARK = '‡';

/** A replay's gait in a table: † where it is the report's own replay, ‡ where the old rule named it. */
const gaitCell = (found: { replay: ReplaySummary; source: 'summary' | 'report' }): string =>
  `${found.replay.gait}${found.source === 'report' ? '†' : ''}${oldRule(found.replay) ? OLD_RULE_MARK : ''}`;

/** Whether a replay walks: yes, no, or ? when the old rule called it walking. */
const walksCell = (replay: ReplaySummary): string => (replay.gait === 'walking' ? (oldRule(replay) ? '?' : 'yes') : 'no');

const num = (value: number | null | undefined, digits: number): string =>
  value === null || value === undefined || !Number.isFinite(value) ? '–' : value.toFixed(digits);

export function markdownTable(header: string[], rows: string[][], align?: ('l' | 'r')[]): string {
  const rule = header.map((_, i) => ((align?.[i] ?? 'r') === 'l' ? ':---' : '---:'));
  return [header, rule, ...rows].map((cells) => `| ${cells.join(' | ')} |`).join('\n');
}

const statusText = (entry: RunEntry): string => `${entry.status}${entry.note ? `: ${entry.note}` : ''}`;

/** One line on what is missing or partial in a config. */
export function statusLine(config: ConfigRuns): string {
  const count = (status: RunEntry['status']) => config.runs.filter((r) => r.status === status).length;
  const parts = [`${count('complete')} of ${config.runs.length} runs complete`];
  for (const status of ['partial', 'missing', 'invalid'] as const) {
    const n = count(status);
    if (n > 0) parts.push(`${n} ${status}`);
  }
  if (config.summaryProblem)
    parts.push(`summary.json not read (${config.summaryProblem}): replays marked † are the report’s own`);
  else if (!config.hasSummary)
    parts.push(
      'no summary.json yet: replays marked † are the report’s own (the best run of each type), the others come with summary.json',
    );
  return parts.join(', ');
}

/** Per type × seed: final best F, evaluations, generations, wall time, workers and the 30 s replay. */
export function configTable(config: ConfigRuns, lookup: ReplayLookup): string {
  const header = [
    'type',
    'seed',
    'status',
    'best F',
    'evaluations',
    'generations',
    'wall time',
    'workers',
    '30 s F',
    'distance (m)',
    'steps',
    'alternating',
    'fall (s)',
    'min pelvis (m)',
    'slip (m)',
    'gait',
  ];
  const rows = config.runs
    .filter((e) => e.run || e.status !== 'missing')
    .map((e) => {
      const run = e.run;
      const last = run?.history.at(-1);
      const found = lookup(e);
      const r = found?.replay;
      return [
        String(e.type),
        String(e.seed),
        statusText(e),
        run ? num(finalFitness(run), 4) : '–',
        run ? String(run.state.evaluations) : '–',
        run ? String(run.history.length) : '–',
        formatDuration(last?.elapsed),
        run?.settings.workers !== undefined ? String(run.settings.workers) : '–',
        num(r?.fitness, 4),
        num(r?.distance, 2),
        r ? String(r.steps) : '–',
        r ? String(r.alternatingSteps) : '–',
        r ? (r.fallTime === null ? 'none' : r.fallTime.toFixed(2)) : '–',
        num(r?.minPelvisHeight, 3),
        num(r?.stanceSlip, 2),
        found ? gaitCell(found) : '–',
      ];
    });
  const missing = config.runs.filter((e) => e.status === 'missing').map((e) => `type ${e.type} seed ${e.seed}`);
  const table =
    rows.length > 0
      ? markdownTable(
          header,
          rows,
          header.map((_, i) => (i === 2 || i === 15 ? 'l' : 'r')),
        )
      : '_No run files yet._';
  return missing.length > 0 && rows.length > 0 ? `${table}\n\nNot started: ${missing.join(', ')}.` : table;
}

/**
 * GA against CMA-ES on the same budget: when the best so far first walked over its evaluation
 * (from history[].bestDiagnostics, where the run recorded them; h0 = the start pose's pelvis height
 * under each config's settings), and whether the walker each run ends with walks in the 30 s replay,
 * with the evaluations and wall time at which that walker was found.
 */
export function compareTables(
  ga: ConfigRuns,
  cmaes: ConfigRuns,
  lookup: ReplayLookup,
  h0: { ga?: number; cmaes?: number },
): string {
  const sides = [
    { key: 'ga' as const, label: 'GA', config: ga },
    { key: 'cmaes' as const, label: 'CMA-ES', config: cmaes },
  ];
  const types = [...new Set([...ga.runs, ...cmaes.runs].filter((e) => e.status === 'complete').map((e) => e.type))].sort(
    (a, b) => a - b,
  );
  const perRun: string[][] = [];
  const perType: string[][] = [];
  const defined = (values: (number | undefined)[]) => values.filter((v): v is number => v !== undefined);
  for (const type of types) {
    for (const { key, label, config } of sides) {
      const runs = config.runs.filter((e) => e.type === type && e.status === 'complete');
      if (runs.length === 0) continue;
      const rows = runs.map((e) => {
        const history = e.run!.history;
        const height = h0[key];
        return {
          e,
          first: height === undefined ? { known: false, at: null } : firstWalkingGait(history, height),
          final: whenFinalBestFound(history),
          replay: lookup(e),
        };
      });
      for (const { e, first, final, replay } of rows) {
        const gait = replay ? gaitCell(replay) : '?';
        perRun.push([
          String(type),
          label,
          String(e.seed),
          num(finalFitness(e.run!), 4),
          first.known ? (first.at ? String(first.at.evaluations) : 'never') : '?',
          first.at ? formatDuration(first.at.elapsed) : first.known ? '–' : '?',
          gait,
          replay ? walksCell(replay.replay) : '?',
          final ? String(final.evaluations) : '–',
          formatDuration(final?.elapsed),
          formatDuration(e.run!.history.at(-1)?.elapsed),
          e.run!.settings.workers !== undefined ? String(e.run!.settings.workers) : '–',
        ]);
      }
      const known = rows.filter((r) => r.first.known);
      const walked = known.filter((r) => r.first.at);
      const replayed = rows.filter((r) => r.replay);
      const walking30 = replayed.filter((r) => walksCell(r.replay!.replay) === 'yes');
      const oldRuleWalking = replayed.filter((r) => walksCell(r.replay!.replay) === '?').length;
      perType.push([
        String(type),
        label,
        String(runs.length),
        known.length === 0 ? '?' : `${walked.length} of ${known.length}`,
        walked.length > 0 ? String(median(walked.map((r) => r.first.at!.evaluations))) : '–',
        walked.length > 0 ? formatDuration(median(defined(walked.map((r) => r.first.at!.elapsed)))) : '–',
        (replayed.length === 0
          ? '?'
          : replayed.length === runs.length
            ? `${walking30.length} of ${runs.length}`
            : `${walking30.length} of ${replayed.length} replayed`) +
          (oldRuleWalking > 0 ? ` (${oldRuleWalking} walking by the old rule${OLD_RULE_MARK})` : ''),
        num(median(runs.map((e) => finalFitness(e.run!))), 4),
        formatDuration(median(defined(runs.map((e) => e.run!.history.at(-1)?.elapsed)))),
      ]);
    }
  }
  if (types.length === 0) return '_No complete compare runs yet._';
  return [
    'Per type and optimiser (complete runs only; medians of the first walking gait over the runs that walked; ' +
      "? where the runs did not record the best's gait per generation):",
    '',
    markdownTable(
      [
        'type',
        'optimiser',
        'runs',
        'walked in evaluation',
        'median evaluations to first walking',
        'median wall time to first walking',
        'final best walks at 30 s',
        'median final F',
        'median wall time of a run',
      ],
      perType,
      ['r', 'l', 'r', 'r', 'r', 'r', 'r', 'r', 'r'],
    ),
    '',
    'Per run:',
    '',
    markdownTable(
      [
        'type',
        'optimiser',
        'seed',
        'final F',
        'first walking: evaluations',
        'first walking: wall time',
        '30 s gait of final best',
        'walks at 30 s',
        'evaluations to final best',
        'wall time to final best',
        'wall time of the run',
        'workers',
      ],
      perRun,
      ['r', 'l', 'r', 'r', 'r', 'r', 'l', 'l', 'r', 'r', 'r', 'r'],
    ),
  ].join('\n');
}

/** `value` of each complete run, per type, in type order (types with none left out). */
function completeByType(config: ConfigRuns, value: (run: RunFile) => number): Map<number, number[]> {
  const byType = new Map<number, number[]>();
  for (const e of config.runs) {
    if (e.status !== 'complete' || !e.run) continue;
    byType.set(e.type, [...(byType.get(e.type) ?? []), value(e.run)]);
  }
  return new Map([...byType].sort(([a], [b]) => a - b));
}

/** Whether a config has several seeds of some type: then its spread over seeds is worth a table. */
export function hasSeedSpread(config: ConfigRuns): boolean {
  return [...completeByType(config, finalFitness).values()].some((f) => f.length >= 2);
}

/** Per type over its complete runs: each seed's best F, their mean ± standard deviation and range,
 *  and the mean F of the last generation (the population's, not the best's), mean over seeds. */
export function seedSpreadTable(config: ConfigRuns): string {
  const lastMean = completeByType(config, (run) => run.history.at(-1)?.mean ?? Number.NaN);
  const rows = [...completeByType(config, finalFitness)].map(([type, fitness]) => [
    String(type),
    String(fitness.length),
    fitness.map((f) => f.toFixed(3)).join(' · '),
    `${mean(fitness).toFixed(3)} ± ${num(standardDeviation(fitness), 3)}`,
    `${Math.min(...fitness).toFixed(3)}–${Math.max(...fitness).toFixed(3)}`,
    num(mean(lastMean.get(type) ?? []), 4),
  ]);
  if (rows.length === 0) return '_No complete runs yet._';
  return markdownTable(['type', 'seeds', 'best F per seed', 'mean ± sd', 'range', 'last generation mean F'], rows);
}

/**
 * The thesis's ranking of the types (§7: the generic and double-cosine types 1–3 above the Fourier
 * types 4–5) tested on the seeds' best F: a one-sided exact Mann–Whitney test of 1–3 over 4–5, and
 * each type's mean rank among all runs (1 = lowest F, ties sharing their ranks). Null without
 * complete runs on both sides.
 */
export function thesisRankingTest(config: ConfigRuns): string | null {
  const byType = completeByType(config, finalFitness);
  const group = (types: number[]) => types.flatMap((t) => byType.get(t) ?? []);
  const higher = group([1, 2, 3]);
  const lower = group([4, 5]);
  if (higher.length === 0 || lower.length === 0) return null;
  const test = mannWhitneyGreater(higher, lower);
  const runs = [...byType].flatMap(([type, fitness]) => fitness.map((f) => ({ type, f })));
  const ranks = midranks(runs.map((r) => r.f));
  const meanRank = (type: number) => mean(ranks.filter((_, i) => runs[i]!.type === type));
  const perType = [...byType.keys()].map((t) => `type ${t} ${meanRank(t).toFixed(1)}`).join(', ');
  return (
    `Types 1–3 (${higher.length} runs) against the Fourier types 4–5 (${lower.length} runs), best F: ` +
    `Mann–Whitney U = ${test.u} of ${test.pairs} pairs, one-sided exact p = ${test.p.toPrecision(2)}. ` +
    `Mean rank of each type among the ${runs.length} runs (1 = lowest F): ${perType}.`
  );
}
