// The replay that judges a walker (issue "make it walk"): its genome run for 30 s without stopping
// at a fall, summarised. The experiment summary, the presets, the report and the tests share it.
import { classifyGait } from '../core/diagnostics.ts';
import type { ReplaySummary } from '../core/presets.ts';
import type { SimulationSettings } from '../core/settings.ts';
import type { IndividualType } from '../core/types.ts';
import type { AmmoModule } from './ammo.ts';
import { simulate, type SimulationResult } from './simulate.ts';

/** Length of the judging replay, s. */
export const REPLAY_SECONDS = 30;

export type { ReplaySummary };

/** The judging replay's settings: REPLAY_SECONDS, stopAtFall off, and the walker's own walk (the
 *  trials it was optimised under are for its F, not for its replay). */
export function replaySettings(settings: SimulationSettings): SimulationSettings {
  return { ...settings, seconds: REPLAY_SECONDS, stopAtFall: false, trials: [] };
}

/** Replays a genome for REPLAY_SECONDS under `settings` with stopAtFall off. */
export function replayWalker(
  ammo: AmmoModule,
  type: IndividualType,
  genes: readonly number[],
  settings: SimulationSettings,
  options: { trace?: boolean } = {},
): { result: SimulationResult; summary: ReplaySummary } {
  const result = simulate(ammo, type, genes, replaySettings(settings), options);
  const d = result.diagnostics;
  return {
    result,
    summary: {
      seconds: REPLAY_SECONDS,
      fitness: result.fitness,
      distance: d.distance,
      steps: d.steps,
      alternatingSteps: d.alternatingSteps,
      fallTime: d.fallTime,
      minPelvisHeight: d.minPelvisHeight,
      stanceSlip: d.stanceSlip,
      ...(d.contactSlip === undefined ? {} : { contactSlip: d.contactSlip }),
      strides: d.strides ?? 0,
      stridesWithDoubleSupport: d.stridesWithDoubleSupport ?? 0,
      stridesWithFlight: d.stridesWithFlight ?? 0,
      gait: classifyGait(d, result.reference.pelvisHeight),
    },
  };
}
