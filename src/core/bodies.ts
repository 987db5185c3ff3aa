// The bodies as descriptions (src/core/body.ts): the thesis's humanoid (docs/MODEL.md §2), from
// BODY and JOINT_LIMITS, and a variant of it with the knees welded straight.
import type { AngleLimits, BodyDescription, JointDescription, PartDescription, SegmentDescription } from './body.ts';
import { PITCH_AXIS } from './body.ts';
import { BODY, JOINT_LIMITS, PELVIS_INERTIA, PERSON, PERSON_3D } from './constants.ts';
import type { KneeMode, PelvisMode } from './modes.ts';
import type { Vec3 } from './types.ts';

/** Start pose heights, m (chosen, docs/MODEL.md §2): the ankle sits so the shin's end just clears the foot's top. */
export const ANKLE_HEIGHT = BODY.foot.radius + BODY.shin.radius;
export const KNEE_HEIGHT = ANKLE_HEIGHT + BODY.shin.length;
export const HIP_HEIGHT = KNEE_HEIGHT + BODY.thigh.length;

/** What of the thesis humanoid the settings choose: the knee's limits and whether the pelvis turns. */
export interface ThesisBodyOptions {
  knee: KneeMode;
  pelvis: PelvisMode;
}

const { pelvis, thigh, shin, foot } = BODY;

const PELVIS_PARTS: readonly PartDescription[] = [
  { name: 'pelvis', shape: { kind: 'sphere', radius: pelvis.radius }, mass: pelvis.mass, offset: [0, 0, 0] },
];
/** From the hip down to the thigh's centre. */
const THIGH_PARTS: readonly PartDescription[] = [
  {
    name: 'thigh',
    shape: { kind: 'capsule', axis: 'y', radius: thigh.radius, length: thigh.length },
    mass: thigh.mass,
    offset: [0, -thigh.length / 2, 0],
  },
];
/** From the ankle: the shin up to the knee, the foot below, its centre ahead. One rigid body: the
 *  thesis's ankle is 0..0 (docs/MODEL.md §2). */
const SHIN_FOOT_PARTS: readonly PartDescription[] = [
  {
    name: 'shin',
    shape: { kind: 'capsule', axis: 'y', radius: shin.radius, length: shin.length },
    mass: shin.mass,
    offset: [0, shin.length / 2, 0],
  },
  {
    name: 'foot',
    shape: { kind: 'capsule', axis: 'z', radius: foot.radius, length: foot.length - 2 * foot.radius },
    mass: foot.mass,
    offset: [0, foot.radius - ANKLE_HEIGHT, foot.forwardOffset],
  },
];

function hinge(
  name: string,
  parent: string,
  child: string,
  anchor: Vec3,
  limits: JointDescription['axes'][0]['limits'],
): JointDescription {
  return { name, kind: 'hinge', parent, child, anchor, axes: [{ axis: PITCH_AXIS, limits, actuator: child }] };
}

/** The thesis's humanoid: five rigid bodies (pelvis, thighs, shin+foot), four pitch hinges, each
 *  driven by its child's torque channel (SegmentTorques). Facing +Z with Y up, the left side is +X. */
export function thesisHumanoid(options: ThesisBodyOptions): BodyDescription {
  const side = pelvis.hipHalfWidth;
  const locked = options.pelvis === 'locked';
  const segments: SegmentDescription[] = [
    {
      name: 'pelvis',
      origin: [0, HIP_HEIGHT, 0],
      parts: PELVIS_PARTS,
      inertia: [PELVIS_INERTIA, PELVIS_INERTIA, PELVIS_INERTIA],
      rotationLocked: locked,
    },
    { name: 'leftThigh', origin: [side, HIP_HEIGHT, 0], parts: THIGH_PARTS },
    { name: 'rightThigh', origin: [-side, HIP_HEIGHT, 0], parts: THIGH_PARTS },
    { name: 'leftShin', origin: [side, ANKLE_HEIGHT, 0], parts: SHIN_FOOT_PARTS },
    { name: 'rightShin', origin: [-side, ANKLE_HEIGHT, 0], parts: SHIN_FOOT_PARTS },
  ];
  // Thesis knee: −π..π is the whole circle, so no limit at all; anatomical: flexion only (a
  // backward swing of the shin, a negative angle here).
  const anatomical = JOINT_LIMITS.anatomicalKnee;
  const knee = options.knee === 'anatomical' ? { low: -anatomical.high, high: -anatomical.low } : null;
  return {
    name: 'thesis',
    segments,
    // Each joint's centre from its child's origin: the hip at the thigh's top, the knee a shin above the ankle.
    // Each joint's centre from its child's origin: the hip at the thigh's top, the knee a shin above the ankle.
    joints: [
      hinge('leftHip', 'pelvis', 'leftThigh', [0, 0, 0], JOINT_LIMITS.hip),
      hinge('rightHip', 'pelvis', 'rightThigh', [0, 0, 0], JOINT_LIMITS.hip),
      hinge('leftKnee', 'leftThigh', 'leftShin', [0, shin.length, 0], knee),
      hinge('rightKnee', 'rightThigh', 'rightShin', [0, shin.length, 0], knee),
    ],
    root: 'pelvis',
    feet: [
      { segment: 'leftShin', part: 'foot' },
      { segment: 'rightShin', part: 'foot' },
    ],
    // A locked pelvis holds the legs in its plane through the hinges; a free one needs the factors.
    plane: locked ? 'none' : 'sagittal',
    rigidJoints: ['leftAnkle', 'rightAnkle'],
  };
}

