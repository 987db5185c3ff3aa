// Foot contact from Bullet's manifolds and the contact-point slip, on capsules placed analytically
// on level and tilted ground: resting reads as contact, lifted clear does not; a capsule sliding
// at a known speed slips speed × time; one rolling without sliding slips (almost) nothing while its
// centre travels the rolled distance, which is what the old foot-centre measure counts as slip.
import { readFileSync } from 'node:fs';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { GaitAccumulator, gaitFromTrace } from '../../src/core/diagnostics.ts';
import { CONTACT_POINTS } from '../../src/core/constants.ts';
import { createWalkerController, randomGenes } from '../../src/core/genome.ts';
import type { Preset } from '../../src/core/presets.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { FootContact, Vec3 } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { AmmoOwner } from '../../src/physics/ammo-owner.ts';
import { emptyFootContact, FootContactReader, type FootShape } from '../../src/physics/foot-contact.ts';
import { HumanoidWorld } from '../../src/physics/humanoid.ts';
import { capsuleInertia } from '../../src/core/inertia.ts';
import { axisAngle, multiply, rotate, type Point, type Quat } from '../../src/physics/rotation.ts';
import { REFERENCE, sample } from '../core/trace-fixtures.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

const presets = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const RADIUS = 0.04;
/** Distance between the hemisphere centres, m (the model's foot: 0.2 m long, radius 0.04 m). */
const SEGMENT = 0.12;
const MASS = 1;
const DT = 1 / 120;
const GRAVITY = 10;

type RigidBody = InstanceType<AmmoModule['btRigidBody']>;

/** A ground plane through the origin tilted by `slopeDegrees` about X (+ rises along +Z), and
 *  capsules whose centres are at `heights` above it, each turned by `turn` (applied before the tilt). */
class CapsuleWorld {
  private readonly owner: AmmoOwner;
  readonly world: InstanceType<AmmoModule['btDiscreteDynamicsWorld']>;
  readonly dispatcher: InstanceType<AmmoModule['btCollisionDispatcher']>;
  readonly ground: RigidBody;
  readonly normal: Point;
  /** Unit vector along the ground's slope line (forward, up the slope when it rises). */
  readonly forward: Point;
  readonly tilt: Quat;
  private readonly scratch: InstanceType<AmmoModule['btVector3']>;

  constructor(slopeDegrees: number, friction: number) {
    const A = ammo;
    const owner = new AmmoOwner(A);
    this.owner = owner;
    const config = owner.own(new A.btDefaultCollisionConfiguration());
    this.dispatcher = owner.own(new A.btCollisionDispatcher(config));
    const broadphase = owner.own(new A.btDbvtBroadphase());
    const solver = owner.own(new A.btSequentialImpulseConstraintSolver());
    this.world = owner.own(new A.btDiscreteDynamicsWorld(this.dispatcher, broadphase, solver, config));
    this.scratch = owner.own(new A.btVector3(0, -GRAVITY, 0));
    this.world.setGravity(this.scratch);
    const slope = (slopeDegrees * Math.PI) / 180;
    this.normal = [0, Math.cos(slope), -Math.sin(slope)];
    this.forward = [0, Math.sin(slope), Math.cos(slope)];
    this.tilt = axisAngle([1, 0, 0], -slope);
    this.scratch.setValue(...this.normal);
    const plane = owner.own(new A.btStaticPlaneShape(this.scratch, 0));
    this.ground = this.body(plane, 0, [0, 0, 0], [0, 0, 0, 1], friction);
  }

  /** A capsule along its local Z (as the model's foot) whose centre is `height` above the ground at
   *  `along` m down the slope line and `side` m in X. */
  capsule(height: number, along: number, side: number, turn: Quat, friction: number): RigidBody {
    const shape = this.owner.own(new ammo.btCapsuleShapeZ(RADIUS, SEGMENT));
    const p: Point = [side, 0, 0];
    for (let i = 0; i < 3; i++) p[i]! += along * this.forward[i]! + height * this.normal[i]!;
    return this.body(shape, MASS, p, multiply(this.tilt, turn), friction);
  }

