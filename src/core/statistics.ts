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
  const mean = values.reduce((sum, v) => sum + v, 0) / values.length;
  return Math.sqrt(values.reduce((sum, v) => sum + (v - mean) ** 2, 0) / (values.length - 1));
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
  const pooled = [...higher.map((v) => ({ v, high: true })), ...lower.map((v) => ({ v, high: false }))].sort((a, b) => a.v - b.v);
  // Twice the midranks, whole numbers.
  const doubled: number[] = new Array<number>(pooled.length);
  for (let i = 0; i < pooled.length; ) {
    let j = i;
    while (j + 1 < pooled.length && pooled[j + 1]!.v === pooled[i]!.v) j++;
    for (let k = i; k <= j; k++) doubled[k] = i + j + 2;
    i = j + 1;
  }
  const observed = pooled.reduce((sum, e, i) => sum + (e.high ? doubled[i]! : 0), 0);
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
