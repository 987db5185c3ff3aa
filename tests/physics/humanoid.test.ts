import { beforeAll, describe, expect, it } from 'vitest';
import { BODY, FALL_HEIGHT_FRACTION, GRAVITY, JOINT_LIMITS } from '../../src/core/constants.ts';
import { createWalkerController, randomGenes, typeInfo } from '../../src/core/genome.ts';
import { gaitFromTrace } from '../../src/core/diagnostics.ts';
import { fitnessFromTrace } from '../../src/core/fitness.ts';
import { Random } from '../../src/core/random.ts';
import { ABSENT_SETTINGS, resolveSettings, type LimitMode, type SimulationSettings } from '../../src/core/settings.ts';
import { ownBody, settingsForType } from '../../src/core/individual-types.ts';
import { INDIVIDUAL_TYPES, THESIS_TYPES, type IndividualType, type SegmentTorques } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { capsuleInertia } from '../../src/core/inertia.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const ZERO: SegmentTorques = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0 };

/** Steps a world under constant torques and returns every sample (copied). */
function run(torques: SegmentTorques, seconds: number, settings = ABSENT_SETTINGS) {
  const world = new HumanoidWorld(ammo, settings);
  try {
    const samples = [];
    const steps = Math.round(seconds / settings.dt);
    for (let i = 1; i <= steps; i++) {
      world.applyTorques(torques);
      world.step();
      const s = world.emptySample();
      world.sample(s, i * settings.dt);
      samples.push(s);
    }
    return { reference: world.reference, samples };
  } finally {
    world.destroy();
  }
}

describe('the humanoid at rest', () => {
  it('starts standing straight with both feet on the ground', () => {
    const world = new HumanoidWorld(ammo, ABSENT_SETTINGS);
    const ref = world.reference;
    world.destroy();
    const ankle = BODY.foot.radius + BODY.shin.radius;
    expect(ref.pelvisHeight).toBeCloseTo(ankle + BODY.shin.length + BODY.thigh.length, 6);
    expect(ref.leftFootHeight).toBeCloseTo(BODY.foot.radius, 6);
    expect(ref.rightFootHeight).toBeCloseTo(BODY.foot.radius, 6);
  });

  it('puts the left foot at +X and the right at −X, mirror images about the pelvis (docs/MODEL.md, "Axes and signs")', () => {
    const world = new HumanoidWorld(ammo, ABSENT_SETTINGS);
    try {
      const start = world.emptySample();
      world.sample(start, 0);
      expect(start.leftFoot[0] - start.pelvis[0]).toBeGreaterThan(0.05);
      expect(start.rightFoot[0] - start.pelvis[0]).toBeCloseTo(-(start.leftFoot[0] - start.pelvis[0]), 6);
    } finally {
      world.destroy();
    }
  });

  // The thesis's knee is free (−π..π), so with zero torque the straight stance is an equilibrium
  // but an unstable one: an inverted pendulum about the knees, with the pelvis (which cannot turn)
  // carried on both thighs. Linearised: θ'' = λ²θ, λ² = g·(m_p + m_t)·L / (m_p·L² + 2·I_knee).
  it('with zero torque holds the standing equilibrium, then leaves it at the inverted-pendulum rate', () => {
    const { reference, samples } = run(ZERO, 4);
    const h0 = reference.pelvisHeight;
    const early = samples.filter((s) => s.t <= 0.3);
    for (const s of early) expect(Math.abs(s.pelvis[1] - h0)).toBeLessThan(0.002);

    const { pelvis, thigh } = BODY;
    const L = thigh.length;
    const iKnee = capsuleInertia(thigh.mass, thigh.radius, L).transverse + thigh.mass * (L / 2) ** 2;
    const lambda = Math.sqrt((GRAVITY * (pelvis.mass + thigh.mass) * L) / (pelvis.mass * L * L + 2 * iKnee));
    // Measure the growth of the knee angle while it is small (0.02..0.2 rad), where the linear model holds.
    const knee = samples.map((s) => ({ t: s.t, angle: Math.abs(s.joints.leftKnee) }));
    const first = knee.find((k) => k.t > 0.3 && k.angle > 0.02)!;
    const second = knee.find((k) => k.t > first.t && k.angle > 0.1)!;
    const measured = Math.log(second.angle / first.angle) / (second.t - first.t);
    // Within 25%: the model leaves out the shins rocking on their heels and the solver's compliance.
    expect(measured / lambda).toBeGreaterThan(0.75);
    expect(measured / lambda).toBeLessThan(1.25);
    // And it does fall: the finding that the free-kneed model cannot stand unactuated.
    expect(samples.at(-1)!.pelvis[1]).toBeLessThan(0.5 * h0);
  });

  it('a positive thigh torque swings the thigh forward (+Z)', () => {
    const { samples } = run({ ...ZERO, leftThigh: 20 }, 0.2);
    const last = samples.at(-1)!;
    expect(last.joints.leftHip).toBeGreaterThan(0.2);
    expect(last.leftFoot[2]).toBeGreaterThan(0.05 + 0.01);
    expect(last.leftFootClearance).toBeGreaterThan(0.005);
  });

  it('a negative shin torque bends the knee backward (flexion, negative angle)', () => {
    const { samples } = run({ ...ZERO, leftThigh: 20, leftShin: -10 }, 0.2);
    expect(samples.at(-1)!.joints.leftKnee).toBeLessThan(-0.05);
  });
});

