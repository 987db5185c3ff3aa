// A first standing controller for the 3D person body (src/core/bodies.ts personBody3d; docs/MODEL.md
// §2.6), the start of issue 32's: every joint held at the start pose by the hold-pose PD, and the
// ankles pushing the centre of mass back over the ankles in the walking direction (the ankle
// strategy of quiet standing). Sideways the two feet, 0.18 m apart, are the base: a capsule
// foot rolls about its long axis, so its inversion has nothing to push against.
import type { BodyDescription } from '../body.ts';
import type { SegmentTorques, TraceSample } from '../types.ts';
import type { WalkerController } from './controller.ts';
import { type AxisGains, createHoldPoseController, personHoldGains } from './hold-pose.ts';

/** The ankles' push per metre of the centre of mass ahead of the ankles' midpoint and per m/s of its
 *  speed, each ankle, N·m/m and N·m·s/m (measured at 1/240 s: with kd 100 alone it stands 16 s;
 *  adding kp 450 or 900 it falls within 3–5 s, so the position term is left at 0). */
export const STAND_BALANCE = { kp: 0, kd: 100 } as const;

/** The ankles' flexion held stiffer than the hold-pose's (which must stay stable at 1/120 s): a
 *  standing body pivots about its ankles, and 2 × 500 N·m/rad outweighs gravity's 900 (m·g·h). It
 *  needs a step of 1/240 s: at 1/120 s a 1 kg foot's explicit PD this stiff kicks the body away. */
const STAND_ANKLE: AxisGains = { kp: 500, kd: 1, limit: 150 };

/** Needs a sample with segments (a recorded sample: emptySample(true)). */
export function createStand3dController(
  body: BodyDescription,
  dt: number,
  balance: { kp: number; kd: number } = STAND_BALANCE,
): WalkerController {
  const hold = createHoldPoseController(
    body,
    (angle) => (angle.includes('AnkleFlexion') ? STAND_ANKLE : personHoldGains(angle)),
    dt,
  );
  const masses = body.segments.map((s) => ({ name: s.name, mass: s.parts.reduce((m, p) => m + p.mass, 0) }));
  const total = masses.reduce((m, s) => m + s.mass, 0);
  let lastOffset = Number.NaN;
  const ankleLimit = STAND_ANKLE.limit;
  return {
    torquesAt(t: number, state?: TraceSample): SegmentTorques {
      const torques = hold.torquesAt(t, state) as unknown as Record<string, number>;
      const segments = state?.segments;
      if (!state || !segments) return torques as unknown as SegmentTorques;
      let centre = 0;
      for (const { name, mass } of masses) centre += (mass * segments[name]!.position[2]) / total;
      // Over the ankles, where the start pose has it (the feet reach 6 cm behind them, 19 cm ahead).
      const left = state.leftAnklePosition ?? state.leftFoot;
      const right = state.rightAnklePosition ?? state.rightFoot;
      const offset = centre - (left[2] + right[2]) / 2;
      const speed = Number.isNaN(lastOffset) ? 0 : (offset - lastOffset) / dt;
      lastOffset = offset;
      // Ahead: press the toes down (plantarflexion, −), whose reaction tips the shins back.
      const push = balance.kp * offset + balance.kd * speed;
      for (const side of ['left', 'right'] as const) {
        const name = `${side}AnkleFlexion`;
        torques[name] = Math.max(-ankleLimit, Math.min(ankleLimit, torques[name]! - push));
      }
      return torques as unknown as SegmentTorques;
    },
  };
}
