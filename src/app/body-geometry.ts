// Where each drawn shape sits inside the simulated bodies: the physics' own layout of a body
// description (src/physics/body-layout.ts), so the picture is the simulated geometry. Pure math.
import {
  layoutBody,
  POSE_BODIES,
  POSE_BODY_ORDER,
  POSE_STRIDE,
  THESIS_LAYOUT,
  type BodyLayout,
  type BodyName,
  type ShapePlacement,
} from '../physics/body-layout.ts';
import type { BodyDescription } from '../core/body.ts';
import { rotate, type Point, type Quat } from '../physics/rotation.ts';

export { POSE_BODIES, POSE_BODY_ORDER, POSE_STRIDE, type BodyName, type ShapePlacement };

/** A body to draw: its bodies in pose order, each with its name and shapes in its frame. */
export interface BodyGeometry {
  bodies: readonly { name: string; shapes: readonly ShapePlacement[] }[];
  /** Which body and where in it each foot's centre is (the trace's leftFoot, rightFoot). */
  feet: readonly { body: number; centre: Point }[];
  /** The description's name (two bodies of one name draw alike). */
  name: string;
  /** The root body's index in a pose frame (the trace's "pelvis": the camera frames it). */
  root: number;
  /** At the start pose, how far the body reaches from the root's centre, m: down to the soles, up
   *  to the root's top. */
  extent: { down: number; up: number };
}

/** The drawing of a laid-out body. */
export function geometryOf(layout: BodyLayout): BodyGeometry {
  const root = layout.segments.findIndex((s) => s.name === layout.description.root);
  const rootHeight = layout.segments[root]!.position[1];
  const top = Math.max(...layout.segments[root]!.shapes.map(shapeTop));
  // The soles: every foot capsule's lowest point at the start pose (its ends turned into world).
  const sole = Math.min(
    ...layout.feet.map((foot) => {
      const segment = layout.segments[foot.segment]!;
      return Math.min(...foot.ends.map((end) => toWorld(segment.position, segment.rotation, end)[1] - foot.radius));
    }),
  );
  return {
    bodies: layout.segments.map((s) => ({ name: s.name, shapes: s.shapes })),
    feet: layout.feet.map((f) => ({ body: f.segment, centre: f.centre })),
    name: layout.description.name,
    root,
    extent: { down: rootHeight - sole, up: top },
  };
}

/** How high a shape reaches above its body's centre, at the body frame's start rotation, m (a
 *  capsule along Y reaches half its segment and its radius). */
function shapeTop(shape: ShapePlacement): number {
  const along = shape.kind === 'capsuleY' ? shape.segment / 2 : 0;
  return shape.offset[1] + along + shape.radius;
}

/** The drawing of a description. @throws Error naming what cannot be laid out. */
export function bodyGeometry(description: BodyDescription): BodyGeometry {
  return geometryOf(layoutBody(description));
}

/** The thesis humanoid's drawing. */
export const THESIS_GEOMETRY: BodyGeometry = geometryOf(THESIS_LAYOUT);

/** Position and rotation of body `body` in pose frame `frame` of a poses array (`bodies` per frame). */
export function bodyPose(
  poses: Float32Array,
  frame: number,
  body: number,
  bodies = POSE_BODIES,
): { position: Point; rotation: Quat } {
  const at = (frame * bodies + body) * POSE_STRIDE;
  return {
    position: [poses[at]!, poses[at + 1]!, poses[at + 2]!],
    rotation: [poses[at + 3]!, poses[at + 4]!, poses[at + 5]!, poses[at + 6]!],
  };
}

/** Number of frames in a poses array (`bodies` per frame). */
export function poseFrameCount(poses: Float32Array | Float64Array, bodies: number = POSE_BODIES): number {
  return Math.floor(poses.length / (bodies * POSE_STRIDE));
}

/** World position of a point given in a body's frame. */
export function toWorld(position: Point, rotation: Quat, local: Point): Point {
  const r = rotate(rotation, local);
  return [position[0] + r[0], position[1] + r[1], position[2] + r[2]];
}

/** World centre of a thesis shin body's foot (what the trace calls leftFoot / rightFoot). */
export function footCentre(position: Point, rotation: Quat): Point {
  return toWorld(position, rotation, THESIS_GEOMETRY.feet[0]!.centre);
}
