// Series extraction from run histories, and medians over seeds. Pure.
import { classifyGait } from '../core/diagnostics.ts';
import type { EvolutionRecord } from '../core/evolution.ts';
import { median } from '../core/statistics.ts';

export interface Point {
  x: number;
  y: number;
}

/** The running maximum of the generation's best F (for the GA with elitism it is the best itself;
 *  for CMA-ES the generation's best can drop, the best found so far cannot). */
export function bestSoFar(history: readonly EvolutionRecord[]): number[] {
  let best = -Infinity;
  return history.map((h) => (best = Math.max(best, Number.isFinite(h.best) ? h.best : -Infinity)));
}

export type Axis = 'generation' | 'evaluations' | 'elapsed';

/** x of each record: generation number, evaluations so far, or wall time (s). Records without
 *  the value (elapsed is optional) are dropped. */
export function xValues(history: readonly EvolutionRecord[], axis: Axis): (number | undefined)[] {
  return history.map((h) => (axis === 'generation' ? h.generation : axis === 'evaluations' ? h.evaluations : h.elapsed));
}

/** Best-so-far F against an axis, as points. */
export function bestSoFarSeries(history: readonly EvolutionRecord[], axis: Axis): Point[] {
  const best = bestSoFar(history);
  const xs = xValues(history, axis);
  const points: Point[] = [];
  xs.forEach((x, i) => {
    // x never goes back (a step series); a record that would is dropped.
    if (x !== undefined && Number.isFinite(x) && x >= (points.at(-1)?.x ?? -Infinity)) points.push({ x, y: best[i]! });
  });
  return points;
}

/** The population's mean F per generation. */
export function meanSeries(history: readonly EvolutionRecord[]): Point[] {
  return history.map((h) => ({ x: h.generation, y: h.mean }));
}

/** The value of a step function (points sorted by x, each value held until the next point) at x;
 *  undefined before its first point. */
export function stepValueAt(points: readonly Point[], x: number): number | undefined {
  let lo = 0;
  let hi = points.length - 1;
  if (hi < 0 || x < points[0]!.x) return undefined;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (points[mid]!.x <= x) lo = mid;
    else hi = mid - 1;
  }
  return points[lo]!.y;
}

/**
 * The median over several step series (one per seed), at every x where any of them has a point,
 * from where all have started to where the first one ends: the median is only drawn where every
 * seed has data, so that it never mixes finished and unfinished seeds.
 */
export function medianStepSeries(series: readonly (readonly Point[])[]): Point[] {
  const nonEmpty = series.filter((s) => s.length > 0);
  if (nonEmpty.length === 0) return [];
  if (nonEmpty.length === 1) return [...nonEmpty[0]!];
  const start = Math.max(...nonEmpty.map((s) => s[0]!.x));
  const end = Math.min(...nonEmpty.map((s) => s[s.length - 1]!.x));
  const xs = [...new Set(nonEmpty.flatMap((s) => s.map((p) => p.x)))].filter((x) => x >= start && x <= end).sort((a, b) => a - b);
  return xs.map((x) => ({ x, y: median(nonEmpty.map((s) => stepValueAt(s, x)!)) }));
}

/** Per-index median over series sharing their x (generations), up to the shortest. */
export function medianByIndex(series: readonly (readonly Point[])[]): Point[] {
  const nonEmpty = series.filter((s) => s.length > 0);
  if (nonEmpty.length === 0) return [];
  const length = Math.min(...nonEmpty.map((s) => s.length));
  return Array.from({ length }, (_, i) => ({ x: nonEmpty[0]![i]!.x, y: median(nonEmpty.map((s) => s[i]!.y)) }));
}

/** The first record at which the best so far reached the run's final best: evaluations and wall
 *  time until the walker that the run ends with was found. */
export function whenFinalBestFound(
  history: readonly EvolutionRecord[],
): { generation: number; evaluations: number; elapsed?: number } | null {
  const best = bestSoFar(history);
  const final = best.at(-1);
  if (final === undefined || !Number.isFinite(final)) return null;
  const i = best.findIndex((b) => b >= final);
  const record = history[i]!;
  return record.elapsed === undefined
    ? { generation: record.generation, evaluations: record.evaluations }
    : { generation: record.generation, evaluations: record.evaluations, elapsed: record.elapsed };
}

/** Every n-th point (and the last), so that a line has at most `max` points. */
export function thin<T>(points: readonly T[], max: number): T[] {
  if (points.length <= max) return [...points];
  const every = Math.ceil(points.length / max);
  const out = points.filter((_, i) => i % every === 0);
  if ((points.length - 1) % every !== 0) out.push(points[points.length - 1]!);
  return out;
}

export interface FirstWalk {
  /** The history records the best's gait diagnostics with the strides' figures (runs written
   *  before those were added do not). */
  known: boolean;
  /** The first record whose best so far walks over its evaluation (classifyGait), or null. */
  at: { generation: number; evaluations: number; elapsed?: number } | null;
}

/** When the best so far first walked, judged on its evaluation (the run's own seconds and settings,
 *  not the 30 s replay), from history[].bestDiagnostics; h0 is the start pose's pelvis height.
 *  Unknown when a record has no diagnostics, or none of the strides' figures that tell a walk from
 *  a run (runs written before them). */
export function firstWalkingGait(history: readonly EvolutionRecord[], h0: number): FirstWalk {
  if (history.length === 0 || history.some((h) => h.bestDiagnostics?.strides === undefined)) return { known: false, at: null };
  const record = history.find((h) => classifyGait(h.bestDiagnostics!, h0) === 'walking');
  if (!record) return { known: true, at: null };
  const at = { generation: record.generation, evaluations: record.evaluations };
  return { known: true, at: record.elapsed === undefined ? at : { ...at, elapsed: record.elapsed } };
}
