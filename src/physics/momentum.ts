// The humanoid's momenta in the sagittal plane, for tests of conservation laws (and the race's
// momentum readout): its centre of mass, linear momentum along Z, angular momentum about the pitch
// axis, and a rigid spin to start one from.
import { PITCH_AXIS } from '../core/body.ts';
import type { AmmoModule } from './ammo.ts';
import type { Segment } from './body-builder.ts';
import { hypot3 } from '../core/math.ts';
import { rotate, type Point, type Quat } from './rotation.ts';

type Vector = InstanceType<AmmoModule['btVector3']>;

/** The centre of mass in the sagittal plane, m, and its velocity, m/s. */
export function centreOfMass(segments: readonly Segment[]): { y: number; z: number; vy: number; vz: number } {
  let mass = 0;
  const c = { y: 0, z: 0, vy: 0, vz: 0 };
  for (const segment of segments) {
    const o = segment.body.getWorldTransform().getOrigin();
    const v = segment.body.getLinearVelocity();
    mass += segment.mass;
    c.y += segment.mass * o.y();
    c.z += segment.mass * o.z();
    c.vy += segment.mass * v.y();
    c.vz += segment.mass * v.z();
  }
  return { y: c.y / mass, z: c.z / mass, vy: c.vy / mass, vz: c.vz / mass };
}

export function totalMass(segments: readonly Segment[]): number {
  return segments.reduce((total, s) => total + s.mass, 0);
}

/** Total angular momentum about the pitch axis (+ forward, as the joint angles) through the
 *  centre of mass, kg·m²/s: each body's spin plus its orbit, Σ I·ω + m·(r − c) × v. */
export function pitchAngularMomentum(segments: readonly Segment[]): number {
  const { y: cy, z: cz, vy, vz } = centreOfMass(segments);
  let momentum = 0;
  for (const { body, mass, pitchInertia } of segments) {
    const o = body.getWorldTransform().getOrigin();
    const v = body.getLinearVelocity();
    // About +X: (r × v)_x = r_y v_z − r_z v_y, relative to the centre of mass and its velocity.
    momentum += pitchInertia * body.getAngularVelocity().x() + mass * ((o.y() - cy) * (v.z() - vz) - (o.z() - cz) * (v.y() - vy));
  }
  // The pitch axis is −X.
  return PITCH_AXIS[0] * momentum;
}

/** Total linear momentum along Z (forward), kg·m/s. */
export function linearMomentumZ(segments: readonly Segment[]): number {
  return centreOfMass(segments).vz * totalMass(segments);
}

/** Sets the whole body turning rigidly in pitch at `rate` rad/s (+ forward) about its centre of mass. */
export function setRigidPitchRate(segments: readonly Segment[], rate: number, scratch: Vector): void {
  const { y: cy, z: cz } = centreOfMass(segments);
  // ω about +X is −rate; v = ω × (r − c) = (0, −ω_x (z − c_z), ω_x (y − c_y)).
  const wx = PITCH_AXIS[0] * rate;
  for (const { body } of segments) {
    const o = body.getWorldTransform().getOrigin();
    scratch.setValue(wx, 0, 0);
    body.setAngularVelocity(scratch);
    scratch.setValue(0, -wx * (o.z() - cz), wx * (o.y() - cy));
    body.setLinearVelocity(scratch);
  }
}

/** The whole body's linear momentum, kg·m/s, and its angular momentum about its centre of mass,
 *  kg·m²/s, in 3D: Σ m·v and Σ R·I·Rᵀ·ω + m·(r − c) × (v − v_c), each body's inertia its principal
 *  moments in its own axes (for tests of conservation laws in 3D); and the scale of the latter,
 *  Σ |each body's own part of it|. */
export function momenta(segments: readonly Segment[]): { linear: Point; angular: Point; angularScale: number } {
  let mass = 0;
  const c: Point = [0, 0, 0];
  const linear: Point = [0, 0, 0];
  const read = segments.map(({ body, mass: m }) => {
    const t = body.getWorldTransform();
    const o = t.getOrigin();
    const r = t.getRotation();
    const v = body.getLinearVelocity();
    const w = body.getAngularVelocity();
    return {
      m,
      r: [o.x(), o.y(), o.z()] as Point,
      q: [r.x(), r.y(), r.z(), r.w()] as Quat,
      v: [v.x(), v.y(), v.z()] as Point,
      w: [w.x(), w.y(), w.z()] as Point,
    };
  });
  for (const { m, r, v } of read) {
    mass += m;
    for (let i = 0; i < 3; i++) {
      c[i] = c[i]! + m * r[i]!;
      linear[i] = linear[i]! + m * v[i]!;
    }
  }
  const centre = c.map((x) => x / mass) as Point;
  const velocity = linear.map((x) => x / mass) as Point;
  const angular: Point = [0, 0, 0];
  let angularScale = 0;
  segments.forEach((segment, k) => {
    const { m, r, q, v, w } = read[k]!;
    // Spin: ω into the body's axes, times its principal moments, back to the world.
    const local = rotate([-q[0], -q[1], -q[2], q[3]], w);
    const spin = rotate(q, [segment.inertia[0] * local[0], segment.inertia[1] * local[1], segment.inertia[2] * local[2]]);
    const d = [r[0] - centre[0], r[1] - centre[1], r[2] - centre[2]];
    const u = [v[0] - velocity[0], v[1] - velocity[1], v[2] - velocity[2]];
    const own = [
      spin[0] + m * (d[1]! * u[2]! - d[2]! * u[1]!),
      spin[1] + m * (d[2]! * u[0]! - d[0]! * u[2]!),
      spin[2] + m * (d[0]! * u[1]! - d[1]! * u[0]!),
    ] as const;
    for (let i = 0; i < 3; i++) angular[i] = angular[i]! + own[i]!;
    angularScale += hypot3(own[0], own[1], own[2]);
  });
  return { linear, angular, angularScale };
}
