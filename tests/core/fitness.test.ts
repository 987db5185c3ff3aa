import { describe, expect, it } from 'vitest';
import {
  directionTerm,
  effortTerm,
  smoothnessTerm,
  evaluationFitness,
  feetDownTerm,
  FitnessAccumulator,
  fitnessFromTrace,
  alternatingShare,
  gaitTerm,
  heightTerm,
  speedTerm,
  symmetryTerm,
} from '../../src/core/fitness.ts';
import { emptyGaitDiagnostics } from '../../src/core/diagnostics.ts';
import type { GaitDiagnostics, TraceSample } from '../../src/core/types.ts';
import { DT, H0, LEFT_X, REFERENCE, RIGHT_X, sample } from './trace-fixtures.ts';

describe('fitness terms (eqs. 16–20)', () => {
  it('standing still at h0 with symmetric feet: H = 1, V = e^(−5·0.49), D = e^(−5), S = 1, PA = 1', () => {
    const s = sample();
    expect(heightTerm(s, REFERENCE)).toBe(1);
    expect(speedTerm(s)).toBeCloseTo(Math.exp(-5 * 0.49), 15);
    expect(directionTerm(s)).toBeCloseTo(Math.exp(-5), 15);
    expect(symmetryTerm(s)).toBe(1);
    expect(feetDownTerm(s, REFERENCE)).toBe(1);
  });

  it('a pelvis moving at 0.7 m/s along +Z: V = 1, D = 1', () => {
    const s = sample({ pelvisVelocity: [0, -0.3, 0.7] });
    expect(speedTerm(s)).toBe(1);
    expect(directionTerm(s)).toBe(1);
  });

  it('reads the heading from the horizontal velocity only, and counts a tiny speed as no heading', () => {
    // 45° between +X and +Z: d·ẑ = 1/√2
    expect(directionTerm(sample({ pelvisVelocity: [1, 5, 1] }))).toBeCloseTo(Math.exp(-5 * (Math.SQRT1_2 - 1) ** 2), 14);
    // Backwards: d·ẑ = −1
    expect(directionTerm(sample({ pelvisVelocity: [0, 0, -2] }))).toBeCloseTo(Math.exp(-20), 15);
    expect(directionTerm(sample({ pelvisVelocity: [0, 0, 5e-7] }))).toBeCloseTo(Math.exp(-5), 15);
  });

  it('H falls off with the height error: exp(−5·0.1²) 0.1 m below h0', () => {
    expect(heightTerm(sample({ pelvis: [0, H0 - 0.1, 0] }), REFERENCE)).toBeCloseTo(Math.exp(-0.05), 14);
  });

  it('S measures mirror symmetry about the pelvis in Z and in X', () => {
    // One foot 0.2 ahead, the other 0.2 behind the pelvis: still symmetric.
    expect(symmetryTerm(sample({ pelvis: [0, H0, 1], leftFoot: [LEFT_X, 0, 1.2], rightFoot: [RIGHT_X, 0, 0.8] }))).toBe(1);
    // Both 0.2 ahead: lf_z + rf_z = 0.4; X still symmetric.
    const ahead = sample({ leftFoot: [LEFT_X, 0, 0.2], rightFoot: [RIGHT_X, 0, 0.2] });
    expect(symmetryTerm(ahead)).toBeCloseTo(0.5 * (Math.exp(-5 * 0.16) + 1), 14);
    // Both feet at +0.1 in X: lf_x + rf_x = 0.2.
    const sideways = sample({ leftFoot: [LEFT_X, 0, 0], rightFoot: [LEFT_X, 0, 0] });
    expect(symmetryTerm(sideways)).toBeCloseTo(0.5 * (1 + Math.exp(-5 * 0.04)), 14);
  });

  it("PA: each foot's height against its start height; 0 when a foot is above the pelvis", () => {
    const lifted = sample({ leftFoot: [LEFT_X, 0.34, 0] });
    expect(feetDownTerm(lifted, REFERENCE)).toBeCloseTo(0.5 * (Math.exp(-5 * 0.09) + 1), 14);
    expect(feetDownTerm(sample({ rightFoot: [RIGHT_X, H0 + 0.01, 0] }), REFERENCE)).toBe(0);
    expect(feetDownTerm(sample({ pelvis: [0, 0.03, 0] }), REFERENCE)).toBe(0);
  });
});

