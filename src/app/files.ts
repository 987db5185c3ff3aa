// What the page reads and writes as files: the presets gallery (public/presets.json), a genome as
// JSON, and an evolution history as CSV. Pure: parse and format only. Every file is checked against
// its schema; a setting a newer writer added is ignored and reported, not silently dropped.
import * as v from 'valibot';
import type { EvolutionRun, EvolutionSettings } from '../core/evolution.ts';
import { validateGenes } from '../core/genome.ts';
import {
  finiteNumber,
  individualTypeSchema,
  InputError,
  parse,
  parseJsonText,
  runFileSchema,
  shownValue,
  simulationSettingsSchema,
  versionProblem,
} from '../core/schemas.ts';
import { DEFAULT_SETTINGS, resolveSettings, type SimulationSettings } from '../core/settings.ts';
import type { IndividualType } from '../core/types.ts';
import type { Walk } from './share.ts';

export interface Preset extends Walk {
  name: string;
  /** One line on how it was made (may be empty). */
  description: string;
  /** F as the preset's author measured it (shown only; the page simulates again). */
  fitness: number | null;
}

const SETTING_NAMES = new Set(Object.keys(DEFAULT_SETTINGS));

/** A walk read from a file, with what was ignored in it (e.g. a setting of a newer writer). */
export interface ReadWalk {
  walk: Walk;
  /** The optimiser that found it, when the file says (a run file). */
  optimizer?: EvolutionSettings['optimizer'];
  /** One line each, naming the field. */
  ignored: string[];
}

/** Settings from a file: unknown keys (a newer writer's) are set apart to be reported, the rest checked. */
function fileSettings(value: unknown, path: string): { settings: unknown; ignored: string[] } {
  if (value === undefined || value === null || typeof value !== 'object' || Array.isArray(value)) return { settings: value ?? {}, ignored: [] };
  const entries = Object.entries(value);
  const ignored = entries.filter(([key]) => !SETTING_NAMES.has(key)).map(([key]) => `${path}.${key.slice(0, 32)} (not a setting this page knows; ignored)`);
  return { settings: Object.fromEntries(entries.filter(([key]) => SETTING_NAMES.has(key))), ignored };
}

const optionalText = v.optional(v.string());

/** A preset entry of public/presets.json, or a walk file: `{type, settings?, genes}` and a preset's own fields. */
const walkEntrySchema = v.strictObject({
  name: optionalText,
  description: optionalText,
  type: individualTypeSchema,
  settings: v.optional(simulationSettingsSchema),
  genes: v.array(v.unknown()),
  fitness: v.optional(v.nullable(finiteNumber)),
  /** What npm run presets measured over the judging replay (shown nowhere; kept by the file). */
  replay: v.optional(v.record(v.string(), v.unknown())),
});

/** The page's own genome file (genomeJson). */
const genomeFileSchema = v.strictObject({
  format: v.literal('walker-genome'),
  version: v.literal(1),
  type: individualTypeSchema,
  settings: simulationSettingsSchema,
  genes: v.array(v.unknown()),
  fitness: v.nullable(finiteNumber),
  best: v.optional(v.strictObject({ type: individualTypeSchema, genes: v.array(v.unknown()) })),
});

/** The best walker of an evolve output file, read loosely: `{settings: {simulation}, best: {type, genes}}`. */
const evolveBestSchema = v.looseObject({
  settings: v.optional(v.looseObject({ simulation: v.optional(simulationSettingsSchema) })),
  best: v.looseObject({ type: individualTypeSchema, genes: v.array(v.unknown()) }),
});

function walkOf(type: IndividualType, settings: SimulationSettings | undefined, genes: readonly unknown[]): Walk {
  try {
    return { type, settings: settings ?? resolveSettings(), genes: validateGenes(type, genes) };
  } catch (error) {
    throw new InputError(`genes: ${message(error)}`);
  }
}

