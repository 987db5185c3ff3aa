// Several humanoids in one world (the thesis's future work, §8: "several humanoids colliding and
// interacting"): each walker keeps its own controller and model options (knee, limits, pelvis,
// torques, pushes) and its bodies collide with every other humanoid's and with the ground. One
// world has one step, one solver and one ground, so the race takes the smallest Δt of its walkers,
// the most solver iterations, and level ground (`RaceWorld.notes` says what it changed).
import { bodyOf, ownBody } from '../core/individual-types.ts';
import { GRAVITY, CONTACT } from '../core/constants.ts';
import { createWalkerController, type WalkerController } from '../core/genome.ts';
import type { ContactForceMode, SimulationSettings } from '../core/settings.ts';
import type { IndividualType, TraceSample } from '../core/types.ts';
import type { BodyDescription } from '../core/body.ts';
import type { AmmoModule } from './ammo.ts';
import { AmmoOwner } from './ammo-owner.ts';
import { POSE_STRIDE } from './body-layout.ts';
import { createWorld, HumanoidWorld } from './humanoid.ts';
import type { Point } from './rotation.ts';

type Ammo = AmmoModule;

export interface RaceEntrant {
  name: string;
  type: IndividualType;
  genes: readonly number[];
  settings: SimulationSettings;
  /** Its body; the thesis's humanoid of its settings when absent. */
  body?: BodyDescription;
}

/** "lanes": side by side, LANE_WIDTH apart in X; "one-lane": in a column along the walk, ONE_LANE_GAP
 *  apart in Z, the first at the front, so a faster walker behind runs into a slower one. */
export type LaneMode = 'lanes' | 'one-lane';

export interface RaceOptions {
  lanes: LaneMode;
  /** Whether the humanoids collide with each other (each always collides with the ground and itself). */
  collide: boolean;
}

/** Lane spacing in X, m (chosen: four times the hips' width, so walkers that sway do not touch). */
export const LANE_WIDTH = 0.8;
/** Start spacing in one lane, m (chosen: twice a foot's length between pelvis centres, so the feet start apart). */
export const ONE_LANE_GAP = 0.4;
/** Most walkers in one race: each humanoid has a collision group bit of its own (Bullet's groups are
 *  16-bit; bit 0 is the ground's). */
export const MAX_RACERS = 8;
const GROUND_GROUP = 1;
const ALL_GROUPS = 0xffff;

interface Runner {
  entrant: RaceEntrant;
  /** The body it walks (the thesis's humanoid of its settings, or its type's or entrant's own). */
  body: BodyDescription;
  world: HumanoidWorld;
  /** Its bodies' poses, filled by bodyPoses(). */
  frame: Float64Array;
  controller: WalkerController;
  sample: TraceSample;
}

/** One world with several humanoids. Create, step, read, then `destroy()`: it owns every ammo object. */
export class RaceWorld {
  /** The race's step, s, solver iterations, and what differs from a walker's own settings. */
  readonly dt: number;
  readonly solverIterations: number;
  readonly notes: string[] = [];
  private readonly owner: AmmoOwner;
  private readonly world: InstanceType<Ammo['btDiscreteDynamicsWorld']>;
  private readonly dispatcher: InstanceType<Ammo['btDispatcher']>;
  private readonly runners: Runner[] = [];
  private steps = 0;
  private contactTotal = 0;
  private touchingNow = 0;
  private destroyed = false;

