// Where each drawn shape sits inside the five simulated bodies: the physics' own layout
// (src/physics/body-layout.ts), so the picture is the simulated geometry. Pure math.
import { BODY } from '../core/constants.ts';
import { POSE_BODIES, POSE_BODY_ORDER, POSE_STRIDE, SHIN_FOOT, type BodyName } from '../physics/body-layout.ts';
import { rotate, type Point, type Quat } from '../physics/rotation.ts';

export { POSE_BODIES, POSE_BODY_ORDER, POSE_STRIDE, type BodyName };

/** A shape in its body's frame: a capsule along local Y (the foot: along Z) or a sphere. */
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

const IDENTITY: Quat = [0, 0, 0, 1];

/** The shin and foot are one body: both shapes as src/physics/body-layout.ts places them. */
const SHIN_FOOT_SHAPES = {
  shin: {
    kind: 'capsuleY',
    radius: BODY.shin.radius,
    segment: BODY.shin.length,
    offset: SHIN_FOOT.shinOffset,
    rotation: SHIN_FOOT.toLocal,
  },
  foot: {
    kind: 'capsuleZ',
    radius: BODY.foot.radius,
    segment: SHIN_FOOT.footSegment,
    offset: SHIN_FOOT.footOffset,
    rotation: SHIN_FOOT.toLocal,
  },
} as const satisfies Record<string, ShapePlacement>;

/** The shapes of each body, in its frame. */
export const BODY_SHAPES: Readonly<Record<BodyName, readonly ShapePlacement[]>> = {
  pelvis: [{ kind: 'sphere', radius: BODY.pelvis.radius, segment: 0, offset: [0, 0, 0], rotation: IDENTITY }],
  leftThigh: [{ kind: 'capsuleY', radius: BODY.thigh.radius, segment: BODY.thigh.length, offset: [0, 0, 0], rotation: IDENTITY }],
  rightThigh: [
    { kind: 'capsuleY', radius: BODY.thigh.radius, segment: BODY.thigh.length, offset: [0, 0, 0], rotation: IDENTITY },
  ],
  leftShin: [SHIN_FOOT_SHAPES.shin, SHIN_FOOT_SHAPES.foot],
  rightShin: [SHIN_FOOT_SHAPES.shin, SHIN_FOOT_SHAPES.foot],
};

/** Position and rotation of body `body` in pose frame `frame` of a poses array. */
export function bodyPose(poses: Float32Array, frame: number, body: number): { position: Point; rotation: Quat } {
  const at = (frame * POSE_BODIES + body) * POSE_STRIDE;
  return {
    position: [poses[at]!, poses[at + 1]!, poses[at + 2]!],
    rotation: [poses[at + 3]!, poses[at + 4]!, poses[at + 5]!, poses[at + 6]!],
  };
}

/** Number of frames in a poses array. */
export function poseFrameCount(poses: Float32Array | Float64Array): number {
  return Math.floor(poses.length / (POSE_BODIES * POSE_STRIDE));
}

/** World position of a point given in a body's frame. */
export function toWorld(position: Point, rotation: Quat, local: Point): Point {
  const r = rotate(rotation, local);
  return [position[0] + r[0], position[1] + r[1], position[2] + r[2]];
}

/** World centre of a shin body's foot (what the trace calls leftFoot / rightFoot). */
export function footCentre(position: Point, rotation: Quat): Point {
  return toWorld(position, rotation, SHIN_FOOT.footOffset);
}