/** A walker at the target speed along +Z for 1 s, bobbing and swinging its feet. */
function movingTrace(): TraceSample[] {
  return Array.from({ length: 60 }, (_, i) => {
    const t = (i + 1) * DT;
    const z = 0.7 * t;
    const swing = 0.15 * Math.sin(6 * t);
    return sample({
      t,
      pelvis: [0.01 * Math.sin(3 * t), H0 - 0.05 * Math.abs(Math.sin(6 * t)), z],
      pelvisVelocity: [0.03 * Math.cos(3 * t), -0.3 * Math.cos(6 * t), 0.7 + 0.1 * Math.sin(6 * t)],
      leftFoot: [LEFT_X, 0.04 + Math.max(0, swing), z + swing],
      rightFoot: [RIGHT_X, 0.04 + Math.max(0, -swing), z - swing * 0.9],
    });
  });
}

describe('FitnessAccumulator', () => {
  it('standing still at h0 (analytic): H = S = PA = 1, V = e^(−5·0.7²), D = e^(−5), F = e^(−7.45)', () => {
    const accumulator = new FitnessAccumulator(REFERENCE);
    for (let i = 1; i <= 60; i++) accumulator.add(sample({ t: i * DT }));
    expect(accumulator.sampleCount).toBe(60);
    const m = accumulator.modules();
    expect(m.H).toBe(1);
    expect(m.S).toBe(1);
    expect(m.PA).toBe(1);
    expect(m.V).toBeCloseTo(0.0862935864993705, 14); // e^(−2.45)
    expect(m.D).toBeCloseTo(0.006737946999085467, 14); // e^(−5): no heading, d·ẑ = 0
    expect(accumulator.fitness()).toBeCloseTo(0.0005814416121937556, 15); // e^(−2.45 − 5)
  });

  it('walking at 0.7 m/s along +Z at h0, feet on the ground beside the pelvis (analytic): every module 1, F = 1', () => {
    const accumulator = new FitnessAccumulator(REFERENCE);
    for (let i = 1; i <= 60; i++) {
      const z = 0.7 * i * DT;
      accumulator.add(
        sample({
          t: i * DT,
          pelvis: [0, H0, z],
          pelvisVelocity: [0, 0, 0.7],
          leftFoot: [LEFT_X, 0.04, z],
          rightFoot: [RIGHT_X, 0.04, z],
        }),
      );
    }
    expect(accumulator.modules()).toEqual({ H: 1, V: 1, D: 1, S: 1, PA: 1 });
    expect(accumulator.fitness()).toBe(1);
  });

  it('averages each module over the samples and multiplies the means: a three-sample trace worked by hand', () => {
    // h0 = 0.9, the feet start at height 0.04 at x = ±0.1, C = 5.
    const trace = [
      // 1: standing at the start pose: H 1, V e^(−2.45), D e^(−5), S 1, PA 1.
      sample({ t: DT }),
      // 2: 0.1 m low, at 0.7 m/s along +Z, the feet level with the pelvis: H e^(−5·0.1²) = e^(−0.05), V 1, D 1, S 1, PA 1.
      sample({
        t: 2 * DT,
        pelvis: [0, 0.8, 0.1],
        pelvisVelocity: [0, 0, 0.7],
        leftFoot: [LEFT_X, 0.04, 0.1],
        rightFoot: [RIGHT_X, 0.04, 0.1],
      }),
      // 3: at h0, heading 45° (d·ẑ = 1/√2), the left foot 0.2 up and 0.2 ahead: H 1, V 1,
      //    D e^(−5·(1/√2 − 1)²) = e^(−0.428932…), S = PA = ½(e^(−5·0.2²) + 1) = ½(e^(−0.2) + 1).
      sample({
        t: 3 * DT,
        pelvis: [0, H0, 0.2],
        pelvisVelocity: [0.7, 0, 0.7],
        leftFoot: [LEFT_X, 0.24, 0.4],
        rightFoot: [RIGHT_X, 0.04, 0.2],
      }),
    ];
    // H = (1 + e^(−0.05) + 1)/3, V = (e^(−2.45) + 2)/3, D = (e^(−5) + 1 + e^(−0.428932…))/3,
    // S = PA = (2 + ½(1 + e^(−0.2)))/3, F = H·V·D·S·PA (worked in double precision outside this code).
    const expected = {
      H: 0.9837431415002381,
      V: 0.6954311954997902,
      D: 0.5526473446822783,
      S: 0.9697884588463302,
      PA: 0.9697884588463302,
    };
    const F = 0.35558054915974774;
    const accumulator = new FitnessAccumulator(REFERENCE);
    for (const s of trace) accumulator.add(s);
    const streamed = accumulator.modules();
    const offline = fitnessFromTrace(trace, REFERENCE);
    for (const modules of [streamed, offline.modules])
      for (const key of Object.keys(expected) as (keyof typeof expected)[]) expect(modules[key]).toBeCloseTo(expected[key], 14);
    expect(accumulator.fitness()).toBeCloseTo(F, 14);
    expect(offline.fitness).toBeCloseTo(F, 14);
    // V's target is the settings' targetSpeed: at 0.5 m/s, sample 1 gives e^(−5·0.25), 2 and 3 e^(−5·0.04).
    expect(fitnessFromTrace(trace, REFERENCE, 0.5).modules.V).toBeCloseTo(0.6413221010053846, 14);
  });

  it('gives F = 0 after a non-finite number, in the trace or marked', () => {
    const trace = movingTrace();
    trace[30] = { ...trace[30]!, pelvisVelocity: [0, NaN, 0.7] };
    const result = fitnessFromTrace(trace, REFERENCE);
    expect(result.fitness).toBe(0);
    // The modules still describe the 30 finite samples before it.
    expect(Number.isFinite(result.modules.H)).toBe(true);

    const infiniteJoint = movingTrace();
    infiniteJoint[5] = { ...infiniteJoint[5]!, joints: { ...infiniteJoint[5]!.joints, leftKnee: Infinity } };
    expect(fitnessFromTrace(infiniteJoint, REFERENCE).fitness).toBe(0);

    const marked = new FitnessAccumulator(REFERENCE);
    for (const s of movingTrace()) marked.add(s);
    expect(marked.fitness()).toBeGreaterThan(0);
    marked.markNonFinite();
    expect(marked.hasNonFinite).toBe(true);
    expect(marked.fitness()).toBe(0);
  });

  it('gives F = 0 and zero modules with no samples', () => {
    const empty = fitnessFromTrace([], REFERENCE);
    expect(empty).toEqual({ modules: { H: 0, V: 0, D: 0, S: 0, PA: 0 }, fitness: 0 });
  });
});

