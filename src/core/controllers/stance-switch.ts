// The stance/swing switching shared by the state machines (types 6 and 7): each leg is in stance or
// in swing; the stance passes to the swing leg when its foot touches down after the half-cycle's
// early part, or when the half-cycle has lasted too long.
import { FOOT_CONTACT } from '../constants.ts';
import type { TraceSample } from '../types.ts';

/** A half-cycle lasts at most this long, s, even without a touch-down (chosen). */
export const MAX_HALF_CYCLE = 1.2;

export interface StancePhase {
  /** Which leg is in stance. */
  stance: 'left' | 'right';
  /** Time since the stance began, s. */
  elapsed: number;
  /** Touch-downs that switched the stance. */
  switches: number;
}

/** Tracks the stance across steps; `update` returns 0 in the early part of the half-cycle, 1 after. */
export function createStanceSwitch(earlyDuration: number) {
  let early = earlyDuration;
  const phase: StancePhase = { stance: 'left', elapsed: 0, switches: 0 };
  // Contact with hysteresis, as the gait diagnostics read it; both feet start on the ground.
  const contact = { left: true, right: true };
  return {
    phase,
    /** Advances by dt (s) with the feet as `state` has them. */
    update(dt: number, state: TraceSample): 0 | 1 {
      const touched = { left: false, right: false };
      for (const side of ['left', 'right'] as const) {
        const clearance = side === 'left' ? state.leftFootClearance : state.rightFootClearance;
        if (contact[side] && clearance > FOOT_CONTACT.liftOffClearance) contact[side] = false;
        else if (!contact[side] && clearance < FOOT_CONTACT.touchDownClearance) {
          contact[side] = true;
          touched[side] = true;
        }
      }
      phase.elapsed += dt;
      const swing = phase.stance === 'left' ? 'right' : 'left';
      if ((phase.elapsed >= early && touched[swing]) || phase.elapsed >= MAX_HALF_CYCLE) {
        phase.stance = swing;
        phase.elapsed = 0;
        phase.switches++;
      }
      return phase.elapsed >= early ? 1 : 0;
    },
    /** A new length of the half-cycle's early part, s, from the next update on (the current
     *  half-cycle keeps its elapsed time, so it may pass into its late part at once). */
    setEarlyDuration(seconds: number): void {
      early = seconds;
    },
  };
}
