import { describe, expect, it } from 'vitest';
import { typeInfo } from '../../src/core/genome.ts';
import {
  ABSENT_SETTINGS,
  declarationOf,
  evaluationSteps,
  MAX_EVALUATION_STEPS,
  MAX_PUSH_FORCE,
  MAX_PUSH_IMPULSE,
  resolveSettings,
  SETTING_NAMES,
  SettingsError,
} from '../../src/core/settings.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import { INDIVIDUAL_TYPES, THESIS_TYPES } from '../../src/core/types.ts';

describe('settings', () => {
  it('mean the old defaults when a link, file or saved run lacks them: dt 1/120 s, the motor guard', () => {
    const old = resolveSettings({ seconds: 4, knee: 'thesis' });
    expect(old.dt).toBe(1 / 120);
    expect(old.limits).toBe('motor');
    expect(old.contact).toBe('height');
    expect(ABSENT_SETTINGS.dt).toBe(1 / 120);
  });

  it("give a new run its type's default step and limits armed near them, unless told otherwise", () => {
    for (const type of INDIVIDUAL_TYPES) {
      const settings = settingsForType(type);
      expect(settings.dt).toBe(typeInfo(type).simulation.dt);
      expect(settings.limits).toBe('near');
      // The thesis's types keep the height contact: nothing of theirs reads the manifolds.
      expect(settings.contact).toBe((THESIS_TYPES as readonly number[]).includes(type) ? 'height' : 'manifold');
    }
    expect(settingsForType(3, { dt: 1 / 240, limits: 'motor' })).toMatchObject({ dt: 1 / 240, limits: 'motor' });
    expect(settingsForType(3, { dt: undefined })).toMatchObject({ dt: typeInfo(3).simulation.dt });
  });

  it('each have a flag and a link key of their own', () => {
    for (const field of ['flag', 'linkKey'] as const) {
      const values = SETTING_NAMES.map((name) => declarationOf(name)[field]);
      const repeated = values.filter((value, i) => values.indexOf(value) !== i);
      expect(repeated, field).toEqual([]);
    }
  });

  it('reject an unknown limit mode with a one-line message', () => {
    expect(() => resolveSettings({ limits: 'soft' })).toThrow(SettingsError);
    expect(() => resolveSettings({ limits: 'soft' })).toThrow("limits must be one of motor, speculative, near, got 'soft'");
  });

  it('reject an unknown contact mode with a one-line message', () => {
    expect(() => resolveSettings({ contact: 'grip' })).toThrow("contact must be one of height, manifold, got 'grip'");
    expect(resolveSettings({ contact: 'manifold' }).contact).toBe('manifold');
  });
});

describe('the budget of work a setting may ask', () => {
  it('refuses an evaluation of more than MAX_EVALUATION_STEPS physics steps, trials counted', () => {
    expect(() => resolveSettings({ dt: 1e-6, seconds: 10 })).toThrow(
      /seconds \/ dt × runs is 10000000 physics steps, more than the 100000 an evaluation may take/,
    );
    // 100 s at 1/1000 s is the budget itself; nine runs of 10 s at 1/120 s are far within it.
    expect(resolveSettings({ dt: 0.001, seconds: 100 }).seconds).toBe(100);
    const nine = Array.from({ length: 8 }, () => ({ pushes: [], slope: 1 }));
    expect(evaluationSteps(resolveSettings({ seconds: 10, trials: nine }))).toBe(1200 * 9);
    expect(() => resolveSettings({ dt: 0.001, seconds: 20, trials: nine })).toThrow(/180000 physics steps/);
    expect(MAX_EVALUATION_STEPS).toBe(100_000);
  });

  it('refuses pushes whose impulse adds up past MAX_PUSH_IMPULSE, each within the force limit', () => {
    const push = (time: number) => ({ time, force: MAX_PUSH_FORCE, duration: 0.2 });
    expect(resolveSettings({ seconds: 10, pushes: [push(1)] }).pushes).toEqual([push(1)]);
    expect(() => resolveSettings({ seconds: 10, pushes: [push(1), push(2)] })).toThrow(
      'pushes give 1200 N·s together, more than the 600 N·s a run may have',
    );
    expect(() => resolveSettings({ seconds: 10, trials: [{ pushes: [push(1), push(2)], slope: 0 }] })).toThrow(
      /^trial 1: pushes give/,
    );
    expect(MAX_PUSH_IMPULSE).toBe(MAX_PUSH_FORCE * 0.2);
  });

  it('reads numbers as decimals or a fraction, never hex, in every setting as in links', () => {
    expect(() => resolveSettings({ dt: '0x10' })).toThrow("dt must be a positive number, got '0x10'");
    expect(() => resolveSettings({ slipWeight: '0b1' })).toThrow(/slipWeight must be a number in 0\.\.100, got '0b1'/);
    expect(resolveSettings({ dt: '1/240' }).dt).toBe(1 / 240);
    expect(resolveSettings({ seconds: '2.5e1' }).seconds).toBe(25);
  });

  it('refuses a number setting outside its declared range, naming it, for every number setting', () => {
    for (const name of SETTING_NAMES) {
      const declaration = declarationOf(name);
      if (typeof declaration.newRun !== 'number' || declaration.words) continue;
      expect(() => resolveSettings({ [name]: 'many' }), name).toThrow(new RegExp(`^${name} must be|^slope must be`));
      expect(() => resolveSettings({ [name]: 1e9 }), name).toThrow(SettingsError);
    }
  });
});
