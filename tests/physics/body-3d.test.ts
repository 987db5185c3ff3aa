// The person body in 3D (src/core/bodies.ts personBody3d, docs/MODEL.md §2.6): every axis turns
// the way its name says, a free body under internal torques keeps its momenta, the limits hold on
// every axis, and the body dropped on the ground with its joints held stands or falls cleanly.
import { beforeAll, describe, expect, it } from 'vitest';
import { axisNames, type BodyDescription } from '../../src/core/body.ts';
import { personBody, personBody3d } from '../../src/core/bodies.ts';
import { PERSON, PERSON_3D } from '../../src/core/constants.ts';
import { createHoldPoseController, personHoldGains } from '../../src/core/controllers/hold-pose.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const BODY = personBody3d();
const SETTINGS = settingsForType(8);
/** Every actuated axis: its angle name (= its torque channel), its limits and its joint's strength. */
const AXES = BODY.joints.flatMap((joint) =>
  joint.axes.map((axis, i) => ({
    name: axisNames(joint)[i]!,
    limits: axis.limits!,
    strength: joint.name.endsWith('Hip')
      ? PERSON.torqueLimits.hip
      : joint.name.endsWith('Knee')
        ? PERSON.torqueLimits.knee
        : PERSON.torqueLimits.ankle,
  })),
);

function zeroTorques(): Record<string, number> {
  return Object.fromEntries(AXES.map((a) => [a.name, 0]));
}

function inTheAir(body: BodyDescription, dt: number): HumanoidWorld {
  return new HumanoidWorld(ammo, { ...SETTINGS, dt, body, gravity: 0, ground: false });
}

