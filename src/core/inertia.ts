// Mass properties of capsules and of the rigid shin+foot body, computed exactly (uniform density).
// Pure math: no ammo.js, so it is tested on its own.

import { atan2, cos, pow, sin } from './math.ts';

/** Principal moments of a solid capsule, kg·m²: about its long axis and about a transverse axis
 *  through its centre. `segment` is the distance between the hemisphere centres, m. */
export function capsuleInertia(mass: number, radius: number, segment: number): { axial: number; transverse: number } {
  const cylinderVolume = Math.PI * radius * radius * segment;
  const spheresVolume = (4 / 3) * Math.PI * pow(radius, 3);
  const density = mass / (cylinderVolume + spheresVolume);
  const mc = density * cylinderVolume;
  const ms = density * spheresVolume;
  const r2 = radius * radius;
  const axial = (mc * r2) / 2 + (ms * 2 * r2) / 5;
  // Each hemisphere: 2/5·m·r² about its own centre's diameter, shifted by its centroid (3r/8 from the flat face).
  const transverse =
    mc * ((segment * segment) / 12 + r2 / 4) + ms * ((2 * r2) / 5 + (segment * segment) / 4 + (3 * segment * radius) / 8);
  return { axial, transverse };
}

/** A part of a rigid body: position of its centre, inertia tensor about that centre in the parts'
 *  common axes (diagonal: each part is a capsule along Y or Z). The parts lie in the Y–Z plane or
 *  mirrored about it in pairs (x and −x), so that X stays a principal axis. */
export interface BodyPart {
  mass: number;
  /** Centre, m, in a common frame (x, y, z); x absent is 0. */
  x?: number;
  y: number;
  z: number;
  ixx: number;
  iyy: number;
  izz: number;
}

export interface PrincipalFrame {
  mass: number;
  /** Centre of mass in the common frame, m. */
  y: number;
  z: number;
  /** Rotation about X, rad, from the common frame to the principal axes. */
  angle: number;
  /** Principal moments about the body's local X, Y, Z, kg·m². */
  inertia: [number, number, number];
}

/** Combines parts into one body: centre of mass, principal axes (a rotation about X, since the
 *  parts lie in the Y–Z plane or mirror each other about it) and principal moments, by the
 *  parallel-axis theorem. */
export function principalFrame(parts: readonly BodyPart[]): PrincipalFrame {
  let mass = 0;
  let my = 0;
  let mz = 0;
  for (const p of parts) {
    mass += p.mass;
    my += p.mass * p.y;
    mz += p.mass * p.z;
  }
  const cy = my / mass;
  const cz = mz / mass;
  let ixx = 0;
  let iyy = 0;
  let izz = 0;
  let iyz = 0;
  for (const p of parts) {
    const dy = p.y - cy;
    const dz = p.z - cz;
    ixx += p.ixx + p.mass * (dy * dy + dz * dz);
    // A part off the plane adds m·x² about Y and Z; written so that x = 0 leaves the sums' bits as they were.
    const dx2 = p.x === undefined ? 0 : p.x * p.x;
    iyy += p.iyy + p.mass * (dx2 === 0 ? dz * dz : dz * dz + dx2);
    izz += p.izz + p.mass * (dx2 === 0 ? dy * dy : dy * dy + dx2);
    iyz -= p.mass * dy * dz;
  }
  // Eigenvectors of the Y–Z block [[iyy, iyz], [iyz, izz]]: local Y = (cos a, sin a).
  const angle = 0.5 * atan2(2 * iyz, iyy - izz);
  const c = cos(angle);
  const s = sin(angle);
  const localY = c * c * iyy + 2 * c * s * iyz + s * s * izz;
  const localZ = s * s * iyy - 2 * c * s * iyz + c * c * izz;
  return { mass, y: cy, z: cz, angle, inertia: [ixx, localY, localZ] };
}
