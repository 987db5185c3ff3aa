// A body is a description (src/core/body.ts): the thesis's humanoid is one, and a second body —
// the same humanoid with its knees welded straight — is built, simulated and checked from its
// description alone.
import { beforeAll, describe, expect, it } from 'vitest';
import type { BodyDescription } from '../../src/core/body.ts';
import { fixedKneeHumanoid, thesisHumanoid } from '../../src/core/bodies.ts';
import { BODY, GRAVITY } from '../../src/core/constants.ts';
import { randomGenes } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import type { SegmentTorques } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { layoutBody, POSE_STRIDE } from '../../src/physics/body-layout.ts';
import { rotate } from '../../src/physics/rotation.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

/** Thesis Table 2: pelvis, and each leg's thigh, shin and foot, kg. */
const TABLE_2_MASS = 9.9718 + 2 * (10.3368 + 3.1609 + 1.0001);
/** How far a welded knee may give, rad: Bullet's constraint is solved iteratively, so it yields a
 *  little under the largest hip torques and impacts (measured: ≤ 0.02 rad with a free pelvis, about
 *  0.08 rad with a locked one, whose legs hit the ground hardest; ≤ 3e-4 rad in the air). */
const WELDED_KNEE_ON_GROUND = 0.1;
const WELDED_KNEE_IN_AIR = 1e-3;

const FREE = resolveSettings({ pelvis: 'free', torqueMode: 'joint', knee: 'anatomical' });

/** Internal hip and knee torques that swing the legs, N·m, at time t (s). */
function swinging(t: number): SegmentTorques {
  return { leftThigh: 30 * Math.sin(8 * t), rightThigh: -25 * Math.cos(6 * t), leftShin: 40, rightShin: -40 };
}

/** Two seconds in the air under gravity with internal torques only: the worst knee angle, the
 *  worst forward and angular momentum, and the pelvis's vertical velocity at the end. */
function inTheAir(body: BodyDescription) {
  const world = new HumanoidWorld(ammo, { ...FREE, ground: false, body });
  try {
    const sample = world.emptySample();
    let knee = 0;
    let forward = 0;
    let angular = 0;
    const steps = Math.round(2 / FREE.dt);
    for (let k = 0; k < steps; k++) {
      world.applyTorques(swinging(k * FREE.dt));
      world.step();
      world.sample(sample, (k + 1) * FREE.dt);
      knee = Math.max(knee, Math.abs(sample.joints.leftKnee), Math.abs(sample.joints.rightKnee));
      forward = Math.max(forward, Math.abs(world.linearMomentumZ()));
      angular = Math.max(angular, Math.abs(world.pitchAngularMomentum()));
    }
    return { knee, forward, angular, fallSpeed: sample.pelvisVelocity[1], time: steps * FREE.dt, mass: world.totalMass };
  } finally {
    world.destroy();
  }
}

