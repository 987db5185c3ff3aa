import { describe, expect, it } from 'vitest';
import { CONTACT_POINTS, FALL_HEIGHT_FRACTION, FOOT_CONTACT } from '../../src/core/constants.ts';
import { GAIT_WORDS, GaitAccumulator, classifyGait, gaitFromTrace } from '../../src/core/diagnostics.ts';
import { gaitLab } from '../../src/core/gait-lab.ts';
import type { FootContact, TraceSample } from '../../src/core/types.ts';
import { DT, H0, LEFT_X, REFERENCE, sample } from './trace-fixtures.ts';

/** Foot clearance, m, for a trace whose feet follow a script of 'ground' | 'air' per sample. */
const clearanceOf = (state: 'ground' | 'air'): number => (state === 'ground' ? 0 : 0.05);

/**
 * An alternating gait over 2 s at 0.5 m/s: the left foot swings in [0.1, 0.4) s and [1.1, 1.4) s,
 * the right in [0.6, 0.9) s and [1.6, 1.9) s; each swing ends in a touch-down.
 */
function alternatingTrace(): TraceSample[] {
  const inSwing = (t: number, starts: number[]): boolean => starts.some((s) => t >= s && t < s + 0.3);
  return Array.from({ length: 120 }, (_, i) => {
    const t = (i + 1) * DT;
    const z = 0.5 * t;
    return sample({
      t,
      pelvis: [0, H0 - 0.02, z],
      pelvisVelocity: [0, 0, 0.5],
      leftFootClearance: clearanceOf(inSwing(t, [0.1, 1.1]) ? 'air' : 'ground'),
      rightFootClearance: clearanceOf(inSwing(t, [0.6, 1.6]) ? 'air' : 'ground'),
    });
  });
}

