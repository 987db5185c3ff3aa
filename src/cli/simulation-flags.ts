// One flag table for the simulation settings, shared by every command that simulates: each setting
// of SimulationSettings is a flag (so that a setting added later is a flag without edits here), named
// in kebab-case unless it has had a shorter name since the first CLI. resolveSettings checks values.
import { INDIVIDUAL_TYPE_TABLE } from '../core/individual-types.ts';
import { DEFAULT_SETTINGS, NEW_RUN_SETTINGS, type SimulationSettings } from '../core/settings.ts';
import { INDIVIDUAL_TYPES } from '../core/types.ts';
import type { Flag, FlagTable } from './cli.ts';

type SettingName = keyof SimulationSettings;

/** Flag names in use since the first CLI, where they differ from the setting's kebab-case name. */
const FLAG_NAMES: Partial<Record<SettingName, string>> = {
  solverIterations: 'iterations',
  torqueMode: 'torque',
  phaseMode: 'phase',
  pushes: 'push',
};

/** What each flag does; a setting without an entry is described by its name. */
const HELP: Partial<Record<SettingName, { help: string; value?: string }>> = {
  dt: { help: 'physics time step, s', value: 'S' },
  solverIterations: { help: 'constraint solver iterations per step', value: 'N' },
  seconds: { help: 'simulated time of one evaluation, s', value: 'S' },
  torqueMode: { help: "segment (the thesis's) or joint (and its opposite on the parent)", value: 'MODE' },
  phaseMode: { help: 'seed (Δ = π/2 s) or half-period', value: 'MODE' },
  knee: { help: 'thesis (free, −π..π) or anatomical (flexion only)', value: 'MODE' },
  stopAtFall: { help: 'end an evaluation at the first fall' },
  gaitReward: { help: 'multiply F by the gait term' },
  limits: {
    help: 'how the joint limits are held: motor, speculative (armed every step) or near (armed near them)',
    value: 'MODE',
  },
  pelvis: { help: "locked (the thesis's) or free (turns in pitch)", value: 'MODE' },
  contact: {
    help: "how the gait reads foot contact and slip: height (foot within mm of the ground) or manifold (Bullet's contact points)",
    value: 'MODE',
  },
  actuation: {
    help: 'how the torques reach Bullet: impulse (an angular impulse before each step, which contacts and joints see) or force (applyTorque, whose effect Bullet adds after the solve; old walks)',
    value: 'MODE',
  },
  pelvisPd: {
    help: "how type 7 holds its pelvis upright: stable (the PD on the state at the step's end) or explicit (on the state as it begins, which chatters at high damping; old walks)",
    value: 'MODE',
  },
  pushes: { help: "pushes on the pelvis, 'T:F:D,…' (s, N, s)", value: 'LIST' },
  slope: { help: 'ground slope, degrees', value: 'DEG' },
  targetSpeed: { help: "V's target speed, m/s", value: 'M/S' },
  slipWeight: { help: "the gait term's weight w on the feet's slip, exp(−w · slip / distance)", value: 'W' },
  alternationWeight: {
    help: "the gait term's weight a on alternation, (share of touch-downs on the other foot)^a",
    value: 'A',
  },
  trials: { help: "more trials per evaluation, 'push=T:F:D+…,slope=DEG;…'", value: 'LIST' },
  trialScore: {
    help: "how F combines the evaluation's and its trials': mean, worst (the least), or mean-worst (the mean of the two)",
    value: 'MODE',
  },
};

/** Settings that a type's entry may set for its new walks and runs. */
const TYPE_DEFAULTS: ReadonlySet<SettingName> = new Set(
  INDIVIDUAL_TYPES.flatMap((type) => Object.keys(INDIVIDUAL_TYPE_TABLE[type].simulation) as SettingName[]),
);

const kebab = (name: string) => name.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);

/** The flag of a setting, e.g. torqueMode → torque, stopAtFall → stop-at-fall. */
export function flagName(setting: SettingName): string {
  return FLAG_NAMES[setting] ?? kebab(setting);
}

function defaultText(value: unknown): string {
  if (value === '') return 'none';
  return typeof value === 'number' && value > 0 && value < 1 && Number.isInteger(1 / value) ? `1/${1 / value}` : String(value);
}

/** The flags of every simulation setting: a boolean setting is a switch (with --no-… when it defaults
 *  to true), any other takes a value. */
export function simulationFlags(): FlagTable {
  const flags: FlagTable = {};
  for (const [setting, value] of Object.entries(DEFAULT_SETTINGS) as [SettingName, unknown][]) {
    const name = flagName(setting);
    const help = HELP[setting]?.help ?? `the ${setting} setting`;
    // A new walk or run takes these from NEW_RUN_SETTINGS or its type's entry (src/core/individual-types.ts);
    // a file made before a setting existed means the setting's first default.
    const newRun = NEW_RUN_SETTINGS[setting];
    const typeDefault =
      newRun !== undefined
        ? `${TYPE_DEFAULTS.has(setting) ? "the type's, else " : ''}${defaultText(newRun)}; ${defaultText(value)} in files made before it`
        : TYPE_DEFAULTS.has(setting)
          ? `the type's, else ${defaultText(value)}`
          : undefined;
    if (typeof value === 'boolean') {
      flags[name] = { type: 'boolean', help, defaultText: value ? 'on' : 'off' };
      if (value) flags[`no-${name}`] = { type: 'boolean', help: `turn ${name} off` };
    } else {
      const flag: Flag = { type: 'string', help, defaultText: typeDefault ?? defaultText(value) };
      if (HELP[setting]?.value) flag.value = HELP[setting]!.value!;
      flags[name] = flag;
    }
  }
  return flags;
}

/** The settings the user gave on the command line (flags absent: not in the result), for resolveSettings. */
export function simulationOverrides(values: Record<string, unknown>): Partial<Record<SettingName, unknown>> {
  const overrides: Partial<Record<SettingName, unknown>> = {};
  for (const [setting, value] of Object.entries(DEFAULT_SETTINGS) as [SettingName, unknown][]) {
    const name = flagName(setting);
    if (typeof value === 'boolean') {
      if (values[name] === true) overrides[setting] = true;
      if (values[`no-${name}`] === true) overrides[setting] = false;
    } else if (values[name] !== undefined) overrides[setting] = values[name];
  }
  return overrides;
}
