// What the page reads and writes as files: the presets gallery (public/presets.json), a genome as
// JSON, and an evolution history as CSV. Pure: parse and format only, tolerant of what others wrote.
import type { EvolutionRun, EvolutionSettings } from '../core/evolution.ts';
import { parseIndividualType, typeInfo, validateGenes } from '../core/genome.ts';
import { DEFAULT_SETTINGS, resolveSettings, type SimulationSettings } from '../core/settings.ts';
import type { Walk } from './share.ts';

export interface Preset extends Walk {
  name: string;
  /** One line on how it was made (may be empty). */
  description: string;
  /** F as the preset's author measured it (shown only; the page simulates again). */
  fitness: number | null;
}

const SETTING_NAMES = new Set(Object.keys(DEFAULT_SETTINGS));

/** A walk's settings from loose data: unknown keys are dropped (a newer writer), the rest checked. */
function looseSettings(value: unknown): SimulationSettings {
  if (value === undefined || value === null) return resolveSettings();
  if (typeof value !== 'object' || Array.isArray(value)) throw new Error('settings must be an object');
  const known = Object.fromEntries(Object.entries(value).filter(([key]) => SETTING_NAMES.has(key)));
  return resolveSettings(known);
}

function message(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** A walk from `{type, settings?, genes}`. @throws Error with a one-line reason. */
export function walkFromData(data: unknown): Walk {
  if (data === null || typeof data !== 'object' || Array.isArray(data)) throw new Error('expected an object with type and genes');
  const record = data as Record<string, unknown>;
  const type = parseIndividualType(record.type);
  if (!Array.isArray(record.genes)) throw new Error('genes must be an array of numbers');
  const genes = validateGenes(type, record.genes);
  return { type, settings: looseSettings(record.settings), genes };
}

/**
 * The presets of public/presets.json (`[{name, type, settings, genes, fitness}]`). Never throws: a
 * file that is not a list gives none; an entry that does not load is skipped, with its reason.
 */
export function parsePresets(data: unknown): { presets: Preset[]; skipped: string[] } {
  const list = Array.isArray(data) ? data : data !== null && typeof data === 'object' && Array.isArray((data as { presets?: unknown }).presets)
    ? ((data as { presets: unknown[] }).presets)
    : null;
  if (list === null) return { presets: [], skipped: data === undefined ? [] : ['presets.json is not a list of presets'] };
  const presets: Preset[] = [];
  const skipped: string[] = [];
  list.forEach((entry, i) => {
    try {
      const walk = walkFromData(entry);
      const record = entry as Record<string, unknown>;
      const name = typeof record.name === 'string' && record.name.trim() !== '' ? record.name.trim() : `Preset ${i + 1}`;
      const fitness = typeof record.fitness === 'number' && Number.isFinite(record.fitness) ? record.fitness : null;
      const description = typeof record.description === 'string' ? record.description.trim() : '';
      presets.push({ ...walk, name, description, fitness });
    } catch (error) {
      skipped.push(`preset ${i + 1}: ${message(error)}`);
    }
  });
  return { presets, skipped };
}

/** What a preset says about the run that found it: the evolution form is set to it on showing the
 *  preset, so that Start evolves the same way (the optimiser's own settings and the seed stay as the
 *  form has them). */
export type PresetSetup = Pick<EvolutionSettings, 'type' | 'optimizer' | 'simulation'>;

/** The optimiser that found a type's presets, from the type's entry (src/core/individual-types.ts). */
export function presetOptimizer(type: Preset['type']): EvolutionSettings['optimizer'] {
  return typeInfo(type).optimizer;
}

export function presetSetup(preset: Preset): PresetSetup {
  return { type: preset.type, optimizer: presetOptimizer(preset.type), simulation: { ...preset.settings } };
}

export const GENOME_FILE_FORMAT = 'walker-genome';

/** A genome as a JSON file the page (and `npm run simulate -- --from`, via `best`) can read back. */
export function genomeJson(walk: Walk, fitness: number | null): string {
  return `${JSON.stringify(
    {
      format: GENOME_FILE_FORMAT,
      version: 1,
      type: walk.type,
      settings: walk.settings,
      genes: walk.genes,
      fitness,
      best: { type: walk.type, genes: walk.genes },
    },
    null,
    2,
  )}\n`;
}

/**
 * A walk from a genome file: this page's own format, a preset entry, or an evolve output file
 * (`{settings: {simulation}, best: {type, genes}}`). @throws Error with a one-line reason.
 */
export function parseGenomeJson(text: string): Walk {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    throw new Error(`not JSON: ${message(error)}`);
  }
  if (data !== null && typeof data === 'object' && !Array.isArray(data)) {
    const record = data as Record<string, unknown>;
    if (record.genes === undefined && record.best !== null && typeof record.best === 'object') {
      const best = record.best as Record<string, unknown>;
      const settings = (record.settings as { simulation?: unknown } | undefined)?.simulation;
      return walkFromData({ type: best.type, genes: best.genes, settings });
    }
  }
  return walkFromData(data);
}

/** The history of a run, one row per generation. Numbers are exact (shortest round-trip decimals). */
export function historyCsv(run: EvolutionRun): string {
  const header = ['generation', 'evaluations', 'best', 'mean', 'best_H', 'best_V', 'best_D', 'best_S', 'best_PA', 'sigma', 'elapsed_s'];
  const rows = run.history.map((r) =>
    [r.generation, r.evaluations, r.best, r.mean, r.bestModules.H, r.bestModules.V, r.bestModules.D, r.bestModules.S, r.bestModules.PA, r.sigma ?? '', r.elapsed ?? '']
      .map(String)
      .join(','),
  );
  return `${[header.join(','), ...rows].join('\n')}\n`;
}