describe('GaitAccumulator', () => {
  it('counts the touch-downs of an alternating gait, its distance and speed', () => {
    const gait = gaitFromTrace(alternatingTrace(), REFERENCE);
    expect(gait.leftTouchdowns).toBe(2);
    expect(gait.rightTouchdowns).toBe(2);
    expect(gait.steps).toBe(4);
    // L R L R: every touch-down after the first changes foot.
    expect(gait.alternatingSteps).toBe(3);
    expect(gait.duration).toBeCloseTo(2, 12);
    expect(gait.distance).toBeCloseTo(1, 12);
    expect(gait.meanSpeed).toBeCloseTo(0.5, 12);
    // 4 swings of 0.3 s in 2 s
    expect(gait.airborneFootFraction).toBeCloseTo(0.6, 1);
    expect(gait.fallTime).toBeNull();
    expect(gait.minPelvisHeight).toBeCloseTo(H0 - 0.02, 12);
    expect(gait.samples).toBe(120);
    expect(gait.nonFinite).toBe(false);
  });

  it('does not count alternation when one foot steps twice', () => {
    const trace = alternatingTrace().map((s) => ({ ...s, rightFootClearance: 0 }));
    const gait = gaitFromTrace(trace, REFERENCE);
    expect([gait.leftTouchdowns, gait.rightTouchdowns, gait.alternatingSteps]).toEqual([2, 0, 0]);
  });

  it('counts no steps for a sliding gait whose feet never leave the ground', () => {
    const trace = Array.from({ length: 240 }, (_, i) => {
      const t = (i + 1) * DT;
      return sample({ t, pelvis: [0, H0, 0.6 * t], pelvisVelocity: [0, 0, 0.6], leftFootClearance: 0.002 });
    });
    const gait = gaitFromTrace(trace, REFERENCE);
    expect(gait.steps).toBe(0);
    expect(gait.alternatingSteps).toBe(0);
    expect(gait.airborneFootFraction).toBe(0);
    expect(gait.distance).toBeCloseTo(2.4, 12);
  });

  it('uses hysteresis: clearance jitter between the thresholds is no step', () => {
    const between = (FOOT_CONTACT.touchDownClearance + FOOT_CONTACT.liftOffClearance) / 2;
    const clearances = [0, FOOT_CONTACT.liftOffClearance + 0.001, between, 0.02, between, 0.004, between, 0.02, 0];
    const trace = clearances.map((c, i) => sample({ t: (i + 1) * DT, leftFootClearance: c }));
    // Lifts off at 1, still in the air at 2–4, touches down at 5, lifts at 7, touches at 8.
    const gait = gaitFromTrace(trace, REFERENCE);
    expect(gait.leftTouchdowns).toBe(2);
    expect(gait.airborneFootFraction).toBeCloseTo(5 / 9, 14);
  });

  it('records the time of a fall below half the start height and the lowest pelvis height', () => {
    const trace = Array.from({ length: 120 }, (_, i) => {
      const t = (i + 1) * DT;
      const height = Math.max(0.1, H0 - 0.8 * t * t);
      return sample({ t, pelvis: [0, height, 0.1 * t] });
    });
    const gait = gaitFromTrace(trace, REFERENCE);
    const firstBelow = trace.find((s) => s.pelvis[1] < FALL_HEIGHT_FRACTION * H0)!;
    expect(gait.fallTime).toBe(firstBelow.t);
    expect(gait.fallTime).toBeCloseTo(Math.ceil(Math.sqrt(0.45 / 0.8) / DT) * DT, 12);
    expect(gait.minPelvisHeight).toBe(0.1);
  });

  it('measures the distance from the first sample when the reference has no start z', () => {
    const trace = [sample({ t: DT, pelvis: [0, H0, 0.3] }), sample({ t: 2 * DT, pelvis: [0, H0, 0.5] })];
    const { pelvisStartZ: _, ...withoutStart } = REFERENCE;
    expect(gaitFromTrace(trace, withoutStart).distance).toBeCloseTo(0.2, 14);
    expect(gaitFromTrace(trace, REFERENCE).distance).toBeCloseTo(0.5, 14);
  });

  it('flags non-finite samples and streams the same result as gaitFromTrace', () => {
    const trace = alternatingTrace();
    const streaming = new GaitAccumulator(REFERENCE);
    for (const s of trace) streaming.add(s);
    expect(streaming.result()).toStrictEqual(gaitFromTrace(trace, REFERENCE));

    trace[50] = { ...trace[50]!, leftFootClearance: NaN };
    const broken = gaitFromTrace(trace, REFERENCE);
    expect(broken.nonFinite).toBe(true);
    expect(broken.samples).toBe(120);

    const marked = new GaitAccumulator(REFERENCE);
    marked.markNonFinite();
    expect(marked.result()).toMatchObject({ nonFinite: true, samples: 0, steps: 0, minPelvisHeight: H0, duration: 0 });
  });
});

