// A minimal Bullet world for the verification experiments (thesis §2.1.2): a static ground plane
// at y = 0 and free rigid bodies. Every ammo object it creates is owned and freed by `release()`.
import type { AmmoModule } from '../physics/ammo.ts';
import type { Vec3 } from '../core/types.ts';
import { AmmoOwner } from '../physics/ammo-owner.ts';

type Ammo = AmmoModule;
type RigidBody = InstanceType<Ammo['btRigidBody']>;
type CollisionShape = InstanceType<Ammo['btCollisionShape']>;

/** Bullet's activation state that keeps a body awake forever (DISABLE_DEACTIVATION). */
const DISABLE_DEACTIVATION = 4;

export interface BodyOptions {
  /** kg; 0 makes a static body. */
  mass: number;
  /** Centre of mass, m. */
  position: Vec3;
  /** Bullet multiplies this with the other body's friction (the ground carries 1). */
  friction: number;
  /** Bullet multiplies this with the other body's restitution (the ground carries 1). */
  restitution: number;
}

export class VerificationWorld {
  readonly world: InstanceType<Ammo['btDiscreteDynamicsWorld']>;
  private readonly dispatcher: InstanceType<Ammo['btCollisionDispatcher']>;
  private readonly owner: AmmoOwner;
  /** Reused for every vector argument: a new btVector3 per call would leak. */
  private readonly scratch: InstanceType<Ammo['btVector3']>;

  /** @param gravity downward acceleration, m/s² (0 for the sphere experiment). */
  constructor(
    private readonly ammo: Ammo,
    gravity: number,
  ) {
    this.owner = new AmmoOwner(ammo);
    const own = this.owner;
    const configuration = own.own(new ammo.btDefaultCollisionConfiguration());
    this.dispatcher = own.own(new ammo.btCollisionDispatcher(configuration));
    const broadphase = own.own(new ammo.btDbvtBroadphase());
    const solver = own.own(new ammo.btSequentialImpulseConstraintSolver());
    this.world = own.own(new ammo.btDiscreteDynamicsWorld(this.dispatcher, broadphase, solver, configuration));
    this.scratch = own.own(new ammo.btVector3(0, -gravity, 0));
    this.world.setGravity(this.scratch);
  }

  /** The ground: a static plane y = 0 with normal +Y. */
  addGroundPlane(friction: number, restitution: number): RigidBody {
    this.scratch.setValue(0, 1, 0);
    const shape = this.owner.own(new this.ammo.btStaticPlaneShape(this.scratch, 0));
    return this.addBody(shape, { mass: 0, position: [0, 0, 0], friction, restitution });
  }

  /** A box of the given half extents, m. */
  createBoxShape(halfExtents: Vec3): CollisionShape {
    this.scratch.setValue(...halfExtents);
    return this.owner.own(new this.ammo.btBoxShape(this.scratch));
  }

  /** A sphere of the given radius, m. */
  createSphereShape(radius: number): CollisionShape {
    return this.owner.own(new this.ammo.btSphereShape(radius));
  }

  /** Adds a rigid body that never sleeps; it leaves the world before it is freed. */
  addBody(shape: CollisionShape, options: BodyOptions): RigidBody {
    const ammo = this.ammo;
    const own = this.owner;
    const transform = own.own(new ammo.btTransform());
    transform.setIdentity();
    this.scratch.setValue(...options.position);
    transform.setOrigin(this.scratch);
    const motionState = own.own(new ammo.btDefaultMotionState(transform));
    const inertia = own.own(new ammo.btVector3(0, 0, 0));
    if (options.mass > 0) shape.calculateLocalInertia(options.mass, inertia);
    const info = own.own(new ammo.btRigidBodyConstructionInfo(options.mass, motionState, shape, inertia));
    const body = own.own(new ammo.btRigidBody(info));
    body.setFriction(options.friction);
    body.setRestitution(options.restitution);
    body.setActivationState(DISABLE_DEACTIVATION);
    this.world.addRigidBody(body);
    own.onRelease(() => this.world.removeRigidBody(body));
    return body;
  }

  setLinearVelocity(body: RigidBody, velocity: Vec3): void {
    this.scratch.setValue(...velocity);
    body.setLinearVelocity(this.scratch);
  }

  /**
   * One physics step of exactly `timeStep` seconds. `stepSimulation(dt)` with its default
   * arguments would step by a fixed 1/60 s instead (docs/MODEL.md §11); maxSubSteps = 0 steps by dt.
   */
  step(timeStep: number): void {
    this.world.stepSimulation(timeStep, 0);
  }

  /** Centre of mass, m. */
  position(body: RigidBody): Vec3 {
    const origin = body.getWorldTransform().getOrigin();
    return [origin.x(), origin.y(), origin.z()];
  }

  /** Linear velocity, m/s. */
  velocity(body: RigidBody): Vec3 {
    const velocity = body.getLinearVelocity();
    return [velocity.x(), velocity.y(), velocity.z()];
  }

  /**
   * Smallest signed distance, m, over the contact points Bullet holds (positive: a gap, negative:
   * penetration), or undefined when there is none. Bullet keeps points up to its contact breaking
   * threshold, so a point can exist while the bodies are still apart.
   */
  closestContactDistance(): number | undefined {
    let closest: number | undefined;
    const manifolds = this.dispatcher.getNumManifolds();
    for (let m = 0; m < manifolds; m++) {
      const manifold = this.dispatcher.getManifoldByIndexInternal(m);
      const contacts = manifold.getNumContacts();
      for (let c = 0; c < contacts; c++) {
        const distance = manifold.getContactPoint(c).getDistance();
        if (closest === undefined || distance < closest) closest = distance;
      }
    }
    return closest;
  }

  /** Frees every ammo object of this world. */
  release(): void {
    this.owner.release();
  }
}
