// Holding a spatial body's joint limits (docs/MODEL.md §2.6). Bullet turns a limit on only once
// the joint is past it, hinge and 6-DoF alike, so a light segment under a strong torque overshoots
// by a step of its rate and more. Before every (sub)step each limited axis's nearer limit is armed
// as a one-sided bound on its rate, at most (limit − angle)/Δt towards the limit — the planar
// bodies' speculative limit (joint-limits.ts), here per axis of each universal and ball joint too.
import type { AmmoModule } from './ammo.ts';
import type { Joint, SegmentReader } from './body-builder.ts';
import { LIMIT_SOFTNESS } from './body-builder.ts';
import { SOLVER_ERP, SPECULATIVE_OFFSET } from './joint-limits.ts';
import { readAngles, sixDofLimits } from './spatial-joints.ts';

type SixDof = InstanceType<AmmoModule['btGeneric6DofConstraint']>;
type Vector = InstanceType<AmmoModule['btVector3']>;

/** btGeneric6DofConstraint's angular axes in setParam: 3 + Bullet's X, Y, Z. */
const ANGULAR_AXIS = 3;

interface LimitedSixDof {
  joint: Joint;
  constraint: SixDof;
  /** Bullet's limits per its X, Y, Z (a free axis low > high, a locked one low = high). */
  lower: [number, number, number];
  upper: [number, number, number];
  /** Per Bullet axis: the torque channel (−1: none) and its sign in Bullet's angle, the child's
   *  inertia about the axis through the joint at the start pose (kg·m²), and the angle as last read. */
  channels: [number, number, number];
  signs: [number, number, number];
  inertia: [number, number, number];
  last: [number, number, number];
}

export class SpatialLimits {
  private readonly sixDofs: LimitedSixDof[] = [];
  private readonly hinges: { joint: Joint; inertia: number; last: number }[] = [];
  private readonly angles = [0, 0, 0];
  private readonly bullet = [0, 0, 0];
  /** The limits as armed for the coming step, per Bullet axis. */
  private readonly armedLow = [0, 0, 0];
  private readonly armedHigh = [0, 0, 0];
  private readonly low: Vector;
  private readonly high: Vector;
  private readonly stopErp: number;

  /** When the joints were last read, s (NaN: not yet). */
  private lastTime = Number.NaN;

  constructor(
    ammo: AmmoModule,
    joints: readonly Joint[],
    private readonly reader: SegmentReader,
    scratch: [Vector, Vector],
    /** Each spatial joint axis's inertia about itself at the start pose, kg·m², by joint and axis. */
    axisInertia: (joint: Joint, axis: number) => number,
  ) {
    this.stopErp = ammo.BT_CONSTRAINT_STOP_ERP;
    [this.low, this.high] = scratch;
    for (const joint of joints) {
      const spatial = joint.spatial;
      if (!spatial) continue;
      if (joint.hinge) {
        if (joint.limits) this.hinges.push({ joint, inertia: axisInertia(joint, 0), last: 0 });
        continue;
      }
      const { lower, upper } = sixDofLimits(joint.description, spatial.thirdSign);
      const ball = spatial.kind === 'ball';
      const c = spatial.channels;
      this.sixDofs.push({
        joint,
        constraint: joint.constraint as SixDof,
        lower,
        upper,
        channels: [ball ? c[2]! : -1, c[1]!, c[0]!],
        signs: [spatial.thirdSign, 1, 1],
        inertia: [ball ? axisInertia(joint, 2) : 1, axisInertia(joint, 1), axisInertia(joint, 0)],
        last: [0, 0, 0],
      });
    }
  }

