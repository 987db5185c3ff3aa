import { beforeAll, describe, expect, it } from 'vitest';
import { gaitFromTrace } from '../../src/core/diagnostics.ts';
import { readFileSync } from 'node:fs';
import type { Preset } from '../../src/core/presets.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import type { TraceSample } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import {
  LARGEST_PUSH,
  largestPush,
  missedBars,
  pushOutcome,
  robustnessReport,
  walkFigures,
  type RobustnessReport,
} from '../../src/physics/robustness.ts';
import type { SimulationResult } from '../../src/physics/simulate.ts';
import { DT, REFERENCE, sample } from '../core/trace-fixtures.ts';
import { ammoPromise } from './ammo.ts';

/** The gallery as the page serves it. */
const presets = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

/** A made-up walk: feet lifting in turn, the left to 6 cm and the right to 4 cm, the pelvis
 *  pitching ±0.2 rad. */
function madeUpWalk(): SimulationResult {
  const trace: TraceSample[] = [];
  for (let k = 0; k < 600; k++) {
    const t = k * DT;
    const phase = (t % 1) / 1;
    const left = phase < 0.5 ? 0.06 * Math.sin(2 * Math.PI * phase) : 0;
    const right = phase >= 0.5 ? 0.04 * Math.sin(2 * Math.PI * (phase - 0.5)) : 0;
    const s = sample({ t, pelvis: [0, 0.9, 0.5 * t], leftFootClearance: left, rightFootClearance: right });
    s.pelvisPitch = 0.2 * Math.sin(2 * Math.PI * t);
    trace.push(s);
  }
  return { trace, reference: REFERENCE, diagnostics: gaitFromTrace(trace, REFERENCE) } as unknown as SimulationResult;
}

describe("the issue's bars", () => {
  // A report on every bar's right side by a little; each case moves one figure just past its bar.
  const passing = (): RobustnessReport => ({
    walk: {
      distance: 25.01,
      minPelvisHeightRatio: 0.76,
      maxPelvisPitch: 0.49,
      touchdowns: 40,
      alternatingShare: 0.96,
      minLift: 0.031,
      fallTime: null,
      stanceSlipShare: 0.2,
      contactSlipShare: 0.049,
    },
    pushes: Array.from({ length: 10 }, (_, i) => ({ time: 6 + 2 * i, force: 150, survived: i >= 2, distance: 25 })),
    slopes: [
      { slope: 5, distance: 15.1, fallTime: null },
      { slope: -5, distance: 30, fallTime: null },
    ],
    largestPush: { forward: 160, back: 160 },
  });

  it('are all met by a walker just inside each', () => {
    expect(missedBars(passing())).toEqual([]);
  });

  it.each([
    ['distance', (r: RobustnessReport) => (r.walk.distance = 24.99)],
    ['height', (r: RobustnessReport) => (r.walk.minPelvisHeightRatio = 0.749)],
    ['pitch', (r: RobustnessReport) => (r.walk.maxPelvisPitch = 0.51)],
    ['steps', (r: RobustnessReport) => (r.walk.touchdowns = 39)],
    ['steps', (r: RobustnessReport) => (r.walk.alternatingShare = 0.94)],
    ['steps', (r: RobustnessReport) => (r.walk.minLift = 0.029)],
    ['steps', (r: RobustnessReport) => (r.walk.minLift = null)],
    ['slip', (r: RobustnessReport) => (r.walk.contactSlipShare = 0.051)],
    ['slip', (r: RobustnessReport) => (r.walk.contactSlipShare = null)],
    ['pushes', (r: RobustnessReport) => (r.pushes[2]!.survived = false)],
    ['slopes', (r: RobustnessReport) => (r.slopes[0]!.distance = 14.9)],
    ['slopes', (r: RobustnessReport) => (r.slopes[1]!.fallTime = 20)],
    ['fall', (r: RobustnessReport) => (r.walk.fallTime = 29)],
  ])('name the one missed: %s', (name, spoil) => {
    const report = passing();
    spoil(report);
    expect(missedBars(report)).toEqual([name]);
  });
});

describe('robustness figures', () => {
  it("read the pelvis's pitch and each foot's lift between its touch-downs from the trace", () => {
    const result = madeUpWalk();
    const figures = walkFigures(result);
    expect(figures.maxPelvisPitch).toBeCloseTo(0.2, 3);
    // The right foot rises less: its 4 cm (to the sampling of the sine) is the least lift.
    expect(figures.minLift).toBeGreaterThan(0.039);
    expect(figures.minLift).toBeLessThanOrEqual(0.04);
    // In 10 s of 1 s strides: the left foot comes down at 0.5, 1.5, …, 9.5 s, the right at 1, …, 9 s
    // and, within 5 mm of the ground, at the last sample (9.98 s).
    expect(figures.touchdowns).toBe(20);
    expect(figures.alternatingShare).toBe(1);
    expect(figures.distance).toBeCloseTo(0.5 * 599 * DT, 9);
  });

  it('find a push the walker survives and one just above that it does not (bisection)', () => {
    const { type, genes, settings: stated } = presets[0]!;
    const settings = resolveSettings(stated);
    const force = largestPush(ammo, type, genes, settings, -1);
    expect(force).toBeGreaterThan(0);
    expect(pushOutcome(ammo, type, genes, settings, LARGEST_PUSH.time, -force).survived).toBe(true);
    // Within the stated resolution above it, a push it does not survive.
    expect(pushOutcome(ammo, type, genes, settings, LARGEST_PUSH.time, -(force + LARGEST_PUSH.resolution)).survived).toBe(false);
  });
  // The free-pelvis issue's bars, on the gallery's first walker: nothing external holds it up, and
  // on its 30 s replay, pushed and on slopes, its body does what the issue asks.
  it("the gallery's first walker balances on its own and meets every bar of its issue", () => {
    const { type, genes, settings: stated, name } = presets[0]!;
    // The walker of the configuration whose seeds meet every bar 2 times in 3 (docs/RESULTS.md §5.11).
    expect(name).toBe("Walker that balances on its own, SIMBICON's feedback signs (type 7)");
    const settings = resolveSettings(stated);
    expect([type, settings.pelvis, settings.torqueMode, settings.knee]).toEqual([7, 'free', 'joint', 'anatomical']);
    const report = robustnessReport(ammo, type, genes, settings);
    const walk = report.walk;
    expect(walk.fallTime).toBeNull();
    expect(walk.distance).toBeGreaterThanOrEqual(25);
    expect(walk.minPelvisHeightRatio).toBeGreaterThanOrEqual(0.75);
    expect(walk.maxPelvisPitch).toBeLessThanOrEqual(0.5);
    expect(walk.touchdowns).toBeGreaterThanOrEqual(40);
    expect(walk.alternatingShare).toBeGreaterThanOrEqual(0.95);
    expect(walk.minLift).toBeGreaterThanOrEqual(0.03);
    expect(walk.contactSlipShare).toBeLessThanOrEqual(0.05);
    expect(report.pushes.filter((p) => p.survived).length).toBeGreaterThanOrEqual(8);
    for (const slope of report.slopes) {
      expect(slope.fallTime, `slope ${slope.slope}°`).toBeNull();
      expect(slope.distance, `slope ${slope.slope}°`).toBeGreaterThanOrEqual(15);
    }
    // The gallery's and the robustness report's check agrees.
    expect(missedBars(report)).toEqual([]);
  }, 120_000);

  // The gallery's two other balancing walkers meet the bars too: tests/physics/robustness.slow.test.ts.
});