describe('flight, slip and the gait class', () => {
  it('counts time with both feet up, and foot travel while in contact', () => {
    const trace = [0, 1, 2, 3].map((k) =>
      sample({
        t: (k + 1) * DT,
        leftFoot: [LEFT_X, 0.04, 0.01 * k],
        rightFootClearance: k >= 2 ? 0.05 : 0,
        leftFootClearance: k === 3 ? 0.05 : 0,
      }),
    );
    const d = gaitFromTrace(trace, REFERENCE);
    // Left foot slides 1 cm per sample while down (samples 0→1→2), then lifts.
    expect(d.stanceSlip).toBeCloseTo(0.02, 12);
    expect(d.flightFraction).toBeCloseTo(1 / 4, 12);
  });

  it('tells walking from sliding, shuffling, hopping, kneeling, standing and falling', () => {
    const base = gaitFromTrace([sample({ t: DT })], REFERENCE);
    const walk = {
      ...base,
      distance: 10,
      steps: 20,
      alternatingSteps: 19,
      stanceSlip: 0.5,
      minPelvisHeight: 0.85,
      fallTime: null,
      strides: 9,
      stridesWithDoubleSupport: 9,
      stridesWithFlight: 0,
    };
    expect(classifyGait(walk, H0)).toBe('walking');
    expect(classifyGait({ ...walk, steps: 2, alternatingSteps: 1 }, H0)).toBe('sliding');
    expect(classifyGait({ ...walk, stanceSlip: 8 }, H0)).toBe('shuffling');
    expect(classifyGait({ ...walk, alternatingSteps: 5 }, H0)).toBe('shuffling');
    // In the air a fifth of the time or more: hopping, unless the steps alternate (then the strides tell).
    expect(classifyGait({ ...walk, flightFraction: 0.5, alternatingSteps: 5 }, H0)).toBe('hopping');
    expect(classifyGait({ ...walk, flightFraction: 0.5, steps: 2, alternatingSteps: 1 }, H0)).toBe('hopping');
    expect(classifyGait({ ...walk, flightFraction: 0.5, stridesWithFlight: 9 }, H0)).toBe('running');
    expect(classifyGait({ ...walk, minPelvisHeight: 0.6 }, H0)).toBe('kneeling');
    expect(classifyGait({ ...walk, distance: 0.1 }, H0)).toBe('standing');
    // The same gait the other way is not walking.
    expect(classifyGait({ ...walk, distance: -walk.distance }, H0)).toBe('backwards');
    expect(classifyGait({ ...walk, fallTime: 2 }, H0)).toBe('fallen');
    expect(classifyGait({ ...walk, stridesWithFlight: 9, distance: -walk.distance }, H0)).toBe('backwards');
  });

  it('walks, runs or is between them by its strides, and only steps when they are unknown', () => {
    const base = gaitFromTrace([sample({ t: DT })], REFERENCE);
    const stepping = { ...base, distance: 10, steps: 20, alternatingSteps: 19, minPelvisHeight: 0.85, strides: 10 };
    const strides = (stridesWithDoubleSupport: number, stridesWithFlight: number) =>
      classifyGait({ ...stepping, stridesWithDoubleSupport, stridesWithFlight }, H0);
    expect(strides(10, 0)).toBe('walking');
    // 9 of 10 strides with double support is still a walk (a hand-over within one step), 8 is not.
    expect(strides(9, 0)).toBe('walking');
    expect(strides(8, 0)).toBe('walk-run');
    // One stride with a flight is no walk; more than half of them is a run.
    expect(strides(10, 1)).toBe('walk-run');
    expect(strides(10, 5)).toBe('walk-run');
    expect(strides(10, 6)).toBe('running');
    expect(strides(0, 10)).toBe('running');
    // A record saved before the stride figures, or without a whole stride: phases unknown.
    const { strides: _, stridesWithDoubleSupport: __, stridesWithFlight: ___, longestFlight: ____, ...old } = stepping;
    expect(classifyGait(old, H0)).toBe('stepping');
    expect(classifyGait({ ...stepping, strides: 0, stridesWithDoubleSupport: 0, stridesWithFlight: 0 }, H0)).toBe('stepping');
    expect(GAIT_WORDS['walk-run']).toBe('between walking and running');
  });
});

