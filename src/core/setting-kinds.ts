// The kinds of simulation setting and their text: how a number, a switch, a choice, pushes and
// trials are checked (valibot) and written in a flag or a link. The declarations themselves are in
// src/core/setting-declarations.ts; src/core/settings.ts derives everything else from them.
import * as v from 'valibot';
import { quoted } from './quote.ts';

/** A horizontal push on the pelvis centre: `force` N along +Z (forward; negative pushes back) from
 *  `time` s for `duration` s. */
export interface Push {
  time: number;
  force: number;
  duration: number;
}

/** One more run of an evaluation under other conditions (a robust walker's): its pushes and slope
 *  replace the settings' own. */
export interface Trial {
  pushes: Push[];
  slope: number;
}

/** Most trials an evaluation may have (chosen: each one is a whole evaluation more). */
export const MAX_TRIALS = 8;
/** V's target speed may range over this, m/s (chosen: a slow walk to a run). */
export const TARGET_SPEED_RANGE = { min: 0.1, max: 3 } as const;
/** The gait term's slip weight a run may have (chosen: at 100 a slip of 1 % of the distance costs
 *  a factor e). */
export const SLIP_WEIGHT_RANGE = { min: 0, max: 100 } as const;
/** The gait term's alternation weight a run may have (chosen: at 10 a gait with one same-foot
 *  touch-down in ten keeps a third of its F). */
export const ALTERNATION_WEIGHT_RANGE = { min: 0, max: 10 } as const;
/** The effort term's weight a run may have (chosen: at 10 a cost of transport of 0.1 costs a factor e). */
export const EFFORT_WEIGHT_RANGE = { min: 0, max: 10 } as const;
/** The smoothness term's weight a run may have (chosen: as the effort term's). */
export const SMOOTHNESS_WEIGHT_RANGE = { min: 0, max: 10 } as const;
/** The joint-limit term's weight a run may have (chosen: at 20 a tenth of the time on a limit costs a factor e²). */
export const LIMIT_WEIGHT_RANGE = { min: 0, max: 20 } as const;
/** The steepest slope a run may have, degrees (chosen: steeper than any walker here manages). */
export const MAX_SLOPE_DEGREES = 30;
/** The largest push force, N (chosen: ten times the body's weight). */
export const MAX_PUSH_FORCE = 3000;
/** The most impulse one run's pushes may give together, N·s: the largest push for 0.2 s (chosen: it
 *  sends the 39 kg body off at 15 m/s; more only fires it through the ground). */
export const MAX_PUSH_IMPULSE = MAX_PUSH_FORCE * 0.2;
/** The largest step, s (chosen: 20 steps a second; coarser steps do not hold a joint). */
export const MAX_DT = 0.05;
/** The most physics steps one evaluation may take, its trials included (chosen: about 5 s of one
 *  core; a 100 s walk at 1/1000 s, or nine 30 s runs at 1/120 s with room to spare). */
export const MAX_EVALUATION_STEPS = 100_000;

export class SettingsError extends Error {
  override name = 'SettingsError';
}

// ---------------------------------------------------------------- the declarations

/** How a setting is declared; T is its value's type. */
export interface SettingDeclaration<T> {
  /** What it does, with its unit: the CLI's --help line and the page's tooltip. */
  readonly help: string;
  /** A short name for a form, e.g. "knee". */
  readonly label: string;
  /** What a new walk or run has, unless its type's entry says otherwise (src/core/individual-types.ts). */
  readonly newRun: T;
  /** What its absence means in a link, file or saved run: its value before it existed (the thesis's). */
  readonly absent: T;
  /** The command-line flag, without '--'. */
  readonly flag: string;
  /** The key in a share link. */
  readonly linkKey: string;
  /** Every link of format 1 carries it: one without it is faulty (the others were added later). */
  readonly inFirstLinks: boolean;
  /** The flag's value in --help, e.g. 'S'. */
  readonly placeholder: string;
  /** For a choice: each word and what it means, in the order shown. */
  readonly words?: Readonly<Record<string, string>>;
  /** Its check's messages name what they are about themselves ("push '5:1' …", "slope 31° is …"),
   *  so the resolver does not put the setting's name before them. */
  readonly namesItself?: boolean;
  /** Checks a value (text is read as `fromText` reads it); returns it, or a message without the name. */
  readonly check: (value: unknown) => { value: T } | { problem: string };
  /** The value as a flag or link writes it, and back (fromText gives what `check` then reads). */
  readonly toText: (value: T) => string;
  readonly fromText: (text: string) => unknown;
}

type Common = Pick<SettingDeclaration<unknown>, 'help' | 'label' | 'flag' | 'linkKey'> & {
  readonly inFirstLinks?: boolean;
  readonly placeholder?: string;
};

const DECIMAL = /^-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;

/** A decimal as links and flags write numbers (no hex, no "Infinity", no blanks), or a fraction of
 *  two ("1/120", as --help writes steps); undefined for anything else. */
