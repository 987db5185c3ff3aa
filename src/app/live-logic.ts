// The live mode's plain rules (no DOM, no physics): how many physics steps a frame takes, what a
// push is, which edits the walking walker can take, and how the page words a departure from the
// share link's walk.
import type { Departure } from '../physics/live.ts';
import type { Walk } from './share.ts';

/** The push buttons' push: along ±Z on the pelvis centre (thesis axes: +Z is forward). */
export const PUSH = { force: 150, seconds: 0.2 } as const;

/** A drag on the walker pushes it: N per metre dragged along the walk, up to a largest force, N, and
 *  drags shorter than the least, m, are clicks (chosen: a half-metre drag is the buttons' 150 N). */
export const DRAG_PUSH = { newtonsPerMetre: 300, maxForce: 450, leastMetres: 0.03 } as const;

/** The push force, N (+ forward), for a drag of `metres` along the walk; null for a click. */
export function dragPushForce(metres: number): number | null {
  if (!Number.isFinite(metres) || Math.abs(metres) < DRAG_PUSH.leastMetres) return null;
  return Math.max(-DRAG_PUSH.maxForce, Math.min(DRAG_PUSH.maxForce, Math.round(metres * DRAG_PUSH.newtonsPerMetre)));
}

/**
 * Physics steps of `dt` s for a frame that advances the walk by `seconds`, with the time left over
 * from the frames before (`carry`, s); never past the walk's end (`remaining` s). Returns the steps
 * and the new carry (0 at the end).
 */
export function liveSteps(seconds: number, carry: number, dt: number, remaining: number): { steps: number; carry: number } {
  const total = carry + Math.max(0, seconds);
  // A hair of tolerance: 1/60 s of frame at dt 1/120 s is two steps, not one and a remainder.
  const steps = Math.floor(total / dt + 1e-9);
  const left = Math.max(0, Math.ceil(remaining / dt - 1e-9));
  if (steps >= left) return { steps: left, carry: 0 };
  return { steps, carry: Math.max(0, total - steps * dt) };
}

/** Whether the walking walker can take `next` in place of `current`: the same type and settings but
 *  for the slope (genes and slope change live; anything else is another walk from the start). */
export function sameRun(current: Walk, next: Walk): boolean {
  if (current.type !== next.type) return false;
  const a = { ...current.settings, slope: 0 };
  const b = { ...next.settings, slope: 0 };
  return (
    (Object.keys(a) as (keyof typeof a)[]).every((key) => a[key] === b[key]) && Object.keys(b).length === Object.keys(a).length
  );
}

/** The bar's words for the live walk: on the link's walk, or where and how it left it. */
export function describeDeparture(departure: Readonly<Departure> | null): string {
  if (departure === null) return "Live: the share link's walk, bit for bit from the start.";
  const at = `${departure.time.toFixed(2)} s`;
  switch (departure.what) {
    case 'genes':
      return `Edited live at ${at} — the link replays the new genes from the start.`;
    case 'slope':
      return `Tilted live at ${at} — the link replays the new slope from the start.`;
    case 'push':
      return `Pushed at ${at} — the link replays the walk from the start, without the push.`;
  }
}
