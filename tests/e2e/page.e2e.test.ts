// The built page (npm run build → dist/) in headless Chromium, served under a sub-path.
// Short evaluations and a small population, set through the page's own controls: the machine is
// shared and slow, so nothing here asserts a timing.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { presetOptimizer } from '../../src/app/files.ts';
import { runKey } from '../../src/app/storage.ts';
import { evolveTo } from '../../src/cli/run-file.ts';
import { createRun } from '../../src/core/evolution.ts';
import { openingPreset } from '../../src/core/presets.ts';
import { parseRun } from '../../src/core/schemas.ts';
import { EvaluatorPool } from '../../workers/pool.ts';
import { spawnNodeWorker } from '../../workers/node/spawn.ts';
import type { IndividualType } from '../../src/core/types.ts';
import { canvasColourCount, recordErrors, useThesisGa } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 90_000 };

const built = useBuiltPage();

/** Errors other than the presets gallery being absent (public/presets.json comes later). */
function unexpected(errors: string[]): string[] {
  return errors.filter((e) => !/Failed to load resource: .*404/.test(e));
}

async function openPage(context: BrowserContext, hash = ''): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors = recordErrors(page);
  await page.goto(`${built.server.url}${hash}`);
  return { page, errors };
}

/** Waits until the F shown is that of the walker on screen, and returns it (all digits). */
async function currentFitness(page: Page): Promise<string> {
  await page.waitForFunction(
    () => {
      const f = document.querySelector<HTMLElement>('#walker-fitness');
      return f !== null && f.dataset.fitness !== '' && f.dataset.current === 'true' && f.dataset.link === location.hash.slice(1);
    },
    null,
    WAIT,
  );
  return (await page.getAttribute('#walker-fitness', 'data-fitness'))!;
}

interface Opener {
  name: string;
  type: IndividualType;
  settings: { seconds: number; knee: string; torqueMode: string; phaseMode: string; stopAtFall: boolean; gaitReward: boolean };
}

/** The entry of the gallery the page serves that a first visit opens on (its first featured), as written. */
async function openerPreset(page: Page): Promise<Opener> {
  const gallery = await page.evaluate(async () => (await (await fetch('./presets.json')).json()) as Opener[]);
  return openingPreset(gallery)!;
}

function generation(page: Page): Promise<number> {
  return page.getAttribute('#status', 'data-generation').then(Number);
}