  constructor(
    ammo: Ammo,
    entrants: readonly RaceEntrant[],
    readonly options: RaceOptions,
  ) {
    if (entrants.length === 0 || entrants.length > MAX_RACERS)
      throw new RangeError(`a race takes 1 to ${MAX_RACERS} walkers, got ${entrants.length}`);
    const A = ammo;
    this.dt = Math.min(...entrants.map((e) => e.settings.dt));
    this.solverIterations = Math.max(...entrants.map((e) => e.settings.solverIterations));
    for (const e of entrants) {
      if (e.settings.dt !== this.dt)
        this.notes.push(`${e.name} steps at 1/${Math.round(1 / this.dt)} s here (its own: 1/${Math.round(1 / e.settings.dt)} s)`);
      if (e.settings.slope !== 0) this.notes.push(`${e.name} walks on level ground here (its own: ${e.settings.slope}°)`);
    }
    // One ground: only touching points push if any walker was made so (no force without contact).
    const forces = entrants.some((e) => e.settings.contactForces === 'touching') ? 'touching' : 'bullet';
    // One note for all it changes (a race of type 8 with the gallery's others would repeat it for each).
    const other = entrants.filter((e) => e.settings.contactForces !== forces);
    if (other.length === 1) this.notes.push(`${other[0]!.name} meets a ground that pushes only where it touches here`);
    else if (other.length > 1) this.notes.push(`${other.length} walkers meet a ground that pushes only where it touches here`);
    // A humanoid's own world, shared.
    const owner = new AmmoOwner(ammo);
    this.owner = owner;
    const world = createWorld(A, owner);
    this.world = world;
    this.dispatcher = world.getDispatcher();
    const scratch = owner.own(new A.btVector3(0, -GRAVITY, 0));
    world.setGravity(scratch);
    world.getSolverInfo().set_m_numIterations(this.solverIterations);
    scratch.setValue(0, 1, 0);
    this.addGround(A, owner.own(new A.btStaticPlaneShape(scratch, 0)), forces);

    entrants.forEach((entrant, i) => {
      const group = 1 << (i + 1);
      const settings: SimulationSettings = {
        ...entrant.settings,
        dt: this.dt,
        solverIterations: this.solverIterations,
        slope: 0,
      };
      const body = entrant.body ?? ownBody(entrant.type);
      const humanoid = new HumanoidWorld(ammo, body ? { ...settings, body } : settings, {
        world,
        offset: startOffset(i, entrants.length, options.lanes),
        tag: i + 1,
        group,
        mask: options.collide ? ALL_GROUPS : GROUND_GROUP | group,
      });
      const sample = humanoid.emptySample();
      humanoid.sample(sample, 0);
      this.runners.push({
        entrant,
        body: body ?? bodyOf(entrant.type, settings),
        world: humanoid,
        frame: new Float64Array(humanoid.bodyCount * POSE_STRIDE),
        controller: createWalkerController(entrant.type, entrant.genes, settings),
        sample,
      });
    });
  }

  /** Walkers in the race. */
  get size(): number {
    return this.runners.length;
  }

  /** Simulated time, s. */
  get time(): number {
    return this.steps * this.dt;
  }

  /** Contact points between bodies of different humanoids, summed over every (sub)step so far. */
  get contactsBetweenHumanoids(): number {
    return this.contactTotal;
  }

  /** Contact points between bodies of different humanoids after the last (sub)step. */
  get touching(): number {
    return this.touchingNow;
  }

  /** Walker i's name, as entered. */
  entrantName(i: number): string {
    return this.runners[i]!.entrant.name;
  }

  /** Walker i's state at the end of the last step (the sample its controller reads). */
  sampleOf(i: number): Readonly<TraceSample> {
    return this.runners[i]!.sample;
  }

  /** Walker i's reference (its start heights and position). */
  referenceOf(i: number): HumanoidWorld['reference'] {
    return this.runners[i]!.world.reference;
  }