describe('joint limits', () => {
  const HIP_TOLERANCE = 0.05;
  const ANKLE_TOLERANCE = 0.05;
  /** After a fall, a body lying on the ground has the ground pressing its legs against the limits
   *  as well as its torques: 0.08 rad measured (type 7, thesis knee, pelvis on the ground). */
  const HIP_TOLERANCE_FALLEN = 0.12;

  /** Random genomes of a type, half of them with every amplitude and constant at its range's edge. */
  function genomes(type: IndividualType, count: number, rng: Random): number[][] {
    const specs = typeInfo(type).genes;
    return Array.from({ length: count }, (_, k) => {
      const genes = randomGenes(type, rng);
      if (k % 2 === 0) return genes;
      return genes.map((g, i) => {
        const spec = specs[i]!;
        const isAmplitude = /\.(a\d*|b\d*|amplitude|constant)$/.test(spec.name);
        return isAmplitude ? (rng.next() < 0.5 ? spec.min : spec.max) : g;
      });
    });
  }

  /** The worst overruns over whole evaluations of 5 random genomes per type at the largest torques;
   *  the hips' before the evaluation's first fall and after it apart. */
  function worstOverruns(settingsOf: (type: IndividualType) => SimulationSettings, rng: Random) {
    const worst = { hip: 0, hipFallen: 0, ankle: 0, knee: 0 };
    // The thesis's humanoid's limits: types with a body of their own are tested on it
    // (tests/physics/person.test.ts).
    for (const type of INDIVIDUAL_TYPES.filter((t) => ownBody(t) === undefined)) {
      const settings = settingsOf(type);
      for (const genes of genomes(type, 5, rng)) {
        const evaluation = simulate(ammo, type, genes, settings, { trace: true });
        let fallen = false;
        for (const s of evaluation.trace!) {
          const j = s.joints;
          fallen ||= s.pelvisHeight < FALL_HEIGHT_FRACTION * evaluation.reference.pelvisHeight;
          const hip = Math.max(Math.abs(j.leftHip), Math.abs(j.rightHip)) - JOINT_LIMITS.hip.high;
          if (fallen) worst.hipFallen = Math.max(worst.hipFallen, hip);
          else worst.hip = Math.max(worst.hip, hip);
          worst.ankle = Math.max(worst.ankle, Math.abs(j.leftAnkle), Math.abs(j.rightAnkle));
          // Anatomical: flexion is a negative angle, 0..−2.6 rad.
          worst.knee = Math.max(
            worst.knee,
            j.leftKnee,
            j.rightKnee,
            -JOINT_LIMITS.anatomicalKnee.high - Math.min(j.leftKnee, j.rightKnee),
          );
        }
      }
    }
    return worst;
  }

  for (const knee of ['thesis', 'anatomical'] as const) {
    for (const limits of ['speculative', 'near'] as const) {
      it(`hold with ${limits} limits at each type's default step, random genomes at the largest torques (${knee} knee)`, () => {
        const worst = worstOverruns((type) => {
          const settings = settingsForType(type, { knee, limits });
          expect(settings.dt).toBe(typeInfo(type).simulation.dt);
          return settings;
        }, new Random(2025));
        expect(worst.hip).toBeLessThan(HIP_TOLERANCE);
        expect(worst.hipFallen).toBeLessThan(HIP_TOLERANCE_FALLEN);
        expect(worst.ankle).toBeLessThan(ANKLE_TOLERANCE);
        // 0.18 rad measured at these extremes (docs/MODEL.md, "Joint limits"): the price of splitting only
        // steps that move more than 0.2 rad, 4 % of them.
        if (knee === 'anatomical') expect(worst.knee).toBeLessThan(0.25);
      });
    }

    it(`hold with the motor guard at 1/120 s over whole evaluations of random genomes of every type at the largest torques (${knee} knee)`, () => {
      const settings = resolveSettings({ knee });
      expect(settings.limits).toBe('motor');
      const worst = worstOverruns(() => settings, new Random(2024));
      expect(worst.hip).toBeLessThan(HIP_TOLERANCE);
      expect(worst.hipFallen).toBeLessThan(HIP_TOLERANCE_FALLEN);
      expect(worst.ankle).toBeLessThan(ANKLE_TOLERANCE);
      // The knee guard is harder (both bodies move): 0.13 rad measured at these extremes.
      if (knee === 'anatomical') expect(worst.knee).toBeLessThan(0.15);
    });
  }
});