  /** Arms every limited axis for the coming (sub)step of `dt` s at `elapsed` s, with the torque
   *  channels' values: on the side the axis is heading, by its rate since the last reading and
   *  the push its torque gives it over the step (on the nearer side when still). */
  beforeSubstep(heap: Float32Array, elapsed: number, dt: number, channels: Float64Array): void {
    const since = elapsed - this.lastTime;
    this.lastTime = elapsed;
    const heading = (angle: number, last: number, channel: number, sign: number, inertia: number): number => {
      const rate = since > 0 ? (angle - last) / since : 0;
      const push = channel < 0 ? 0 : (sign * channels[channel]! * dt) / inertia;
      return rate + push;
    };
    for (const h of this.hinges) {
      const angle = h.joint.hinge!.getHingeAngle();
      armHinge(h.joint, angle, heading(angle, h.last, h.joint.channel, 1, h.inertia));
      h.last = angle;
    }
    for (const limited of this.sixDofs) this.armSixDof(heap, limited, heading);
  }

  private armSixDof(
    heap: Float32Array,
    { joint, constraint, lower, upper, channels, signs, inertia, last }: LimitedSixDof,
    heading: (angle: number, last: number, channel: number, sign: number, inertia: number) => number,
  ): void {
    const spatial = joint.spatial!;
    readAngles(spatial, this.reader.rotation(heap, joint.parent), this.reader.rotation(heap, joint.child), this.angles);
    // Bullet's X, Y, Z angles: the third axis's (its sign), the second's, the first's.
    const b = this.bullet;
    b[0] = spatial.kind === 'ball' ? spatial.thirdSign * this.angles[2]! : 0;
    b[1] = this.angles[1]!;
    b[2] = this.angles[0]!;
    const low = this.armedLow;
    const high = this.armedHigh;
    for (let i = 0; i < 3; i++) {
      low[i] = lower[i]!;
      high[i] = upper[i]!;
    }
    for (let axis = 0; axis < 3; axis++) {
      const lo = lower[axis]!;
      const hi = upper[axis]!;
      if (lo >= hi) continue;
      const angle = b[axis]!;
      const towards = heading(angle, last[axis]!, channels[axis]!, signs[axis]!, inertia[axis]!);
      last[axis] = angle;
      // A limit past the angle is active now; its error reduction makes its target rate the
      // wanted one: the angle's rate is at most (limit − angle)/Δt towards it (negative inside).
      let erp: number;
      if (armHigh(angle, lo, hi, towards)) {
        high[axis] = angle - SPECULATIVE_OFFSET;
        erp = (angle - hi) / SPECULATIVE_OFFSET;
      } else {
        low[axis] = angle + SPECULATIVE_OFFSET;
        erp = (lo - angle) / SPECULATIVE_OFFSET;
      }
      constraint.setParam(this.stopErp, erp, ANGULAR_AXIS + axis);
    }
    this.low.setValue(low[0]!, low[1]!, low[2]!);
    this.high.setValue(high[0]!, high[1]!, high[2]!);
    constraint.setAngularLowerLimit(this.low);
    constraint.setAngularUpperLimit(this.high);
  }
}

/** A hinge's limit on the side it heads for (`towards`, rad/s; the nearer when 0) armed as
 *  joint-limits.ts's armSpeculativeLimit does. */
function armHinge(joint: Joint, angle: number, towards: number): void {
  const hinge = joint.hinge!;
  const { low, high } = joint.limits!;
  if (armHigh(angle, low, high, towards)) {
    const bias = (high - angle) / (SOLVER_ERP * -SPECULATIVE_OFFSET);
    hinge.setLimit(low, angle - SPECULATIVE_OFFSET, LIMIT_SOFTNESS, bias, 0);
  } else {
    const bias = (low - angle) / (SOLVER_ERP * SPECULATIVE_OFFSET);
    hinge.setLimit(angle + SPECULATIVE_OFFSET, high, LIMIT_SOFTNESS, bias, 0);
  }
}

/** Whether to arm the high limit rather than the low: the one the angle is past, else the one it
 *  heads for (the nearer when still), unless the armed limit would cross the other (Bullet reads
 *  low > high as no limit). Bullet tests the low limit first: past it, only the low can be armed. */
function armHigh(angle: number, low: number, high: number, towards: number): boolean {
  if (angle <= low + SPECULATIVE_OFFSET) return false;
  if (angle >= high - SPECULATIVE_OFFSET) return true;
  return towards > 0 || (towards === 0 && angle > (low + high) / 2);
}
