// Pushed trials drawn afresh each generation: what is drawn, from what, and what a run gets.
import { describe, expect, it } from 'vitest';
import {
  createRun,
  drawnPushesProblem,
  drawnPushTrials,
  generationSimulation,
  type DrawnPushes,
  type EvolutionRun,
} from '../../src/core/evolution.ts';
import { EXPERIMENTS } from '../../src/core/experiments.ts';
import { parsePushes, parseTrials, resolveSettings } from '../../src/core/settings.ts';

const DRAWN: DrawnPushes = { trials: 2, pushes: 3, force: 150, duration: 0.2, first: 2, last: 9.5 };

describe('drawnPushTrials', () => {
  it('draws the trials asked for, each push in its own share of the window, ±force for the duration', () => {
    for (let generation = 0; generation < 50; generation++) {
      const trials = parseTrials(drawnPushTrials(DRAWN, 7, generation));
      expect(trials).toHaveLength(DRAWN.trials);
      for (const trial of trials) {
        expect(trial.slope).toBe(0);
        const pushes = parsePushes(trial.pushes);
        expect(pushes).toHaveLength(DRAWN.pushes);
        const slot = (DRAWN.last - DRAWN.first) / DRAWN.pushes;
        pushes.forEach((push, k) => {
          // Times are written to the millisecond.
          expect(push.time).toBeGreaterThanOrEqual(DRAWN.first + slot * k - 5e-4);
          expect(push.time).toBeLessThanOrEqual(DRAWN.first + slot * (k + 1) + 5e-4);
          expect(Math.abs(push.force)).toBe(DRAWN.force);
          expect(push.duration).toBe(DRAWN.duration);
        });
      }
    }
  });

  it('is a function of the seed and the generation: the same again, another for either changed', () => {
    expect(drawnPushTrials(DRAWN, 7, 3)).toBe(drawnPushTrials(DRAWN, 7, 3));
    expect(drawnPushTrials(DRAWN, 7, 4)).not.toBe(drawnPushTrials(DRAWN, 7, 3));
    expect(drawnPushTrials(DRAWN, 8, 3)).not.toBe(drawnPushTrials(DRAWN, 7, 3));
  });

  it('pushes both ways, and over the whole window, across generations', () => {
    const pushes = Array.from({ length: 200 }, (_, g) => parseTrials(drawnPushTrials(DRAWN, 1, g)))
      .flat()
      .flatMap((trial) => parsePushes(trial.pushes));
    const forward = pushes.filter((p) => p.force > 0).length / pushes.length;
    // 1,200 fair coin flips: within 0.1 of a half by far more than 5 standard deviations (0.014).
    expect(Math.abs(forward - 0.5)).toBeLessThan(0.1);
    const times = pushes.map((p) => p.time);
    expect(Math.min(...times)).toBeLessThan(DRAWN.first + 0.1);
    expect(Math.max(...times)).toBeGreaterThan(DRAWN.last - 0.1);
  });
});

describe('generationSimulation', () => {
  const settings = {
    type: 7 as const,
    optimizer: 'cmaes' as const,
    optimizerSettings: {},
    simulation: resolveSettings({ seconds: 10, trials: 'slope=5' }),
    seed: 3,
  };

  it('is the run’s own simulation when the run draws nothing (every run made before)', () => {
    const run = createRun(settings);
    expect(generationSimulation(run)).toBe(run.settings.simulation);
  });

  it('adds the generation’s drawn trials after the run’s own, and nothing else', () => {
    const run = createRun({ ...settings, drawnPushes: DRAWN });
    // The generation a run is at is the length of its history.
    const at = (generation: number): EvolutionRun => ({ ...run, history: new Array(generation) });
    const first = generationSimulation(run);
    expect(first.trials).toBe(`slope=5;${drawnPushTrials(DRAWN, 3, 0)}`);
    expect({ ...first, trials: '' }).toEqual({ ...run.settings.simulation, trials: '' });
    expect(generationSimulation(at(2)).trials).toBe(`slope=5;${drawnPushTrials(DRAWN, 3, 2)}`);
  });
});

describe('drawnPushesProblem', () => {
  const simulation = resolveSettings({ seconds: 10, trials: 'slope=5;slope=-5' });

  it('accepts what fits', () => {
    expect(drawnPushesProblem(DRAWN, simulation)).toBeNull();
  });

  it.each([
    [{ ...DRAWN, trials: 7 }, /7 drawn and 2 of the simulation's own make more than 8 trials/],
    [{ ...DRAWN, last: 12 }, /12 s is past the 10 s evaluation/],
    [{ ...DRAWN, pushes: 40 }, /40 pushes of 0.2 s do not fit apart in 2–9.5 s/],
  ])('names what does not: %j', (drawn, message) => {
    expect(drawnPushesProblem(drawn, simulation)).toMatch(message);
  });

  it('holds for every experiment configuration that draws pushes', () => {
    const drawing = Object.values(EXPERIMENTS).filter((config) => config.drawnPushes);
    // Some do (walk-balance-drawn and the searches after it), so the check has a subject.
    expect(drawing.length).toBeGreaterThan(0);
    for (const config of drawing) expect(drawnPushesProblem(config.drawnPushes!, config.simulation)).toBeNull();
  });
});