describe('speculative limits', () => {
  // Armed every step ("speculative") or only near the limit ("near", new runs' default), each mode
  // named, so that the test keeps its subject whatever new runs use.
  for (const limits of ['speculative', 'near'] as const) {
    it(`land a joint driven hard into its limit on the limit, from either side, without pulling it there (${limits})`, () => {
      for (const torque of [200, -200]) {
        const world = new HumanoidWorld(ammo, settingsForType(3, { seconds: 1, limits }));
        try {
          const sample = world.emptySample();
          const hips: number[] = [];
          for (let k = 0; k < 60; k++) {
            world.applyTorques({ ...ZERO, leftThigh: torque });
            world.step();
            world.sample(sample, 0);
            hips.push(sample.joints.leftHip);
          }
          const limit = Math.sign(torque) * JOINT_LIMITS.hip.high;
          // Within 1 mrad of the limit once there, and never past it by more than that.
          expect(Math.max(...hips.map((h) => Math.sign(torque) * (h - limit)))).toBeLessThan(1e-3);
          expect(Math.abs(hips.at(-1)! - limit)).toBeLessThan(1e-3);
        } finally {
          world.destroy();
        }
      }
    });
  }

  it('far from the limits, move a joint as the motor guard does', () => {
    // An armed limit is a bound that does not bind: gentle torques give the same motion as with the
    // motor guard (which is off there) to within float32 solver noise.
    const gentle = { leftThigh: 5, rightThigh: -5, leftShin: 0, rightShin: 0 };
    const hipsWith = (limits: LimitMode) => run(gentle, 0.2, resolveSettings({ limits })).samples.map((s) => s.joints.leftHip);
    const motor = hipsWith('motor');
    const speculative = hipsWith('speculative');
    expect(Math.max(...motor.map(Math.abs))).toBeLessThan(0.5);
    motor.forEach((h, i) => expect(Math.abs(speculative[i]! - h)).toBeLessThan(1e-4));
    // Armed only near the limits, there is nothing armed here: the motion is the motor guard's
    // (which is off here too), bit for bit.
    expect(hipsWith('near')).toEqual(motor);
  });
});