describe('F beyond the thesis', () => {
  const diagnostics = (alternatingSteps: number, stanceSlip: number, distance: number): GaitDiagnostics => ({
    ...emptyGaitDiagnostics(),
    steps: alternatingSteps,
    alternatingSteps,
    stanceSlip,
    distance,
  });

  it('gait term: alternating steps against 1.5 per second, capped at 1, times exp(−slip/distance)', () => {
    expect(gaitTerm(diagnostics(15, 0, 8), 10)).toBe(1);
    expect(gaitTerm(diagnostics(30, 0, 8), 10)).toBe(1);
    expect(gaitTerm(diagnostics(6, 0, 8), 10)).toBeCloseTo(0.4, 14);
    expect(gaitTerm(diagnostics(15, 2, 8), 10)).toBeCloseTo(Math.exp(-0.25), 14);
    // A distance under 1 m counts as 1 m, and a backward walk by its length.
    expect(gaitTerm(diagnostics(15, 0.5, 0.1), 10)).toBeCloseTo(Math.exp(-0.5), 14);
    expect(gaitTerm(diagnostics(15, 2, -4), 10)).toBeCloseTo(Math.exp(-0.5), 14);
    expect(gaitTerm(diagnostics(0, 0, 8), 10)).toBe(0);
  });

  it('gait term: the contact-point slip where it was measured (contact "manifold"), else the foot-centre slip', () => {
    expect(gaitTerm({ ...diagnostics(15, 2, 8), contactSlip: 0 }, 10)).toBe(1);
    expect(gaitTerm({ ...diagnostics(15, 0, 8), contactSlip: 2 }, 10)).toBeCloseTo(Math.exp(-0.25), 14);
  });

  it('gait term: the slip weighs slipWeight times as much (0 ignores it)', () => {
    expect(gaitTerm(diagnostics(15, 2, 8), 10, 10)).toBeCloseTo(Math.exp(-2.5), 14);
    expect(gaitTerm(diagnostics(15, 2, 8), 10, 0)).toBe(1);
    expect(gaitTerm(diagnostics(6, 2, 8), 10, 4)).toBeCloseTo(0.4 * Math.exp(-1), 14);
    const gait = diagnostics(15, 2, 8);
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: true,
      slipWeight: 10,
      alternationWeight: 0,
      effortWeight: 0,
      smoothnessWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 1, gait, settings)).toBeCloseTo(0.5 * Math.exp(-2.5), 14);
    // Without the gait term the weight does nothing.
    expect(evaluationFitness(0.5, 1, gait, { ...settings, gaitReward: false })).toBe(0.5);
  });

  it('gait term: alternationWeight a charges same-foot touch-downs by (alternating share)^a, past the cadence cap too', () => {
    // 31 touch-downs, 24 of the 30 after the first on the other foot: share 0.8, cadence capped at 1.
    const skipping: GaitDiagnostics = { ...emptyGaitDiagnostics(), steps: 31, alternatingSteps: 24, distance: 8 };
    expect(alternatingShare(skipping)).toBe(0.8);
    expect(gaitTerm(skipping, 10, 1, 0)).toBe(1);
    expect(gaitTerm(skipping, 10, 1, 2)).toBeCloseTo(0.64, 14);
    expect(gaitTerm(skipping, 10, 1, 4)).toBeCloseTo(0.4096, 14);
    // Every touch-down alternating: no charge, whatever the weight.
    const alternating: GaitDiagnostics = { ...skipping, alternatingSteps: 30 };
    expect(gaitTerm(alternating, 10, 1, 10)).toBe(1);
    // Fewer than two touch-downs: nothing to alternate yet; the cadence is what is missing.
    expect(alternatingShare({ ...emptyGaitDiagnostics(), steps: 1 })).toBe(1);
    expect(alternatingShare(emptyGaitDiagnostics())).toBe(1);
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: true,
      slipWeight: 0,
      alternationWeight: 3,
      effortWeight: 0,
      smoothnessWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 1, skipping, settings)).toBeCloseTo(0.5 * 0.512, 14);
  });

  it('scales the thesis F by the fraction survived and by the gait term only when asked', () => {
    const gait = diagnostics(6, 0, 8);
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: false,
      slipWeight: 1,
      alternationWeight: 0,
      effortWeight: 0,
      smoothnessWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 0.25, gait, settings)).toBe(0.5);
    expect(evaluationFitness(0.5, 0.25, gait, { ...settings, stopAtFall: true })).toBe(0.125);
    expect(evaluationFitness(0.5, 0.25, gait, { ...settings, gaitReward: true })).toBeCloseTo(0.2, 14);
    expect(evaluationFitness(0.5, 0.25, gait, { ...settings, stopAtFall: true, gaitReward: true })).toBeCloseTo(0.05, 14);
  });

  it('effort term: F × exp(−w · cost of transport), only with a weight', () => {
    expect(effortTerm(0, 5)).toBe(1);
    expect(effortTerm(0.2, 5)).toBeCloseTo(Math.exp(-1), 14);
    const walk = { ...diagnostics(6, 0, 8), costOfTransport: 0.3 };
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: false,
      slipWeight: 1,
      alternationWeight: 0,
      effortWeight: 2,
      smoothnessWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 1, walk, settings)).toBeCloseTo(0.5 * Math.exp(-0.6), 14);
    expect(evaluationFitness(0.5, 1, walk, { ...settings, effortWeight: 0 })).toBe(0.5);
  });

  it('smoothness term: F × exp(−s · relative torque rate), only with a weight, beside the effort term', () => {
    expect(smoothnessTerm(0, 3)).toBe(1);
    expect(smoothnessTerm(0.5, 2)).toBeCloseTo(Math.exp(-1), 14);
    const walk = { ...diagnostics(6, 0, 8), costOfTransport: 0.3, relativeTorqueRate: 0.8 };
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: false,
      slipWeight: 1,
      alternationWeight: 0,
      effortWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 1, walk, { ...settings, smoothnessWeight: 0.5 })).toBeCloseTo(0.5 * Math.exp(-0.4), 14);
    expect(evaluationFitness(0.5, 1, walk, { ...settings, smoothnessWeight: 0 })).toBe(0.5);
    expect(evaluationFitness(0.5, 1, walk, { ...settings, effortWeight: 2, smoothnessWeight: 0.5 })).toBeCloseTo(
      0.5 * Math.exp(-0.6) * Math.exp(-0.4),
      14,
    );
  });

  it('joint-limit term: F × exp(−l · the largest share of the time on a limit), only with a weight', () => {
    const walk = { ...diagnostics(6, 0, 8), timeAtJointLimit: 0.2 };
    const settings = {
      seconds: 10,
      stopAtFall: false,
      gaitReward: false,
      slipWeight: 1,
      alternationWeight: 0,
      effortWeight: 0,
      smoothnessWeight: 0,
      limitWeight: 0,
    };
    expect(evaluationFitness(0.5, 1, walk, { ...settings, limitWeight: 5 })).toBeCloseTo(0.5 * Math.exp(-1), 14);
    expect(evaluationFitness(0.5, 1, walk, { ...settings, limitWeight: 0 })).toBe(0.5);
  });
});