describe('gait from the manifold contact', () => {
  const contact = (inContact: boolean, slipSpeed = 0): FootContact => ({
    inContact,
    points: inContact ? 1 : 0,
    point: [0, 0, 0],
    slipSpeed: inContact ? slipSpeed : 0,
  });
  /** Samples from scripts of the feet's contact, one letter per step: 'g' on the ground, 'a' in the
   *  air; clearances stay 0 (the height measure sees both feet down all the time). */
  const scripted = (left: string, right: string, slipSpeed = 0): TraceSample[] =>
    [...left].map((l, i) => ({
      ...sample({ t: (i + 1) * DT }),
      leftContact: contact(l === 'g', slipSpeed),
      rightContact: contact(right[i] === 'g', slipSpeed),
    }));
  const air = 'a'.repeat(Math.round(CONTACT_POINTS.minAirTime / DT));

  it('counts a touch-down when a foot comes back after minAirTime out of contact, not after a shorter bounce', () => {
    const left = `gg${air}${'g'.repeat(12)}`;
    const right = `${'g'.repeat(8)}${air}gagggg`;
    const trace = scripted(left, right);
    expect(left.length).toBe(right.length);
    const d = gaitFromTrace(trace, REFERENCE, 'manifold');
    // Left: one swing of minAirTime; right: one swing, then a one-step bounce that is no step.
    expect(d.leftTouchdowns).toBe(1);
    expect(d.rightTouchdowns).toBe(1);
    expect(d.alternatingSteps).toBe(1);
    // By height both feet never left the ground: no steps.
    expect(gaitFromTrace(trace, REFERENCE).steps).toBe(0);
    expect(d.airborneFootFraction).toBeCloseTo((2 * air.length + 1) / trace.length, 12);
  });

  it('integrates the contact-point slip speed over contact time, per foot and in all', () => {
    const trace = scripted('gggggaaaaa', 'gggggggggg', 0.3);
    const d = gaitFromTrace(trace, REFERENCE, 'manifold');
    expect(d.leftContactSlip).toBeCloseTo(0.3 * 5 * DT, 12);
    expect(d.rightContactSlip).toBeCloseTo(0.3 * 10 * DT, 12);
    expect(d.contactSlip).toBe(d.leftContactSlip! + d.rightContactSlip!);
    // The height mode measures none (and says so by leaving the fields out).
    expect(gaitFromTrace(trace, REFERENCE).contactSlip).toBeUndefined();
  });

  it('flags a non-finite slip speed and keeps the slip finite', () => {
    const trace = scripted('ggg', 'ggg', 0.3);
    trace[1]!.leftContact!.slipSpeed = Number.NaN;
    const d = gaitFromTrace(trace, REFERENCE, 'manifold');
    expect(d.nonFinite).toBe(true);
    expect(d.leftContactSlip).toBeCloseTo(0.3 * 2 * DT, 12);
  });

  it('refuses samples without manifold contacts in manifold mode', () => {
    expect(() => gaitFromTrace([sample({ t: DT })], REFERENCE, 'manifold')).toThrow(/needs samples with leftContact/);
  });

  it('classifies by the contact-point slip where it was measured', () => {
    const base = gaitFromTrace([sample({ t: DT })], REFERENCE);
    const walk = { ...base, distance: 10, steps: 20, alternatingSteps: 19, stanceSlip: 8, minPelvisHeight: 0.85 };
    expect(classifyGait(walk, H0)).toBe('shuffling');
    expect(classifyGait({ ...walk, contactSlip: 0.5 }, H0)).toBe('stepping');
    expect(classifyGait({ ...walk, contactSlip: 0.5, strides: 9, stridesWithDoubleSupport: 9, stridesWithFlight: 0 }, H0)).toBe(
      'walking',
    );
    expect(classifyGait({ ...walk, stanceSlip: 0.5, contactSlip: 8 }, H0)).toBe('shuffling');
  });
});