  private body(
    shape: InstanceType<AmmoModule['btCollisionShape']>,
    mass: number,
    position: Point,
    rotation: Quat,
    friction: number,
  ) {
    const A = ammo;
    const own = this.owner;
    const transform = own.own(new A.btTransform());
    transform.setIdentity();
    this.scratch.setValue(...position);
    transform.setOrigin(this.scratch);
    transform.setRotation(own.own(new A.btQuaternion(...rotation)));
    const motionState = own.own(new A.btDefaultMotionState(transform));
    // The capsule's exact inertia (Bullet's own estimate is its bounding box's), about its local axes.
    const { axial, transverse } = capsuleInertia(mass, RADIUS, SEGMENT);
    const inertia = own.own(mass > 0 ? new A.btVector3(transverse, transverse, axial) : new A.btVector3(0, 0, 0));
    const body = own.own(new A.btRigidBody(own.own(new A.btRigidBodyConstructionInfo(mass, motionState, shape, inertia))));
    body.setFriction(friction);
    body.setRestitution(0);
    body.setActivationState(4);
    // In the sagittal plane, as the free-pelvis humanoid: no sideways motion, no roll or yaw (a
    // capsule on one end point would otherwise yaw, and its ends slide as it turns).
    this.scratch.setValue(0, 1, 1);
    body.setLinearFactor(this.scratch);
    this.scratch.setValue(1, 0, 0);
    body.setAngularFactor(this.scratch);
    this.world.addRigidBody(body);
    own.onRelease(() => this.world.removeRigidBody(body));
    return body;
  }

  setVelocity(body: RigidBody, linear: Vec3, angular: Vec3): void {
    this.scratch.setValue(...linear);
    body.setLinearVelocity(this.scratch);
    this.scratch.setValue(...angular);
    body.setAngularVelocity(this.scratch);
  }

  centre(body: RigidBody): Vec3 {
    const o = body.getWorldTransform().getOrigin();
    return [o.x(), o.y(), o.z()];
  }

  step(): void {
    this.world.stepSimulation(DT, 0);
  }

  release(): void {
    this.owner.release();
  }
}

/** The whole capsule as a foot: its segment ends in its own frame. */
function footOf(
  body: RigidBody,
  ends: readonly [Point, Point] = [
    [0, 0, -SEGMENT / 2],
    [0, 0, SEGMENT / 2],
  ],
): FootShape {
  return { body, ends, radius: RADIUS };
}

let world: CapsuleWorld | undefined;
afterEach(() => {
  world?.release();
  world = undefined;
});

/** One step, then each foot's contact. */
function contactsAfterStep(w: CapsuleWorld, feet: FootShape[]): FootContact[] {
  const reader = new FootContactReader(ammo, w.dispatcher, w.ground, w.normal, feet);
  const out = feet.map(() => emptyFootContact());
  w.step();
  reader.read(out);
  return out;
}

describe('foot contact from the manifolds', () => {
  for (const slope of [0, 10, -20]) {
    it(`reads a capsule resting on the ground as in contact and one lifted 1 cm clear as not (slope ${slope}°)`, () => {
      world = new CapsuleWorld(slope, 0.75);
      const lying = world.capsule(RADIUS, 0, 0.3, [0, 0, 0, 1], 0.75);
      // Bullet keeps manifold points up to 2 cm apart: the lifted one has points, but not within 1 mm.
      const lifted = world.capsule(RADIUS + 0.01, 0, -0.3, [0, 0, 0, 1], 0.75);
      const [down, up] = contactsAfterStep(world, [footOf(lying), footOf(lifted)]);
      expect(down!.inContact).toBe(true);
      // The points lie on the ground, under the capsule.
      expect(down!.points).toBeGreaterThan(0);
      const p = down!.point;
      expect(Math.abs(p[0] * world.normal[0] + p[1] * world.normal[1] + p[2] * world.normal[2])).toBeLessThan(1e-3);
      expect(p[0]).toBeCloseTo(0.3, 3);
      expect(up).toEqual(emptyFootContact());
    });
  }

  it("counts only points on the foot's capsule: a body touching with another part is not a foot contact", () => {
    world = new CapsuleWorld(0, 0.75);
    // Tipped 0.3 rad about X so that only its back end (−Z) touches, that end just on the ground.
    const turn = axisAngle([1, 0, 0], -0.3);
    const back = rotate(turn, [0, 0, -SEGMENT / 2]);
    const body = world.capsule(RADIUS - back[1], -back[2], 0, turn, 0.75);
    const half: [Point, Point][] = [
      [
        [0, 0, -SEGMENT / 2],
        [0, 0, 0],
      ],
      [
        [0, 0, 0],
        [0, 0, SEGMENT / 2],
      ],
    ];
    const [backFoot, frontFoot] = contactsAfterStep(
      world,
      half.map((ends) => footOf(body, ends)),
    );
    expect(backFoot!.inContact).toBe(true);
    expect(frontFoot!.inContact).toBe(false);
  });
});

