// Live mode on the built page: a gene slider moved while the walker walks changes the torques of
// its next physics step; a push changes its speed; pause, step and start over; a live tilt; the
// pelvis model option; no sideways scroll on a phone. The live state is read back from the live
// bar's data attributes (#live-status), written by the page after each step.
import { readFileSync } from 'node:fs';
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { START_FUNCTION_DURATION } from '../../src/core/constants.ts';
import { createWalkerController } from '../../src/core/genome.ts';
import { parsePresets } from '../../src/app/files.ts';
import { openingPreset } from '../../src/core/presets.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import type { SegmentTorques } from '../../src/core/types.ts';
import { decodeShareLink, encodeShareLink } from '../../src/app/share.ts';
import { recordErrors } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 90_000 };
const built = useBuiltPage();
// Read as the page reads them: settings resolved (pushes and trials as data).
const PRESETS = parsePresets(JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8'))).presets;

const unexpected = (errors: string[]) => errors.filter((e) => !/Failed to load resource: .*404/.test(e));

interface LiveState {
  time: number;
  steps: number;
  torques: SegmentTorques;
  bodySpeed: number;
  onLink: boolean;
  text: string;
}

function liveState(page: Page): Promise<LiveState> {
  return page.evaluate(() => {
    const node = document.querySelector<HTMLElement>('#live-status')!;
    const d = node.dataset;
    return {
      time: Number(d.time),
      steps: Number(d.steps),
      torques: JSON.parse(d.torques ?? '{}'),
      bodySpeed: Number(d.bodySpeed),
      onLink: d.onLink === 'true',
      text: node.textContent ?? '',
    };
  });
}

/** Opens the page and waits until the live walker has stepped. */
async function openLive(context: BrowserContext, hash = ''): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors = recordErrors(page);
  await page.goto(`${built.server.url}${hash}`);
  await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > 10, null, WAIT);
  return { page, errors };
}

async function pause(page: Page): Promise<void> {
  if ((await page.textContent('#play')) === 'Pause') await page.click('#play');
  expect(await page.textContent('#play')).toBe('Play');
}

/** Clicks Step `n` times inside the page (one task: the clicks are the test's, not its timing). */
function stepTimes(page: Page, n: number): Promise<void> {
  return page.evaluate((count) => {
    for (let i = 0; i < count; i++) document.querySelector<HTMLButtonElement>('#live-step')!.click();
  }, n);
}

