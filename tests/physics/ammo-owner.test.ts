// The one owner of ammo objects (src/physics/ammo-owner.ts): what it frees, in which order, and that a
// world built and released through it leaves the wasm heap as it was.
import { beforeAll, describe, expect, it } from 'vitest';
import { AmmoOwner } from '../../src/physics/ammo-owner.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

describe('AmmoOwner', () => {
  it('undoes everything in reverse order, once', () => {
    const log: string[] = [];
    const fakeAmmo = { destroy: (object: { name: string }) => log.push(`destroy ${object.name}`) } as unknown as AmmoModule;
    const owner = new AmmoOwner(fakeAmmo);
    owner.own({ name: 'world' });
    owner.own({ name: 'body' });
    owner.onRelease(() => log.push('remove body'));
    expect(owner.pending).toBe(3);
    owner.release();
    owner.release();
    expect(log).toEqual(['remove body', 'destroy body', 'destroy world']);
    expect(owner.pending).toBe(0);
  });

  it('releases what is left after an action that threw', () => {
    const log: string[] = [];
    const fakeAmmo = { destroy: (object: { name: string }) => log.push(`destroy ${object.name}`) } as unknown as AmmoModule;
    const owner = new AmmoOwner(fakeAmmo);
    owner.own({ name: 'world' });
    owner.onRelease(() => {
      throw new Error('failed');
    });
    expect(() => owner.release()).toThrow('failed');
    owner.release();
    expect(log).toEqual(['destroy world']);
  });

  it('frees real worlds: the wasm heap stays flat over 500 of them', () => {
    const build = (): void => {
      const A = ammo;
      const owner = new AmmoOwner(A);
      const config = owner.own(new A.btDefaultCollisionConfiguration());
      const dispatcher = owner.own(new A.btCollisionDispatcher(config));
      const broadphase = owner.own(new A.btDbvtBroadphase());
      const solver = owner.own(new A.btSequentialImpulseConstraintSolver());
      const world = owner.own(new A.btDiscreteDynamicsWorld(dispatcher, broadphase, solver, config));
      const shape = owner.own(new A.btSphereShape(0.1));
      const transform = owner.own(new A.btTransform());
      transform.setIdentity();
      const motionState = owner.own(new A.btDefaultMotionState(transform));
      const inertia = owner.own(new A.btVector3(0, 0, 0));
      const info = owner.own(new A.btRigidBodyConstructionInfo(1, motionState, shape, inertia));
      const body = owner.own(new A.btRigidBody(info));
      world.addRigidBody(body);
      owner.onRelease(() => world.removeRigidBody(body));
      world.stepSimulation(1 / 60, 0);
      owner.release();
    };
    for (let i = 0; i < 50; i++) build();
    const before = ammo.HEAP8.length;
    for (let i = 0; i < 500; i++) build();
    expect(ammo.HEAP8.length).toBe(before);
  });
});