/** Runs `steps` steps with two capsules given the same motion, feeding a GaitAccumulator with
 *  samples whose feet are the capsules (centre, clearance above the ground, manifold contact). */
function slide(w: CapsuleWorld, feet: RigidBody[], steps: number, linear: Vec3, angular: Vec3) {
  for (const body of feet) w.setVelocity(body, linear, angular);
  const reader = new FootContactReader(
    ammo,
    w.dispatcher,
    w.ground,
    w.normal,
    feet.map((body) => footOf(body)),
  );
  const gait = new GaitAccumulator(REFERENCE, 'manifold');
  const start = w.centre(feet[0]!);
  for (let k = 1; k <= steps; k++) {
    w.step();
    const s = sample({ t: k * DT, leftFoot: w.centre(feet[0]!), rightFoot: w.centre(feet[1]!) });
    const above = (p: Vec3) => p[0] * w.normal[0] + p[1] * w.normal[1] + p[2] * w.normal[2] - RADIUS;
    s.leftFootClearance = above(s.leftFoot);
    s.rightFootClearance = above(s.rightFoot);
    s.leftContact = emptyFootContact();
    s.rightContact = emptyFootContact();
    reader.read([s.leftContact, s.rightContact]);
    expect(s.leftContact.inContact && s.rightContact.inContact).toBe(true);
    gait.add(s);
  }
  const end = w.centre(feet[0]!);
  return { diagnostics: gait.result(), travel: Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]) };
}

describe('contact-point slip', () => {
  it('of a capsule sliding on frictionless ground at 1 m/s for 1 s is 1 m per foot (within 1 %)', () => {
    world = new CapsuleWorld(0, 0);
    const feet = [world.capsule(RADIUS, 0, 0.2, [0, 0, 0, 1], 0), world.capsule(RADIUS, 0, -0.2, [0, 0, 0, 1], 0)];
    const { diagnostics: d, travel } = slide(world, feet, 120, [0, 0, 1], [0, 0, 0]);
    expect(travel).toBeCloseTo(1, 2);
    expect(d.leftContactSlip).toBeGreaterThan(0.99);
    expect(d.leftContactSlip).toBeLessThan(1.01);
    expect(d.rightContactSlip).toBeGreaterThan(0.99);
    expect(d.rightContactSlip).toBeLessThan(1.01);
    expect(d.contactSlip).toBe(d.leftContactSlip! + d.rightContactSlip!);
    // Sliding is what the old measure was for: it agrees.
    expect(d.stanceSlip).toBeCloseTo(2, 1);
  });

  for (const slope of [0, -10]) {
    it(`of a capsule rolling without sliding (ω × r cancelling v) is near 0, where the foot-centre measure reads the rolled distance (slope ${slope}°)`, () => {
      world = new CapsuleWorld(slope, 0.75);
      // Lying across the slope (its axis along X) it rolls like a cylinder down the slope line.
      const across = axisAngle([0, 1, 0], Math.PI / 2);
      const feet = [world.capsule(RADIUS, 0, 0.2, across, 0.75), world.capsule(RADIUS, 0, -0.2, across, 0.75)];
      const speed = 0.5;
      const v = world.forward.map((f) => speed * f) as Vec3;
      // Rolling along +forward: ω about +X of speed / radius makes ω × (−radius · n) = −v.
      const { diagnostics: d, travel } = slide(world, feet, 120, v, [speed / RADIUS, 0, 0]);
      // Gravity along the slope speeds it up or slows it down (a rolling capsule: g sinθ / (1 + I/(m r²))).
      const { axial } = capsuleInertia(MASS, RADIUS, SEGMENT);
      const acceleration = (-GRAVITY * Math.sin((slope * Math.PI) / 180)) / (1 + axial / (MASS * RADIUS ** 2));
      expect(travel).toBeCloseTo(speed + acceleration / 2, 2);
      expect(d.leftContactSlip).toBeLessThan(0.01 * travel);
      expect(d.rightContactSlip).toBeLessThan(0.01 * travel);
      // The foot-centre measure counts the whole roll as slip, both feet.
      expect(d.stanceSlip).toBeGreaterThan(2 * 0.99 * travel * Math.cos((slope * Math.PI) / 180));
    });
  }
});

