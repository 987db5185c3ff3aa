import { beforeAll, describe, expect, it } from 'vitest';
import { GRAVITY } from '../../src/core/constants.ts';
import { parsePushes, resolveSettings, SettingsError } from '../../src/core/settings.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const ZERO = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0 };

/** Steps the world `steps` times without torques and returns the state then. */
function limp(world: HumanoidWorld, steps: number) {
  for (let k = 0; k < steps; k++) {
    world.applyTorques(ZERO);
    world.step();
  }
  const sample = world.emptySample();
  world.sample(sample, 0);
  return sample;
}

describe('pushes', () => {
  it('read T:F:D lists and reject malformed ones with a one-line message', () => {
    expect(parsePushes('5:150:0.2, 12:-150:0.2')).toEqual([
      { time: 5, force: 150, duration: 0.2 },
      { time: 12, force: -150, duration: 0.2 },
    ]);
    expect(parsePushes('')).toEqual([]);
    for (const bad of ['5:150', '5:x:0.2', '-1:150:0.2', '5:150:0', '5:150:-1', '5:9999:0.2', '5::0.2']) {
      expect(() => resolveSettings({ pushes: bad })).toThrow(SettingsError);
    }
  });

  it('give the body the impulse F·D along +Z, in the air without gravity (momentum conservation)', () => {
    const settings = resolveSettings({ pushes: '0.1:150:0.2', pelvis: 'free', torqueMode: 'joint', seconds: 0.5 });
    const world = new HumanoidWorld(ammo, { ...settings, gravity: 0, ground: false });
    try {
      const sample = limp(world, 60);
      // Nothing else acts along Z: the body's momentum is the push's impulse F·D (Bullet: float32).
      expect(sample.pelvisVelocity[2]).toBeGreaterThan(0);
      expect(Math.abs(world.linearMomentumZ() - 150 * 0.2)).toBeLessThan(1e-3 * 150 * 0.2);
    } finally {
      world.destroy();
    }
  });
});

describe('slopes', () => {
  it('measure heights from the tilted ground: the humanoid starts on it at its usual height, and feet that slid along it read as down', () => {
    const flat = new HumanoidWorld(ammo, resolveSettings({}));
    try {
      for (const slope of [10, -10, 20]) {
        const tilted = new HumanoidWorld(ammo, resolveSettings({ slope }));
        try {
          expect(tilted.reference.pelvisHeight).toBeCloseTo(flat.reference.pelvisHeight, 12);
          const sample = limp(tilted, 120);
          for (const [foot, clearance] of [
            [sample.leftFoot, sample.leftFootClearance],
            [sample.rightFoot, sample.rightFootClearance],
          ] as const) {
            // The foot moved along the slope far enough that level-ground heights would be off by a centimetre…
            expect(Math.abs(foot[2] * Math.tan((slope * Math.PI) / 180))).toBeGreaterThan(0.01);
            // …yet it lies on the ground, and reads so.
            expect(Math.abs(clearance)).toBeLessThan(0.002);
          }
        } finally {
          tilted.destroy();
        }
      }
    } finally {
      flat.destroy();
    }
  });

  it('send a limp humanoid downhill, no faster than a body sliding freely (g·sin θ)', () => {
    // A limp humanoid on a 20° slope: its pelvis starts moving downhill (−Z), not uphill.
    const world = new HumanoidWorld(ammo, resolveSettings({ slope: 20, seconds: 1 }));
    try {
      const sample = limp(world, 60);
      expect(sample.pelvisVelocity[2]).toBeLessThan(0);
      expect(Math.abs(sample.pelvisVelocity[2])).toBeLessThan(GRAVITY * Math.sin((20 * Math.PI) / 180) * 0.5 + 1e-9);
    } finally {
      world.destroy();
    }
  });

  it('reject slopes beyond ±30° with a one-line message', () => {
    expect(() => resolveSettings({ slope: 31 })).toThrow('slope 31° is beyond ±30°');
    expect(() => resolveSettings({ slope: 'steep' })).toThrow(SettingsError);
  });
});