describe('simulate', () => {
  const rng = new Random(7);
  const genes3 = randomGenes(3, rng);

  it('steps exactly dt: one sample per physics step at t = k·dt', () => {
    for (const dt of [1 / 60, 1 / 120, 1 / 240]) {
      const { trace } = simulate(ammo, 3, genes3, resolveSettings({ dt, seconds: 0.5 }), { trace: true });
      expect(trace!.length).toBe(Math.round(0.5 / dt));
      trace!.forEach((s, k) => expect(s.t).toBeCloseTo((k + 1) * dt, 12));
    }
    // Free fall of the whole body is not available, so check the step through gravity on the pelvis
    // velocity in the first step: every body starts at rest and only gravity and contacts act.
    const still = new Array(12).fill(0).map((_, i) => (i % 6 === 2 || i % 6 === 3 ? 1 : 0));
    const { trace } = simulate(ammo, 1, still, resolveSettings({ dt: 1 / 240, seconds: 1 / 240 }), { trace: true });
    expect(Math.abs(trace![0]!.pelvisVelocity[1])).toBeLessThan(GRAVITY / 240 + 1e-9);
  });

  it('records the actuator torques evaluated at each step start, and F recomputes from the trace', () => {
    for (const type of THESIS_TYPES) {
      const genes = randomGenes(type, rng);
      for (const phaseMode of ['seed', 'half-period'] as const) {
        const settings = resolveSettings({ phaseMode });
        const result = simulate(ammo, type, genes, settings, { trace: true });
        const controller = createWalkerController(type, genes, settings);
        result.trace!.forEach((s, step) => {
          expect(s.torques).toEqual(controller.torquesAt(step * settings.dt));
        });
        const recomputed = fitnessFromTrace(result.trace!, result.reference);
        expect(recomputed.fitness).toBe(result.fitness);
        expect(recomputed.modules).toEqual(result.modules);
      }
    }
  });

  it('gives bit-identical results for the same input, with or without a trace', () => {
    for (const type of INDIVIDUAL_TYPES) {
      const genes = randomGenes(type, rng);
      const a = simulate(ammo, type, genes, ABSENT_SETTINGS);
      const b = simulate(ammo, type, genes, ABSENT_SETTINGS, { trace: true });
      expect(b.fitness).toBe(a.fitness);
      expect(b.modules).toEqual(a.modules);
      expect(b.diagnostics).toEqual(a.diagnostics);
    }
  });

  it('in joint mode, torques are internal: a shin torque also turns the thigh the other way', () => {
    const settings = resolveSettings({ torqueMode: 'joint', seconds: 0.1 });
    const segment = resolveSettings({ seconds: 0.1 });
    const world = (s: typeof settings) => {
      const w = new HumanoidWorld(ammo, s);
      const out = w.emptySample();
      for (let i = 1; i <= 12; i++) {
        w.applyTorques({ ...ZERO, leftThigh: 15, leftShin: 8 });
        w.step();
      }
      w.sample(out, 0.1);
      w.destroy();
      return out.joints.leftHip;
    };
    expect(world(settings)).toBeLessThan(world(segment));
  });

  it('a trace that went non-finite scores F = 0 and its diagnostics say so', () => {
    // Valid genes cannot make the physics non-finite; corrupt one recorded sample instead.
    const { trace, reference } = simulate(ammo, 3, genes3, resolveSettings({ seconds: 0.1 }), { trace: true });
    trace![3]!.pelvis[1] = Number.NaN;
    expect(fitnessFromTrace(trace!, reference).fitness).toBe(0);
    expect(gaitFromTrace(trace!, reference).nonFinite).toBe(true);
  });
});
