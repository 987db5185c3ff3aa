// The report's view of an experiment's files (runs/<config>/type<T>-seed<S>.json and summary.json),
// and which of them are complete. Pure: the reading from disk is in load.ts.
import type { BestWalker, EvolutionRecord, EvolutionSettings } from '../core/evolution.ts';
import type { IndividualType } from '../core/types.ts';
import type { ReplaySummary } from '../physics/replay.ts';

/** An evolve run file as written by src/cli/run-file.ts (the optimiser's state is not read here). */
export interface RunFile {
  version: number;
  settings: EvolutionSettings & { workers?: number };
  history: EvolutionRecord[];
  best: BestWalker | null;
  state: { evaluations: number };
}

/** The 30 s replay of a best walker, as `npm run experiment` writes it into summary.json. */
export type { ReplaySummary };

export interface SummaryEntry {
  type: IndividualType;
  seed: number;
  fitness: number;
  evaluations: number;
  generations: number;
  wallSeconds: number | null;
  workers: number;
  replay: ReplaySummary;
}

export type RunStatus = 'complete' | 'partial' | 'missing' | 'invalid';

/** One type × seed of a configuration, whatever state its file is in. */
export interface RunEntry {
  config: string;
  type: IndividualType;
  seed: number;
  status: RunStatus;
  /** Why it is partial, missing or invalid, in words. */
  note?: string;
  run?: RunFile;
  /** The summary.json entry, only when it describes this very run (same evaluation count). */
  summary?: SummaryEntry;
}

export interface ConfigRuns {
  config: string;
  description: string;
  optimizer: string;
  /** The evaluation budget of each run. */
  budget: number;
  runs: RunEntry[];
  /** summary.json was present and readable. */
  hasSummary: boolean;
  /** Why summary.json was there but not read (one line naming the field). */
  summaryProblem?: string;
}

/**
 * A run is complete when it used its budget of evaluations, or when summary.json (written by
 * `npm run experiment` once every run of the config has finished) lists it with the same number of
 * evaluations (a run given a smaller --evaluations). A summary entry with another evaluation count is
 * stale and is not used.
 */
export function classifyRun(
  config: string,
  type: IndividualType,
  seed: number,
  run: RunFile | undefined,
  budget: number,
  summary: SummaryEntry | undefined,
): RunEntry {
  const base = { config, type, seed };
  if (!run) return { ...base, status: 'missing', note: 'no run file' };
  const evaluations = run.state.evaluations;
  const matching = summary && summary.evaluations === evaluations ? summary : undefined;
  const entry: RunEntry = { ...base, status: 'complete', run };
  if (matching) entry.summary = matching;
  if (run.history.length === 0 || !run.best) return { ...entry, status: 'partial', note: 'no generation finished yet' };
  if (evaluations < budget) {
    if (!matching) return { ...entry, status: 'partial', note: `${evaluations} of ${budget} evaluations` };
    return { ...entry, note: `a smaller budget (${evaluations} of the config's ${budget} evaluations)` };
  }
  return entry;
}

/** Checks the shape of a parsed run file; returns a reason when it is not one. */
export function runFileProblem(file: unknown): string | null {
  if (typeof file !== 'object' || file === null) return 'not a JSON object';
  const f = file as Partial<RunFile>;
  if (f.version !== 1) return `format version ${String(f.version)}, expected 1`;
  if (!f.settings || typeof f.settings !== 'object') return 'no settings';
  if (!Array.isArray(f.history)) return 'no history';
  if (!f.state || typeof f.state.evaluations !== 'number') return 'no optimiser state';
  return null;
}

/** Final best F of a run: the best walker's (the history's maximum, for either optimiser). */
export function finalFitness(run: RunFile): number {
  return run.best?.fitness ?? Math.max(0, ...run.history.map((h) => h.best));
}

/** The complete (or, with includePartial, any readable) run of each type with the highest final F. */
export function bestRunPerType(config: ConfigRuns, includePartial = false): RunEntry[] {
  const byType = new Map<IndividualType, RunEntry>();
  for (const entry of config.runs) {
    if (!usable(entry, includePartial)) continue;
    const current = byType.get(entry.type);
    if (!current || finalFitness(entry.run!) > finalFitness(current.run!)) byType.set(entry.type, entry);
  }
  return [...byType.values()].sort((a, b) => a.type - b.type);
}

/** Whether a run goes into the charts: complete, or readable with a best walker when partial runs are wanted. */
export function usable(entry: RunEntry, includePartial: boolean): boolean {
  if (!entry.run?.best || entry.run.history.length === 0) return false;
  return entry.status === 'complete' || (includePartial && entry.status === 'partial');
}
