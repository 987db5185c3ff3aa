// What this ammo.js build (Bullet 2.82) offers for joints of several axes, measured (docs/MODEL.md
// §2.6): btConeTwistConstraint's motor against its swing limit, and the 6-DoF spring constraint bound.
import { beforeAll, describe, expect, it } from 'vitest';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { AmmoOwner } from '../../src/physics/ammo-owner.ts';
import { createWorld } from '../../src/physics/humanoid.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

/** A static anchor and a 10 kg capsule hanging from it, in a world without gravity. */
function pendulum(owner: AmmoOwner) {
  const A = ammo;
  const world = createWorld(A, owner);
  world.setGravity(owner.own(new A.btVector3(0, 0, 0)));
  world.getSolverInfo().set_m_numIterations(10);
  const body = (mass: number, inertia: number, y: number, shape: InstanceType<AmmoModule['btCollisionShape']>) => {
    const transform = owner.own(new A.btTransform());
    transform.setIdentity();
    transform.setOrigin(owner.own(new A.btVector3(0, y, 0)));
    const motion = owner.own(new A.btDefaultMotionState(transform));
    const local = owner.own(new A.btVector3(inertia, inertia / 10, inertia));
    const info = owner.own(new A.btRigidBodyConstructionInfo(mass, motion, shape, local));
    const b = owner.own(new A.btRigidBody(info));
    b.setActivationState(4);
    world.addRigidBody(b);
    return b;
  };
  const anchor = body(0, 0, 1, owner.own(new A.btSphereShape(0.1)));
  const limb = body(10, 0.5, 0.8, owner.own(new A.btCapsuleShape(0.06, 0.4)));
  return { world, anchor, limb };
}

describe('joints of several axes in this ammo.js build', () => {
  it("btConeTwistConstraint's motor, driven past the swing limit, stops at the limit", () => {
    const A = ammo;
    const owner = new AmmoOwner(A);
    try {
      const { world, anchor, limb } = pendulum(owner);
      // The cone's axis (frame X) down the limb.
      const down = owner.own(new A.btQuaternion(0, 0, Math.sin(-Math.PI / 4), Math.cos(-Math.PI / 4)));
      const frameA = owner.own(new A.btTransform());
      frameA.setIdentity();
      frameA.setRotation(down);
      const frameB = owner.own(new A.btTransform());
      frameB.setIdentity();
      frameB.setRotation(down);
      frameB.setOrigin(owner.own(new A.btVector3(0, 0.2, 0)));
      const cone = owner.own(new A.btConeTwistConstraint(anchor, limb, frameA, frameB));
      const limit = 0.5;
      for (const index of [3, 4, 5]) cone.setLimit(index, limit);
      world.addConstraint(cone, true);
      cone.enableMotor(true);
      cone.setMaxMotorImpulse(50);
      const target = 1.2;
      cone.setMotorTargetInConstraintSpace(owner.own(new A.btQuaternion(0, Math.sin(target / 2), 0, Math.cos(target / 2))));
      let worst = 0;
      let swing = 0;
      for (let k = 0; k < 240; k++) {
        world.stepSimulation(1 / 120, 0);
        // The limb's long axis against the vertical.
        swing = Math.acos(Math.min(1, limb.getWorldTransform().getBasis().getRow(1).y()));
        worst = Math.max(worst, swing);
      }
      // Measured: 0.595 at worst, then 0.501.
      expect(worst).toBeGreaterThan(limit);
      expect(worst).toBeLessThan(limit + 0.15);
      expect(swing).toBeCloseTo(limit, 2);
      world.removeConstraint(cone);
      world.removeRigidBody(limb);
      world.removeRigidBody(anchor);
    } finally {
      owner.release();
    }
  });

  it('binds btGeneric6DofSpringConstraint, and btMultiBody not at all', () => {
    expect(typeof ammo.btGeneric6DofSpringConstraint).toBe('function');
    expect((ammo as unknown as Record<string, unknown>).btMultiBody).toBeUndefined();
  });
});
