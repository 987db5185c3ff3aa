// The inertia a joint's torque turns, read from a body description at its start pose: what a stable
// PD (docs/MODEL.md §8.1) divides by. Pitch only (about the X axis), which is what planar hinges turn.
import { segmentNamed, type BodyDescription, type SegmentDescription } from './body.ts';
import { capsuleInertia } from './inertia.ts';
import type { Vec3 } from './types.ts';

interface PitchMass {
  mass: number;
  /** Centre of mass (world, start pose), m. */
  centre: Vec3;
  /** Moment of inertia about the X axis through the centre, kg·m². */
  inertia: number;
}

function segmentPitchMass(segment: SegmentDescription): PitchMass {
  let mass = 0;
  let y = 0;
  let z = 0;
  for (const part of segment.parts) {
    mass += part.mass;
    y += part.mass * (segment.origin[1] + part.offset[1]);
    z += part.mass * (segment.origin[2] + part.offset[2]);
  }
  const centre: Vec3 = [segment.origin[0], y / mass, z / mass];
  if (segment.inertia) return { mass, centre, inertia: segment.inertia[0] };
  let inertia = 0;
  for (const part of segment.parts) {
    const { shape } = part;
    // A capsule along Y or Z turns about X transversely.
    const own =
      shape.kind === 'sphere'
        ? (2 / 5) * part.mass * shape.radius ** 2
        : capsuleInertia(part.mass, shape.radius, shape.length).transverse;
    const dy = segment.origin[1] + part.offset[1] - centre[1];
    const dz = segment.origin[2] + part.offset[2] - centre[2];
    inertia += own + part.mass * (dy * dy + dz * dz);
  }
  return { mass, centre, inertia };
}

/** A segment's moment of inertia in pitch about `point` (world, start pose), kg·m². */
export function pitchInertiaAbout(body: BodyDescription, segmentName: string, point: Vec3): number {
  const { mass, centre, inertia } = segmentPitchMass(segmentNamed(body, segmentName));
  const dy = centre[1] - point[1];
  const dz = centre[2] - point[2];
  return inertia + mass * (dy * dy + dz * dz);
}

/** The joint's centre in the world at the start pose, m. */
export function jointCentre(body: BodyDescription, jointName: string): Vec3 {
  const joint = body.joints.find((j) => j.name === jointName);
  if (!joint) throw new Error(`body '${body.name}': no joint named '${jointName}'`);
  const origin = segmentNamed(body, joint.child).origin;
  return [origin[0] + joint.anchor[0], origin[1] + joint.anchor[1], origin[2] + joint.anchor[2]];
}

/** The inertia in pitch a joint turns, kg·m², about its centre in the start pose, each side taken
 *  as one rigid body: `child` — the child and everything hung below it (what a swinging leg's joint
 *  turns); `parent` — the rest of the body (what it turns when the child is planted, as a stance
 *  foot is). */
export interface JointLoad {
  child: number;
  parent: number;
}

/** Each joint's load (JointLoad), by joint name. */
export function jointPitchLoads(body: BodyDescription): Record<string, JointLoad> {
  const below = (segment: string): string[] =>
    body.joints.filter((j) => j.parent === segment).flatMap((j) => [j.child, ...below(j.child)]);
  const loads: Record<string, JointLoad> = {};
  for (const joint of body.joints) {
    const centre = jointCentre(body, joint.name);
    const childSide = new Set([joint.child, ...below(joint.child)]);
    const load = { child: 0, parent: 0 };
    for (const segment of body.segments) {
      const inertia = pitchInertiaAbout(body, segment.name, centre);
      if (childSide.has(segment.name)) load.child += inertia;
      else load.parent += inertia;
    }
    loads[joint.name] = load;
  }
  return loads;
}