/** The thesis's humanoid with each shin welded straight to its thigh (fixed knees, not actuated):
 *  the example of a second body made by a description alone. */
export function fixedKneeHumanoid(options: ThesisBodyOptions): BodyDescription {
  const thesis = thesisHumanoid(options);
  return {
    ...thesis,
    name: 'fixed-knee',
    joints: thesis.joints.map((joint) => (joint.name.endsWith('Knee') ? { ...joint, kind: 'fixed', axes: [] } : joint)),
  };
}

/** The person's start pose heights, m: the ankle above the sole, the knee a shin above it, the hip
 *  a thigh above that (the thesis's legs). */
const PERSON_ANKLE = PERSON.foot.ankleHeight;
const PERSON_KNEE = PERSON_ANKLE + shin.length;
export const PERSON_HIP = PERSON_KNEE + thigh.length;

const TRUNK_PARTS: readonly PartDescription[] = [
  {
    name: 'trunk',
    shape: { kind: 'capsule', axis: 'y', radius: PERSON.trunkRadius, length: PERSON.trunkLength },
    mass: PERSON.hatMass,
    offset: [0, PERSON.hatCentreHeight, 0],
  },
];
/** From the ankle up to the knee. */
const SHIN_PARTS: readonly PartDescription[] = [
  {
    name: 'shin',
    shape: { kind: 'capsule', axis: 'y', radius: shin.radius, length: shin.length },
    mass: shin.mass,
    offset: [0, shin.length / 2, 0],
  },
];
/** From the ankle: a sole from the heel, behind it, to the toe, ahead. */
const FOOT_PARTS: readonly PartDescription[] = (() => {
  const { radius, length, heel, ankleHeight } = PERSON.foot;
  return [
    {
      name: 'foot',
      shape: { kind: 'capsule', axis: 'z', radius, length: length - 2 * radius },
      mass: foot.mass,
      offset: [0, radius - ankleHeight, length / 2 - heel],
    },
  ];
})();

/** A body that walks like a person (docs/MODEL.md §2.5): one rigid body for the head, arms, trunk and
 *  pelvis (Winter's share of the mass, its centre 0.3 m above the hips), the thesis's thighs and
 *  shins, and feet on actuated ankles, heel behind the ankle and toe ahead. Eight bodies, six pitch
 *  hinges, each driven by its child's torque channel; held in the sagittal plane. */
export function personBody(): BodyDescription {
  const side = pelvis.hipHalfWidth;
  const trunkInertia = PERSON.hatInertia;
  const segments: SegmentDescription[] = [
    // In pitch Winter's; about the trunk's long axis (yaw, which the plane holds still) a cylinder's ½·m·r².
    {
      name: 'pelvis',
      origin: [0, PERSON_HIP, 0],
      parts: TRUNK_PARTS,
      inertia: [trunkInertia, 0.5 * PERSON.hatMass * PERSON.trunkRadius ** 2, trunkInertia],
    },
    { name: 'leftThigh', origin: [side, PERSON_HIP, 0], parts: THIGH_PARTS },
    { name: 'rightThigh', origin: [-side, PERSON_HIP, 0], parts: THIGH_PARTS },
    { name: 'leftShin', origin: [side, PERSON_ANKLE, 0], parts: SHIN_PARTS },
    { name: 'rightShin', origin: [-side, PERSON_ANKLE, 0], parts: SHIN_PARTS },
    { name: 'leftFoot', origin: [side, PERSON_ANKLE, 0], parts: FOOT_PARTS },
    { name: 'rightFoot', origin: [-side, PERSON_ANKLE, 0], parts: FOOT_PARTS },
  ];
  const knee = { low: -PERSON.kneeLimits.high, high: -PERSON.kneeLimits.low };
  return {
    name: 'person',
    segments,
    joints: [
      hinge('leftHip', 'pelvis', 'leftThigh', [0, 0, 0], PERSON.hipLimits),
      hinge('rightHip', 'pelvis', 'rightThigh', [0, 0, 0], PERSON.hipLimits),
      hinge('leftKnee', 'leftThigh', 'leftShin', [0, shin.length, 0], knee),
      hinge('rightKnee', 'rightThigh', 'rightShin', [0, shin.length, 0], knee),
      hinge('leftAnkle', 'leftShin', 'leftFoot', [0, 0, 0], PERSON.ankleLimits),
      hinge('rightAnkle', 'rightShin', 'rightFoot', [0, 0, 0], PERSON.ankleLimits),
    ],
    root: 'pelvis',
    feet: [
      { segment: 'leftFoot', part: 'foot' },
      { segment: 'rightFoot', part: 'foot' },
    ],
    plane: 'sagittal',
    rigidJoints: [],
  };
}