function message(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** A walk from a preset entry or `{type, settings?, genes}`. @throws InputError with a one-line reason. */
export function walkFromEntry(data: unknown): ReadWalk {
  const record = data !== null && typeof data === 'object' && !Array.isArray(data) ? (data as Record<string, unknown>) : null;
  const { settings, ignored } = fileSettings(record?.settings, 'settings');
  const entry = parse(walkEntrySchema, record ? { ...record, ...(record.settings === undefined ? {} : { settings }) } : data);
  return { walk: walkOf(entry.type, entry.settings, entry.genes), ignored };
}

/**
 * The presets of public/presets.json (`[{name, type, settings, genes, fitness}]`). Never throws: a
 * file that is not a list gives none; an entry that does not load is skipped, with its reason.
 */
export function parsePresets(data: unknown): { presets: Preset[]; skipped: string[]; ignored: string[] } {
  const list = Array.isArray(data) ? data : data !== null && typeof data === 'object' && Array.isArray((data as { presets?: unknown }).presets)
    ? ((data as { presets: unknown[] }).presets)
    : null;
  if (list === null) return { presets: [], skipped: data === undefined ? [] : ['presets.json is not a list of presets'], ignored: [] };
  const presets: Preset[] = [];
  const skipped: string[] = [];
  const ignored: string[] = [];
  list.forEach((entry, i) => {
    try {
      const read = walkFromEntry(entry);
      const record = entry as Record<string, unknown>;
      const name = typeof record.name === 'string' && record.name.trim() !== '' ? record.name.trim() : `Preset ${i + 1}`;
      const fitness = typeof record.fitness === 'number' ? record.fitness : null;
      const description = typeof record.description === 'string' ? record.description.trim() : '';
      presets.push({ ...read.walk, name, description, fitness });
      ignored.push(...read.ignored.map((line) => `preset ${i + 1}: ${line}`));
    } catch (error) {
      skipped.push(`preset ${i + 1}: ${message(error)}`);
    }
  });
  return { presets, skipped, ignored };
}

/** What a preset says about the run that found it: the evolution form is set to it on showing the
 *  preset, so that Start evolves the same way (the optimiser's own settings and the seed stay as the
 *  form has them). */
export type PresetSetup = Pick<EvolutionSettings, 'type' | 'optimizer' | 'simulation'>;

/** The optimiser that found a type's presets: CMA-ES for the type-6 walker (the GA did not find a
 *  gait there), the GA for the thesis's types 1–5. */
export function presetOptimizer(type: Preset['type']): EvolutionSettings['optimizer'] {
  return type === 6 ? 'cmaes' : 'ga';
}

export function presetSetup(preset: Walk, optimizer = presetOptimizer(preset.type)): PresetSetup {
  return { type: preset.type, optimizer, simulation: { ...preset.settings } };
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

/** Largest genome or run file read, characters (a thesis-sized run file is about 2 MB). */
export const MAX_FILE_CHARACTERS = 20_000_000;

/**
 * A walk from a genome file: this page's own format, a preset entry, an evolve or experiment output
 * file (its best walker). @throws InputError with a one-line reason naming the field.
 */
export function parseGenomeJson(text: string): ReadWalk {
  if (text.length > MAX_FILE_CHARACTERS) throw new InputError(`too large (${text.length} characters; at most ${MAX_FILE_CHARACTERS})`);
  const data = parseJsonText(text);
  if (data === null || typeof data !== 'object' || Array.isArray(data)) throw new InputError(`expected an object (a genome, a preset or a run file), got ${shownValue(data)}`);
  const record = data as Record<string, unknown>;
  if (record.format !== undefined) {
    if (record.format !== GENOME_FILE_FORMAT) throw new InputError(`format: expected '${GENOME_FILE_FORMAT}', got ${shownValue(record.format)}`);
    const { settings, ignored } = fileSettings(record.settings, 'settings');
    const file = parse(genomeFileSchema, { ...record, settings });
    return { walk: walkOf(file.type, file.settings, file.genes), ignored };
  }
  if (record.state !== undefined) {
    const version = versionProblem(record);
    if (version) throw new InputError(version);
    const run = parse(runFileSchema, record);
    if (!run.best) throw new InputError('best: the run has no best walker yet (no generation finished)');
    return { walk: walkOf(run.best.type, run.settings.simulation, run.best.genes), optimizer: run.settings.optimizer, ignored: [] };
  }
  if (record.genes === undefined && record.best !== undefined) {
    const simulation = (record.settings as { simulation?: unknown } | undefined)?.simulation;
    const { settings, ignored } = fileSettings(simulation, 'settings.simulation');
    const withSettings = simulation === undefined ? record : { ...record, settings: { ...(record.settings as object), simulation: settings } };
    const file = parse(evolveBestSchema, withSettings);
    return { walk: walkOf(file.best.type, file.settings?.simulation, file.best.genes), ignored };
  }
  return walkFromEntry(data);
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
