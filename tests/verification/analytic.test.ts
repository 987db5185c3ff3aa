import { describe, expect, it } from 'vitest';
import {
  measuredRestitution,
  restitutionLossSpeed,
  restitutionRelativeError,
  slidingPosition,
  slidingStopDistance,
  slidingStopTime,
  speculativeContactFinalVelocity,
} from '../../src/verification/analytic.ts';

describe('thesis eq. 4 with the stop', () => {
  it('stops at v_i/(μ_d·g) after v_i²/(2·μ_d·g) and stays there', () => {
    expect(slidingStopTime(10, 0.25, 10)).toBeCloseTo(4, 12);
    expect(slidingStopDistance(10, 0.25, 10)).toBeCloseTo(20, 12);
    expect(slidingPosition(4, 10, 0.25, 10)).toBeCloseTo(20, 12);
    expect(slidingPosition(9, 10, 0.25, 10)).toBeCloseTo(20, 12);
    expect(slidingPosition(1, 10, 0.25, 10)).toBeCloseTo(10 - 1.25, 12);
  });
});

describe('thesis eqs. 5 and 6', () => {
  it('e_measured = v_f/|v_i| and ε_rel = (e − e_measured)/e', () => {
    expect(measuredRestitution(2.5, -5)).toBe(0.5);
    expect(restitutionRelativeError(0.8, 0.2)).toBeCloseTo(0.75, 12);
    expect(restitutionRelativeError(0.5, 0)).toBe(1);
  });
});

describe("Bullet's speculative contact rule", () => {
  it('gives e·u when the contact is found touching, less when it is found apart, 0 when too far', () => {
    expect(speculativeContactFinalVelocity(0.5, 10, 0, 0.001)).toBe(5);
    expect(speculativeContactFinalVelocity(0.5, 10, 0.002, 0.001)).toBeCloseTo(3, 12);
    expect(speculativeContactFinalVelocity(0.5, 10, 0.03, 0.001)).toBe(0);
    // Shallow penetration: Baumgarte adds erp·|d|/Δt = 0.2·0.002/0.001 = 0.4 m/s.
    expect(speculativeContactFinalVelocity(0.5, 38, -0.002, 0.001)).toBeCloseTo(19.4, 9);
    // Deep penetration: split impulse fixes the position without adding velocity.
    expect(speculativeContactFinalVelocity(0.5, 38, -0.05, 0.001)).toBeCloseTo(19, 9);
  });

  it('loses e below B/((1 + e)·Δt)', () => {
    expect(restitutionLossSpeed(0.03, 0.5, 0.001)).toBeCloseTo(20, 9);
  });
});