describe('the person body in 3D', () => {
  it('is built with its hips apart, every axis named in the sample, each segment with a rotation', () => {
    const world = inTheAir(BODY, SETTINGS.dt);
    try {
      const sample = world.emptySample(true);
      world.sample(sample, 0);
      expect(Object.keys(sample.joints).sort()).toEqual(AXES.map((a) => a.name).sort());
      for (const angle of Object.values(sample.joints)) expect(Math.abs(angle)).toBeLessThan(1e-6);
      const segments = sample.segments!;
      expect(segments.leftThigh!.position[0]).toBeCloseTo(PERSON_3D.hipHalfWidth, 6);
      expect(segments.rightThigh!.position[0]).toBeCloseTo(-PERSON_3D.hipHalfWidth, 6);
      for (const { rotation } of Object.values(segments)) expect(rotation).toEqual([0, 0, 0, 1]);
    } finally {
      world.destroy();
    }
  });

  it('turns each axis its own way: a torque gives an angle of its sign, mirrored left and right', () => {
    for (const { name, limits } of AXES) {
      const world = inTheAir(BODY, SETTINGS.dt);
      try {
        const torques = zeroTorques();
        // Away from a limit the start pose touches (the straight knee's).
        const sign = limits.high > 0 ? 1 : -1;
        torques[name] = 2 * sign;
        const sample = world.emptySample();
        for (let k = 0; k < 6; k++) {
          world.applyTorques(torques);
          world.step();
        }
        world.sample(sample, 0);
        const angles = sample.joints as unknown as Record<string, number>;
        expect(sign * angles[name]!, name).toBeGreaterThan(1e-3);
        // Its mirror on the other side moves far less (only through the trunk's reaction).
        const mirror = name.startsWith('left') ? name.replace('left', 'right') : name.replace('right', 'left');
        expect(Math.abs(angles[mirror]!), mirror).toBeLessThan(Math.abs(angles[name]!));
      } finally {
        world.destroy();
      }
    }
  });

  it('floating free under internal torques on every axis keeps its momenta', () => {
    /** Linear momentum from rest, kg·m/s: float32 rounding of a 90 kg body's impulses (measured
     *  3·10⁻⁶). Angular momentum about the centre of mass, the worst over 1 s as a fraction of its
     *  largest scale (Σ of each body's own, about 6 kg·m²/s): Bullet's integration error, first order
     *  in Δt (measured 0.019 at 1/120 s, 0.0023 at 1/960 s; without the gyroscopic term 0.029 at both). */
    const LINEAR = 1e-4;
    const ANGULAR_AT_120 = 0.025;
    const drift = (dt: number) => {
      const world = inTheAir(BODY, dt);
      try {
        const torques = zeroTorques();
        let linear = 0;
        let angular = 0;
        let scale = 0;
        const steps = Math.round(1 / dt);
        for (let k = 0; k < steps; k++) {
          // Slow sines of a few N·m on every axis (less on the light feet): far from the limits' reach.
          AXES.forEach((axis, i) => {
            torques[axis.name] = (axis.name.includes('Ankle') ? 0.3 : 2) * Math.sin(3 * k * dt + i);
          });
          world.applyTorques(torques);
          world.step();
          const m = world.momenta();
          linear = Math.max(linear, Math.hypot(...m.linear));
          angular = Math.max(angular, Math.hypot(...m.angular));
          scale = Math.max(scale, m.angularScale);
        }
        return { linear, angular: angular / scale };
      } finally {
        world.destroy();
      }
    };
    const coarse = drift(1 / 120);
    const fine = drift(1 / 960);
    expect(coarse.linear).toBeLessThan(LINEAR);
    expect(fine.linear).toBeLessThan(LINEAR);
    expect(coarse.angular).toBeLessThan(ANGULAR_AT_120);
    // First order: 8 times the steps, at least 4 times less drift.
    expect(fine.angular).toBeLessThan(coarse.angular / 4);
  });

  it('holds every limit under its full strength pushing into it (ankles: a tenth), within 0.08 rad (ankles 0.15)', () => {
    /** Margin past a limit, rad (measured worst: 0.070, the hip's rotation, whose thigh turns 0.02
     *  kg·m² about its own axis; the ankle's inversion 0.117 under 15 N·m on a foot of 0.002). */
    const MARGIN = 0.08;
    const ANKLE_MARGIN = 0.15;
    for (const { name, limits, strength } of AXES)
      for (const side of [1, -1]) {
        const world = inTheAir(BODY, SETTINGS.dt);
        try {
          const torques = zeroTorques();
          // In the air a 1 kg foot under 150 N·m turns 25 000 rad/s²: a tenth is what it can be held against.
          torques[name] = side * strength * (name.includes('Ankle') ? 0.1 : 1);
          const sample = world.emptySample();
          let worst = -Infinity;
          for (let k = 0; k < Math.round(1 / SETTINGS.dt); k++) {
            world.applyTorques(torques);
            world.step();
            world.sample(sample, 0);
            const angle = (sample.joints as unknown as Record<string, number>)[name]!;
            worst = Math.max(worst, side > 0 ? angle - limits.high : limits.low - angle);
          }
          expect(worst, `${name} pushed ${side > 0 ? 'up' : 'down'}`).toBeLessThan(
            name.includes('Ankle') ? ANKLE_MARGIN : MARGIN,
          );
          // It reached the limit: the torque pushed into it.
          expect(worst, name).toBeGreaterThan(-0.02);
        } finally {
          world.destroy();
        }
      }
  });

  it('dropped on the ground with its joints held stands, then falls without NaN or passing through', () => {
    const world = new HumanoidWorld(ammo, { ...SETTINGS, body: BODY, readContacts: true });
    try {
      const controller = createHoldPoseController(BODY, personHoldGains, SETTINGS.dt);
      const sample = world.emptySample(true);
      world.sample(sample, 0);
      const standing = sample.pelvisHeight;
      let deepest = 0;
      let stoodFor = 0;
      const steps = Math.round(4 / SETTINGS.dt);
      for (let k = 0; k < steps; k++) {
        world.applyTorques(controller.torquesAt(k * SETTINGS.dt, sample));
        world.step();
        world.sample(sample, (k + 1) * SETTINGS.dt);
        deepest = Math.min(deepest, world.groundClearance());
        if (stoodFor === 0 && sample.pelvisHeight < 0.8 * standing) stoodFor = (k + 1) * SETTINGS.dt;
        for (const { position, rotation } of Object.values(sample.segments!)) {
          for (const x of [...position, ...rotation!]) expect(Number.isFinite(x)).toBe(true);
          // No body passes through the ground: every centre stays above it less the thinnest
          // body's radius (the foot's, whose centre line is its radius above its sole).
          expect(position[1]).toBeGreaterThan(-PERSON.foot.radius);
        }
      }
      // It stands a while (measured 1.29 s: a rigid body with no balance topples) and lies on the
      // ground at the end. With contacts that push only where they touch (type 8's), a body that
      // hits the ground sinks up to a step of its speed (measured 0.094 m, the trunk's radius 0.12).
      expect(stoodFor).toBeGreaterThan(0.5);
      expect(sample.pelvisHeight).toBeLessThan(0.5 * standing);
      expect(deepest).toBeGreaterThan(-PERSON.trunkRadius);
      for (const { name, limits } of AXES) {
        const angle = (sample.joints as unknown as Record<string, number>)[name]!;
        expect(angle, name).toBeGreaterThan(limits.low - 0.1);
        expect(angle, name).toBeLessThan(limits.high + 0.1);
      }
    } finally {
      world.destroy();
    }
  });

  it('driven in the sagittal plane alone, in the air, moves as the planar person body does', () => {
    /** Measured over 1 s: the pelvis 2·10⁻⁴ m apart, the hips and knees 2·10⁻³ rad, the ankles 0.014
     *  rad (their limits held another way), 4·10⁻⁵ m sideways (the solver's order breaks the
     *  symmetry). On the ground the two depart within 0.25 s (2.8 cm, the extra axes held by a PD):
     *  a foot in 3D rolls and slides sideways at its contacts, which the plane forbids. */
    const air = { ...SETTINGS, ground: false, gravity: 0 };
    // The planar body with the 3D body's feet (two capsules side by side), so that only the joints differ.
    const planarBody = personBody();
    const withFeet: BodyDescription = {
      ...planarBody,
      segments: planarBody.segments.map((s) =>
        s.name.endsWith('Foot') ? { ...s, parts: BODY.segments.find((t) => t.name === s.name)!.parts } : s,
      ),
      feet: BODY.feet,
    };
    const planar = new HumanoidWorld(ammo, { ...air, body: withFeet });
    const spatial = new HumanoidWorld(ammo, { ...air, body: BODY });
    try {
      const a = planar.emptySample();
      const b = spatial.emptySample();
      const torques3d = zeroTorques();
      let apart = 0;
      let angles = 0;
      let sideways = 0;
      for (let k = 0; k < Math.round(1 / SETTINGS.dt); k++) {
        const t = k * SETTINGS.dt;
        const hip = 40 * Math.sin(4 * t);
        const knee = -30 * (1 - Math.cos(4 * t));
        const ankle = 5 * Math.sin(6 * t);
        planar.applyTorques({
          leftThigh: hip,
          rightThigh: hip,
          leftShin: knee,
          rightShin: knee,
          leftFoot: ankle,
          rightFoot: ankle,
        });
        for (const side of ['left', 'right']) {
          torques3d[`${side}HipFlexion`] = hip;
          torques3d[`${side}Knee`] = knee;
          torques3d[`${side}AnkleFlexion`] = ankle;
        }
        spatial.applyTorques(torques3d);
        planar.step();
        spatial.step();
        planar.sample(a, t);
        spatial.sample(b, t);
        const j = b.joints as unknown as Record<string, number>;
        apart = Math.max(apart, Math.hypot(a.pelvis[1] - b.pelvis[1], a.pelvis[2] - b.pelvis[2]));
        angles = Math.max(
          angles,
          Math.abs(a.joints.leftHip - j.leftHipFlexion!),
          Math.abs(a.joints.rightKnee - j.rightKnee!),
          Math.abs(a.joints.leftAnkle - j.leftAnkleFlexion!),
        );
        sideways = Math.max(sideways, Math.abs(b.pelvis[0]));
      }
      expect(apart).toBeLessThan(2e-3);
      expect(angles).toBeLessThan(0.02);
      expect(sideways).toBeLessThan(1e-3);
    } finally {
      planar.destroy();
      spatial.destroy();
    }
  });
});
