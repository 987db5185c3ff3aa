// A step of Δt must be a step of Δt: stepSimulation's default arguments step by 1/60 s (docs/MODEL.md §11).
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { measureStepDisplacement } from '../../src/verification/step-check.ts';
import { VerificationWorld } from '../../src/verification/verification-world.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await loadAmmoNode();
});

describe('VerificationWorld.step', () => {
  // Float32 positions: a few ulps of a 10 m coordinate, far below one step of travel (≥ 3 mm here).
  const tolerance = 1e-6;

  it.each([0.001, 1 / 60, 0.01])('moves a free body by v·Δt in one step of %s s', (timeStep) => {
    const { measured, expected } = measureStepDisplacement(ammo, timeStep, 3);
    expect(Math.abs(measured - expected)).toBeLessThan(tolerance);
  });

  it('moves it by v·N·Δt in N steps', () => {
    const { measured, expected } = measureStepDisplacement(ammo, 0.001, 3, 1000);
    expect(expected).toBeCloseTo(3, 12);
    expect(Math.abs(measured - expected)).toBeLessThan(1e-4);
  });

  it('differs from stepSimulation(dt) with default arguments, which waits to step by 1/60 s', () => {
    const scene = new VerificationWorld(ammo, 0);
    try {
      const body = scene.addBody(scene.createSphereShape(0.5), { mass: 1, position: [0, 0, 0], friction: 0, restitution: 0 });
      scene.setLinearVelocity(body, [0, 0, 3]);
      scene.world.stepSimulation(0.001);
      expect(scene.position(body)[2]).toBe(0);
      for (let call = 1; call < 17; call++) scene.world.stepSimulation(0.001);
      expect(scene.position(body)[2]).toBeCloseTo(3 / 60, 6);
    } finally {
      scene.release();
    }
  });
});
