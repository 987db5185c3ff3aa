// The actuators of thesis §4 (docs/MODEL.md §3): periodic torques, N·m, as functions of time t, s.
// Each equation is one function named after it; they allocate nothing (they run every physics step).

import { cos, sin, sinCos } from './math.ts';

const TWO_PI = 2 * Math.PI;

/** Genes of the generic actuator (eq. 7); also each segment's start function (§5). */
export interface GenericParams {
  /** Amplitudes, N·m. */
  a1: number;
  a2: number;
  /** Angular frequencies, 1/s (the thesis's ω, used as rad/s). */
  w1: number;
  w2: number;
  /** Phase φ, rad, added to both angles ω·t. */
  phase: number;
  /** Constant offset, N·m. */
  constant: number;
}

/** Genes of the double-frequency cosine actuator (eqs. 8–10). */
export interface DoubleCosineParams {
  /** Amplitude A, N·m. */
  amplitude: number;
  /** Angular frequency of the first (ω1) and second (ω2) half cycle, 1/s. */
  w1: number;
  w2: number;
  /** Time shift φ, s: ψ = (t + φ) mod P. */
  phase: number;
  /** Constant offset C, N·m. */
  constant: number;
}

/** Genes of the Fourier actuator of order n = a.length = b.length (eqs. 11–12). */
export interface FourierParams {
  /** Sine coefficients A_1..A_n, N·m. */
  a: readonly number[];
  /** Cosine coefficients B_1..B_n, N·m. */
  b: readonly number[];
  /** Fundamental angular frequency ω, 1/s. */
  w: number;
  /** Phase φ, rad, added to every harmonic's angle k·ω·t. */
  phase: number;
  /** Constant offset C, N·m. */
  constant: number;
}

/** An actuator with its genes, tagged by kind (fourier2 and fourier9 differ only in the order). */
export type Actuator =
  | { kind: 'generic'; params: GenericParams }
  | { kind: 'doubleCosine'; params: DoubleCosineParams }
  | { kind: 'fourier2' | 'fourier9'; params: FourierParams };

/** Generic actuator, thesis eq. 7: A1·sin(ω1·t + φ) + A2·cos(ω2·t + φ) + C. */
export function genericTorque(p: GenericParams, t: number): number {
  return p.a1 * sin(p.w1 * t + p.phase) + p.a2 * cos(p.w2 * t + p.phase) + p.constant;
}

/** Period of the double cosine, thesis eq. 9: P = π/ω1 + π/ω2, s. */
export function doubleCosinePeriod(p: Pick<DoubleCosineParams, 'w1' | 'w2'>): number {
  return Math.PI / p.w1 + Math.PI / p.w2;
}

/**
 * Double-frequency cosine, thesis eqs. 8–10: with ψ = (t + φ) mod P in [0, P),
 * A·cos(ω1·ψ) + C while ω1·ψ < π (falls from A+C to −A+C), else A·cos(ω2·(ψ − π/ω1 + π/ω2)) + C
 * (rises back to A+C at ψ = P). Continuous at both joins.
 */
export function doubleCosineTorque(p: DoubleCosineParams, t: number): number {
  const period = doubleCosinePeriod(p);
  const shifted = t + p.phase;
  // A floored modulo, not %, so that negative t + φ also lands in [0, P).
  let psi = shifted - period * Math.floor(shifted / period);
  // Rounding can give exactly P for a tiny negative t + φ; P and 0 are the same point of the cycle.
  if (psi >= period) psi = 0;
  const firstHalf = Math.PI / p.w1;
  if (psi < firstHalf) return p.amplitude * cos(p.w1 * psi) + p.constant;
  return p.amplitude * cos(p.w2 * (psi - firstHalf + Math.PI / p.w2)) + p.constant;
}

/**
 * Fourier series actuator, thesis eqs. 11 (n = 2) and 12 (n = 9):
 * Σ_{k=1..n} [A_k·sin(k·ω·t + φ) + B_k·cos(k·ω·t + φ)] + C.
 */
export function fourierTorque(p: FourierParams, t: number): number {
  let torque = p.constant;
  const n = p.a.length;
  for (let k = 1; k <= n; k++) {
    sinCos(k * p.w * t + p.phase, harmonic);
    torque += p.a[k - 1]! * harmonic[0]! + p.b[k - 1]! * harmonic[1]!;
  }
  return torque;
}

/** The sine and cosine of one harmonic's angle, for fourierTorque (which allocates nothing). */
const harmonic = new Float64Array(2);

/** Fundamental period of the generic actuator, s: that of its first term, 2π/ω1 (docs/MODEL.md §4). */
export function genericPeriod(p: Pick<GenericParams, 'w1'>): number {
  return TWO_PI / p.w1;
}

/** Fundamental period of the Fourier actuator, s: 2π/ω. */
export function fourierPeriod(p: Pick<FourierParams, 'w'>): number {
  return TWO_PI / p.w;
}

/** Torque of any actuator at time t, s, N·m. */
export function actuatorTorque(actuator: Actuator, t: number): number {
  switch (actuator.kind) {
    case 'generic':
      return genericTorque(actuator.params, t);
    case 'doubleCosine':
      return doubleCosineTorque(actuator.params, t);
    case 'fourier2':
    case 'fourier9':
      return fourierTorque(actuator.params, t);
  }
}

/** Fundamental period of any actuator, s (docs/MODEL.md §4: generic 2π/ω1, double cosine P, Fourier 2π/ω). */
export function fundamentalPeriod(actuator: Actuator): number {
  switch (actuator.kind) {
    case 'generic':
      return genericPeriod(actuator.params);
    case 'doubleCosine':
      return doubleCosinePeriod(actuator.params);
    case 'fourier2':
    case 'fourier9':
      return fourierPeriod(actuator.params);
  }
}
