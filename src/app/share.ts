// Share links: the walk on screen (individual type, the settings that change the walk, every gene) in
// the URL hash, so that opening the link reproduces the same F to the last digit.
//
// Format, version 1 ('/'-separated fields, each `key=value` after the version):
//   #v1/t=3/s=4/dt=0.008333333333333333/it=10/tq=segment/ph=seed/kn=thesis/fall=0/gr=0/lim=motor/pv=locked/push=/sl=0/vt=0.7/tr=/ct=height/g=1.5,-0.25,…
// Numbers are written as the shortest decimal that reads back as the same float64 (String(x), with
// −0 kept), so the round trip is exact. Pure: no DOM.
import { GenomeError, parseIndividualType, typeInfo } from '../core/genome.ts';
import { DEFAULT_SETTINGS, resolveSettings, SettingsError, type SimulationSettings } from '../core/settings.ts';
import { shownValue } from '../core/schemas.ts';
import type { Walk } from '../core/walk-files.ts';
import { INDIVIDUAL_TYPES, type IndividualType } from '../core/types.ts';

export const SHARE_VERSION = 1;

/** What a share link holds: everything that decides the walk and its F. */
export type { Walk };

export interface DecodedLink {
  /** The walk of the link, or the nearest valid walk when it had problems. */
  walk: Walk;
  /** One line per problem found; empty when the link was read exactly. */
  problems: string[];
  /** How `walk` was made from a faulty link, e.g. "genes 34–37 taken from the walker shown before". */
  repairs: string[];
}

/** Short keys of the settings in the link, in the order written. A setting not listed here (added
 *  to SimulationSettings later) is written under its own name, so that no setting is ever left out. */
const SHORT_KEYS: Partial<Record<keyof SimulationSettings, string>> = {
  seconds: 's',
  dt: 'dt',
  solverIterations: 'it',
  torqueMode: 'tq',
  phaseMode: 'ph',
  knee: 'kn',
  stopAtFall: 'fall',
  gaitReward: 'gr',
  limits: 'lim',
  pelvis: 'pv',
  pushes: 'push',
  slope: 'sl',
  targetSpeed: 'vt',
  trials: 'tr',
  contact: 'ct',
  slipWeight: 'sw',
  actuation: 'ac',
  alternationWeight: 'aw',
  pelvisPd: 'pp',
  trialScore: 'ts',
};

/** Settings every v1 link carries; the others were added later and default when absent. */
const REQUIRED_SETTINGS: ReadonlySet<keyof SimulationSettings> = new Set([
  'seconds',
  'dt',
  'torqueMode',
  'phaseMode',
  'knee',
  'stopAtFall',
]);

/** Every setting, in the order written: the short-keyed ones first. */
const SETTING_NAMES: readonly (keyof SimulationSettings)[] = (() => {
  const all = Object.keys(DEFAULT_SETTINGS) as (keyof SimulationSettings)[];
  const short = (Object.keys(SHORT_KEYS) as (keyof SimulationSettings)[]).filter((name) => all.includes(name));
  return [...short, ...all.filter((name) => !short.includes(name))];
})();

function settingKey(name: keyof SimulationSettings): string {
  return SHORT_KEYS[name] ?? name;
}

const SETTING_BY_KEY = new Map<string, keyof SimulationSettings>(SETTING_NAMES.map((name) => [settingKey(name), name]));

const DECIMAL = /^-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;