export function parseDecimal(text: string): number | undefined {
  const fraction = /^([^/]+)\/([^/]+)$/.exec(text);
  if (fraction) {
    const [top, bottom] = [parseDecimal(fraction[1]!), parseDecimal(fraction[2]!)];
    return top === undefined || bottom === undefined || bottom === 0 ? undefined : top / bottom;
  }
  if (!DECIMAL.test(text)) return undefined;
  const value = Number(text);
  return Number.isFinite(value) ? value : undefined;
}

/** The shortest decimal that reads back as exactly `x` (String(x) drops the sign of −0). */
export function exactDecimal(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

/** A number's text, read as a number; anything else as it is (and then refused as not a number). */
export const numberFromText = (text: string): unknown => parseDecimal(text.trim()) ?? text;

/** Runs a valibot schema: the value, or its first issue's message. */
function checked<T>(schema: v.GenericSchema<unknown, T>, value: unknown): { value: T } | { problem: string } {
  const result = v.safeParse(schema, value);
  return result.success ? { value: result.output } : { problem: result.issues[0].message };
}

export function numberSetting(
  common: Common & { newRun: number; absent?: number },
  rule: { expects: string; min?: number; above?: number; max?: number; integer?: boolean; tooLarge?: string },
): SettingDeclaration<number> {
  const got = (issue: v.BaseIssue<unknown>) => `must be ${rule.expects}, got ${quoted(issue.input)}`;
  const tooLarge = (issue: v.BaseIssue<unknown>) => (rule.tooLarge ? `${rule.tooLarge}, got ${quoted(issue.input)}` : got(issue));
  const { min, above, max } = rule;
  const schema = v.pipe(
    v.union([v.number(), v.pipe(v.string(), v.transform(numberFromText))], got),
    v.number(got),
    v.finite(got),
    v.check((n) => !rule.integer || Number.isInteger(n), got),
    v.check((n) => (min === undefined || n >= min) && (above === undefined || n > above), got),
    v.check((n) => max === undefined || n <= max, tooLarge),
  ) as v.GenericSchema<unknown, number>;
  return {
    inFirstLinks: false,
    placeholder: 'X',
    absent: common.newRun,
    ...common,
    check: (value) => checked(schema, value),
    toText: exactDecimal,
    fromText: numberFromText,
  };
}

export function booleanSetting(common: Common & { newRun: boolean; absent?: boolean }): SettingDeclaration<boolean> {
  const schema = v.pipe(
    v.union([v.boolean(), v.picklist(['true', 'false'])]),
    v.transform((value) => value === true || value === 'true'),
  );
  return {
    inFirstLinks: false,
    placeholder: '',
    absent: common.newRun,
    ...common,
    check: (value) => {
      const result = checked(schema, value);
      return 'value' in result ? result : { problem: `must be true or false, got ${quoted(value)}` };
    },
    toText: (value) => (value ? '1' : '0'),
    fromText: (text) => (text === '1' ? true : text === '0' ? false : text),
  };
}

export function choiceSetting<const W extends readonly [string, ...string[]]>(
  options: W,
  common: Common & { newRun: W[number]; absent?: W[number]; words: Readonly<Record<W[number], string>> },
): SettingDeclaration<W[number]> {
  const schema = v.picklist(options);
  return {
    inFirstLinks: false,
    placeholder: 'MODE',
    absent: common.newRun,
    ...common,
    check: (value) => {
      const result = checked(schema, value);
      return 'value' in result ? result : { problem: `must be one of ${options.join(', ')}, got ${quoted(value)}` };
    },
    toText: (value) => value,
    fromText: (text) => text,
  };
}

// ---------------------------------------------------------------- pushes and trials

const pushSchema = v.strictObject({
  time: v.pipe(v.number(), v.finite(), v.minValue(0, 'starts before 0 s')),
  force: v.pipe(
    v.number(),
    v.finite(),
    v.check((force) => Math.abs(force) <= MAX_PUSH_FORCE, `is beyond ±${MAX_PUSH_FORCE} N`),
  ),
  duration: v.pipe(v.number(), v.finite(), v.gtValue(0, 'must last more than 0 s')),
});

/** A push as --push and links write it: "T:F:D" (s, N, s). */
export function pushText(push: Push): string {
  return `${exactDecimal(push.time)}:${exactDecimal(push.force)}:${exactDecimal(push.duration)}`;
}

/** One push, checked; @throws SettingsError naming it. */
function checkedPush(value: unknown, shown: string): Push {
  const result = v.safeParse(pushSchema, value);
  if (!result.success) {
    const issue = result.issues[0];
    const own = issue.type === 'min_value' || issue.type === 'gt_value' || issue.type === 'check';
    throw new SettingsError(
      own ? `push '${shown}' ${issue.message}` : `push ${shown} must be T:F:D (start s, force N, duration s), e.g. 5:150:0.2`,
    );
  }
  return { time: result.output.time, force: result.output.force, duration: result.output.duration };
}

/** "T:F:D[,T:F:D…]" (the flag's and the link's form, and every file's before pushes were data) read
 *  into pushes, in the order written; @throws SettingsError naming the bad part. */
export function parsePushes(text: string, separator = ','): Push[] {
  if (text.trim() === '') return [];
  return text.split(separator).map((part) => {
    const fields = part.trim().split(':');
    const numbers = fields.map((f) => (f.trim() === '' ? Number.NaN : Number(f)));
    if (fields.length !== 3 || !numbers.every(Number.isFinite)) {
      throw new SettingsError(`push '${part.trim()}' must be T:F:D (start s, force N, duration s), e.g. 5:150:0.2`);
    }
    const [time, force, duration] = numbers as [number, number, number];
    return checkedPush({ time, force, duration }, part.trim());
  });
}

/** Pushes as data or in their text form; @throws SettingsError naming the bad one. */
export function pushList(value: unknown): Push[] {
  if (typeof value === 'string') return parsePushes(value);
  if (!Array.isArray(value)) throw new SettingsError(`pushes must be a list of pushes or T:F:D[,T:F:D…], got ${quoted(value)}`);
  return value.map((push, i) => checkedPush(push, `[${i}]`));
}

/** "push=T:F:D+T:F:D,slope=DEG;…" (the flag's and the link's form) read into trials; @throws
 *  SettingsError naming the bad part. */
export function parseTrials(text: string): Trial[] {
  if (text.trim() === '') return [];
  const parts = text.split(';');
  if (parts.length > MAX_TRIALS) throw new SettingsError(`at most ${MAX_TRIALS} trials, got ${parts.length}`);
  return parts.map((part) => {
    const trial: Trial = { pushes: [], slope: 0 };
    const fields = part
      .split(',')
      .map((f) => f.trim())
      .filter((f) => f !== '');
    if (fields.length === 0) throw new SettingsError(`trial '${part.trim()}' is empty: write push=T:F:D and/or slope=DEG`);
    for (const field of fields) {
      const [key, value, extra] = field.split('=');
      if (extra !== undefined || value === undefined) throw new SettingsError(`trial part '${field}' must be key=value`);
      if (key === 'push') trial.pushes = parsePushes(value, '+');
      else if (key === 'slope') trial.slope = slopeOf(value);
      else throw new SettingsError(`trial part '${field}': unknown key '${key}' (push or slope)`);
    }
    return trial;
  });
}

/** Trials as the flag and links write them. */
export function trialsText(trials: readonly Trial[]): string {
  return trials
    .map((trial) => {
      const parts = [];
      if (trial.pushes.length > 0) parts.push(`push=${trial.pushes.map(pushText).join('+')}`);
      if (trial.slope !== 0 || trial.pushes.length === 0) parts.push(`slope=${exactDecimal(trial.slope)}`);
      return parts.join(',');
    })
    .join(';');
}

/** Trials as data or in their text form; @throws SettingsError naming the bad one. */
export function trialList(value: unknown): Trial[] {
  const trials = (() => {
    if (typeof value === 'string') return parseTrials(value);
    if (!Array.isArray(value)) throw new SettingsError(`trials must be a list of trials or text, got ${quoted(value)}`);
    return value.map((trial, i) => {
      if (typeof trial !== 'object' || trial === null || Array.isArray(trial))
        throw new SettingsError(`trial [${i}] must be {pushes, slope}, got ${quoted(trial)}`);
      const { pushes = [], slope = 0, ...rest } = trial as Record<string, unknown>;
      const unknown = Object.keys(rest)[0];
      if (unknown !== undefined) throw new SettingsError(`trial [${i}]: unknown field ${quoted(unknown)} (pushes or slope)`);
      return { pushes: pushList(pushes), slope: slopeOf(slope) };
    });
  })();
  if (trials.length > MAX_TRIALS) throw new SettingsError(`at most ${MAX_TRIALS} trials, got ${trials.length}`);
  return trials;
}

export function slopeOf(value: unknown): number {
  const n = typeof value === 'string' ? numberFromText(value) : value;
  if (typeof n !== 'number' || !Number.isFinite(n))
    throw new SettingsError(`slope must be a number of degrees, got ${quoted(value)}`);
  if (Math.abs(n) > MAX_SLOPE_DEGREES) throw new SettingsError(`slope ${n}° is beyond ±${MAX_SLOPE_DEGREES}°`);
  return n;
}

/** Wraps a checker that throws SettingsError into a declaration's check. */
export function thrown<T>(read: (value: unknown) => T): (value: unknown) => { value: T } | { problem: string } {
  return (value) => {
    try {
      return { value: read(value) };
    } catch (error) {
      if (error instanceof SettingsError) return { problem: error.message };
      throw error;
    }
  };
}

/** A declaration written out in full (for the settings no builder fits). */
export function declared<T>(declaration: SettingDeclaration<T>): SettingDeclaration<T> {
  return declaration;
}
