// Type 9 in Bullet (src/core/controllers/person-3d.ts on personBody3d): its torques are internal —
// driven in the air by its own controller the body keeps its momenta — and an evaluation with
// mid-range genes runs without NaN and leaves wasm memory flat.
import { beforeAll, describe, expect, it } from 'vitest';
import { personBody3d } from '../../src/core/bodies.ts';
import { createPerson3dController, decodePerson3d, PERSON_3D_GENES } from '../../src/core/controllers/person-3d.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const MID = PERSON_3D_GENES.map((g) => (g.min + g.max) / 2);

describe('type 9 in the physics', () => {
  it('driven by its controller in the air, keeps its momenta: every torque is internal', () => {
    /** Over 0.5 s in the air, its own torques (up to the joints' strengths, the limits reached):
     *  linear momentum stays at float32 rounding; the angular momentum's drift is Bullet's
     *  integration error (first order in Δt, as for the floating body of body-3d.test.ts), against
     *  a torque impulse Σ|τ|·Δt that, were one side of any torque missing, would show in full
     *  (measured: 6.2 kg·m²/s against 332 N·m·s at 1/240 s, 0.32 against 152 at 1/960 s; linear
     *  4·10⁻⁵ kg·m/s). */
    const drift = (dt: number) => {
      const settings = settingsForType(9, { dt });
      const world = new HumanoidWorld(ammo, { ...settings, body: personBody3d(), gravity: 0, ground: false });
      try {
        const controller = createPerson3dController(decodePerson3d(MID));
        const sample = world.emptySample();
        world.sample(sample, 0);
        let linear = 0;
        let angular = 0;
        let impulse = 0;
        for (let k = 0; k < Math.round(0.5 / dt); k++) {
          const torques = controller.torquesAt(k * dt, sample);
          for (const value of Object.values(torques)) impulse += Math.abs(value) * dt;
          world.applyTorques(torques);
          world.step();
          world.sample(sample, (k + 1) * dt);
          const m = world.momenta();
          linear = Math.max(linear, Math.hypot(...m.linear));
          angular = Math.max(angular, Math.hypot(...m.angular));
        }
        return { linear, angular, impulse };
      } finally {
        world.destroy();
      }
    };
    const coarse = drift(1 / 240);
    const fine = drift(1 / 960);
    expect(coarse.impulse).toBeGreaterThan(10);
    expect(coarse.linear).toBeLessThan(1e-3);
    expect(coarse.angular).toBeLessThan(0.05 * coarse.impulse);
    expect(fine.angular).toBeLessThan(coarse.angular / 2);
  });

  it('runs an evaluation with mid-range genes without NaN, memory flat over repeats', () => {
    const settings = settingsForType(9, { seconds: 1 });
    const heapBytes = () => (ammo as unknown as { HEAP8: Int8Array }).HEAP8.buffer.byteLength;
    const first = simulate(ammo, 9, MID, settings);
    const before = heapBytes();
    let last = first;
    for (let i = 0; i < 12; i++) last = simulate(ammo, 9, MID, settings);
    expect(first.diagnostics.nonFinite).toBe(false);
    expect(Number.isFinite(first.fitness)).toBe(true);
    expect(first.diagnostics.lateralDrift).toEqual(expect.any(Number));
    expect(first.diagnostics.largestTilt).toEqual(expect.any(Number));
    // The same evaluation again, bit for bit.
    expect(last.fitness).toBe(first.fitness);
    expect(last.diagnostics).toEqual(first.diagnostics);
    // A leaked world is about 3.5 MiB (docs/MODEL.md §11).
    expect(heapBytes() - before).toBeLessThanOrEqual(1 << 20);
  });
});
