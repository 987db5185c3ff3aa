// Small statistics shared by the report, the benchmarks and the page.

/** The median of `values`: the middle one, or the mean of the two middle ones; NaN for none. */
export function median(values: readonly number[]): number {
  if (values.length === 0) return Number.NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** The sample standard deviation of `values` (n − 1 in the denominator); NaN for fewer than 2. */
export function standardDeviation(values: readonly number[]): number {
  if (values.length < 2) return Number.NaN;
  const m = mean(values);
  return Math.sqrt(values.reduce((sum, v) => sum + (v - m) ** 2, 0) / (values.length - 1));
}

/** The arithmetic mean of `values`; NaN for none. */
export function mean(values: readonly number[]): number {
  return values.length === 0 ? Number.NaN : values.reduce((sum, v) => sum + v, 0) / values.length;
}

/** Each value's rank among `values` (1 = lowest), ties sharing the mean of their ranks (midranks). */
export function midranks(values: readonly number[]): number[] {
  const order = values.map((v, i) => ({ v, i })).sort((a, b) => a.v - b.v);
  const ranks = new Array<number>(values.length);
  for (let i = 0; i < order.length; ) {
    let j = i;
    while (j + 1 < order.length && order[j + 1]!.v === order[i]!.v) j++;
    for (let k = i; k <= j; k++) ranks[order[k]!.i] = (i + j + 2) / 2;
    i = j + 1;
  }
  return ranks;
}

export interface RankTest {
  /** Mann–Whitney U of `higher`: the pairs (a from higher, b from lower) with a > b, ties counting ½. */
  u: number;
  /** Its largest possible value, |higher|·|lower|. */
  pairs: number;
  /** One-sided exact p: the chance, if both groups came from one distribution, of a U this large or
   *  larger, over every way of splitting the pooled ranks into groups of these sizes. With ties,
   *  the ranks are the pooled midranks, so the p stays exact for the data as they are. */
  p: number;
}

/**
 * The Mann–Whitney (Wilcoxon rank-sum) test that `higher`'s values tend to be above `lower`'s,
 * exact by enumerating the rank sums of every split (a count over subsets by dynamic programming,
 * in half-ranks so that midranks stay whole numbers): no normal approximation, which small samples
 * (3 seeds a group) would not support.
 */
export function mannWhitneyGreater(higher: readonly number[], lower: readonly number[]): RankTest {
  const m = higher.length;
  const n = lower.length;
  if (m === 0 || n === 0) throw new Error('mannWhitneyGreater needs values in both groups');
  // Twice the pooled midranks, whole numbers; `higher`'s come first.
  const doubled = midranks([...higher, ...lower]).map((r) => 2 * r);
  const observed = doubled.slice(0, m).reduce((sum, r) => sum + r, 0);
  // ways[k][s]: subsets of k of the ranks seen so far whose doubled ranks sum to s.
  const maxSum = doubled.reduce((sum, r) => sum + r, 0);
  let ways: number[][] = Array.from({ length: m + 1 }, () => new Array<number>(maxSum + 1).fill(0));
  ways[0]![0] = 1;
  for (const r of doubled) {
    const next = ways.map((row) => row.slice());
    for (let k = 1; k <= m; k++) for (let s = r; s <= maxSum; s++) next[k]![s]! += ways[k - 1]![s - r]!;
    ways = next;
  }
  const splits = ways[m]!.reduce((sum, w) => sum + w, 0);
  const atLeast = ways[m]!.reduce((sum, w, s) => sum + (s >= observed ? w : 0), 0);
  const u = observed / 2 - (m * (m + 1)) / 2;
  return { u, pairs: m * n, p: atLeast / splits };
}
