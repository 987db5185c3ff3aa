// The loads a joint's torque turns, against the parallel-axis theorem worked by hand.
import { describe, expect, it } from 'vitest';
import { PITCH_AXIS, type BodyDescription, type SegmentDescription } from '../../src/core/body.ts';
import { personBody } from '../../src/core/bodies.ts';
import { capsuleInertia } from '../../src/core/inertia.ts';
import { jointCentre, jointPitchLoads, pitchInertiaAbout } from '../../src/core/joint-inertia.ts';

const sphere = (name: string, mass: number, radius: number, y: number): SegmentDescription => ({
  name,
  origin: [0, y, 0],
  parts: [{ name, shape: { kind: 'sphere', radius }, mass, offset: [0, 0, 0] }],
});

/** Three balls on a vertical line, hung from each other: top 1 m up, middle 0.6 m, bottom 0.2 m. */
const chain: BodyDescription = {
  name: 'chain',
  segments: [sphere('top', 4, 0.1, 1), sphere('middle', 2, 0.05, 0.6), sphere('bottom', 1, 0.05, 0.2)],
  joints: [
    {
      name: 'upper',
      kind: 'hinge',
      parent: 'top',
      child: 'middle',
      anchor: [0, 0.2, 0],
      axes: [{ axis: PITCH_AXIS, limits: null, actuator: null }],
    },
    {
      name: 'lower',
      kind: 'hinge',
      parent: 'middle',
      child: 'bottom',
      anchor: [0, 0.2, 0],
      axes: [{ axis: PITCH_AXIS, limits: null, actuator: null }],
    },
  ],
  root: 'top',
  feet: [
    { segment: 'bottom', part: 'bottom' },
    { segment: 'bottom', part: 'bottom' },
  ],
  plane: 'sagittal',
  rigidJoints: [],
};

const ball = (mass: number, radius: number, distance: number) => 0.4 * mass * radius ** 2 + mass * distance ** 2;

describe('the loads a joint turns', () => {
  it('on a chain of balls: each side about the joint by the parallel-axis theorem', () => {
    expect(jointCentre(chain, 'upper')).toEqual([0, 0.8, 0]);
    const loads = jointPitchLoads(chain);
    // The upper joint (0.8 m) turns the middle ball (0.2 m below) and the bottom one (0.6 m below)...
    expect(loads.upper!.child).toBeCloseTo(ball(2, 0.05, 0.2) + ball(1, 0.05, 0.6), 12);
    // ...against the top ball 0.2 m above.
    expect(loads.upper!.parent).toBeCloseTo(ball(4, 0.1, 0.2), 12);
    // The lower joint (0.4 m): the bottom ball 0.2 m below; above, the middle 0.2 m and the top 0.6 m.
    expect(loads.lower!.child).toBeCloseTo(ball(1, 0.05, 0.2), 12);
    expect(loads.lower!.parent).toBeCloseTo(ball(2, 0.05, 0.2) + ball(4, 0.1, 0.6), 12);
  });

  it('on the person body: the foot about the ankle from its capsule, and the trunk its stated inertia', () => {
    const body = personBody();
    const foot = body.segments.find((s) => s.name === 'leftFoot')!;
    const part = foot.parts[0]!;
    if (part.shape.kind !== 'capsule') throw new Error('the foot is a capsule');
    const [, dy, dz] = part.offset; // the ankle is the foot's origin
    const own = capsuleInertia(part.mass, part.shape.radius, part.shape.length).transverse;
    expect(jointPitchLoads(body).leftAnkle!.child).toBeCloseTo(own + part.mass * (dy * dy + dz * dz), 12);
    // The trunk about the hips: its stated inertia plus its mass at its centre's height above them.
    const trunk = body.segments.find((s) => s.name === body.root)!;
    const height = trunk.parts[0]!.offset[1];
    expect(pitchInertiaAbout(body, body.root, jointCentre(body, 'leftHip'))).toBeCloseTo(
      trunk.inertia![0] + trunk.parts[0]!.mass * height ** 2,
      12,
    );
    // A whole body's inertia about any joint is the same whichever way it is split.
    const loads = jointPitchLoads(body);
    const knee = jointCentre(body, 'leftKnee');
    const whole = body.segments.reduce((sum, s) => sum + pitchInertiaAbout(body, s.name, knee), 0);
    expect(loads.leftKnee!.child + loads.leftKnee!.parent).toBeCloseTo(whole, 10);
    expect(loads.leftKnee!.parent).toBeGreaterThan(20 * loads.leftKnee!.child);
  });
});
