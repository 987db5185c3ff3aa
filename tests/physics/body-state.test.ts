import { beforeAll, describe, expect, it } from 'vitest';
import { Random } from '../../src/core/random.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { AmmoOwner } from '../../src/physics/ammo-owner.ts';
import { addTorqueX, bodyStateView, bodyTorqueView, originOf, rotationOf } from '../../src/physics/body-state.ts';
import type { Quat } from '../../src/physics/rotation.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

/** A sphere of 1 kg and unit inertia at the origin, at rest, owned by `owner`. */
function restingSphere(owner: AmmoOwner) {
  const A = ammo;
  const shape = owner.own(new A.btSphereShape(0.1));
  const transform = owner.own(new A.btTransform());
  transform.setIdentity();
  const motion = owner.own(new A.btDefaultMotionState(transform));
  const inertia = owner.own(new A.btVector3(1, 1, 1));
  return owner.own(new A.btRigidBody(owner.own(new A.btRigidBodyConstructionInfo(1, motion, shape, inertia))));
}

describe('body state read from the heap', () => {
  it('gives the bindings’ rotation, origin and velocities bit for bit, over every branch of getRotation', () => {
    const A = ammo;
    const owner = new AmmoOwner(A);
    try {
      const body = restingSphere(owner);
      const view = bodyStateView(A, body);
      const rng = new Random(7);
      const quaternion = owner.own(new A.btQuaternion(0, 0, 0, 1));
      const vector = owner.own(new A.btVector3(0, 0, 0));
      const fromHeap: Quat = [0, 0, 0, 0];
      // Which branch of Bullet's getRotation each rotation took (trace > 0, else the largest diagonal).
      const branches = new Set<string>();
      for (let n = 0; n < 20_000; n++) {
        // Uniform rotations, and half of them planar about X (the walker's), up to a half turn.
        const planar = n % 2 === 0;
        const angle = (rng.next() * 2 - 1) * Math.PI;
        const q: Quat = planar
          ? [Math.sin(angle / 2), 0, 0, Math.cos(angle / 2)]
          : [rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5];
        quaternion.setValue(...q);
        quaternion.normalize();
        const t = body.getWorldTransform();
        t.setRotation(quaternion);
        vector.setValue(rng.next() * 10 - 5, rng.next(), rng.next() * 100);
        t.setOrigin(vector);
        body.setLinearVelocity(vector);
        vector.setValue(rng.next() - 0.5, rng.next() * 20 - 10, 3);
        body.setAngularVelocity(vector);
        const heap = A.HEAPF32;
        rotationOf(heap, view, fromHeap);
        const r = t.getRotation();
        expect([...fromHeap]).toEqual([r.x(), r.y(), r.z(), r.w()]);
        const o = t.getOrigin();
        expect([originOf(heap, view, 0), originOf(heap, view, 1), originOf(heap, view, 2)]).toEqual([o.x(), o.y(), o.z()]);
        const v = body.getLinearVelocity();
        const w = body.getAngularVelocity();
        const at = (i: number) => heap[i]!;
        expect([at(view.linearVelocity), at(view.linearVelocity + 1), at(view.linearVelocity + 2)]).toEqual([
          v.x(),
          v.y(),
          v.z(),
        ]);
        expect([at(view.angularVelocity), at(view.angularVelocity + 1), at(view.angularVelocity + 2)]).toEqual([
          w.x(),
          w.y(),
          w.z(),
        ]);
        const b = t.getBasis();
        const d = [b.getRow(0).x(), b.getRow(1).y(), b.getRow(2).z()];
        const trace = d[0]! + d[1]! + d[2]!;
        branches.add(trace > 0 ? 'trace' : `diagonal ${d.indexOf(Math.max(...d))}`);
      }
      expect([...branches].sort()).toEqual(['diagonal 0', 'diagonal 1', 'diagonal 2', 'trace']);
    } finally {
      owner.release();
    }
  });

  it('adds a torque to the heap as applyTorque adds it, bit for bit, for a free, a locked and a scaled axis', () => {
    const A = ammo;
    const owner = new AmmoOwner(A);
    try {
      const vector = owner.own(new A.btVector3(0, 0, 0));
      const throughBindings = restingSphere(owner);
      const throughHeap = restingSphere(owner);
      // Each view is checked by its own probe; the bindings' body is read where its probe landed.
      const bindingsView = bodyTorqueView(A, throughBindings, vector);
      const heapView = bodyTorqueView(A, throughHeap, vector);
      const accumulated = (view: typeof heapView) => [0, 1, 2].map((c) => A.HEAPF32[view.totalTorque + c]);
      const rng = new Random(11);
      let compared = 0;
      for (const factor of [
        [1, 0, 0],
        [0, 0, 0],
        [0.7, 1, 1],
      ] as const) {
        for (const body of [throughBindings, throughHeap]) {
          vector.setValue(factor[0], factor[1], factor[2]);
          body.setAngularFactor(vector);
          body.clearForces();
        }
        for (let n = 0; n < 5_000; n++) {
          // Torques of the actuators' sizes and far beyond, sums that cancel, and a clear now and then (a step).
          const torque = (rng.next() * 2 - 1) * 10 ** (rng.next() * 8 - 4);
          vector.setValue(torque, 0, 0);
          throughBindings.applyTorque(vector);
          addTorqueX(A.HEAPF32, heapView, torque);
          expect(accumulated(heapView)).toEqual(accumulated(bindingsView));
          compared++;
          if (n % 7 === 6) for (const body of [throughBindings, throughHeap]) body.clearForces();
        }
      }
      expect(compared).toBe(15_000);
      expect(accumulated(heapView).slice(1)).toEqual([0, 0]);
    } finally {
      owner.release();
    }
  });
});
