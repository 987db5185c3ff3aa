import { beforeAll, describe, expect, it } from 'vitest';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { restitutionLossSpeed } from '../../src/verification/analytic.ts';
import {
  BOUNCE_FRACTION,
  RESTITUTION_THESIS_CASES,
  runRestitutionCase,
  type RestitutionCase,
} from '../../src/verification/restitution.ts';
import {
  bouncesFromSomeStart,
  DEFAULT_LOSS_SPEED_SEARCH,
  findRestitutionLossSpeed,
  measureContactBreakingThreshold,
} from '../../src/verification/restitution-threshold.ts';
import { thesisTable1Row } from '../../src/verification/thesis-reference.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await loadAmmoNode();
});

const fastCases: RestitutionCase[] = [-5, -10].flatMap((initialVelocity) =>
  [0.2, 0.5, 0.8].map((restitution) => ({ initialVelocity, restitution })),
);
/** |e_measured − e| when Bullet finds the contact touching: float32 arithmetic and an iterative solver. */
const restitutionTolerance = 1e-3;

describe('restitution at 5 and 10 m/s', () => {
  it('matches e when the sphere starts touching the ground (Δt = 0.001 s)', () => {
    for (const restitutionCase of fastCases) {
      const result = runRestitutionCase(ammo, restitutionCase, { startGap: 0 });
      expect(result.settled).toBe(true);
      expect(Math.abs(result.measuredRestitution - restitutionCase.restitution)).toBeLessThan(restitutionTolerance);
    }
  });

  it("is lost in the thesis's own setting (Δt = 0.001 s, centre 4 m up), unlike its Table 1", () => {
    for (const restitutionCase of fastCases) {
      const result = runRestitutionCase(ammo, restitutionCase);
      expect(result.settled).toBe(true);
      expect(result.bounced).toBe(false);
      expect(Math.abs(result.measuredRestitution)).toBeLessThan(BOUNCE_FRACTION);
    }
  });

  it('matches e as in Table 1 with Δt = 0.01 s, where 3 m is a whole number of steps of travel', () => {
    for (const restitutionCase of fastCases) {
      const result = runRestitutionCase(ammo, restitutionCase, { timeStep: 0.01 });
      expect(Math.abs(result.measuredRestitution - restitutionCase.restitution)).toBeLessThan(restitutionTolerance);
    }
  });
});

describe("Table 1's slow rows with Δt = 0.01 s", () => {
  it('are lost where the thesis lost them, and give its v_f = 0.3 m/s at −3.5 m/s, e = 0.8', () => {
    const run = (initialVelocity: number, restitution: number) =>
      runRestitutionCase(ammo, { initialVelocity, restitution }, { timeStep: 0.01 });
    for (const [initialVelocity, restitution] of [
      [-0.5, 0.2],
      [-0.5, 0.5],
      [-0.5, 0.8],
      [-3.5, 0.2],
      [-3.5, 0.5],
    ] as const) {
      expect(run(initialVelocity, restitution).bounced).toBe(false);
    }
    const thesis = thesisTable1Row(-3.5, 0.8);
    expect(Math.abs(run(-3.5, 0.8).finalVelocity - (thesis?.finalVelocity ?? NaN))).toBeLessThan(0.005);
    // Measured difference: at −4 m/s the sphere lands exactly on a step here and keeps e; the thesis lost it.
    expect(run(-4, 0.5).bounced).toBe(true);
  });
});

describe("Bullet's speculative contact rule", () => {
  it('predicts v_f from the gap at which the contact point was first found', () => {
    const cases: Array<[RestitutionCase, number, number]> = [
      ...RESTITUTION_THESIS_CASES.map((c): [RestitutionCase, number, number] => [c, 0.001, 3]),
      ...RESTITUTION_THESIS_CASES.map((c): [RestitutionCase, number, number] => [c, 0.01, 3]),
      [{ initialVelocity: -31.5, restitution: 0.5 }, 0.001, 3],
      [{ initialVelocity: -38, restitution: 0.5 }, 0.001, 3],
      [{ initialVelocity: -100, restitution: 0.8 }, 0.001, 3],
    ];
    for (const [restitutionCase, timeStep, startGap] of cases) {
      const result = runRestitutionCase(ammo, restitutionCase, { timeStep, startGap });
      const speed = -restitutionCase.initialVelocity;
      // Where e is lost the sphere keeps a residual below 0.1 % of v_i (measured), hence this bound.
      expect(Math.abs(result.finalVelocity - (result.predictedFinalVelocity ?? NaN))).toBeLessThan(1e-3 * speed);
    }
  });

  it('finds contacts at the contact breaking threshold 0.02·√3·r (the bounding radius of a sphere)', () => {
    for (const radius of [1, 0.5]) {
      expect(measureContactBreakingThreshold(ammo, radius)).toBeCloseTo(0.02 * Math.sqrt(3) * radius, 4);
    }
  });
});

describe('the speed below which this build loses e (bisection over v_i, Δt = 0.001 s)', () => {
  const search = DEFAULT_LOSS_SPEED_SEARCH;

  it.each([0.2, 0.5, 0.8])('exists for e = %s, between B/((1+e)Δt) and its bound for the search', (restitution) => {
    const threshold = measureContactBreakingThreshold(ammo);
    const found = findRestitutionLossSpeed(ammo, restitution);
    expect(found.status).toBe('found');
    const lossSpeed = found.lossSpeed ?? NaN;
    // Below the model speed no start can bounce; the search sees a bounce only once it leaves
    // BOUNCE_FRACTION·u and one of its startPhases lands within u·Δt/startPhases of the best gap.
    const modelSpeed = restitutionLossSpeed(threshold, restitution, search.timeStep);
    const searchBound = threshold / ((1 + restitution - BOUNCE_FRACTION - 1 / search.startPhases) * search.timeStep);
    expect(lossSpeed).toBeGreaterThan(modelSpeed * 0.999);
    expect(lossSpeed).toBeLessThan(searchBound);
    // Measured on both sides: lost from every start just below, kept from some start just above.
    const settings = { ...search, restitution };
    expect(bouncesFromSomeStart(ammo, lossSpeed * 0.97, settings)).toBe(false);
    expect(bouncesFromSomeStart(ammo, lossSpeed * 1.03, settings)).toBe(true);
    // All of the thesis's speeds (≤ 10 m/s) are far below it.
    expect(bouncesFromSomeStart(ammo, 10, settings)).toBe(false);
  });

  it('is no low-speed threshold of the restitution itself: started touching, 0.5 m/s keeps e', () => {
    const result = runRestitutionCase(ammo, { initialVelocity: -0.5, restitution: 0.5 }, { startGap: 0 });
    expect(Math.abs(result.measuredRestitution - 0.5)).toBeLessThan(restitutionTolerance);
  });
});
