// The first standing controller of the 3D person body (src/core/controllers/stand-3d.ts): how long
// it stands on level ground at 1/240 s, the step it needs (docs/MODEL.md §2.6).
import { beforeAll, describe, expect, it } from 'vitest';
import { personBody3d } from '../../src/core/bodies.ts';
import { createStand3dController } from '../../src/core/controllers/stand-3d.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

/** Seconds until the pelvis is below 0.8 of its start height (Infinity if not within `seconds`). */
function standingTime(dt: number, seconds: number, contactForces: 'touching' | 'bullet' = 'touching'): number {
  const body = personBody3d();
  const settings = settingsForType(8, { dt, contactForces });
  const world = new HumanoidWorld(ammo, { ...settings, body });
  try {
    const controller = createStand3dController(body, dt);
    const sample = world.emptySample(true);
    world.sample(sample, 0);
    const standing = sample.pelvisHeight;
    for (let k = 0; k < Math.round(seconds / dt); k++) {
      world.applyTorques(controller.torquesAt(k * dt, sample));
      world.step();
      world.sample(sample, (k + 1) * dt);
      if (!(sample.pelvisHeight > 0.8 * standing)) return (k + 1) * dt;
    }
    return Number.POSITIVE_INFINITY;
  } finally {
    world.destroy();
  }
}

describe('the 3D person standing', () => {
  it('stands at 1/240 s for seconds, and at 1/120 s falls within one', () => {
    // Measured on feet of two capsules (0.10 m wide): 12.7 s, then it topples sideways (nothing
    // balances it that way); at 1/120 s 0.48 s, the stiff ankles' explicit PD kicking the light feet.
    expect(standingTime(1 / 240, 12)).toBeGreaterThan(6);
    expect(standingTime(1 / 120, 2)).toBeLessThan(1.5);
  });

  it("stands on with Bullet's contacts (type 9's), whose flat feet hold at more than one point", () => {
    // Measured: the whole 60 s at 1/240 s, the pelvis 2 cm sideways at the end.
    expect(standingTime(1 / 240, 20, 'bullet')).toBe(Number.POSITIVE_INFINITY);
  });
});
