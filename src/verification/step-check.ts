// Is a step of Δt really a step of Δt? `stepSimulation(dt)` with default arguments steps by 1/60 s
// (docs/MODEL.md §11); this measures what the verification world's `step` does.
import type { AmmoModule } from '../physics/ammo.ts';
import { VerificationWorld } from './verification-world.ts';

export interface StepDisplacement {
  /** Displacement along Z, m, of a free body moving at `speed` after `steps` steps (g = 0). */
  measured: number;
  /** speed·steps·Δt, m. */
  expected: number;
}

/** Moves a free sphere at `speed` m/s for `steps` steps of `timeStep` s, with no gravity and no ground. */
export function measureStepDisplacement(ammo: AmmoModule, timeStep: number, speed: number, steps = 1): StepDisplacement {
  const scene = new VerificationWorld(ammo, 0);
  try {
    const body = scene.addBody(scene.createSphereShape(0.5), { mass: 1, position: [0, 10, 0], friction: 0, restitution: 0 });
    scene.setLinearVelocity(body, [0, 0, speed]);
    for (let step = 0; step < steps; step++) scene.step(timeStep);
    return { measured: scene.position(body)[2], expected: speed * steps * timeStep };
  } finally {
    scene.release();
  }
}
