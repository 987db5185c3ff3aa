// A rigid body's state read straight from the wasm heap, without a call into ammo.js per number.
// Each read through ammo.js's bindings crosses into wasm and looks up a wrapper object; the
// evaluator made about 80 of them per step for 9 in a bare loop (docs/speed.md "State read from the heap"). The numbers are
// the same float32s either way: origins and velocities are copied, and the rotation is computed
// as Bullet's btMatrix3x3::getRotation computes it, in float32, step for step (tested bit for bit).
import type { AmmoModule } from './ammo.ts';
import type { Quat } from './rotation.ts';

type RigidBody = InstanceType<AmmoModule['btRigidBody']>;

/** Where a body's state lives in HEAPF32 (float indices). */
export interface BodyStateView {
  /** btTransform: the basis's three rows of 4 floats, then the origin. */
  readonly transform: number;
  readonly linearVelocity: number;
  readonly angularVelocity: number;
}

const FLOAT_BYTES = 4;
/** btTransform's origin follows its 3×4-float basis. */
const ORIGIN_OFFSET = 12;

/** The body's state in the heap. Its members do not move while the body lives; the layout is
 *  checked against the bindings once. */
export function bodyStateView(ammo: AmmoModule, body: RigidBody): BodyStateView {
  const transform = body.getWorldTransform();
  const at = ammo.getPointer(transform);
  if (ammo.getPointer(transform.getOrigin()) !== at + ORIGIN_OFFSET * FLOAT_BYTES) {
    throw new Error('ammo.js btTransform layout is not basis then origin: cannot read body state from the heap');
  }
  return {
    transform: at / FLOAT_BYTES,
    linearVelocity: ammo.getPointer(body.getLinearVelocity()) / FLOAT_BYTES,
    angularVelocity: ammo.getPointer(body.getAngularVelocity()) / FLOAT_BYTES,
  };
}

/** The body's origin component (0 x, 1 y, 2 z), m. */
export function originOf(heap: Float32Array, view: BodyStateView, axis: 0 | 1 | 2): number {
  return heap[view.transform + ORIGIN_OFFSET + axis]!;
}

const f = Math.fround;

/** The basis as a quaternion [x, y, z, w] into `out`: Bullet's btMatrix3x3::getRotation in float32
 *  (btTransform::getRotation), so the result equals what the bindings return, bit for bit. */
export function rotationOf(heap: Float32Array, view: BodyStateView, out: Quat): Quat {
  const b = view.transform;
  // m[r][c] is heap[b + 4r + c].
  const m00 = heap[b]!;
  const m11 = heap[b + 5]!;
  const m22 = heap[b + 10]!;
  const trace = f(f(m00 + m11) + m22);
  if (trace > 0) {
    let s = f(Math.sqrt(f(trace + 1)));
    out[3] = f(s * 0.5);
    s = f(0.5 / s);
    out[0] = f(f(heap[b + 9]! - heap[b + 6]!) * s);
    out[1] = f(f(heap[b + 2]! - heap[b + 8]!) * s);
    out[2] = f(f(heap[b + 4]! - heap[b + 1]!) * s);
    return out;
  }
  const i = m00 < m11 ? (m11 < m22 ? 2 : 1) : m00 < m22 ? 2 : 0;
  const j = (i + 1) % 3;
  const k = (i + 2) % 3;
  // No closure here: this runs for every body every step.
  const ri = b + 4 * i;
  const rj = b + 4 * j;
  const rk = b + 4 * k;
  let s = f(Math.sqrt(f(f(f(heap[ri + i]! - heap[rj + j]!) - heap[rk + k]!) + 1)));
  out[i] = f(s * 0.5);
  s = f(0.5 / s);
  out[3] = f(f(heap[rk + j]! - heap[rj + k]!) * s);
  out[j] = f(f(heap[rj + i]! + heap[ri + j]!) * s);
  out[k] = f(f(heap[rk + i]! + heap[ri + k]!) * s);
  return out;
}

/** Where a body's torque accumulator and angular factor live in HEAPF32 (float indices). */
export interface BodyTorqueView {
  /** btRigidBody::m_totalTorque: the torques applied since the last step. */
  readonly totalTorque: number;
  readonly angularFactor: number;
}

/** m_totalTorque comes five btVector3s (4 floats each) after m_linearFactor: m_linearFactor,
 *  m_gravity, m_gravity_acceleration, m_invInertiaLocal, m_totalForce. */
const TOTAL_TORQUE_AFTER_LINEAR_FACTOR = 5 * 4;
/** A probe torque that a float32 holds exactly. */
const PROBE_TORQUE = 12345.5;

/** The body's torque accumulator in the heap, found from the linear factor's address and checked
 *  by a probe torque through the bindings, then cleared. Call it on a new body: no force applied
 *  yet, its angular factor still Bullet's default of 1. */
export function bodyTorqueView(ammo: AmmoModule, body: RigidBody, probe: InstanceType<AmmoModule['btVector3']>): BodyTorqueView {
  const view = {
    totalTorque: ammo.getPointer(body.getLinearFactor()) / FLOAT_BYTES + TOTAL_TORQUE_AFTER_LINEAR_FACTOR,
    angularFactor: ammo.getPointer(body.getAngularFactor()) / FLOAT_BYTES,
  };
  probe.setValue(PROBE_TORQUE, 0, 0);
  body.applyTorque(probe);
  const heap = ammo.HEAPF32;
  const found = heap[view.totalTorque];
  body.clearForces();
  if (heap[view.angularFactor] !== 1 || found !== PROBE_TORQUE || heap[view.totalTorque] !== 0) {
    throw new Error('ammo.js btRigidBody layout is not as expected: cannot apply torques through the heap');
  }
  return view;
}

/** What body.applyTorque((torque, 0, 0)) does, bit for bit, without the calls into wasm:
 *  m_totalTorque += torque · m_angularFactor, each number a float32 (the heap rounds the sum; the
 *  product is rounded first, as Bullet rounds it). Y and Z add +0 to +0 and stay as they are. */
export function addTorqueX(heap: Float32Array, view: BodyTorqueView, torque: number): void {
  heap[view.totalTorque] = heap[view.totalTorque]! + f(f(torque) * heap[view.angularFactor]!);
}

/** What body.applyTorque((x, y, z)) does, bit for bit, without the calls into wasm (as addTorqueX
 *  for each component). */
export function addTorqueVector(heap: Float32Array, view: BodyTorqueView, x: number, y: number, z: number): void {
  const t = view.totalTorque;
  const a = view.angularFactor;
  heap[t] = heap[t]! + f(f(x) * heap[a]!);
  heap[t + 1] = heap[t + 1]! + f(f(y) * heap[a + 1]!);
  heap[t + 2] = heap[t + 2]! + f(f(z) * heap[a + 2]!);
}