describe('the walker page', () => {
  let context: BrowserContext;
  beforeAll(async () => {
    context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
  });
  afterAll(() => context?.close());

  it("opens on the gallery's first featured walker, the body with a trunk, when there is a gallery", async () => {
    const { page, errors } = await openPage(context);
    await currentFitness(page);
    const presets = await page.locator('#presets button').count();
    if (presets > 0) {
      // The gallery's first button is the walker shown, named for what it does; its title names it.
      const preset = await openerPreset(page);
      expect(preset.type).toBe(8);
      const first = (await page.locator('#presets button').first().getAttribute('title'))!;
      expect(first.split(' — ')[0]).toBe(preset.name);
      expect(first.split(' — ')[0]).toBe((await page.textContent('#walker-source'))!.replace(/^Preset: (.*) — .*$/, '$1'));
      expect(await page.textContent('#walker-source')).toMatch(/^Preset: /);
      // The view draws its own body: the trunk, thighs, shins and feet, seven bodies.
      expect(await page.getAttribute('#view', 'data-walker-body')).toBe('person/7');
      // The evolution form is set up as that preset was evolved: Start would evolve the same way.
      expect(await page.inputValue('#type')).toBe(String(preset.type));
      expect(await page.inputValue('#optimizer')).toBe(presetOptimizer(preset.type));
      expect(Number(await page.inputValue('#seconds'))).toBe(preset.settings.seconds);
      expect(await page.inputValue('#knee')).toBe(preset.settings.knee);
      expect(await page.inputValue('#torque-mode')).toBe(preset.settings.torqueMode);
      expect(await page.inputValue('#phase-mode')).toBe(preset.settings.phaseMode);
      expect(await page.isChecked('#stop-at-fall')).toBe(preset.settings.stopAtFall);
      expect(await page.isChecked('#gait-reward')).toBe(preset.settings.gaitReward);
      // A reload (the URL now links to the preset) keeps both.
      await page.reload();
      await currentFitness(page);
      expect(await page.textContent('#walker-source')).toMatch(/^Preset: /);
      expect(await page.inputValue('#optimizer')).toBe(presetOptimizer(preset.type));
      expect(Number(await page.inputValue('#seconds'))).toBe(preset.settings.seconds);
    } else {
      expect(await page.textContent('#walker-source')).toMatch(/random genome/);
    }
    expect(await page.isVisible('#presets-section')).toBe(presets > 0);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('evolves: generations advance, the fitness chart gains points, the 3D view is drawn, a reload keeps the run', async () => {
    const { page, errors } = await openPage(context);
    await currentFitness(page);
    if ((await page.locator('#presets button').count()) > 0) {
      // Reopened on the preset of the first open: shown as it, the form set up as it was evolved.
      expect(await page.textContent('#walker-source')).toMatch(/^Preset: /);
      expect(await page.inputValue('#optimizer')).toBe(presetOptimizer((await openerPreset(page)).type));
    }
    await page.selectOption('#type', '3');
    await useThesisGa(page);
    await page.fill('#population', '6');
    await page.fill('#seconds', '0.5');
    await page.click('#start');
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 3, null, WAIT);
    const points = Number(await page.getAttribute('#chart-fitness', 'data-points'));
    expect(points).toBeGreaterThanOrEqual(3);
    // A GA run has no step size: no σ line.
    expect(await page.getAttribute('#chart-fitness', 'data-sigma-points')).toBe('0');
    // Ground, sky, the walker's colours, shading and shadows: a blank canvas would give one or two.
    expect(await canvasColourCount(page)).toBeGreaterThan(50);
    // The view follows the run's best.
    expect(await page.textContent('#walker-source')).toMatch(/Best of the type-3 run/);
    await page.click('#start'); // pause
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'paused', null, WAIT);
    const before = await generation(page);
    const bestBefore = await page.getAttribute('#status', 'data-best');
    // The hall of fame: generation 1 found the run's first best; choosing it shows that walker.
    await page.focus('#hall-of-fame');
    const entries = await page.locator('#hall-of-fame option').allTextContents();
    expect(entries[1]).toMatch(/^generation 1: F \d\.\d{4}$/);
    await page.selectOption('#hall-of-fame', { index: 1 });
    await page.waitForFunction(() => document.querySelector('#walker-source')?.textContent?.includes('hall of fame'), null, WAIT);
    expect(await page.textContent('#walker-source')).toMatch(/as it was at generation 1 \(hall of fame\)/);
    await page.reload();
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'paused', null, WAIT);
    expect(await generation(page)).toBe(before);
    expect(await page.getAttribute('#status', 'data-best')).toBe(bestBefore);
    expect(Number(await page.getAttribute('#chart-fitness', 'data-points'))).toBe(before);
    expect(await page.inputValue('#population')).toBe('6');
    // It resumes where it stopped.
    await page.click('#start');
    await page.waitForFunction(
      (g) => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) > g,
      before,
      WAIT,
    );
    await page.click('#start');
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('re-simulates on a slider move, puts it in the URL, and the URL reproduces the same F', async () => {
    const { page, errors } = await openPage(context);
    const fitnessBefore = await currentFitness(page);
    const hashBefore = new URL(page.url()).hash;
    // The left thigh's start-function constant (it acts from t = 0, so even within the short
    // evaluations of the run above), moved with the keyboard.
    const slider = page.locator('input[type=range][data-gene="start.leftThigh.constant"]');
    await slider.focus();
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
    await page.waitForFunction((h) => location.hash !== h, hashBefore, WAIT);
    const fitnessAfter = await currentFitness(page);
    expect(fitnessAfter).not.toBe(fitnessBefore);
    expect(await page.textContent('#walker-source')).toMatch(/Edited walker/);
    const link = page.url();

    const other = await context.newPage();
    const otherErrors = recordErrors(other);
    await other.goto(link);
    expect(await currentFitness(other)).toBe(fitnessAfter);
    expect(await other.textContent('#walker-source')).toMatch(/share link/);
    expect(await other.locator('.notice.error').count()).toBe(0);
    expect(unexpected([...errors, ...otherErrors])).toEqual([]);
    await other.close();
    await page.close();
  });

  it('shows a message for a malformed link and shows the nearest valid walker', async () => {
    const { page, errors } = await openPage(
      context,
      '#v1/t=3/s=4/dt=0.008333333333333333/tq=segment/ph=seed/kn=thesis/fall=0/g=1,2,oops',
    );
    const message = page.locator('.notice.error');
    await message.waitFor(WAIT);
    expect(await message.textContent()).toMatch(/could not be read.*type 3 needs 34 genes, the link has 3.*nearest valid walker/);
    // The nearest valid walker is shown and simulated; the link now says what is on screen.
    await currentFitness(page);
    expect(new URL(page.url()).hash).toMatch(/^#v1\/t=3\/.*g=1,2,/);
    // Nothing else is lost: the run of the first test is still there.
    expect(await generation(page)).toBeGreaterThanOrEqual(3);

    await page.goto(`${built.server.url}#v7/whatever`);
    await page.waitForFunction(() => /version 'v7'/.test(document.querySelector('.notice.error')?.textContent ?? ''), null, WAIT);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('asks before a reset, and a reset clears the run', async () => {
    const { page } = await openPage(context);
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 3, null, WAIT);
    // A preset shown while the run is paused: the form follows it to its type (whose run, if any,
    // keeps its settings); the type-3 run stays as it was, and is back on picking type 3.
    if ((await page.locator('#presets button').count()) > 0) {
      const preset = await openerPreset(page);
      await page.locator('#presets button').first().click();
      await page.waitForFunction(() => /^Preset: /.test(document.querySelector('#walker-source')?.textContent ?? ''), null, WAIT);
      expect(await page.inputValue('#type')).toBe(String(preset.type));
      expect(await page.inputValue('#optimizer')).toBe(presetOptimizer(preset.type));
      expect(await page.textContent('#form-hint')).toMatch(/Start evolves walkers like it/);
      await page.selectOption('#type', '3');
      await page.waitForFunction(
        () => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 3,
        null,
        WAIT,
      );
      expect(await page.inputValue('#optimizer')).toBe('ga');
      expect(await page.inputValue('#population')).toBe('6');
      expect(await page.isDisabled('#population')).toBe(true);
    }
    page.once('dialog', (dialog) => void dialog.dismiss());
    await page.click('#reset');
    expect(await generation(page)).toBeGreaterThanOrEqual(3);
    page.once('dialog', (dialog) => void dialog.accept());
    await page.click('#reset');
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.generation === '0', null, WAIT);
    expect(await page.getAttribute('#chart-fitness', 'data-points')).toBe('0');
    expect(await page.isDisabled('#population')).toBe(false);
    await page.close();
  });

  it("charts a CMA-ES run's step size σ per generation", async () => {
    const { page, errors } = await openPage(context);
    await currentFitness(page);
    await page.selectOption('#type', '1');
    await page.selectOption('#optimizer', 'cmaes');
    await page.fill('#cma-population', '4');
    await page.fill('#seconds', '1');
    await page.click('#start');
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 2, null, WAIT);
    await page.click('#start'); // pause
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'paused', null, WAIT);
    const points = Number(await page.getAttribute('#chart-fitness', 'data-points'));
    expect(points).toBeGreaterThanOrEqual(2);
    // One σ per generation, beside best and mean F.
    expect(Number(await page.getAttribute('#chart-fitness', 'data-sigma-points'))).toBe(points);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });
});