describe('a body description', () => {
  it("gives the thesis humanoid its five bodies and Table 2's mass", () => {
    const world = new HumanoidWorld(ammo, { ...FREE, body: thesisHumanoid(FREE) });
    try {
      expect(world.bodyCount).toBe(5);
      expect(world.totalMass).toBeCloseTo(TABLE_2_MASS, 9);
      expect(world.layout.segments.map((s) => s.name)).toEqual(['pelvis', 'leftThigh', 'rightThigh', 'leftShin', 'rightShin']);
    } finally {
      world.destroy();
    }
  });

  it("lays the thesis's shin and foot out as one body at their common centre of mass", () => {
    const layout = layoutBody(thesisHumanoid(FREE));
    const shin = layout.segments[3]!;
    const ankle = BODY.foot.radius + BODY.shin.radius;
    // The two capsules' centres, from the ankle: the shin's half up, the foot's at its own height and ahead.
    const mass = BODY.shin.mass + BODY.foot.mass;
    const y = (BODY.shin.mass * (BODY.shin.length / 2) + BODY.foot.mass * (BODY.foot.radius - ankle)) / mass;
    const z = (BODY.foot.mass * BODY.foot.forwardOffset) / mass;
    expect(shin.mass).toBeCloseTo(mass, 12);
    expect(shin.position[0]).toBe(BODY.pelvis.hipHalfWidth);
    expect(shin.position[1]).toBeCloseTo(ankle + y, 12);
    expect(shin.position[2]).toBeCloseTo(z, 12);
    expect(shin.shapes.map((s) => s.kind)).toEqual(['capsuleY', 'capsuleZ']);
    // The foot's ends, back and front, lie on the ground at the start, a foot's length less its caps apart.
    const [back, front] = layout.feet[0]!.ends.map((end) => rotate(shin.rotation, end).map((v, i) => v + shin.position[i]!));
    expect(back![1]!).toBeCloseTo(BODY.foot.radius, 12);
    expect(front![1]!).toBeCloseTo(BODY.foot.radius, 12);
    expect(front![2]! - back![2]!).toBeCloseTo(BODY.foot.length - 2 * BODY.foot.radius, 12);
  });

  it('builds a humanoid with welded knees that holds them straight in the air, where only gravity acts from outside', () => {
    const welded = inTheAir(fixedKneeHumanoid(FREE));
    expect(welded.mass).toBeCloseTo(TABLE_2_MASS, 9);
    expect(welded.knee).toBeLessThan(WELDED_KNEE_IN_AIR);
    // Internal torques change neither the forward nor the angular momentum (both start at 0) …
    expect(welded.forward).toBeLessThan(1e-4);
    expect(welded.angular).toBeLessThan(1e-3);
    // … and gravity alone accelerates it downward.
    expect(welded.fallSpeed).toBeCloseTo(-GRAVITY * welded.time, 2);
    // The same torques bend the thesis's hinged knee: the weld is what holds it.
    expect(inTheAir(thesisHumanoid(FREE)).knee).toBeGreaterThan(0.5);
  });

  it('simulates the welded-knee humanoid under a controller on the ground: finite, knees straight, the pelvis moves', () => {
    for (const pelvis of ['free', 'locked'] as const) {
      const settings = resolveSettings({ seconds: 4, stopAtFall: false, pelvis, torqueMode: 'joint', knee: 'anatomical' });
      const body = fixedKneeHumanoid(settings);
      const result = simulate(ammo, 1, randomGenes(1, new Random(3)), settings, { trace: true, posesEvery: 10, body });
      const trace = result.trace!;
      expect(Number.isFinite(result.fitness)).toBe(true);
      expect(result.diagnostics.nonFinite).toBe(false);
      expect(trace).toHaveLength(Math.round(4 / settings.dt));
      for (const sample of trace) {
        expect(Math.abs(sample.joints.leftKnee)).toBeLessThan(WELDED_KNEE_ON_GROUND);
        expect(Math.abs(sample.joints.rightKnee)).toBeLessThan(WELDED_KNEE_ON_GROUND);
      }
      // It moves (falls, or steps stiff-legged), and never through the ground.
      const moved = Math.max(
        ...trace.map((s) => Math.hypot(s.pelvis[1] - trace[0]!.pelvis[1], s.pelvis[2] - trace[0]!.pelvis[2])),
      );
      expect(moved).toBeGreaterThan(0.01);
      expect(result.diagnostics.minPelvisHeight).toBeGreaterThan(0);
      expect(result.poses!.length % (5 * POSE_STRIDE)).toBe(0);
    }
  });

  it('names the joint it cannot build', () => {
    const thesis = thesisHumanoid(FREE);
    const hip = thesis.joints[0]!;
    const threeAxes: BodyDescription = {
      ...thesis,
      joints: [
        { ...hip, axes: [hip.axes[0]!, { ...hip.axes[0]!, axis: [0, 0, 1] }, { ...hip.axes[0]!, axis: [0, 1, 0] }] },
        ...thesis.joints.slice(1),
      ],
    };
    expect(() => new HumanoidWorld(ammo, { ...FREE, body: threeAxes })).toThrow(/joint 'leftHip' is a hinge with 3 axes/);
    const limits = { low: -0.5, high: 0.5 };
    const ball = (axes: [number, number, number][]): BodyDescription => ({
      ...thesis,
      joints: [
        { ...hip, kind: 'ball', axes: axes.map((axis, i) => ({ name: `a${i}`, axis, limits, actuator: null })) },
        ...thesis.joints.slice(1),
      ],
    });
    expect(
      () =>
        new HumanoidWorld(ammo, {
          ...FREE,
          body: ball([
            [-1, 0, 0],
            [0.6, 0, 0.8],
            [0, 1, 0],
          ]),
        }),
    ).toThrow(/joint 'leftHip' has axes 1 and 2 not orthogonal/);
    expect(
      () =>
        new HumanoidWorld(ammo, {
          ...FREE,
          body: ball([
            [-1, 0, 0],
            [0, 0, 1],
            [0, 0, 1],
          ]),
        }),
    ).toThrow(/joint 'leftHip' has an axis 3 that is not ±\(axis 1 × axis 2\)/);
    expect(
      () =>
        new HumanoidWorld(ammo, {
          ...FREE,
          body: ball([
            [-1, 0, 0],
            [0, 0, 2],
            [0, 1, 0],
          ]),
        }),
    ).toThrow(/joint 'leftHip' axis 2 \[0, 0, 2\] is not a unit vector/);
  });
});
