// A controller that holds every actuated joint axis at a target angle by a PD on its angle as the
// sample reads it (the start pose's 0 unless given): what a 3D body stands or falls with before it
// has a controller of its own (tests, `npm run bench`). Each axis's rate is the change of its angle
// over the last step; each torque stays within the axis's strength.
import type { BodyDescription } from '../body.ts';
import { axisNames } from '../body.ts';
import type { SegmentTorques, TraceSample } from '../types.ts';
import type { WalkerController } from './controller.ts';

/** One axis's gains and strength: N·m/rad, N·m·s/rad, N·m. */
export interface AxisGains {
  kp: number;
  kd: number;
  limit: number;
}

interface HeldAxis extends AxisGains {
  /** The sample's angle name and the torque channel. */
  angle: string;
  channel: string;
  target: number;
  last: number;
}

/**
 * @param gainsOf each actuated axis's gains, by its angle name.
 * @param targets angles to hold, rad, by angle name (0 where absent).
 * @param dt the physics step, s (the rates' denominator).
 */
export function createHoldPoseController(
  body: BodyDescription,
  gainsOf: (angle: string) => AxisGains,
  dt: number,
  targets: Readonly<Record<string, number>> = {},
): WalkerController {
  const held: HeldAxis[] = body.joints.flatMap((joint) => {
    const names = axisNames(joint);
    return joint.axes.flatMap((axis, i) => {
      if (axis.actuator === null) return [];
      const angle = names[i]!;
      return [{ ...gainsOf(angle), angle, channel: axis.actuator, target: targets[angle] ?? 0, last: Number.NaN }];
    });
  });
  const torques: Record<string, number> = Object.fromEntries(held.map((h) => [h.channel, 0]));
  return {
    torquesAt(_t: number, state?: TraceSample): SegmentTorques {
      const angles = state?.joints as unknown as Record<string, number> | undefined;
      for (const h of held) {
        const angle = angles?.[h.angle] ?? 0;
        const rate = Number.isNaN(h.last) ? 0 : (angle - h.last) / dt;
        h.last = angle;
        const torque = h.kp * (h.target - angle) - h.kd * rate;
        torques[h.channel] = Math.max(-h.limit, Math.min(h.limit, torque));
      }
      return torques as unknown as SegmentTorques;
    },
  };
}

/** Gains that hold the 3D person body (src/core/bodies.ts personBody3d) at its start pose, by the
 *  joint an angle name belongs to, within type 8's strengths (chosen: stiff enough to carry the
 *  trunk, damped below the explicit PD's limit for each axis's segment at 1/120 s). */
export function personHoldGains(angle: string): AxisGains {
  // About the thigh's own long axis it turns little inertia (0.02 kg·m²): gentler gains.
  if (angle.includes('HipRotation')) return { kp: 100, kd: 2, limit: 250 };
  if (angle.includes('Hip')) return { kp: 800, kd: 40, limit: 250 };
  if (angle.includes('Knee')) return { kp: 800, kd: 15, limit: 200 };
  if (angle.includes('AnkleInversion')) return { kp: 20, kd: 0.15, limit: 150 };
  return { kp: 100, kd: 0.5, limit: 150 };
}