describe('the presets in the page', () => {
  it('each replays to the F it was saved with in Node, bit for bit', async () => {
    const context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
    try {
      const { page, errors } = await openPage(context);
      const gallery = await page.evaluate(
        async () => (await (await fetch('./presets.json')).json()) as { name: string; fitness: number }[],
      );
      const stated = gallery.map((p) => p.fitness);
      const shown: number[] = [];
      // Each by its name (the button's title begins with it): featured ones first, the rest behind "more".
      for (const { name } of gallery) {
        await page.evaluate((wanted) => {
          const buttons = [...document.querySelectorAll<HTMLButtonElement>('#presets-section button')];
          buttons.find((b) => b.title.split(' — ')[0] === wanted)!.click();
        }, name);
        shown.push(Number(await currentFitness(page)));
      }
      // Node made them: the page's own evaluation gives the same bits (before the engine's Math was
      // replaced by src/core/math.ts, two of the thesis presets differed in their last digit).
      expect(shown).toEqual(stated);
      expect(unexpected(errors)).toEqual([]);
    } finally {
      await context.close();
    }
  });
});

describe('a run in the page', () => {
  it("is the CLI's run: the same settings and seed evolve the same history in Node, bit for bit", async () => {
    const context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const pool = new EvaluatorPool(spawnNodeWorker, { size: 1 });
    try {
      const { page, errors } = await openPage(context);
      await currentFitness(page);
      // Type 1's generic actuators and CMA-ES's normal draws call sin, cos, log and exp throughout
      // (with the engine's Math, this run left Node's in its first generations).
      await page.selectOption('#type', '1');
      await useThesisGa(page); // the thesis's model options
      await page.selectOption('#optimizer', 'cmaes');
      await page.fill('#seconds', '2');
      await page.click('#start');
      await page.waitForFunction(
        () => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 4,
        null,
        WAIT,
      );
      await page.click('#start'); // pause
      await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'paused', null, WAIT);
      const stored = await page.evaluate((key) => localStorage.getItem(key), runKey(1));
      const inPage = parseRun(JSON.parse(stored!));
      // The CLI's loop (npm run evolve) from the page's settings and seed, as many generations.
      const inNode = await evolveTo(createRun(inPage.settings), pool, inPage.history.length, () => {});
      const withoutTimes = (history: typeof inPage.history) => history.map(({ elapsed: _, ...record }) => record);
      expect(withoutTimes(inNode.history)).toEqual(withoutTimes(inPage.history));
      expect(inNode.best).toEqual(inPage.best);
      expect(inNode.state).toEqual(inPage.state);
      expect(unexpected(errors)).toEqual([]);
    } finally {
      pool.terminate();
      await context.close();
    }
  });
});
