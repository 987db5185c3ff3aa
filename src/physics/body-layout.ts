// Where a body description's rigid bodies and shapes sit (docs/MODEL.md §2.4): each segment's mass,
// principal moments, start position and rotation, and its parts' shapes in its own frame (a compound
// at the parts' common centre of mass, turned to their principal axes). Pure math: the physics
// builds from it and the page draws from it, so both agree exactly.
import type { BodyDescription, PartDescription, SegmentDescription } from '../core/body.ts';
import { segmentNamed } from '../core/body.ts';
import { thesisHumanoid } from '../core/bodies.ts';
import type { Vec3 } from '../core/types.ts';
import { capsuleInertia, principalFrame, type BodyPart } from '../core/inertia.ts';
import { IDENTITY, axisAngle, rotate, type Point, type Quat } from './rotation.ts';

/** Floats per body per pose frame: position x, y, z and rotation x, y, z, w. */
export const POSE_STRIDE = 7;

/** A shape in its body's frame: a capsule along local Y or Z, or a sphere. */
export interface ShapePlacement {
  kind: 'sphere' | 'capsuleY' | 'capsuleZ';
  radius: number;
  /** Distance between the capsule's hemisphere centres, m (0 for a sphere). */
  segment: number;
  /** Centre in the body frame, m. */
  offset: Point;
  /** Rotation in the body frame [x, y, z, w]. */
  rotation: Quat;
}

export interface SegmentLayout {
  description: SegmentDescription;
  name: string;
  mass: number;
  /** Principal moments about the centre of mass, in the body's axes, kg·m². */
  inertia: Vec3;
  /** The body (its centre of mass) at the start pose, m, and its rotation. */
  position: Point;
  rotation: Quat;
  /** Each part's shape in the body frame, in the parts' order. */
  shapes: ShapePlacement[];
  /** The centre of mass from the segment's origin, in world axes at the start pose, m. */
  centre: Point;
}

export interface FootLayout {
  /** Index of the foot's segment in the layout (and the pose frame). */
  segment: number;
  /** The foot capsule's end-sphere centres (back, front) in the body frame, m, and its radius. */
  ends: [Point, Point];
  radius: number;
  /** The foot capsule's centre in the body frame, m. */
  centre: Point;
  /** A foot of two capsules side by side (FootDescription.twin): the other's ends, as `ends`. */
  twinEnds?: [Point, Point];
}

export interface BodyLayout {
  description: BodyDescription;
  /** In the description's order: the build order and the pose frame's. */
  segments: SegmentLayout[];
  feet: [FootLayout, FootLayout];
}

function partInertia(part: PartDescription): { ixx: number; iyy: number; izz: number } {
  const { shape, mass } = part;
  if (shape.kind === 'sphere') {
    const i = (2 / 5) * mass * shape.radius ** 2;
    return { ixx: i, iyy: i, izz: i };
  }
  const { axial, transverse } = capsuleInertia(mass, shape.radius, shape.length);
  return shape.axis === 'y' ? { ixx: transverse, iyy: axial, izz: transverse } : { ixx: transverse, iyy: transverse, izz: axial };
}

function placement(part: PartDescription, offset: Point, rotation: Quat): ShapePlacement {
  const { shape } = part;
  if (shape.kind === 'sphere') return { kind: 'sphere', radius: shape.radius, segment: 0, offset, rotation };
  return { kind: shape.axis === 'y' ? 'capsuleY' : 'capsuleZ', radius: shape.radius, segment: shape.length, offset, rotation };
}

/** The ends of a capsule part, relative to the point `from` in the segment's frame, before turning. */
function capsuleEnds(part: PartDescription, from: { y: number; z: number }): [Point, Point] {
  const { shape, offset } = part;
  if (shape.kind !== 'capsule') throw new Error(`part '${part.name}' is a foot but not a capsule`);
  const half = shape.length / 2;
  if (shape.axis === 'z')
    return [
      [offset[0], offset[1] - from.y, offset[2] - half - from.z],
      [offset[0], offset[1] - from.y, offset[2] + half - from.z],
    ];
  return [
    [offset[0], offset[1] - half - from.y, offset[2] - from.z],
    [offset[0], offset[1] + half - from.y, offset[2] - from.z],
  ];
}

/** The first part off the plane x = 0 that has no mirror image (same shape, mass, y and z at −x),
 *  or undefined: only then is X a principal axis of the compound. */
function mirrorFailure(parts: readonly PartDescription[]): PartDescription | undefined {
  return parts.find(
    (p) =>
      p.offset[0] !== 0 &&
      !parts.some(
        (q) =>
          q.offset[0] === -p.offset[0] &&
          q.offset[1] === p.offset[1] &&
          q.offset[2] === p.offset[2] &&
          q.mass === p.mass &&
          JSON.stringify(q.shape) === JSON.stringify(p.shape),
      ),
  );
}

