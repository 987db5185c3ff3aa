// Both experiments with the thesis's cases, and the restitution-loss search: the one flow that the
// command line (src/cli/verify.ts) and the page (src/app/verify-page.ts) present.
import type { AmmoModule } from '../physics/ammo.ts';
import { restitutionLossSpeed } from './analytic.ts';
import { FRICTION_THESIS_CASES, runFrictionCase, type FrictionResult, type FrictionSettings } from './friction.ts';
import {
  DEFAULT_RESTITUTION_SETTINGS,
  RESTITUTION_THESIS_CASES,
  runRestitutionCase,
  type RestitutionResult,
  type RestitutionSettings,
} from './restitution.ts';
import { findRestitutionLossSpeed, measureContactBreakingThreshold, type LossSpeedResult } from './restitution-threshold.ts';
import { THESIS_RESTITUTION, thesisTable1Row, type ThesisRestitutionRow } from './thesis-reference.ts';

export interface RestitutionComparison {
  result: RestitutionResult;
  /** The thesis's Table 1 row for the same case, if it has one. */
  thesis: ThesisRestitutionRow | undefined;
}

export interface LossSpeedFinding {
  /** The bisection over v_i. */
  search: LossSpeedResult;
  /** B/((1 + e)·Δt), m/s, from the measured contact breaking threshold B. */
  modelSpeed: number;
}

export interface VerificationReport {
  friction: FrictionResult[];
  restitution: RestitutionComparison[];
  /** Bullet's contact breaking threshold for the sphere, m (measured). */
  contactBreakingThreshold: number;
  /** One per thesis e, at the restitution experiment's Δt; empty if not asked for. */
  lossSpeeds: LossSpeedFinding[];
}

export interface VerificationOptions {
  friction?: Partial<FrictionSettings>;
  restitution?: Partial<RestitutionSettings>;
  /** Run the bisection for the restitution-loss speed (about a second per e). Default true. */
  findLossSpeeds?: boolean;
}

/** The friction experiment: every thesis case (thesis §2.1.2.2, Figs. 2–4). */
export function runFrictionVerification(ammo: AmmoModule, settings?: Partial<FrictionSettings>): FrictionResult[] {
  return FRICTION_THESIS_CASES.map((frictionCase) => runFrictionCase(ammo, frictionCase, settings));
}

export type RestitutionVerification = Pick<VerificationReport, 'restitution' | 'contactBreakingThreshold' | 'lossSpeeds'>;

/** The restitution experiment: every thesis case beside Table 1, and the speeds below which e is lost. */
export function runRestitutionVerification(
  ammo: AmmoModule,
  options: Pick<VerificationOptions, 'restitution' | 'findLossSpeeds'> = {},
): RestitutionVerification {
  const restitution = RESTITUTION_THESIS_CASES.map((restitutionCase) => ({
    result: runRestitutionCase(ammo, restitutionCase, options.restitution),
    thesis: thesisTable1Row(restitutionCase.initialVelocity, restitutionCase.restitution),
  }));
  const radius = options.restitution?.sphereRadius ?? DEFAULT_RESTITUTION_SETTINGS.sphereRadius;
  const timeStep = options.restitution?.timeStep ?? DEFAULT_RESTITUTION_SETTINGS.timeStep;
  const contactBreakingThreshold = measureContactBreakingThreshold(ammo, radius);
  const lossSpeeds =
    options.findLossSpeeds === false
      ? []
      : THESIS_RESTITUTION.restitutions.map((e) => ({
          search: findRestitutionLossSpeed(ammo, e, { timeStep, overrides: options.restitution }),
          modelSpeed: restitutionLossSpeed(contactBreakingThreshold, e, timeStep),
        }));
  return { restitution, contactBreakingThreshold, lossSpeeds };
}

/** Both experiments, as the command line and the page present them. */
export function runVerification(ammo: AmmoModule, options: VerificationOptions = {}): VerificationReport {
  return { friction: runFrictionVerification(ammo, options.friction), ...runRestitutionVerification(ammo, options) };
}
