import { describe, expect, it } from 'vitest';
import { formatDuration } from '../../src/core/format.ts';
import { mannWhitneyGreater, mean, median, midranks, standardDeviation } from '../../src/core/statistics.ts';
import { Random } from '../../src/core/random.ts';

describe('median', () => {
  it('takes the middle value, or the mean of the two middle ones, whatever the order', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 2, 3])).toBe(2.5);
    expect(median([5])).toBe(5);
    expect(median([])).toBeNaN();
  });

  it('leaves its input unsorted', () => {
    const values = [3, 1, 2];
    median(values);
    expect(values).toEqual([3, 1, 2]);
  });
});

describe('formatDuration', () => {
  it('reads as seconds, minutes or hours', () => {
    expect(formatDuration(42.4)).toBe('42 s');
    expect(formatDuration(59.7)).toBe('1m00s');
    expect(formatDuration(125)).toBe('2m05s');
    expect(formatDuration(3725)).toBe('1h02m');
  });

  it('gives a dash for an unknown duration', () => {
    expect(formatDuration(undefined)).toBe('–');
    expect(formatDuration(null)).toBe('–');
    expect(formatDuration(Number.POSITIVE_INFINITY)).toBe('–');
  });
});

describe('mean and midranks', () => {
  it('average, and rank with ties sharing the mean of their ranks, in the input order', () => {
    expect(mean([1, 2, 6])).toBe(3);
    expect(mean([])).toBeNaN();
    expect(midranks([30, 10, 20, 10])).toEqual([4, 1.5, 3, 1.5]);
  });
});

describe('standardDeviation', () => {
  it('divides by n − 1', () => {
    expect(standardDeviation([2, 4, 4, 4, 5, 5, 7, 9])).toBeCloseTo(Math.sqrt(32 / 7), 14);
    expect(standardDeviation([1])).toBeNaN();
  });
});

/** U and the exact one-sided p by brute force: every split of the pooled values into groups of the
 *  two sizes, U counted pair by pair (ties ½). */
function bruteForce(higher: number[], lower: number[]): { u: number; p: number } {
  const uOf = (a: number[], b: number[]) => a.reduce((s, x) => s + b.reduce((t, y) => t + (x > y ? 1 : x === y ? 0.5 : 0), 0), 0);
  const pooled = [...higher, ...lower];
  const u = uOf(higher, lower);
  let splits = 0;
  let atLeast = 0;
  for (let mask = 0; mask < 1 << pooled.length; mask++) {
    const a = pooled.filter((_, i) => mask & (1 << i));
    if (a.length !== higher.length) continue;
    splits++;
    if (
      uOf(
        a,
        pooled.filter((_, i) => !(mask & (1 << i))),
      ) >=
      u - 1e-9
    )
      atLeast++;
  }
  return { u, p: atLeast / splits };
}

describe('mannWhitneyGreater', () => {
  it('gives the exact p of the textbook cases', () => {
    // 3 against 3, wholly above: 1 split in C(6,3) = 20.
    expect(mannWhitneyGreater([4, 5, 6], [1, 2, 3])).toEqual({ u: 9, pairs: 9, p: 1 / 20 });
    // One pair out of order: U = 8, two splits of 20 reach it.
    expect(mannWhitneyGreater([3, 5, 6], [1, 2, 4])).toEqual({ u: 8, pairs: 9, p: 2 / 20 });
    // 9 against 6, wholly above (types 1–3 over types 4–5, three seeds each): 1 in C(15,6) = 5005.
    const high = [10, 11, 12, 13, 14, 15, 16, 17, 18];
    expect(mannWhitneyGreater(high, [1, 2, 3, 4, 5, 6]).p).toBeCloseTo(1 / 5005, 15);
    // Wholly below: every split reaches U = 0.
    expect(mannWhitneyGreater([1, 2, 3], [4, 5, 6]).p).toBe(1);
  });

  it('agrees with brute force over every split, with and without ties', () => {
    const random = new Random(7);
    for (let trial = 0; trial < 40; trial++) {
      const m = 1 + Math.floor(random.next() * 5);
      const n = 1 + Math.floor(random.next() * 5);
      // Few distinct values, so that ties are common.
      const draw = () => Math.floor(random.next() * 6);
      const higher = Array.from({ length: m }, draw);
      const lower = Array.from({ length: n }, draw);
      const exact = mannWhitneyGreater(higher, lower);
      const brute = bruteForce(higher, lower);
      expect(exact.u).toBe(brute.u);
      expect(exact.p).toBeCloseTo(brute.p, 12);
    }
  });

  it('refuses an empty group', () => {
    expect(() => mannWhitneyGreater([], [1])).toThrow(/both groups/);
  });
});