describe('the strides: double support and flight', () => {
  /** Physics steps of 1/120 s, as the walkers', so that FLIGHT_TOLERANCE (10 ms) lies between one step and two. */
  const STEP = 1 / 120;
  /** Stance length, samples: each foot's swing (stance ± a hand-over) is longer than minAirTime. */
  const STANCE = 24;
  /**
   * A gait made by hand: stances alternate left, right, left, … (the first the left's, from the
   * first sample), each STANCE samples long; handOvers[k] is what comes between stance k and k + 1:
   * that many samples with both feet off (> 0), both down (< 0), or neither (0: the one foot lifts
   * at the sample the other lands). The pelvis goes forward at 1 m/s. Left touch-downs begin
   * stances 2, 4, …: stride j (from stance 2j + 2 to 2j + 4) holds hand-overs 2j + 1 (its
   * double support at the stride's start), 2j + 2 and 2j + 3 (its first sample, the stride's last).
   */
  function madeGait(handOvers: readonly number[]): TraceSample[] {
    const starts = [0];
    for (const h of handOvers) starts.push(starts.at(-1)! + STANCE + h);
    const length = starts.at(-1)! + STANCE;
    const down = (foot: 0 | 1, i: number) => starts.some((start, k) => k % 2 === foot && i >= start && i < start + STANCE);
    return Array.from({ length }, (_, i) => {
      const t = (i + 1) * STEP;
      const [left, right] = [down(0, i), down(1, i)];
      return {
        ...sample({ t, pelvis: [0, H0, t], leftFootClearance: left ? 0 : 0.05, rightFootClearance: right ? 0 : 0.05 }),
        leftContact: { inContact: left, points: left ? 1 : 0, point: [0, 0, 0], slipSpeed: 0 },
        rightContact: { inContact: right, points: right ? 1 : 0, point: [0, 0, 0], slipSpeed: 0 },
      };
    });
  }
  const phasesOf = (d: ReturnType<typeof gaitFromTrace>) => [d.strides, d.stridesWithDoubleSupport, d.stridesWithFlight];
  const both = (trace: TraceSample[]) =>
    (['height', 'manifold'] as const).map((contact) => gaitFromTrace(trace, REFERENCE, contact));

  it('a walk: 25 ms of double support at every hand-over, no flight', () => {
    // 9 stances: left touch-downs begin stances 2, 4, 6, 8: three strides.
    for (const d of both(madeGait(Array(8).fill(-3)))) {
      expect([d.leftTouchdowns, d.rightTouchdowns, d.alternatingSteps]).toEqual([4, 4, 7]);
      expect(phasesOf(d)).toEqual([3, 3, 0]);
      expect(d.longestFlight).toBe(0);
      expect(classifyGait(d, H0)).toBe('walking');
    }
  });

  it('a run: 25 ms of flight at every hand-over, no double support', () => {
    for (const d of both(madeGait(Array(8).fill(3)))) {
      expect(phasesOf(d)).toEqual([3, 0, 3]);
      expect(d.longestFlight).toBeCloseTo(3 * STEP, 12);
      // 8 flights of 3 samples in 8 · 27 + 24 samples.
      expect(d.flightFraction).toBeCloseTo(24 / 240, 12);
      expect(classifyGait(d, H0)).toBe('running');
    }
  });

  it('a mixed gait: double support throughout, a flight in one stride of three', () => {
    // Hand-over 4 (inside the second stride, stances 4 to 6) is a flight of 25 ms.
    for (const d of both(madeGait([-3, -3, -3, -3, 3, -3, -3, -3]))) {
      expect(phasesOf(d)).toEqual([3, 3, 1]);
      expect(classifyGait(d, H0)).toBe('walk-run');
    }
  });

  it('a flight of one step (8.3 ms) is within FLIGHT_TOLERANCE, of two (16.7 ms) is not', () => {
    for (const d of both(madeGait(Array(8).fill(1)))) {
      expect(phasesOf(d)).toEqual([3, 0, 0]);
      expect(d.longestFlight).toBeCloseTo(STEP, 12);
      // No flight, but no double support either: not a walk.
      expect(classifyGait(d, H0)).toBe('walk-run');
    }
    for (const d of both(madeGait(Array(8).fill(2)))) expect(phasesOf(d)).toEqual([3, 0, 3]);
  });

  it('a walk with one hand-over in a step of ten strides still walks, with two it does not', () => {
    // 23 stances, ten strides; stride j holds hand-overs 2j + 1 to 2j + 3.
    const oneStride = Array(22).fill(-3);
    oneStride.splice(5, 3, 0, 0, 0);
    const [height, manifold] = both(madeGait(oneStride));
    expect(phasesOf(height!)).toEqual([10, 9, 0]);
    expect(phasesOf(manifold!)).toEqual([10, 9, 0]);
    expect(classifyGait(manifold!, H0)).toBe('walking');
    const twoStrides = [...oneStride];
    twoStrides.splice(13, 3, 0, 0, 0);
    expect(phasesOf(gaitFromTrace(madeGait(twoStrides), REFERENCE, 'manifold'))).toEqual([10, 8, 0]);
    expect(classifyGait(gaitFromTrace(madeGait(twoStrides), REFERENCE, 'manifold'), H0)).toBe('walk-run');
  });

  it('counts the strides as the gait lab does from the same contacts', () => {
    const trace = madeGait([-3, 2, -1, 0, 3, -2, 1, 4, -3, 0]);
    const d = gaitFromTrace(trace, REFERENCE, 'manifold');
    const lab = gaitLab({
      samples: trace,
      mass: 1,
      legLength: 1,
      legs: { left: { hip: 'leftHip', knee: 'leftKnee' }, right: { hip: 'rightHip', knee: 'rightKnee' } },
      actuators: [],
      limits: {},
      from: 0,
    });
    expect(phasesOf(d)).toEqual([lab.strides, lab.stridesWithDoubleSupport, lab.stridesWithFlight]);
    expect(d.longestFlight).toBeCloseTo(lab.longestFlight, 12);
    expect(d.strides).toBe(4);
  });
});
