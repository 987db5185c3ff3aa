// The gallery's presets (public/presets.json): plain data the page loads and a test replays.
import type { GaitClass } from './diagnostics.ts';
import type { SimulationSettings } from './settings.ts';
import type { IndividualType } from './types.ts';

/** A 30 s judging replay, summarised (made by src/physics/replay.ts; stated by each preset). */
export interface ReplaySummary {
  seconds: number;
  fitness: number;
  /** Along +Z, m. */
  distance: number;
  steps: number;
  alternatingSteps: number;
  fallTime: number | null;
  minPelvisHeight: number;
  /** Feet's horizontal travel while down, m. */
  stanceSlip: number;
  /** With contact "manifold": the feet's slip at their contact points, m (GaitDiagnostics.contactSlip). */
  contactSlip?: number;
  gait: GaitClass;
}

export interface Preset {
  name: string;
  description: string;
  type: IndividualType;
  /** The settings it was evolved under; its F is for these. */
  settings: SimulationSettings;
  genes: number[];
  fitness: number;
  /** The judging replay (src/physics/replay.ts: 30 s, stopAtFall off). */
  replay: ReplaySummary;
}