describe("the humanoid's feet", () => {
  const ZERO = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0 };

  for (const slope of [0, 10, -10]) {
    it(`stand on the ground at the start pose: both in contact, at the foot's lowest point (slope ${slope}°)`, () => {
      const humanoid = new HumanoidWorld(ammo, { ...resolveSettings({ slope }), readContacts: true });
      try {
        const s = humanoid.emptySample();
        for (let k = 0; k < 3; k++) {
          humanoid.applyTorques(ZERO);
          humanoid.step();
        }
        humanoid.sample(s, 0);
        const n = [0, Math.cos((slope * Math.PI) / 180), -Math.sin((slope * Math.PI) / 180)];
        for (const [contact, clearance] of [
          [s.leftContact!, s.leftFootClearance],
          [s.rightContact!, s.rightFootClearance],
        ] as const) {
          expect(contact.inContact).toBe(true);
          // The contact point is as far from the ground as the foot's lowest point (its clearance,
          // computed from the pose alone). On a slope the level foot starts with one end in the
          // ground (1.6 cm at 10°), and the ground pushes it out over the first steps.
          const above = contact.point[0] * n[0]! + contact.point[1] * n[1]! + contact.point[2] * n[2]!;
          expect(Math.abs(above - clearance)).toBeLessThan(1e-3);
          if (slope === 0) expect(Math.abs(above)).toBeLessThan(1e-3);
        }
      } finally {
        humanoid.destroy();
      }
    });
  }

  it('read no contact without a ground, and none in the samples unless asked', () => {
    const floating = new HumanoidWorld(ammo, { ...resolveSettings({}), ground: false, readContacts: true });
    const plain = new HumanoidWorld(ammo, resolveSettings({}));
    try {
      floating.step();
      const s = floating.emptySample();
      floating.sample(s, 0);
      expect(s.leftContact).toEqual(emptyFootContact());
      expect(s.rightContact).toEqual(emptyFootContact());
      plain.step();
      const p = plain.emptySample();
      plain.sample(p, 0);
      expect(p.leftContact).toBeUndefined();
    } finally {
      floating.destroy();
      plain.destroy();
    }
  });

  it("agree with the foot's height over a walker's replay: in contact only within 1 cm of the ground, never above it", () => {
    const walker = presets[0]!;
    const settings = { ...resolveSettings(walker.settings), seconds: 10, contact: 'manifold' as const };
    const { trace } = simulate(ammo, walker.type, walker.genes, settings, { trace: true });
    let inContact = 0;
    for (const s of trace!) {
      for (const [contact, clearance] of [
        [s.leftContact!, s.leftFootClearance],
        [s.rightContact!, s.rightFootClearance],
      ] as const) {
        if (contact.inContact) inContact++;
        if (clearance > 0.01) expect(contact.inContact).toBe(false);
      }
    }
    // Both feet are down for much of a walk, and each lifts for its swing.
    expect(inContact).toBeGreaterThan(0.5 * trace!.length);
    expect(inContact).toBeLessThan(1.9 * trace!.length);
  });

  it("read from the wasm heap the same points as ammo.js's bindings give, step by step over a walk", () => {
    const walker = presets[0]!;
    const settings = { ...resolveSettings(walker.settings), seconds: 3 };
    const humanoid = new HumanoidWorld(ammo, { ...settings, readContacts: true });
    const controller = createWalkerController(walker.type, walker.genes, settings);
    // The world's dispatcher, through the bindings: the reference the heap reads are checked against.
    const { world } = humanoid as unknown as { world: InstanceType<AmmoModule['btDiscreteDynamicsWorld']> };
    const dispatcher = world.getDispatcher();
    const { feet: footSegments } = humanoid as unknown as { feet: { segment: { body: RigidBody } }[] };
    const feet = footSegments.map(({ segment }) => ammo.getPointer(segment.body));
    try {
      let sample = humanoid.emptySample();
      humanoid.sample(sample, 0);
      let points = 0;
      // Steps where a foot lies flat and low, so that every point near it is its capsule's.
      let exactChecks = 0;
      for (let step = 0; step < Math.round(settings.seconds / settings.dt); step++) {
        humanoid.applyTorques(controller.torquesAt(step * settings.dt, sample));
        humanoid.step();
        sample = humanoid.emptySample();
        humanoid.sample(sample, (step + 1) * settings.dt);
        // Each foot's points within the distance, by the bindings (foot or shin capsule alike).
        const near = [0, 0];
        for (let m = 0; m < dispatcher.getNumManifolds(); m++) {
          const manifold = dispatcher.getManifoldByIndexInternal(m);
          const pair = [ammo.getPointer(manifold.getBody0()), ammo.getPointer(manifold.getBody1())];
          const foot = feet.findIndex((f) => pair.includes(f));
          if (foot < 0 || pair.some((b) => feet.includes(b) && b !== feet[foot])) continue;
          for (let p = 0; p < manifold.getNumContacts(); p++) {
            if (manifold.getContactPoint(p).getDistance() <= CONTACT_POINTS.distance) near[foot]!++;
          }
        }
        // The heap reads count a subset (the foot's capsule only), never a point the bindings lack.
        expect(sample.leftContact!.points).toBeLessThanOrEqual(near[0]!);
        expect(sample.rightContact!.points).toBeLessThanOrEqual(near[1]!);
        expect(sample.leftContact!.inContact).toBe(sample.leftContact!.points > 0);
        points += sample.leftContact!.points + sample.rightContact!.points;
        if (near[0]! > 0 && sample.leftFoot[1] < 0.06) {
          expect(sample.leftContact!.points).toBe(near[0]);
          exactChecks++;
        }
        if (near[1]! > 0 && sample.rightFoot[1] < 0.06) {
          expect(sample.rightContact!.points).toBe(near[1]);
          exactChecks++;
        }
      }
      expect(points).toBeGreaterThan(0);
      expect(exactChecks).toBeGreaterThan(10);
    } finally {
      humanoid.destroy();
    }
  });

  it('reading them changes nothing: the same F, modules and physics with or without, in either mode', () => {
    const walker = presets[0]!;
    const settings = { ...resolveSettings(walker.settings), seconds: 3 };
    const height = simulate(ammo, walker.type, walker.genes, settings);
    const traced = simulate(ammo, walker.type, walker.genes, settings, { trace: true });
    const manifold = simulate(ammo, walker.type, walker.genes, { ...settings, contact: 'manifold' });
    const manifoldTraced = simulate(ammo, walker.type, walker.genes, { ...settings, contact: 'manifold' }, { trace: true });
    expect(traced.fitness).toBe(height.fitness);
    expect(traced.diagnostics).toEqual(height.diagnostics);
    expect(manifold.modules).toEqual(height.modules);
    expect(manifold.diagnostics.distance).toBe(height.diagnostics.distance);
    expect(manifold.diagnostics.stanceSlip).toBe(height.diagnostics.stanceSlip);
    expect(manifoldTraced.fitness).toBe(manifold.fitness);
    expect(manifoldTraced.diagnostics).toEqual(manifold.diagnostics);
    expect(gaitFromTrace(manifoldTraced.trace!, manifoldTraced.reference, 'manifold')).toEqual(manifold.diagnostics);
  });

  it('keep the wasm heap and the wrapper caches flat over hundreds of evaluations', () => {
    const settings = settingsForType(6, { seconds: 0.25 });
    const rng = new Random(3);
    // ammo.js keeps one JS wrapper per pointer it has handed out, per class (not in its typings).
    const { getCache } = ammo as unknown as { getCache(type: unknown): Record<string, unknown> };
    const cached = () =>
      Object.keys(getCache(ammo.btPersistentManifold)).length + Object.keys(getCache(ammo.btManifoldPoint)).length;
    const run = () => simulate(ammo, 6, randomGenes(6, rng), settings);
    for (let k = 0; k < 20; k++) run();
    const heap = ammo.HEAP8.length;
    const wrappers = cached();
    for (let k = 0; k < 300; k++) run();
    expect(ammo.HEAP8.length).toBe(heap);
    // Manifolds come from a pool whose addresses the next world reuses: a few new ones at most.
    expect(cached()).toBeLessThan(wrappers + 10);
  });
});