  /** One step of dt for every walker: each controller's torques from its own last sample, then the
   *  world stepped once per substep (as many as the walker that wants most), as simulate() steps one. */
  step(): void {
    const t = this.steps * this.dt;
    const torques = this.runners.map((r) => {
      const tq = r.controller.torquesAt(t, r.sample);
      r.world.applyTorques(tq);
      return tq;
    });
    let substeps = 1;
    for (const r of this.runners) substeps = Math.max(substeps, r.world.substepsWanted());
    const subDt = this.dt / substeps;
    for (let k = 0; k < substeps; k++) {
      for (const r of this.runners) r.world.beforeSubstep(k, subDt);
      this.world.stepSimulation(subDt, 0);
      for (const r of this.runners) r.world.afterSubstep(k, substeps, subDt);
      this.countContacts();
    }
    this.steps++;
    this.runners.forEach((r, i) => {
      r.world.sample(r.sample, this.steps * this.dt);
      Object.assign(r.sample.torques, torques[i]);
    });
  }

  /** Walker i's body: what its poses are frames of. */
  bodyOf(i: number): BodyDescription {
    return this.runners[i]!.body;
  }

  /** Where walker i's poses start in what bodyPoses() writes: the floats of the walkers before it
   *  (each its bodies × POSE_STRIDE). */
  poseOffset(i: number): number {
    let at = 0;
    for (let k = 0; k < i; k++) at += this.runners[k]!.frame.length;
    return at;
  }

  /** Floats bodyPoses() writes: every walker's bodies × POSE_STRIDE. */
  get poseFloats(): number {
    return this.poseOffset(this.runners.length);
  }

  /** Every walker's body poses, walker after walker (its bodyCount × POSE_STRIDE floats each:
   *  POSE_BODIES for the thesis's humanoid, 7 bodies for the person's). */
  bodyPoses(out: Float64Array | Float32Array): void {
    let at = 0;
    for (const r of this.runners) {
      r.world.bodyPoses(r.frame);
      out.set(r.frame, at);
      at += r.frame.length;
    }
  }

  /** Walker i's linear momentum along Z (forward), kg·m/s. */
  momentumZ(i: number): number {
    return this.runners[i]!.world.linearMomentumZ();
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    for (const r of this.runners) r.world.destroy();
    this.owner.release();
  }

  /** Reads the dispatcher's manifolds: contact points (distance ≤ 0) between two humanoids' bodies. */
  private countContacts(): void {
    // Without collisions between humanoids their masks leave no such manifold: nothing to read.
    if (!this.options.collide) return;
    let touching = 0;
    const manifolds = this.dispatcher.getNumManifolds();
    for (let m = 0; m < manifolds; m++) {
      const manifold = this.dispatcher.getManifoldByIndexInternal(m);
      const a = manifold.getBody0().getUserIndex();
      const b = manifold.getBody1().getUserIndex();
      if (a === 0 || b === 0 || a === b) continue;
      for (let p = 0; p < manifold.getNumContacts(); p++) if (manifold.getContactPoint(p).getDistance() <= 0) touching++;
    }
    this.touchingNow = touching;
    this.contactTotal += touching;
  }

  private addGround(A: Ammo, shape: InstanceType<Ammo['btCollisionShape']>, forces: ContactForceMode): void {
    const owner = this.owner;
    const transform = owner.own(new A.btTransform());
    transform.setIdentity();
    const motionState = owner.own(new A.btDefaultMotionState(transform));
    const inertia = owner.own(new A.btVector3(0, 0, 0));
    const info = owner.own(new A.btRigidBodyConstructionInfo(0, motionState, shape, inertia));
    const body = owner.own(new A.btRigidBody(info));
    body.setFriction(CONTACT.groundFriction);
    body.setRestitution(CONTACT.restitution);
    body.setUserIndex(0);
    if (forces === 'touching') body.setContactProcessingThreshold(0);
    this.world.addRigidBody(body, GROUND_GROUP, ALL_GROUPS);
    owner.onRelease(() => this.world.removeRigidBody(body));
  }
}

/** Where walker i of n starts, relative to the usual start: lanes centred on X = 0, or a column. */
export function startOffset(i: number, n: number, lanes: LaneMode): Point {
  return lanes === 'lanes' ? [(i - (n - 1) / 2) * LANE_WIDTH, 0, 0] : [0, 0, -i * ONE_LANE_GAP];
}
