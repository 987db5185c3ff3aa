// The effort, smoothness and joint-limit figures an evaluation streams (no trace kept) are those
// read back from the trace of the same walk: positive joint work Σ max(0, τ·Δθ), the RMS rate of
// torque change over every channel and every step after the first, and the time on a limit.
import { galleryWalker } from '../gallery.ts';
import { beforeAll, describe, expect, it } from 'vitest';
import { personBody } from '../../src/core/bodies.ts';
import { legLengthOf } from '../../src/core/body.ts';
import { GRAVITY } from '../../src/core/constants.ts';
import { evaluationFitness } from '../../src/core/fitness.ts';
import { LIMIT_TOLERANCE } from '../../src/core/gait-lab.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

const person = galleryWalker(8);

describe('the effort meters', () => {
  it('stream the positive work and the torque rate that the trace gives, and F counts both', () => {
    const settings = resolveSettings({ ...person.settings, seconds: 3, effortWeight: 1, smoothnessWeight: 0.5, limitWeight: 2 });
    const streamed = simulate(ammo, person.type, person.genes, settings);
    const traced = simulate(ammo, person.type, person.genes, settings, { trace: true });
    const trace = traced.trace!;
    const channels = Object.keys(trace[0]!.torques);
    expect(channels).toHaveLength(6);
    const byName = (values: object) => values as Record<string, number>;
    const joint = (channel: string) => channel.replace('Thigh', 'Hip').replace('Shin', 'Knee').replace('Foot', 'Ankle');
    let work = 0;
    let squares = 0;
    let count = 0;
    for (let i = 1; i < trace.length; i++) {
      const [before, now] = [trace[i - 1]!, trace[i]!];
      for (const channel of channels) {
        const torque = byName(now.torques)[channel]!;
        const angles = [before, now].map((s) => byName(s.joints)[joint(channel)]!);
        work += Math.max(0, torque * (angles[1]! - angles[0]!));
        const rate = (torque - byName(before.torques)[channel]!) / settings.dt;
        squares += rate * rate;
        count++;
      }
    }
    const d = streamed.diagnostics;
    // The first step's work is from the start pose, which the trace does not hold: within it.
    expect(d.positiveWork!).toBeGreaterThanOrEqual(work - 1e-9);
    expect(d.positiveWork! - work).toBeLessThan(0.01 * work);
    expect(d.torqueRateRms!).toBeCloseTo(Math.sqrt(squares / count), 6);
    const body = personBody();
    // The time on a limit: per hinge, the samples within LIMIT_TOLERANCE of one; the largest share.
    const shares = body.joints.map((j) => {
      const { low, high } = j.axes[0]!.limits!;
      const at = trace.filter((s) => {
        const angle = byName(s.joints)[j.name]!;
        return angle <= low + LIMIT_TOLERANCE || angle >= high - LIMIT_TOLERANCE;
      }).length;
      return at / trace.length;
    });
    expect(d.timeAtJointLimit!).toBe(Math.max(...shares));
    expect(d.timeAtJointLimit!).toBeGreaterThan(0);
    const mass = body.segments.reduce((m, s) => m + s.parts.reduce((p, part) => p + part.mass, 0), 0);
    expect(d.relativeTorqueRate!).toBeCloseTo(d.torqueRateRms! / (mass * GRAVITY * legLengthOf(body)), 9);
    // F is the same with or without the trace, and without the smoothness and limit weights
    // exp(0.5·R + 2·share) more.
    expect(traced.fitness).toBe(streamed.fitness);
    const unweighted = simulate(ammo, person.type, person.genes, { ...settings, smoothnessWeight: 0, limitWeight: 0 });
    const charged = Math.exp(-0.5 * d.relativeTorqueRate! - 2 * d.timeAtJointLimit!);
    expect(unweighted.fitness * charged).toBeCloseTo(streamed.fitness, 12);
    expect(evaluationFitness(1, 1, d, { ...settings, gaitReward: false })).toBeCloseTo(
      Math.exp(-d.costOfTransport!) * charged,
      12,
    );
  });
});
