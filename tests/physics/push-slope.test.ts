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
      const sample = world.emptySample();
      for (let k = 0; k < 60; k++) {
        world.applyTorques(ZERO);
        world.step();
      }
      world.sample(sample, 0.5);
      // Nothing else acts along Z: the body's momentum is the push's impulse F·D (Bullet: float32).
      expect(sample.pelvisVelocity[2]).toBeGreaterThan(0);
      expect(Math.abs(world.linearMomentumZ() - 150 * 0.2)).toBeLessThan(1e-3 * 150 * 0.2);
    } finally {
      world.destroy();
    }
  });
});

describe('slopes', () => {
  it('measure heights from the tilted ground: the humanoid starts standing on it at its usual height', () => {
    const flat = new HumanoidWorld(ammo, resolveSettings({}));
    const up = new HumanoidWorld(ammo, resolveSettings({ slope: 10 }));
    try {
      expect(up.reference.pelvisHeight).toBeCloseTo(flat.reference.pelvisHeight, 12);
      const sample = up.emptySample();
      up.sample(sample, 0);
      expect(sample.pelvisHeight).toBeCloseTo(sample.pelvis[1] - sample.pelvis[2] * Math.tan((10 * Math.PI) / 180), 12);
    } finally {
      flat.destroy();
      up.destroy();
    }
  });

  it('send a limp humanoid downhill, no faster than a body sliding freely (g·sin θ)', () => {
    // A limp humanoid on a 20° slope: its pelvis starts moving downhill (−Z), not uphill.
    const world = new HumanoidWorld(ammo, resolveSettings({ slope: 20, seconds: 1 }));
    try {
      const sample = world.emptySample();
      for (let k = 0; k < 60; k++) {
        world.applyTorques(ZERO);
        world.step();
      }
      world.sample(sample, 0.5);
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
