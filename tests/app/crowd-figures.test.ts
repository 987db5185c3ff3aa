// The crowd's figures (the population's ghosts, a race's runners) are drawn from a body's
// description, as the physics builds it: each shape sits where the simulated body puts it, for the
// thesis's humanoid and for the person (a trunk, feet on ankles) alike.
import { InstancedMesh, Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { bodyGeometry, THESIS_GEOMETRY, toWorld, type BodyGeometry } from '../../src/app/body-geometry.ts';
import { WalkerFigures } from '../../src/app/crowd-figures.ts';
import { crowdReach } from '../../src/app/view3d.ts';
import { fixedKneeHumanoid, personBody } from '../../src/core/bodies.ts';
import { randomGenes } from '../../src/core/genome.ts';
import { bodyOf, settingsForType } from '../../src/core/individual-types.ts';
import { Random } from '../../src/core/random.ts';
import type { IndividualType } from '../../src/core/types.ts';
import { POSE_STRIDE } from '../../src/physics/body-layout.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from '../physics/ammo.ts';

/** Every instanced mesh of the figures, in the order of the body's shapes. */
function meshes(figures: WalkerFigures): InstancedMesh[] {
  return figures.object.children.filter((c): c is InstancedMesh => c instanceof InstancedMesh);
}

/** Simulates `type` for 1 s recording every step's poses; returns the last frame and its body. */
async function lastFrame(type: IndividualType): Promise<{ geometry: BodyGeometry; frame: Float32Array }> {
  const ammo = await ammoPromise;
  const settings = settingsForType(type, { seconds: 1 });
  const result = simulate(ammo, type, randomGenes(type, new Random(3)), settings, { posesEvery: 1 });
  const geometry = bodyGeometry(bodyOf(type, settings));
  const floats = geometry.bodies.length * POSE_STRIDE;
  return { geometry, frame: result.poses!.slice(result.poses!.length - floats) };
}

describe('the crowd figures', () => {
  for (const type of [7, 8] as const) {
    it(`put each shape of a type-${type} walker where its simulated body is`, async () => {
      const { geometry, frame } = await lastFrame(type);
      const figures = new WalkerFigures(2, { opacity: 1, shadows: false }, geometry);
      expect(figures.frameFloats).toBe(frame.length);
      figures.count = 2;
      figures.place(1, frame, 0, 0.8);
      const all = meshes(figures);
      expect(all).toHaveLength(geometry.bodies.reduce((n, b) => n + b.shapes.length, 0));
      let k = 0;
      let worst = 0;
      const matrix = new Matrix4();
      const drawn = new Vector3();
      geometry.bodies.forEach((body, b) => {
        const at = b * POSE_STRIDE;
        const position = [frame[at]!, frame[at + 1]!, frame[at + 2]!] as const;
        const rotation = [frame[at + 3]!, frame[at + 4]!, frame[at + 5]!, frame[at + 6]!] as const;
        for (const shape of body.shapes) {
          const expected = toWorld([...position], [...rotation], shape.offset);
          all[k++]!.getMatrixAt(1, matrix);
          drawn.setFromMatrixPosition(matrix);
          worst = Math.max(
            worst,
            Math.abs(drawn.x - 0.8 - expected[0]),
            Math.abs(drawn.y - expected[1]),
            Math.abs(drawn.z - expected[2]),
          );
        }
      });
      expect(worst).toBeLessThan(1e-6);
      // The camera frames the root: the trace's pelvis (the person's trunk).
      const root = figures.rootOf(frame, 0, new Vector3());
      expect(root.toArray()).toEqual([...frame.subarray(geometry.root * POSE_STRIDE, geometry.root * POSE_STRIDE + 3)]);
      figures.dispose();
    });
  }

  it("draws the person's trunk and feet, and the welded-knee body as the thesis's", () => {
    const person = bodyGeometry(personBody());
    expect(person.bodies.map((b) => b.name)).toEqual([
      'pelvis',
      'leftThigh',
      'rightThigh',
      'leftShin',
      'rightShin',
      'leftFoot',
      'rightFoot',
    ]);
    const welded = bodyGeometry(fixedKneeHumanoid({ knee: 'anatomical', pelvis: 'free' }));
    expect(welded.bodies).toEqual(THESIS_GEOMETRY.bodies);
    expect(welded.name).toBe('fixed-knee');
  });

  it('frames a body that reaches further than the thesis humanoid further', () => {
    const thesis = crowdReach([THESIS_GEOMETRY]);
    expect(thesis).toEqual({ side: 0.45, down: 1.0, up: 0.35 });
    const person = bodyGeometry(personBody());
    // The trunk's centre stands higher above the soles than the thesis's pelvis, and its top higher above it.
    expect(person.extent.down).toBeGreaterThan(THESIS_GEOMETRY.extent.down + 0.2);
    const mixed = crowdReach([THESIS_GEOMETRY, person]);
    expect(mixed.down).toBeCloseTo(1.0 + person.extent.down - THESIS_GEOMETRY.extent.down, 12);
    expect(mixed.up).toBeGreaterThanOrEqual(thesis.up);
  });
});