/** The shortest decimal that reads back as exactly `x` (String(x) drops the sign of −0). */
export function exactDecimal(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

/** A decimal as written by exactDecimal; undefined for anything else (no hex, no "Infinity", no blanks). */
export function parseDecimal(text: string): number | undefined {
  if (!DECIMAL.test(text)) return undefined;
  const value = Number(text);
  return Number.isFinite(value) ? value : undefined;
}

function settingText(value: SimulationSettings[keyof SimulationSettings]): string {
  if (typeof value === 'number') return exactDecimal(value);
  if (typeof value === 'boolean') return value ? '1' : '0';
  return value;
}

/** The hash (without '#') that reproduces `walk`. Genes and settings are taken as valid. */
export function encodeShareLink(walk: Walk): string {
  const fields = [`v${SHARE_VERSION}`, `t=${walk.type}`];
  for (const name of SETTING_NAMES) fields.push(`${settingKey(name)}=${settingText(walk.settings[name])}`);
  fields.push(`g=${walk.genes.map(exactDecimal).join(',')}`);
  return fields.join('/');
}

/** The middle of each gene's range: a neutral stand-in when nothing better is known. */
function rangeCentres(type: IndividualType): number[] {
  return typeInfo(type).genes.map((g) => (g.min + g.max) / 2);
}

/** "5", "5–9" or "5, 8, 12–14" for gene indices (sorted). */
function indexList(indices: readonly number[]): string {
  const parts: string[] = [];
  for (let i = 0; i < indices.length; i++) {
    const start = indices[i]!;
    let end = start;
    while (indices[i + 1] === end + 1) end = indices[++i]!;
    parts.push(end === start ? String(start) : `${start}–${end}`);
  }
  return parts.join(', ');
}

/** A setting's value read by the kind of its default: number, boolean (1/0) or a word. */
function settingFromText(name: keyof SimulationSettings, text: string): unknown {
  const kind = typeof DEFAULT_SETTINGS[name];
  if (kind === 'boolean') return text === '1' ? true : text === '0' ? false : text;
  if (kind === 'number') return parseDecimal(text) ?? text;
  return text;
}

/**
 * Reads a share-link hash ('#' optional). Never throws: a faulty link gives the nearest valid walk,
 * built from what the link got right and, for the rest, from `fallback` (the walk shown before).
 * Empty hashes are not links: check `isShareLink` first.
 */
export function decodeShareLink(hash: string, fallback: Walk): DecodedLink {
  const problems: string[] = [];
  const repairs: string[] = [];
  let text = hash.startsWith('#') ? hash.slice(1) : hash;
  try {
    text = decodeURIComponent(text);
  } catch {
    // Not percent-encoded (or badly): read it as it is.
  }
  const [version, ...rest] = text.split('/');
  if (version !== `v${SHARE_VERSION}`) {
    const shown = version === undefined || version === '' ? 'none' : shownValue(version);
    problems.push(
      /^v\d+$/.test(version ?? '')
        ? `share-link version ${shown} is not one this page reads (it reads v${SHARE_VERSION})`
        : `not a share link: it must start with v${SHARE_VERSION}, found ${shown}`,
    );
    repairs.push('the walker shown before is kept');
    return { walk: fallback, problems, repairs };
  }

  const fields = new Map<string, string>();
  for (const field of rest) {
    if (field === '') continue;
    const eq = field.indexOf('=');
    const key = eq < 0 ? field : field.slice(0, eq);
    if (eq < 0) {
      problems.push(`field ${shownValue(key)} has no value`);
      continue;
    }
    if (fields.has(key)) problems.push(`field ${shownValue(key)} appears twice; the last is used`);
    fields.set(key, field.slice(eq + 1));
  }
  for (const key of fields.keys()) {
    if (key !== 't' && key !== 'g' && !SETTING_BY_KEY.has(key)) problems.push(`unknown field ${shownValue(key)} ignored`);
  }

  let type = fallback.type;
  const typeText = fields.get('t');
  if (typeText === undefined) {
    problems.push(`the individual type (t=, one of ${INDIVIDUAL_TYPES.join(', ')}) is missing`);
    repairs.push(`type ${type} kept`);
  } else {
    try {
      type = parseIndividualType(typeText);
    } catch (error) {
      problems.push(error instanceof GenomeError ? error.message : String(error));
      repairs.push(`type ${type} kept`);
    }
  }

  let settings = fallback.settings;
  for (const name of SETTING_NAMES) {
    const key = settingKey(name);
    const raw = fields.get(key);
    if (raw === undefined) {
      // A setting added after the first links were made: absent means its default, which held then.
      if (!REQUIRED_SETTINGS.has(name)) settings = { ...settings, [name]: DEFAULT_SETTINGS[name] };
      else {
        problems.push(`setting ${name} (${key}=) is missing`);
        repairs.push(`${name} = ${String(settings[name])} kept`);
      }
      continue;
    }
    try {
      settings = resolveSettings({ ...settings, [name]: settingFromText(name, raw) });
    } catch (error) {
      problems.push(error instanceof SettingsError ? `setting ${error.message}` : String(error));
      repairs.push(`${name} = ${String(settings[name])} kept`);
    }
  }

  const info = typeInfo(type);
  const stand = type === fallback.type && fallback.genes.length === info.geneCount ? fallback.genes : rangeCentres(type);
  const standName = stand === fallback.genes ? 'the walker shown before' : 'the middle of their ranges';
  const genesText = fields.get('g');
  const genes = [...stand];
  if (genesText === undefined) {
    problems.push(`the genes (g=) are missing`);
    repairs.push(`all genes taken from ${standName}`);
  } else {
    const parts = genesText === '' ? [] : genesText.split(',');
    const unreadable: number[] = [];
    const clamped: number[] = [];
    for (let i = 0; i < info.geneCount && i < parts.length; i++) {
      const spec = info.genes[i]!;
      const value = parseDecimal(parts[i]!.trim());
      if (value === undefined) {
        unreadable.push(i);
        continue;
      }
      if (value < spec.min || value > spec.max) {
        clamped.push(i);
        if (clamped.length === 1) {
          problems.push(`gene ${i} (${spec.name}) = ${value} is outside ${spec.min}..${spec.max}`);
        }
        genes[i] = Math.min(spec.max, Math.max(spec.min, value));
        continue;
      }
      genes[i] = value;
    }
    if (clamped.length > 1) problems.push(`${clamped.length - 1} more genes are out of range`);
    if (clamped.length > 0) repairs.push(`gene${clamped.length > 1 ? 's' : ''} ${indexList(clamped)} set to the nearest bound`);
    if (unreadable.length > 0) {
      problems.push(`gene${unreadable.length > 1 ? 's' : ''} ${indexList(unreadable)} not a number`);
      repairs.push(`gene${unreadable.length > 1 ? 's' : ''} ${indexList(unreadable)} taken from ${standName}`);
    }
    if (parts.length < info.geneCount) {
      const missing = Array.from({ length: info.geneCount - parts.length }, (_, k) => parts.length + k);
      problems.push(`type ${type} needs ${info.geneCount} genes, the link has ${parts.length} (truncated?)`);
      repairs.push(`gene${missing.length > 1 ? 's' : ''} ${indexList(missing)} taken from ${standName}`);
    } else if (parts.length > info.geneCount) {
      problems.push(`type ${type} needs ${info.geneCount} genes, the link has ${parts.length}; the extra ones are ignored`);
    }
  }
  return { walk: { type, settings, genes }, problems, repairs };
}

/** Whether a hash is meant as a share link at all (an empty hash is not). */
export function isShareLink(hash: string): boolean {
  return hash.replace(/^#/, '').trim() !== '';
}
