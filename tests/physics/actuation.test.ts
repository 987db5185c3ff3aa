// How the actuators' torques reach Bullet (the setting `actuation`, docs/MODEL.md §2.3). Bullet's
// solver leaves a torque set by applyTorque out of the contacts and joints it solves and adds its
// change of velocity after, so a torqued body on the ground slides, however high the friction; the
// same torque given as an angular impulse before the step is seen by the solver, and the contact holds.
import { readFileSync } from 'node:fs';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { Preset } from '../../src/core/presets.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { AmmoOwner } from '../../src/physics/ammo-owner.ts';
import { emptyFootContact, FootContactReader } from '../../src/physics/foot-contact.ts';
import { capsuleInertia } from '../../src/core/inertia.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

const presets = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

let owner: AmmoOwner | undefined;
afterEach(() => {
  owner?.release();
  owner = undefined;
});

const DT = 1 / 120;
const RADIUS = 0.04;
const SEGMENT = 0.12;
const MASS = 4;

/** A capsule lying on level ground (friction 10 × 1: far beyond any torque here), kept in its
 *  sagittal plane as the humanoid is, given `torque` N·m about X each step for 12 steps after it has
 *  settled, as a torque or as an impulse; returns its contact point's slip speed each step, m/s. */
function slipUnderTorque(torque: number, as: 'force' | 'impulse'): number[] {
  const A = ammo;
  owner = new AmmoOwner(A);
  const own = owner;
  const config = own.own(new A.btDefaultCollisionConfiguration());
  const dispatcher = own.own(new A.btCollisionDispatcher(config));
  const world = own.own(
    new A.btDiscreteDynamicsWorld(
      dispatcher,
      own.own(new A.btDbvtBroadphase()),
      own.own(new A.btSequentialImpulseConstraintSolver()),
      config,
    ),
  );
  const v = own.own(new A.btVector3(0, -10, 0));
  world.setGravity(v);
  const body = (
    shape: InstanceType<AmmoModule['btCollisionShape']>,
    mass: number,
    inertia: [number, number, number],
    y: number,
  ) => {
    const transform = own.own(new A.btTransform());
    transform.setIdentity();
    v.setValue(0, y, 0);
    transform.setOrigin(v);
    v.setValue(...inertia);
    const info = own.own(new A.btRigidBodyConstructionInfo(mass, own.own(new A.btDefaultMotionState(transform)), shape, v));
    const b = own.own(new A.btRigidBody(info));
    world.addRigidBody(b);
    own.onRelease(() => world.removeRigidBody(b));
    return b;
  };
  v.setValue(0, 1, 0);
  const ground = body(own.own(new A.btStaticPlaneShape(v, 0)), 0, [0, 0, 0], 0);
  ground.setFriction(1);
  const { axial, transverse } = capsuleInertia(MASS, RADIUS, SEGMENT);
  const foot = body(own.own(new A.btCapsuleShapeZ(RADIUS, SEGMENT)), MASS, [transverse, transverse, axial], RADIUS);
  foot.setFriction(10);
  foot.setRestitution(0);
  foot.setActivationState(4);
  v.setValue(0, 1, 1);
  foot.setLinearFactor(v);
  v.setValue(1, 0, 0);
  foot.setAngularFactor(v);
  const reader = new FootContactReader(
    A,
    dispatcher,
    ground,
    [0, 1, 0],
    [
      {
        body: foot,
        ends: [
          [0, 0, -SEGMENT / 2],
          [0, 0, SEGMENT / 2],
        ],
        radius: RADIUS,
      },
    ],
  );
  const contact = [emptyFootContact()];
  for (let k = 0; k < 30; k++) world.stepSimulation(DT, 0);
  const slips: number[] = [];
  for (let k = 0; k < 12; k++) {
    if (as === 'force') {
      v.setValue(torque, 0, 0);
      foot.applyTorque(v);
    } else {
      v.setValue(torque * DT, 0, 0);
      foot.applyTorqueImpulse(v);
    }
    world.stepSimulation(DT, 0);
    reader.read(contact);
    expect(contact[0]!.inContact).toBe(true);
    slips.push(contact[0]!.slipSpeed);
  }
  return slips;
}

describe('torques as forces or as impulses', () => {
  it('as forces, a torqued body slides on its contact even with a friction of 10, faster with more torque', () => {
    const small = slipUnderTorque(1, 'force');
    const large = slipUnderTorque(4, 'force');
    // 1 N·m on 4 kg cannot overcome 400 N of friction, yet the contact point slides every step.
    expect(Math.min(...small)).toBeGreaterThan(0.02);
    expect(Math.min(...large)).toBeGreaterThan(3 * Math.max(...small));
  });

  it('as impulses before the step, the same torques leave the contact point still', () => {
    expect(Math.max(...slipUnderTorque(1, 'impulse'))).toBeLessThan(1e-3);
    // At 4 N·m the capsule rolls up onto its end (5 rad/s by the last step): its contact point
    // still moves 20 times slower than under the same torque as a force.
    const rolling = slipUnderTorque(4, 'impulse');
    const forced = slipUnderTorque(4, 'force');
    for (let k = 0; k < rolling.length; k++) expect(rolling[k]!).toBeLessThan(forced[k]! / 10);
  });

  it("take the walker's feet from sliding a third of the way to a tenth, with the same genome; old walks keep forces", () => {
    // The robust walker made with torques as forces (walk-robust's).
    const walker = presets.find((p) => p.type === 7 && p.settings.trials && p.settings.actuation === 'force')!;
    const settings = { ...resolveSettings(walker.settings), seconds: 30, stopAtFall: false, contact: 'manifold' as const };
    expect(settings.actuation).toBe('force');
    const forced = simulate(ammo, 7, walker.genes, settings, {}).diagnostics;
    const impulses = simulate(ammo, 7, walker.genes, { ...settings, actuation: 'impulse' }, {}).diagnostics;
    const share = (d: typeof forced) => d.contactSlip! / Math.abs(d.distance);
    expect(forced.fallTime).toBeNull();
    expect(share(forced)).toBeGreaterThan(0.25);
    expect(impulses.fallTime).toBeNull();
    expect(share(impulses)).toBeLessThan(0.12);
    // New runs take impulses; what was made before (no actuation in its settings) takes forces.
    expect(settingsForType(7).actuation).toBe('impulse');
    expect(settingsForType(1).actuation).toBe('impulse');
    expect(resolveSettings({}).actuation).toBe('force');
  });
});
