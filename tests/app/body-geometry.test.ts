import { describe, expect, it } from 'vitest';
import { randomGenes } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import {
  POSE_BODIES as SIMULATED_POSE_BODIES,
  POSE_STRIDE as SIMULATED_POSE_STRIDE,
  simulate,
} from '../../src/physics/simulate.ts';
import {
  bodyPose,
  footCentre,
  POSE_BODY_ORDER,
  POSE_STRIDE,
  poseFrameCount,
  THESIS_GEOMETRY,
} from '../../src/app/body-geometry.ts';
import { BODY } from '../../src/core/constants.ts';
import { ammoPromise } from '../physics/ammo.ts';

describe('the drawn body geometry', () => {
  it("puts each foot where the trace's foot centre is, at every frame", async () => {
    const ammo = await ammoPromise;
    const settings = resolveSettings({ seconds: 1.5 });
    const result = simulate(ammo, 3, randomGenes(3, new Random(4)), settings, { trace: true, posesEvery: 1 });
    const poses = result.poses!;
    const trace = result.trace!;
    expect(poseFrameCount(poses)).toBe(trace.length + 1);
    let worst = 0;
    for (let k = 0; k < trace.length; k++) {
      // Frame k + 1 is the state at the end of step k, as is trace[k].
      for (const [body, foot] of [
        [3, trace[k]!.leftFoot],
        [4, trace[k]!.rightFoot],
      ] as const) {
        const { position, rotation } = bodyPose(poses, k + 1, body);
        const drawn = footCentre(position, rotation);
        for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(drawn[i]! - foot[i]!));
      }
    }
    // Poses are stored as float32: about 1e-7 relative, a few µm at most here.
    expect(worst).toBeLessThan(2e-5);
  });

  it('reads the bodies in the order the physics writes them (one order, src/physics/body-layout.ts)', async () => {
    const ammo = await ammoPromise;
    expect([SIMULATED_POSE_BODIES, SIMULATED_POSE_STRIDE]).toEqual([POSE_BODY_ORDER.length, POSE_STRIDE]);
    const result = simulate(ammo, 1, randomGenes(1, new Random(2)), resolveSettings({ seconds: 0.1 }), { posesEvery: 1 });
    const at = (name: (typeof POSE_BODY_ORDER)[number]) => bodyPose(result.poses!, 0, POSE_BODY_ORDER.indexOf(name)).position;
    // At the start pose: the pelvis above the thighs above the shins; left (+X) and right (−X) mirrored.
    expect(at('pelvis')[1]).toBeGreaterThan(at('leftThigh')[1]);
    expect(at('leftThigh')[1]).toBeGreaterThan(at('leftShin')[1]);
    expect(at('rightThigh')[1]).toBeCloseTo(at('leftThigh')[1], 6);
    expect(at('rightShin')[1]).toBeCloseTo(at('leftShin')[1], 6);
    for (const side of ['Thigh', 'Shin'] as const) {
      expect(at(`left${side}`)[0]).toBeGreaterThan(0);
      expect(at(`right${side}`)[0]).toBeCloseTo(-at(`left${side}`)[0], 6);
    }
  });

  it('stands the walker on the ground at the start', async () => {
    const ammo = await ammoPromise;
    const result = simulate(ammo, 1, randomGenes(1, new Random(1)), resolveSettings({ seconds: 0.1 }), { posesEvery: 1 });
    const { position, rotation } = bodyPose(result.poses!, 0, 3);
    const foot = footCentre(position, rotation);
    expect(foot[1]).toBeCloseTo(BODY.foot.radius, 6);
    expect(foot[0]).toBeCloseTo(BODY.pelvis.hipHalfWidth, 6);
    expect(THESIS_GEOMETRY.bodies[POSE_BODY_ORDER.indexOf('leftShin')]!.shapes).toHaveLength(2);
  });
});