interface Placed {
  layout: SegmentLayout;
  /** From the segment's frame (relative to its origin, world axes) into the body frame. */
  toLocal: Quat;
  centre: { y: number; z: number };
}

function layoutSegment(segment: SegmentDescription): Placed {
  const { parts, origin } = segment;
  if (parts.length === 0) throw new Error(`segment '${segment.name}' has no parts`);
  if (parts.length === 1) {
    const part = parts[0]!;
    const i = partInertia(part);
    return {
      layout: {
        description: segment,
        name: segment.name,
        mass: part.mass,
        inertia: segment.inertia ?? [i.ixx, i.iyy, i.izz],
        position: [origin[0] + part.offset[0], origin[1] + part.offset[1], origin[2] + part.offset[2]],
        rotation: IDENTITY,
        shapes: [placement(part, [0, 0, 0], IDENTITY)],
        centre: part.offset,
      },
      toLocal: IDENTITY,
      centre: { y: part.offset[1], z: part.offset[2] },
    };
  }
  // A compound: its parts in the sagittal plane through the origin, or mirrored about it in pairs
  // (a foot of two side-by-side capsules), so the principal axes are a rotation about X
  // (inertia.ts principalFrame).
  const asymmetric = mirrorFailure(parts);
  if (asymmetric)
    throw new Error(
      `segment '${segment.name}': part '${asymmetric.name}' is off its plane (x ≠ 0) without a mirror image; such compounds are not built`,
    );
  const frame = principalFrame(
    parts.map(
      (p): BodyPart => ({
        mass: p.mass,
        ...(p.offset[0] !== 0 ? { x: p.offset[0] } : {}),
        y: p.offset[1],
        z: p.offset[2],
        ...partInertia(p),
      }),
    ),
  );
  const toLocal = axisAngle([1, 0, 0], -frame.angle);
  return {
    layout: {
      description: segment,
      name: segment.name,
      mass: frame.mass,
      inertia: segment.inertia ?? frame.inertia,
      position: [origin[0], origin[1] + frame.y, frame.z + origin[2]],
      rotation: axisAngle([1, 0, 0], frame.angle),
      shapes: parts.map((p) =>
        placement(p, rotate(toLocal, [p.offset[0], p.offset[1] - frame.y, p.offset[2] - frame.z]), toLocal),
      ),
      centre: [0, frame.y, frame.z],
    },
    toLocal,
    centre: { y: frame.y, z: frame.z },
  };
}

/** The layout of a description. @throws Error naming the segment or part that cannot be laid out. */
export function layoutBody(description: BodyDescription): BodyLayout {
  const placed = description.segments.map(layoutSegment);
  const feet = description.feet.map((foot): FootLayout => {
    const index = description.segments.indexOf(segmentNamed(description, foot.segment));
    const segment = description.segments[index]!;
    const part = segment.parts.find((p) => p.name === foot.part);
    if (!part) throw new Error(`body '${description.name}': segment '${foot.segment}' has no part '${foot.part}'`);
    const { toLocal, centre } = placed[index]!;
    const ends = capsuleEnds(part, centre);
    const layout: FootLayout = {
      segment: index,
      ends: [rotate(toLocal, ends[0]), rotate(toLocal, ends[1])],
      radius: part.shape.radius,
      centre: rotate(toLocal, [0, part.offset[1] - centre.y, part.offset[2] - centre.z]),
    };
    if (foot.twin !== undefined) {
      const twin = segment.parts.find((p) => p.name === foot.twin);
      if (!twin || JSON.stringify(twin.shape) !== JSON.stringify(part.shape))
        throw new Error(`body '${description.name}': foot '${foot.segment}' has no twin part '${foot.twin}' of its shape`);
      const twinEnds = capsuleEnds(twin, centre);
      layout.twinEnds = [rotate(toLocal, twinEnds[0]), rotate(toLocal, twinEnds[1])];
    }
    return layout;
  });
  return { description, segments: placed.map((p) => p.layout), feet: feet as [FootLayout, FootLayout] };
}

/** The thesis humanoid's layout (any knee and pelvis: they change joints and factors, not shapes). */
export const THESIS_LAYOUT: Readonly<BodyLayout> = layoutBody(thesisHumanoid({ knee: 'thesis', pelvis: 'locked' }));

/** The thesis humanoid's five rigid bodies, in the order of a pose frame (each shin carries its foot). */
export const POSE_BODY_ORDER = ['pelvis', 'leftThigh', 'rightThigh', 'leftShin', 'rightShin'] as const;
export type BodyName = (typeof POSE_BODY_ORDER)[number];
/** The thesis humanoid's bodies per pose frame. */
export const POSE_BODIES = POSE_BODY_ORDER.length;
