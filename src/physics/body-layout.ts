// Where the humanoid's shapes sit, from BODY (docs/MODEL.md §2): the start pose's joint heights and the
// shin+foot body (one rigid body at their common centre of mass, turned to its principal axes).
// Pure math: the physics builds from it and the page draws from it, so both agree exactly.
import { BODY } from '../core/constants.ts';
import { capsuleInertia, principalFrame, type PrincipalFrame } from './inertia.ts';
import { axisAngle, rotate, type Point, type Quat } from './rotation.ts';

/** Start pose heights, m (chosen, docs/MODEL.md §2): the ankle sits so the shin's end just clears the foot's top. */
export const ANKLE_HEIGHT = BODY.foot.radius + BODY.shin.radius;
export const KNEE_HEIGHT = ANKLE_HEIGHT + BODY.shin.length;
export const HIP_HEIGHT = KNEE_HEIGHT + BODY.thigh.length;

/** The five rigid bodies, in the order of a pose frame (each shin carries its foot). */
export const POSE_BODY_ORDER = ['pelvis', 'leftThigh', 'rightThigh', 'leftShin', 'rightShin'] as const;
export type BodyName = (typeof POSE_BODY_ORDER)[number];
/** Bodies per pose frame. */
export const POSE_BODIES = POSE_BODY_ORDER.length;
/** Floats per body per pose frame: position x, y, z and rotation x, y, z, w. */
export const POSE_STRIDE = 7;

export interface ShinFootLayout {
  /** Mass, centre (relative to the ankle, m), principal rotation about X and moments. */
  frame: PrincipalFrame;
  /** Rotation from the start pose's axes into the body's principal axes. */
  toLocal: Quat;
  /** Shin and foot capsule centres in the body frame, m. */
  shinOffset: Point;
  footOffset: Point;
  /** Centres of the foot capsule's two end spheres (heel, toe) in the body frame, m. */
  footEnds: [Point, Point];
  /** Foot capsule's distance between its hemisphere centres, m. */
  footSegment: number;
}

function shinFootLayout(): ShinFootLayout {
  const { shin, foot } = BODY;
  const shinI = capsuleInertia(shin.mass, shin.radius, shin.length);
  const footSegment = foot.length - 2 * foot.radius;
  const footI = capsuleInertia(foot.mass, foot.radius, footSegment);
  const footY = foot.radius - ANKLE_HEIGHT; // relative to the ankle
  const frame = principalFrame([
    { mass: shin.mass, y: shin.length / 2, z: 0, ixx: shinI.transverse, iyy: shinI.axial, izz: shinI.transverse },
    { mass: foot.mass, y: footY, z: foot.forwardOffset, ixx: footI.transverse, iyy: footI.transverse, izz: footI.axial },
  ]);
  const toLocal = axisAngle([1, 0, 0], -frame.angle);
  const halfFoot = footSegment / 2;
  return {
    frame,
    toLocal,
    shinOffset: rotate(toLocal, [0, shin.length / 2 - frame.y, -frame.z]),
    footOffset: rotate(toLocal, [0, footY - frame.y, foot.forwardOffset - frame.z]),
    footEnds: [
      rotate(toLocal, [0, footY - frame.y, foot.forwardOffset - halfFoot - frame.z]),
      rotate(toLocal, [0, footY - frame.y, foot.forwardOffset + halfFoot - frame.z]),
    ],
    footSegment,
  };
}

export const SHIN_FOOT: Readonly<ShinFootLayout> = shinFootLayout();
