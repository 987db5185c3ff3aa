// No force without contact: while no body touches the ground, only gravity acts from outside, so the
// centre of mass's horizontal momentum stays constant. Bullet's solver lets points up to 2 cm away
// push; walks with contactForces "touching" (every new run) keep the momentum to float error.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { createWalkerController } from '../../src/core/genome.ts';
import { resolveSettings, type SimulationSettings } from '../../src/core/settings.ts';
import type { IndividualType } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

interface Entry {
  type: IndividualType;
  genes: number[];
  settings: Record<string, unknown>;
}
/** The gallery's first walker (type 7, balancing on its own), which has both feet off the ground 5 % of the time. */
const FIRST_WALKER = (JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Entry[])[0]!;

/** The gallery's first walker's walk for `seconds`: over the steps in which no body was within `clearance` m of the
 *  ground (as the step's collision pass found it), the mean and largest horizontal acceleration of
 *  the centre of mass, m/s². */
function airborneAcceleration(settings: SimulationSettings, seconds: number, clearance: number) {
  const world = new HumanoidWorld(ammo, { ...settings, readContacts: true });
  try {
    const controller = createWalkerController(FIRST_WALKER.type, FIRST_WALKER.genes, settings);
    const mass = world.totalMass;
    let sample = world.emptySample();
    world.sample(sample, 0);
    let sum = 0;
    let largest = 0;
    let steps = 0;
    for (let step = 0; step < Math.round(seconds / settings.dt); step++) {
      const momentumBefore = world.linearMomentumZ();
      world.applyTorques(controller.torquesAt(step * settings.dt, sample));
      world.step();
      sample = world.emptySample();
      world.sample(sample, (step + 1) * settings.dt);
      if (world.groundClearance() > clearance) {
        const acceleration = Math.abs(world.linearMomentumZ() - momentumBefore) / mass / settings.dt;
        sum += acceleration;
        largest = Math.max(largest, acceleration);
        steps++;
      }
    }
    return { mean: steps > 0 ? sum / steps : 0, largest, steps };
  } finally {
    world.destroy();
  }
}

describe('while no body touches the ground', () => {
  const settings = resolveSettings(FIRST_WALKER.settings);

  it("Bullet's own contacts push the body along from a millimetre away (the gallery's first walker, as it was made)", () => {
    expect(settings.contactForces).toBe('bullet');
    const { mean, steps } = airborneAcceleration(settings, 10, 0.001);
    expect(steps).toBeGreaterThan(20);
    // Measured 0.24 m/s² on average; anything above 0.02 is a force without contact.
    expect(mean).toBeGreaterThan(0.02);
  });

  it('with only touching points pushing, the centre of mass is ballistic: no horizontal acceleration beyond float error', () => {
    // The same genome walks otherwise on this ground, with both feet up less often.
    const { mean, largest, steps } = airborneAcceleration({ ...settings, contactForces: 'touching' }, 10, 0);
    expect(steps).toBeGreaterThan(10);
    // ammo.js is float32: each body's momentum (up to ~40 kg·m/s) rounds by ~40·6e-8 a step, which
    // over 1/120 s and 39 kg is a few 1e-6 m/s²; measured at most 4e-6. Allow 1e-4.
    expect(largest).toBeLessThan(1e-4);
    expect(mean).toBeLessThan(1e-4);
  });
});
