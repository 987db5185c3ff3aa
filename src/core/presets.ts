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
  /** Strides, those with double support and those with a flight (GaitDiagnostics); absent in
   *  replays summarised before them, whose gait was classified without them. */
  strides?: number;
  stridesWithDoubleSupport?: number;
  stridesWithFlight?: number;
  gait: GaitClass;
}

export interface Preset {
  name: string;
  description: string;
  /** In the gallery's first row, named for what it does (a visitor's pick); the others are behind
   *  "more". Set by src/cli/presets.ts's curation, which every regeneration applies again. */
  featured?: string;
  type: IndividualType;
  /** The settings it was evolved under; its F is for these. */
  settings: SimulationSettings;
  genes: number[];
  fitness: number;
  /** The judging replay (src/physics/replay.ts: 30 s, stopAtFall off). */
  replay: ReplaySummary;
}

/** The gallery's first row, in this order: a handful of walkers a visitor would pick, named for
 *  what they do (keyed by their preset's name); every other preset is behind "more". The first is
 *  the walker the page opens on (openingPreset). npm run presets applies it on every regeneration,
 *  to the presets it keeps as well. */
export const FEATURED: readonly { preset: string; title: string }[] = [
  { preset: 'A body with a trunk and smooth joints (type 8)', title: 'Walks with a trunk, feet and smooth joints' },
  { preset: 'A body with a trunk and smoother joints (type 8)', title: 'Lands on its heels and walks on a straight knee' },
  {
    preset: "Walker that balances on its own, SIMBICON's feedback signs (type 7)",
    title: 'Balances on its own and takes a shove',
  },
  { preset: "Walker, thesis's knee (type 6)", title: 'Runs by feeling the ground with its feet' },
  { preset: 'Walker on its own (type 7)', title: 'Walks with nothing holding it up' },
  { preset: 'Thesis type 5', title: "The thesis's Fourier walker: lurches 11 m, then falls" },
];

/** A gallery entry as far as its place goes (the page's and the file's presets alike). */
interface Placed {
  name: string;
  featured?: string | null;
}

/** The featured presets of a gallery, in FEATURED's order (one not in FEATURED last, as listed). */
export function featuredInOrder<T extends Placed>(presets: readonly T[]): T[] {
  const rank = (p: T) => {
    const i = FEATURED.findIndex((f) => f.preset === p.name);
    return i < 0 ? FEATURED.length : i;
  };
  return presets.filter((p) => p.featured != null).sort((a, b) => rank(a) - rank(b));
}

/** The walker the page opens on a first visit: the gallery's first featured one (FEATURED's first,
 *  the body with a trunk), else its first. */
export function openingPreset<T extends Placed>(presets: readonly T[]): T | undefined {
  return featuredInOrder(presets)[0] ?? presets[0];
}

/** The presets, in their order, each featured one titled from FEATURED and no other. */
export function curate(presets: readonly Preset[]): Preset[] {
  return presets.map((preset): Preset => {
    const { featured: _, ...rest } = preset;
    const feature = FEATURED.find((f) => f.preset === preset.name);
    return feature ? { ...rest, featured: feature.title } : rest;
  });
}
