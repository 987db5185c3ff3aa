import { describe, expect, it } from 'vitest';
import {
  BALANCE_GENES,
  BALANCE_TORQUE_LIMIT,
  createBalanceController,
  decodeBalance,
  pelvisPdTorque,
  type BalanceParams,
} from '../../../src/core/controllers/balance.ts';
import { FOOT_CONTACT, PELVIS_INERTIA } from '../../../src/core/constants.ts';
import type { PelvisPdMode } from '../../../src/core/settings.ts';
import { typeInfo, validateGenes } from '../../../src/core/genome.ts';
import { Random } from '../../../src/core/random.ts';
import { sample } from '../trace-fixtures.ts';

const params: BalanceParams = {
  earlyDuration: 0.2,
  swingThigh: [0.5, 0.3],
  swingKnee: [-1, -0.1],
  stanceKnee: [-0.05, 0],
  feedbackDistance: 1,
  feedbackVelocity: 0.5,
  pelvisTarget: 0.05,
  pelvisKp: 300,
  pelvisKd: 20,
  hipKp: 100,
  hipKd: 10,
  kneeKp: 50,
  kneeKd: 5,
};

const DT = 1 / 120;

describe('type 7: the balancing state machine', () => {
  it('has 16 named genes in range, decoded in order', () => {
    expect(typeInfo(7).geneCount).toBe(BALANCE_GENES.length);
    const genes = BALANCE_GENES.map((g) => (g.min + g.max) / 2);
    expect(validateGenes(7, genes)).toEqual(genes);
    const decoded = decodeBalance(genes);
    expect(decoded.earlyDuration).toBe(genes[0]);
    expect(decoded.pelvisTarget).toBe(genes[9]);
    expect(decoded.kneeKd).toBe(genes[15]);
  });

  it('turns the pelvis by the hips alone: their reaction on it is the PD on its pitch in the world', () => {
    const controller = createBalanceController(params);
    controller.torquesAt(0, sample({ t: 0 }));
    // The pelvis tipped back 0.1 rad in one step; the hips hold world angles, not relative ones.
    const state = sample({ t: DT });
    state.pelvisPitch = -0.1;
    state.joints.leftHip = 0.1;
    state.joints.rightHip = 0.1;
    const tq = controller.torquesAt(DT, state);
    const rate = -0.1 / DT;
    const wanted = params.pelvisKp * (params.pelvisTarget - -0.1) - params.pelvisKd * rate;
    const pelvisTorque = Math.max(-BALANCE_TORQUE_LIMIT, Math.min(BALANCE_TORQUE_LIMIT, wanted));
    expect(-(tq.leftThigh + tq.rightThigh)).toBeCloseTo(pelvisTorque, 10);
    // The swing thigh (right) was at world angle 0 both times: its PD sees no motion, and gets what
    // the stance hip's limit leaves after the pelvis.
    const swingTarget = params.swingThigh[0] + params.feedbackDistance * (state.pelvis[2] - state.leftFoot[2]);
    const swingWanted = Math.min(BALANCE_TORQUE_LIMIT, params.hipKp * swingTarget);
    expect(tq.rightThigh).toBeCloseTo(Math.min(BALANCE_TORQUE_LIMIT - pelvisTorque, swingWanted), 10);
    expect(Math.abs(tq.leftThigh)).toBeLessThanOrEqual(BALANCE_TORQUE_LIMIT);
  });

  // The pelvis alone, as Bullet integrates it (semi-implicit Euler: the rate first, then the pitch),
  // turned only by the capped PD on the rate measured as the last step's difference, as the
  // controller measures it.
  function pelvisAlone(mode: PelvisPdMode, kp: number, kd: number, steps: number) {
    const p = { ...params, pelvisTarget: 0, pelvisKp: kp, pelvisKd: kd };
    let pitch = 0.3;
    let rate = 0;
    let capped = 0;
    let signChanges = 0;
    let lastTorque = 0;
    for (let i = 0; i < steps; i++) {
      const wanted = pelvisPdTorque(p, mode, pitch, rate, DT);
      const torque = Math.max(-BALANCE_TORQUE_LIMIT, Math.min(BALANCE_TORQUE_LIMIT, wanted));
      if (Math.abs(torque) === BALANCE_TORQUE_LIMIT) capped++;
      if (torque * lastTorque < 0) signChanges++;
      lastTorque = torque;
      const before = pitch;
      pitch += DT * (rate + (DT * torque) / PELVIS_INERTIA);
      rate = (pitch - before) / DT;
    }
    return { pitch, rate, capped, signChanges };
  }

  it('explicit pelvis PD: the old formula; with kd·Δt/I > 2 it chatters between the caps', () => {
    const p = { ...params, pelvisTarget: 0.1 };
    expect(pelvisPdTorque(p, 'explicit', -0.2, 3, DT)).toBe(p.pelvisKp * (0.1 - -0.2) - p.pelvisKd * 3);
    // The pelvis's inertia is a 10 kg sphere's of radius 8.7 cm: kd = 60 gives kd·Δt/I ≈ 17.
    expect((60 * DT) / PELVIS_INERTIA).toBeGreaterThan(2);
    const chatter = pelvisAlone('explicit', 300, 60, 240);
    expect(chatter.signChanges).toBeGreaterThan(200);
    expect(chatter.capped).toBeGreaterThan(200);
    // Below the bound it settles.
    const calm = pelvisAlone('explicit', 300, 2, 240);
    expect(Math.abs(calm.pitch)).toBeLessThan(1e-3);
  });

  it('stable pelvis PD: settles from 0.3 rad within 25 s for every gain in the genes’ ranges', () => {
    const kp = BALANCE_GENES.find((g) => g.name === 'bal.pelvis.kp')!;
    const kd = BALANCE_GENES.find((g) => g.name === 'bal.pelvis.kd')!;
    for (const p of [kp.min, (kp.min + kp.max) / 2, kp.max])
      for (const d of [kd.min, 1, (kd.min + kd.max) / 2, kd.max]) {
        const settled = pelvisAlone('stable', p, d, 3000);
        expect(Math.abs(settled.pitch), `kp ${p}, kd ${d}`).toBeLessThan(1e-3);
        expect(Math.abs(settled.rate), `kp ${p}, kd ${d}`).toBeLessThan(1e-2);
      }
    // It is the gains on the state at the step's end, τ = kp(e − Δt·ω′) − kd·ω′, ω′ = ω + Δt·τ/I.
    const torque = pelvisPdTorque(params, 'stable', -0.2, 3, DT);
    const rateAtEnd = 3 + (DT * torque) / PELVIS_INERTIA;
    const atEnd = params.pelvisKp * (params.pelvisTarget + 0.2 - DT * rateAtEnd) - params.pelvisKd * rateAtEnd;
    expect(torque).toBeCloseTo(atEnd, 10);
    // At a vanishing step it is the explicit PD.
    expect(pelvisPdTorque(params, 'stable', -0.2, 3, 1e-9)).toBeCloseTo(pelvisPdTorque(params, 'explicit', -0.2, 3, 1e-9), 4);
  });

  it('never asks any joint for more than its limit, and gives the pelvis priority over the swing leg', () => {
    const rng = new Random(3);
    const controller = createBalanceController({ ...params, pelvisKp: 800, hipKp: 600, kneeKp: 400 });
    for (let k = 0; k < 500; k++) {
      const state = sample({ t: k * DT, leftFootClearance: rng.next() * 0.05, rightFootClearance: rng.next() * 0.05 });
      state.pelvisPitch = (rng.next() - 0.5) * 2;
      state.joints.leftHip = (rng.next() - 0.5) * 1.6;
      state.joints.rightHip = (rng.next() - 0.5) * 1.6;
      state.joints.leftKnee = -rng.next() * 2;
      state.joints.rightKnee = -rng.next() * 2;
      const tq = controller.torquesAt(k * DT, state);
      for (const value of Object.values(tq)) expect(Math.abs(value)).toBeLessThanOrEqual(BALANCE_TORQUE_LIMIT + 1e-12);
    }
  });

  it('hands the stance to the swing leg at its touch-down after the early part, not before', () => {
    const controller = createBalanceController(params);
    let t = 0;
    const step = (left: number, right: number) => {
      controller.torquesAt(t, sample({ t, leftFootClearance: left, rightFootClearance: right }));
      t += DT;
    };
    step(0, 0);
    const up = FOOT_CONTACT.liftOffClearance + 0.01;
    step(0, up);
    step(0, 0); // a touch-down in the early part does not switch
    expect(controller.phase.stance).toBe('left');
    step(0, up);
    while (t < params.earlyDuration + DT) step(0, up);
    step(0, 0);
    expect(controller.phase.stance).toBe('right');
    expect(controller.phase.switches).toBe(1);
  });
});
