// Where does this build lose the coefficient of restitution? The answer depends on where the
// contact point is first found, i.e. on the start position modulo one step of travel, so the
// search tries several start gaps per speed and bisects on "bounces from at least one of them".
import type { AmmoModule } from '../physics/ammo.ts';
import { runRestitutionCase, type RestitutionSettings } from './restitution.ts';
import { VerificationWorld } from './verification-world.ts';

export interface LossSpeedSearch {
  /** e */
  restitution: number;
  /** Physics step Δt, s. */
  timeStep: number;
  /** Bracket of approach speeds, m/s: e is expected lost at `lowSpeed` and kept at `highSpeed`. */
  lowSpeed: number;
  highSpeed: number;
  /** Stop when the bracket is narrower than this, m/s. */
  speedTolerance: number;
  /** Start gaps tried per speed, spread evenly over one step of travel u·Δt. */
  startPhases: number;
  /** Smallest start gap, m; above the contact band (≈ 0.035 m for r = 1 m) so every phase is free. */
  baseGap: number;
  /** Other settings of the runs (sphere, friction). */
  overrides?: Partial<RestitutionSettings>;
}

export const DEFAULT_LOSS_SPEED_SEARCH: Omit<LossSpeedSearch, 'restitution'> = {
  timeStep: 0.001,
  lowSpeed: 0.1,
  highSpeed: 200,
  speedTolerance: 0.01,
  startPhases: 32,
  baseGap: 0.1,
};

export interface LossSpeedResult {
  search: LossSpeedSearch;
  /**
   * 'found': below `lossSpeed` the sphere loses e from every start tried, above it some start
   * bounces. 'never-lost': it bounces already at lowSpeed. 'always-lost': not even at highSpeed.
   */
  status: 'found' | 'never-lost' | 'always-lost';
  /** m/s: the bracket's midpoint when found; undefined otherwise. */
  lossSpeed: number | undefined;
  /** Final bracket, m/s: lost at [0], bounced at [1]. */
  bracket: [number, number];
  /** Restitution runs made. */
  runs: number;
}

/** Does a sphere at `approachSpeed` m/s bounce (e_measured ≥ BOUNCE_FRACTION) from at least one start phase? */
export function bouncesFromSomeStart(
  ammo: AmmoModule,
  approachSpeed: number,
  search: LossSpeedSearch,
  countRun: () => void = () => {},
): boolean {
  const travelPerStep = approachSpeed * search.timeStep;
  for (let phase = 0; phase < search.startPhases; phase++) {
    countRun();
    const result = runRestitutionCase(
      ammo,
      { initialVelocity: -approachSpeed, restitution: search.restitution },
      { ...search.overrides, timeStep: search.timeStep, startGap: search.baseGap + (phase / search.startPhases) * travelPerStep },
    );
    if (result.bounced) return true;
  }
  return false;
}

/** Bisection over the approach speed for the speed below which e is lost from every start. */
export function findRestitutionLossSpeed(
  ammo: AmmoModule,
  restitution: number,
  options: Partial<Omit<LossSpeedSearch, 'restitution'>> = {},
): LossSpeedResult {
  const search: LossSpeedSearch = { ...DEFAULT_LOSS_SPEED_SEARCH, ...options, restitution };
  let runs = 0;
  const countRun = (): void => {
    runs++;
  };
  let lost = search.lowSpeed;
  let kept = search.highSpeed;
  if (bouncesFromSomeStart(ammo, lost, search, countRun)) {
    return { search, status: 'never-lost', lossSpeed: undefined, bracket: [lost, lost], runs };
  }
  if (!bouncesFromSomeStart(ammo, kept, search, countRun)) {
    return { search, status: 'always-lost', lossSpeed: undefined, bracket: [kept, kept], runs };
  }
  while (kept - lost > search.speedTolerance) {
    const middle = (lost + kept) / 2;
    if (bouncesFromSomeStart(ammo, middle, search, countRun)) kept = middle;
    else lost = middle;
  }
  return { search, status: 'found', lossSpeed: (lost + kept) / 2, bracket: [lost, kept], runs };
}

/**
 * Bullet's contact breaking threshold for a sphere over the ground, m, measured: the gap at which
 * its first contact point appears when it creeps toward the ground at `creepSpeed` m/s (the
 * resolution is one step of travel, creepSpeed·Δt).
 */
export function measureContactBreakingThreshold(ammo: AmmoModule, sphereRadius = 1, creepSpeed = 0.01, timeStep = 0.001): number {
  const scene = new VerificationWorld(ammo, 0);
  try {
    scene.addGroundPlane(1, 0);
    const startGap = 0.2 * sphereRadius;
    const sphere = scene.addBody(scene.createSphereShape(sphereRadius), {
      mass: 1,
      position: [0, sphereRadius + startGap, 0],
      friction: 0,
      restitution: 0,
    });
    scene.setLinearVelocity(sphere, [0, -creepSpeed, 0]);
    const maxSteps = Math.ceil(startGap / (creepSpeed * timeStep)) + 1;
    for (let step = 0; step < maxSteps; step++) {
      scene.step(timeStep);
      const gap = scene.closestContactDistance();
      if (gap !== undefined) return gap;
    }
    throw new Error('the sphere reached the ground without a contact point');
  } finally {
    scene.release();
  }
}
