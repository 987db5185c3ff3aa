// Type 9's controller (src/core/controllers/person-3d.ts) on hand-made states: the trunk's angles
// from its rotation, the feedback's signs in both planes, the hips' split (internal torques), the
// swing foot's share of the load.
import { describe, expect, it } from 'vitest';
import {
  createPerson3dController,
  decodePerson3d,
  hipOnTrunk,
  PERSON_3D_GENES,
  splitHip,
  swingLoadShare,
  swingTargets,
  trunkAngles,
} from '../../../src/core/controllers/person-3d.ts';
import type { SegmentTorques, TraceSample } from '../../../src/core/types.ts';

const MID = PERSON_3D_GENES.map((g) => (g.min + g.max) / 2);
const PARAMS = decodePerson3d(MID);

function about(axis: [number, number, number], angle: number): [number, number, number, number] {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** A standing 3D person's sample: trunk over the feet, both feet down, every angle 0. */
function standing(overrides: Partial<TraceSample> = {}): TraceSample {
  const joints: Record<string, number> = {};
  for (const side of ['left', 'right'])
    for (const axis of ['HipFlexion', 'HipAbduction', 'HipRotation', 'Knee', 'AnkleFlexion', 'AnkleInversion'])
      joints[`${side}${axis}`] = 0;
  return {
    t: 0,
    pelvis: [0, 1.17, 0],
    pelvisVelocity: [0, 0, 0],
    pelvisHeight: 1.17,
    pelvisPitch: 0,
    pelvisRotation: [0, 0, 0, 1],
    leftFoot: [0.09, 0.025, 0.065],
    rightFoot: [-0.09, 0.025, 0.065],
    leftFootClearance: 0,
    rightFootClearance: 0,
    torques: {} as SegmentTorques,
    joints: joints as unknown as TraceSample['joints'],
    ...overrides,
  };
}

describe("type 9's controller", () => {
  it('has named genes with ranges and a description each', () => {
    expect(new Set(PERSON_3D_GENES.map((g) => g.name)).size).toBe(PERSON_3D_GENES.length);
    for (const gene of PERSON_3D_GENES) {
      expect(gene.min).toBeLessThan(gene.max);
      expect(gene.description.length).toBeGreaterThan(10);
    }
  });

  it("reads the trunk's pitch, roll and yaw from its rotation, each in its own sense", () => {
    const out = { pitch: 0, roll: 0, yaw: 0 };
    trunkAngles(about([-1, 0, 0], 0.3), out);
    expect(out).toEqual({ pitch: expect.closeTo(0.3, 9), roll: expect.closeTo(0, 9), yaw: expect.closeTo(0, 9) });
    trunkAngles(about([0, 0, 1], -0.2), out);
    expect(out).toEqual({ pitch: expect.closeTo(0, 9), roll: expect.closeTo(-0.2, 9), yaw: expect.closeTo(0, 9) });
    trunkAngles(about([0, 1, 0], 1), out);
    expect(out).toEqual({ pitch: expect.closeTo(0, 9), roll: expect.closeTo(0, 9), yaw: expect.closeTo(1, 9) });
    // A pitched trunk turned to a heading reads the same pitch in its heading's frame.
    const [x, y, z, w] = about([0, 1, 0], 1);
    const [a, b, c, d] = about([-1, 0, 0], 0.3);
    const yawThenPitch: [number, number, number, number] = [
      w * a + x * d + y * c - z * b,
      w * b - x * c + y * d + z * a,
      w * c + x * b - y * a + z * d,
      w * d - x * a - y * b - z * c,
    ];
    trunkAngles(yawThenPitch, out);
    expect(out.pitch).toBeCloseTo(0.3, 9);
    expect(out.roll).toBeCloseTo(0, 9);
    expect(out.yaw).toBeCloseTo(1, 9);
  });

  it('sends the swing foot further out the faster or further the trunk moves to its side', () => {
    const still = { x: 0, z: 0 };
    for (const out of [1, -1] as const) {
      const base = swingTargets(PARAMS, 0, still, still, out).lean;
      // Toward the swing leg's own side (+X for the left).
      expect(swingTargets(PARAMS, 0, still, { x: 0.3 * out, z: 0 }, out).lean).toBeGreaterThan(base);
      expect(swingTargets(PARAMS, 0, { x: 0.05 * out, z: 0 }, still, out).lean).toBeGreaterThan(base);
      expect(swingTargets(PARAMS, 0, still, { x: -0.3 * out, z: 0 }, out).lean).toBeLessThan(base);
    }
    // And further forward the faster it goes forward.
    expect(swingTargets(PARAMS, 1, still, { x: 0, z: 0.5 }, 1).pitch).toBeGreaterThan(
      swingTargets(PARAMS, 1, still, still, 1).pitch,
    );
  });

  it("moves the swing hip's abduction toward the side the trunk moves to, in a whole step", () => {
    // Left in stance (both start so), the right foot in the air: its hip's abduction torque.
    const abduction = (vx: number) => {
      const controller = createPerson3dController(PARAMS);
      const dt = 1 / 240;
      let torques: Record<string, number> = {};
      for (let k = 0; k < 24; k++) {
        const sample = standing({ t: k * dt, rightFootClearance: 0.05, pelvisVelocity: [vx, 0, 0] });
        torques = { ...(controller.torquesAt(k * dt, sample) as unknown as Record<string, number>) };
      }
      return torques.rightHipAbduction!;
    };
    // Moving toward the right (−X) takes the right thigh out: more abduction.
    expect(abduction(-0.3)).toBeGreaterThan(abduction(0));
    expect(abduction(0.3)).toBeLessThan(abduction(0));
  });

  it("splits each hip axis so that the two together turn the trunk by its PD's torque (internal torques)", () => {
    const limit = 250;
    for (const axis of ['flexion', 'abduction', 'rotation'] as const)
      for (const [stanceOut, swingOut] of [
        [1, -1],
        [-1, 1],
      ] as const)
        for (const [trunk, swing] of [
          [40, -30],
          [-200, 180],
          [300, 10],
          [0, -400],
        ]) {
          const stanceOn = hipOnTrunk(axis, stanceOut);
          const swingOn = hipOnTrunk(axis, swingOut);
          const hips = splitHip(trunk!, swing!, stanceOn, swingOn, limit);
          // The trunk gets the hips' reactions: Σ (factor · torque) is its PD's torque, within the strength.
          expect(stanceOn * hips.stance + swingOn * hips.swing).toBeCloseTo(Math.max(-limit, Math.min(limit, trunk!)), 9);
          expect(Math.abs(hips.stance)).toBeLessThanOrEqual(limit + 1e-9);
          expect(Math.abs(hips.swing)).toBeLessThanOrEqual(limit + 1e-9);
        }
  });

  it('gives the swing foot its share of the weight by where the trunk lies between the feet', () => {
    const stance = [0.09, 0, 0];
    const swing = [-0.09, 0, 0];
    expect(swingLoadShare([0, 1, 0], stance, swing, 1, 0)).toBeCloseTo(0.5, 9);
    expect(swingLoadShare([0.09, 1, 0], stance, swing, 1, 0)).toBeCloseTo(0, 9);
    expect(swingLoadShare([-0.2, 1, 0], stance, swing, 1, 0)).toBe(1);
  });

  it('gives no torque, and no NaN, without a spatial sample', () => {
    const controller = createPerson3dController(PARAMS);
    const torques = controller.torquesAt(0, { ...standing(), pelvisRotation: undefined }) as unknown as Record<string, number>;
    for (const value of Object.values(torques)) expect(value).toBe(0);
  });
});