describe('the live walker on the page', () => {
  let context: BrowserContext;
  beforeAll(async () => {
    context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
  });
  afterAll(() => context?.close());

  it("a slider moved while it walks sets the next physics step's torques; Start over returns to the link's walk", async () => {
    const preset = PRESETS.find((p) => p.type === 3)!;
    const { page, errors } = await openLive(context, `#${encodeShareLink(preset)}`);
    await pause(page);
    // Past the start function, whose own genes drive the legs until START_FUNCTION_DURATION: the
    // thigh actuator's genes act only after it (the page may pause before then).
    const paused = await liveState(page);
    const dt = resolveSettings(preset.settings).dt;
    if (paused.time <= START_FUNCTION_DURATION)
      await stepTimes(page, Math.ceil((START_FUNCTION_DURATION + 0.1 - paused.time) / dt));
    const before = await liveState(page);
    expect(before.time).toBeGreaterThan(START_FUNCTION_DURATION);
    expect(before.onLink).toBe(true);
    expect(before.text).toMatch(/bit for bit/);
    // The thigh actuator's amplitude, to its maximum, with the keyboard.
    const slider = page.locator('input[type=range][data-gene="thigh.amplitude"]');
    await slider.focus();
    await page.keyboard.press('End');
    const edited = decodeShareLink(new URL(page.url()).hash.slice(1), preset).walk;
    expect(edited.genes).not.toEqual(preset.genes);
    await page.click('#live-step');
    const after = await liveState(page);
    expect(after.steps).toBe(before.steps + 1);
    // The step taken at t = before.time used the new genes: its torques are theirs (type 3's
    // torques are a function of t), not the old genes'.
    const t = before.time;
    const wanted = createWalkerController(3, edited.genes, edited.settings).torquesAt(t);
    const old = { ...createWalkerController(3, preset.genes, preset.settings).torquesAt(t) };
    for (const key of Object.keys(wanted) as (keyof SegmentTorques)[]) expect(after.torques[key]).toBeCloseTo(wanted[key]!, 9);
    expect(after.torques.leftThigh).not.toBeCloseTo(old.leftThigh, 3);
    expect(after.onLink).toBe(false);
    expect(after.text).toMatch(new RegExp(`Edited live at ${t.toFixed(2)} s — the link replays the new genes from the start`));
    // Back to the start: the link's walk (the new genes from t = 0).
    await page.click('#live-restart');
    const restarted = await liveState(page);
    expect(restarted.steps).toBe(0);
    expect(restarted.onLink).toBe(true);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('pauses, steps one physics step at a time, and plays on', async () => {
    const { page, errors } = await openLive(context);
    await pause(page);
    const paused = await liveState(page);
    await page.waitForTimeout(500);
    expect((await liveState(page)).steps).toBe(paused.steps);
    await page.click('#live-step');
    const stepped = await liveState(page);
    expect(stepped.steps).toBe(paused.steps + 1);
    const dt = decodeShareLink(new URL(page.url()).hash.slice(1), openingPreset(PRESETS)!).walk.settings.dt;
    expect(stepped.time).toBeCloseTo(paused.time + dt, 12);
    // The scrubber walks the link's walk to the time chosen, ahead or back.
    for (const seconds of [1.5, 0.5]) {
      await page.locator('#scrub').evaluate((input: HTMLInputElement, value) => {
        input.value = String(value);
        input.dispatchEvent(new Event('input'));
      }, seconds);
      const at = await liveState(page);
      expect(Math.abs(at.time - seconds)).toBeLessThan(dt);
      expect(at.steps).toBe(Math.round(at.time / dt));
      expect(at.onLink).toBe(true);
    }
    // Slow motion, then play: it walks on.
    await page.selectOption('#speed', '0.25');
    await page.click('#play');
    await page.waitForFunction(
      (s) => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > s,
      stepped.steps,
      WAIT,
    );
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it("a push changes the walker's speed: 150 N forward for 0.2 s, against the same walk unpushed", async () => {
    // The 39 kg type-7 walker (the opener, type 8, weighs 90 kg: the same push moves it less).
    const light = PRESETS.find((p) => p.type === 7)!;
    const { page, errors } = await openLive(context, `#${encodeShareLink(light)}`);
    await pause(page);
    const speedAfter = async (push: 'push-forward' | 'push-back' | null): Promise<number> => {
      await page.click('#live-restart');
      await stepTimes(page, 60);
      if (push) await page.click(`#${push}`);
      await stepTimes(page, 30);
      return (await liveState(page)).bodySpeed;
    };
    const unpushed = await speedAfter(null);
    expect(await speedAfter(null)).toBe(unpushed); // the same walk, bit for bit
    const forward = await speedAfter('push-forward');
    expect((await liveState(page)).text).toMatch(/Pushed at .* s — the link replays the walk from the start, without the push/);
    const back = await speedAfter('push-back');
    // 150 N · 0.2 s on 39 kg is 0.77 m/s in the air; on the ground, friction takes some.
    expect(forward - unpushed).toBeGreaterThan(0.3);
    expect(unpushed - back).toBeGreaterThan(0.3);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('a drag on the walker pushes it along the drag; a drag on the sky orbits and pushes nothing', async () => {
    const { page, errors } = await openLive(context, '?full-resolution');
    await pause(page);
    await page.click('#live-restart');
    await stepTimes(page, 30);
    // The follow camera glides to the walker over some frames; then it is held still, so that the
    // walker stays where the canvas shows it.
    await page.waitForTimeout(2500);
    await page.setChecked('#follow', false);
    await page.waitForTimeout(300);
    // The right leg's orange, found in the canvas (CSS pixels from the page's top left).
    const leg = await page.evaluate(() => {
      const source = document.querySelector<HTMLCanvasElement>('#view canvas')!;
      const copy = document.createElement('canvas');
      copy.width = source.width;
      copy.height = source.height;
      const context = copy.getContext('2d')!;
      context.drawImage(source, 0, 0);
      const { data } = context.getImageData(0, 0, copy.width, copy.height);
      const w = copy.width;
      const isOrange = (x: number, y: number) => {
        const i = 4 * (y * w + x);
        return data[i]! > data[i + 1]! + 30 && data[i]! > data[i + 2]! + 60;
      };
      // An orange pixel deep inside the leg (orange 4 px around it), not on its edge.
      let found: [number, number] | null = null;
      for (let y = 4; y < copy.height - 4 && !found; y++)
        for (let x = 4; x < w - 4 && !found; x++)
          if (isOrange(x, y) && isOrange(x - 4, y) && isOrange(x + 4, y) && isOrange(x, y - 4) && isOrange(x, y + 4))
            found = [x, y];
      if (!found) return null;
      const [x, y] = found;
      const box = source.getBoundingClientRect();
      return { x: box.left + ((x + 0.5) * box.width) / copy.width, y: box.top + ((y + 0.5) * box.height) / copy.height };
    });
    expect(leg).not.toBeNull();
    await page.mouse.move(leg!.x, leg!.y);
    await page.mouse.down();
    await page.mouse.move(leg!.x + 200, leg!.y, { steps: 5 });
    await page.mouse.up();
    expect(Number(await page.getAttribute('#live-status', 'data-last-push'))).toBeGreaterThan(0);
    expect((await liveState(page)).text).toMatch(/^Pushed at/);
    // From the sky (top left corner): an orbit, no push.
    await page.click('#live-restart');
    const box = (await page.locator('#view canvas').boundingBox())!;
    await page.evaluate(() => delete document.querySelector<HTMLElement>('#live-status')!.dataset.lastPush);
    await page.mouse.move(box.x + 20, box.y + 20);
    await page.mouse.down();
    await page.mouse.move(box.x + 220, box.y + 20, { steps: 5 });
    await page.mouse.up();
    expect(await page.getAttribute('#live-status', 'data-last-push')).toBeNull();
    expect((await liveState(page)).onLink).toBe(true);
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('tilts the ground live: the walk takes the slope, and its link with it', async () => {
    const { page, errors } = await openLive(context);
    await page.locator('#live-slope').evaluate((input: HTMLInputElement) => {
      input.value = '8';
      input.dispatchEvent(new Event('input'));
      input.dispatchEvent(new Event('change'));
    });
    await page.waitForFunction(() => /\/sl=8\//.test(location.hash), null, WAIT);
    expect(await page.textContent('#live-slope-value')).toBe('8°');
    expect((await liveState(page)).text).toMatch(/Tilted live at .* — the link replays the new slope from the start/);
    const steps = (await liveState(page)).steps;
    await page.waitForFunction(
      (s) => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > s,
      steps,
      WAIT,
    );
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it("offers the pelvis model option, set by the type's defaults", async () => {
    const { page, errors } = await openLive(context);
    await page.click('details.model-options summary');
    await page.selectOption('#type', '7');
    expect(await page.inputValue('#pelvis')).toBe('free');
    await page.selectOption('#type', '3');
    expect(await page.inputValue('#pelvis')).toBe('locked');
    expect(unexpected(errors)).toEqual([]);
    await page.close();
  });

  it('on a phone (390×844): no sideways scroll, a scrubber one can use, the view in sight over the sliders', async () => {
    const phone = await built.browser.newContext({ viewport: { width: 390, height: 844 } });
    try {
      const { page, errors } = await openLive(phone);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
      const scrub = await page.locator('#scrub').boundingBox();
      expect(scrub!.width).toBeGreaterThan(200);
      await page.locator('#gene-sliders input[type=range]').first().scrollIntoViewIfNeeded();
      const view = await page.locator('#view').boundingBox();
      const slider = await page.locator('#gene-sliders input[type=range]').first().boundingBox();
      expect(view!.y).toBeGreaterThanOrEqual(-1);
      expect(view!.y + view!.height).toBeLessThanOrEqual(slider!.y);
      expect(unexpected(errors)).toEqual([]);
    } finally {
      await phone.close();
    }
  });
});