/** The 3D person's foot (PERSON_3D.foot): two capsules side by side under the ankle, so that the
 *  sole has a width to stand on and inversion something to push against; both feet share it (it is
 *  its own mirror image). */
const FOOT_3D_PARTS: readonly PartDescription[] = (() => {
  const { length, heel, ankleHeight } = PERSON.foot;
  const { radius, halfSpacing } = PERSON_3D.foot;
  const capsule = (name: string, x: number): PartDescription => ({
    name,
    shape: { kind: 'capsule', axis: 'z', radius, length: length - 2 * radius },
    mass: foot.mass / 2,
    offset: [x, radius - ankleHeight, length / 2 - heel],
  });
  return [capsule('foot', -halfSpacing), capsule('footTwin', halfSpacing)];
})();

/** One axis of a joint of the 3D person: its angle and its torque channel share the name. */
function axis(name: string, direction: Vec3, limits: AngleLimits): JointDescription['axes'][0] {
  return { name, axis: direction, limits, actuator: name };
}

/** The person body in 3D (docs/MODEL.md §2.6): type 8's trunk, thighs and shins, feet of two
 *  capsules side by side (0.10 m wide), the hips 0.18 m apart (PERSON_3D), free of the sagittal plane. Hips of 3 axes — flexion (about −X, as the
 *  planar hip), ab/adduction, rotation about the thigh — hinge knees, ankles of 2 — flexion, then
 *  inversion about the foot's long axis — each axis with a human range and a torque channel of its
 *  own name (leftHipFlexion, …, leftKnee, …, leftAnkleInversion). Positive abduction takes each
 *  thigh out to its own side, internal rotation and inversion turn the toe and the sole in. */
export function personBody3d(): BodyDescription {
  const planar = personBody();
  const side = PERSON_3D.hipHalfWidth;
  // Left is +X: its thigh swings out about +Z, turns in about −Y, its sole turns in about −Z.
  const leg = (prefix: 'left' | 'right', out: 1 | -1): JointDescription[] => [
    {
      name: `${prefix}Hip`,
      kind: 'ball',
      parent: 'pelvis',
      child: `${prefix}Thigh`,
      anchor: [0, 0, 0],
      axes: [
        axis(`${prefix}HipFlexion`, PITCH_AXIS, PERSON.hipLimits),
        axis(`${prefix}HipAbduction`, [0, 0, out], PERSON_3D.hipAbduction),
        axis(`${prefix}HipRotation`, [0, -out, 0], PERSON_3D.hipRotation),
      ],
    },
    {
      name: `${prefix}Knee`,
      kind: 'hinge',
      parent: `${prefix}Thigh`,
      child: `${prefix}Shin`,
      anchor: [0, shin.length, 0],
      axes: [
        { axis: PITCH_AXIS, limits: { low: -PERSON.kneeLimits.high, high: -PERSON.kneeLimits.low }, actuator: `${prefix}Knee` },
      ],
    },
    {
      name: `${prefix}Ankle`,
      kind: 'universal',
      parent: `${prefix}Shin`,
      child: `${prefix}Foot`,
      anchor: [0, 0, 0],
      axes: [
        axis(`${prefix}AnkleFlexion`, PITCH_AXIS, PERSON.ankleLimits),
        axis(`${prefix}AnkleInversion`, [0, 0, -out], PERSON_3D.ankleInversion),
      ],
    },
  ];
  const sideways = (segment: SegmentDescription): SegmentDescription => {
    const x = segment.origin[0];
    if (x === 0) return segment;
    const parts = segment.name.endsWith('Foot') ? FOOT_3D_PARTS : segment.parts;
    return { ...segment, origin: [Math.sign(x) * side, segment.origin[1], segment.origin[2]], parts };
  };
  const [left, right] = [leg('left', 1), leg('right', -1)];
  return {
    ...planar,
    name: 'person-3d',
    segments: planar.segments.map(sideways),
    // The planar body's order: hips, knees, ankles.
    joints: [left[0]!, right[0]!, left[1]!, right[1]!, left[2]!, right[2]!],
    feet: [
      { segment: 'leftFoot', part: 'foot', twin: 'footTwin' },
      { segment: 'rightFoot', part: 'foot', twin: 'footTwin' },
    ],
    plane: 'none',
  };
}

/** The bodies by name (the page's ?body= option, tests). */
export const BODY_DESCRIPTIONS = {
  thesis: thesisHumanoid,
  'fixed-knee': fixedKneeHumanoid,
  person: personBody,
  'person-3d': personBody3d,
} as const satisfies Record<string, (options: ThesisBodyOptions) => BodyDescription>;

export type BodyDescriptionName = keyof typeof BODY_DESCRIPTIONS;
