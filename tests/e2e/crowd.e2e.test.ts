// The population view, the race and the video recorder on the built page in headless Chromium.
// Read back from the page: the walkers drawn, the contacts between raced humanoids, the video's bytes
// and duration. Nothing here asserts a timing (shared, slow machine).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { encodeShareLink } from '../../src/app/share.ts';
import { parsePresets } from '../../src/app/files.ts';
import { featuredInOrder, openingPreset, type Preset } from '../../src/core/presets.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { canvasColourCount, recordErrors, useThesisGa } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 150_000 };

const built = useBuiltPage();

async function openPage(context: BrowserContext): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors = recordErrors(page);
  await page.goto(built.server.url);
  await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  return { page, errors };
}

/** Opens the race panel and waits for its list; returns the walkers ticked by default. */
async function openRacePanel(page: Page): Promise<string[]> {
  await page.click('#race-panel summary');
  await page.waitForFunction(`document.querySelectorAll('#race-walkers input').length > 1`, null, WAIT);
  return page
    .locator('#race-walkers label')
    .evaluateAll((labels) => labels.filter((l) => l.querySelector('input')!.checked).map((l) => l.textContent!.trim()));
}

/** Ticks exactly the race's walkers named (their labels' text), opening the race panel unless it is open. */
async function chooseRacers(page: Page, names: string[], open = true): Promise<void> {
  if (open) await openRacePanel(page);
  const labels = page.locator('#race-walkers label');
  for (let i = 0; i < (await labels.count()); i++) {
    const label = labels.nth(i);
    const name = (await label.textContent())!.trim();
    await label.locator('input').setChecked(names.includes(name));
  }
}

describe('the crowd: population, race, video', () => {
  let context: BrowserContext;
  beforeAll(async () => {
    context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
  });
  afterAll(() => context?.close());

  it('draws one walker per individual of the generation, the best among them', async () => {
    const { page, errors } = await openPage(context);
    await page.selectOption('#type', '3');
    await useThesisGa(page);
    await page.fill('#population', '7');
    await page.fill('#seconds', '1');
    await page.setChecked('#population-toggle', true);
    await page.click('#start');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.populationGeneration) >= 2`, null, WAIT);
    expect(await page.getAttribute('#view', 'data-ghosts')).toBe('7');
    expect(await page.textContent('#population-status')).toMatch(
      /^Generation \d+: 7 walkers, the best opaque \(F \d\.\d{3}\)\.$/,
    );
    await page.click('#start'); // pause
    expect(await canvasColourCount(page)).toBeGreaterThan(20);
    // Off: the view's own walker again, and no ghosts.
    await page.setChecked('#population-toggle', false);
    expect(await page.getAttribute('#view', 'data-ghosts')).toBeNull();
    expect(errors).toEqual([]);
    await page.close();
  });

  it("draws a generation of the body with a trunk (the opener's own run, type 8), every walker in frame", async () => {
    // A first visit (nothing remembered): the page opens on the type-8 walker, set up to evolve it.
    const fresh = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const { page, errors } = await openPage(fresh);
    expect(await page.inputValue('#type')).toBe('8');
    await page.fill('#cma-population', '5');
    await page.fill('#seconds', '1');
    await page.setChecked('#population-toggle', true);
    await page.click('#start');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.populationGeneration) >= 1`, null, WAIT);
    await page.click('#start'); // pause: the generation shown walks on
    expect(await page.getAttribute('#view', 'data-ghosts')).toBe('5');
    expect(await page.textContent('#population-status')).toMatch(
      /^Generation \d+: 5 walkers, the best opaque \(F \d\.\d{3}\)\.$/,
    );
    await page.waitForFunction(`document.querySelector('#view')?.dataset.framed === '5/5'`, null, WAIT);
    expect(await canvasColourCount(page)).toBeGreaterThan(20);
    expect(errors).toEqual([]);
    await fresh.close();
  });

  it('races the body with a trunk beside the thesis humanoid, each drawn from its own body', async () => {
    const { page, errors } = await openPage(context);
    // Ticked by default: the gallery's first row's first three, the type-8 opener among them.
    const gallery = parsePresets(JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8'))).presets;
    const firstRow = new Set(
      featuredInOrder(gallery)
        .slice(0, 3)
        .map((p) => p.name),
    );
    expect(await openRacePanel(page)).toEqual(gallery.filter((p) => firstRow.has(p.name)).map((p) => p.name));
    const opener = openingPreset(gallery)!;
    expect(opener.type).toBe(8);
    expect(firstRow.has(opener.name)).toBe(true);
    await chooseRacers(page, [opener.name, "Walker, thesis's knee (type 6)"], false);
    await page.selectOption('#race-lanes', 'lanes');
    await page.click('#race-start');
    await page.waitForFunction(`document.querySelector('#view')?.dataset.raceWalkers === '2'`, null, WAIT);
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) > 3`, null, WAIT);
    expect(await page.textContent('#race-status')).toMatch(/^2 walkers in one world at 1\/120 s, side by side/);
    // Both walk on: each one's distance in the standings is above a metre after 3 s.
    const standings = await page.locator('#race-standings li').allTextContents();
    expect(standings).toHaveLength(2);
    for (const line of standings) expect(Number(line.match(/: (-?\d+\.\d) m$/)![1])).toBeGreaterThan(1);
    expect(await page.getAttribute('#view', 'data-framed')).toBe('2/2');
    expect(await canvasColourCount(page)).toBeGreaterThan(20);
    await page.click('#race-start'); // stop
    expect(errors).toEqual([]);
    await page.close();
  });

  it('races two walkers in one lane with collisions: contacts between them, none with collisions off', async () => {
    const { page, errors } = await openPage(context);
    // The gallery's best walker starts behind the thesis's type 3, which stumbles and falls in its way.
    await chooseRacers(page, ["Walker, thesis's knee (type 6)", 'Thesis type 3']);
    await page.selectOption('#race-lanes', 'one-lane');
    await page.click('#race-start');
    await page.waitForFunction(`document.querySelector('#view')?.dataset.raceWalkers === '2'`, null, WAIT);
    await page.waitForFunction(
      `(() => { const d = document.querySelector('#view').dataset; return Number(d.raceContacts) > 0 && Number(d.raceTime) > 1; })()`,
      null,
      WAIT,
    );
    expect(await page.textContent('#race-status')).toMatch(
      /^2 walkers in one world at 1\/120 s, in one lane, collisions between them on\./,
    );
    expect(await page.locator('#race-standings li').count()).toBe(2);
    expect(await canvasColourCount(page)).toBeGreaterThan(20);
    await page.click('#race-start'); // stop
    expect(await page.getAttribute('#view', 'data-race-walkers')).toBeNull();

    await page.setChecked('#race-collide', false);
    await page.click('#race-start');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) >= 6`, null, WAIT);
    expect(await page.getAttribute('#view', 'data-race-contacts')).toBe('0');
    await page.click('#race-start');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a race obeys Pause and shows its own clock on the replay bar; side by side, every runner stays in frame', async () => {
    const { page, errors } = await openPage(context);
    await chooseRacers(page, ["Walker, thesis's knee (type 6)", 'Thesis type 3']);
    await page.selectOption('#race-lanes', 'lanes');
    await page.click('#race-start');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) > 1`, null, WAIT);
    await page.click('#play'); // pause
    const raceTime = () => page.getAttribute('#view', 'data-race-time').then(Number);
    await page.waitForTimeout(600); // the standings (and data-race-time) are shown every 250 ms
    const paused = await raceTime();
    await page.waitForTimeout(1500);
    expect(await raceTime()).toBe(paused);
    // The replay bar shows the race's clock, not the hidden walker's.
    expect(Number((await page.textContent('#replay-time'))!.replace(' s', ''))).toBeCloseTo(paused, 1);
    expect(await page.getAttribute('#view', 'data-framed')).toBe('2/2');
    await page.click('#play');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) > ${paused + 0.5}`, null, WAIT);
    expect(await page.getAttribute('#view', 'data-framed')).toBe('2/2');
    await page.click('#race-start'); // stop
    expect(errors).toEqual([]);
    await page.close();
  });

  it('records the replay as a 1280×720 WebM file, whatever the window, that is not empty and plays', async () => {
    const { page, errors } = await openPage(context);
    // The gallery's opener with a 2 s evaluation, so that a 2 s replay is the walk's whole length.
    const preset = openingPreset(
      JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[],
    )!;
    // Its trials go too: their pushes (from 2.5 s) would start after a 2 s evaluation ends.
    const short = {
      type: preset.type,
      settings: resolveSettings({ ...preset.settings, seconds: 2, trials: [] }),
      genes: preset.genes,
    };
    await page.goto(`${built.server.url}#${encodeShareLink(short)}`);
    await page.fill('#replay-seconds', '2');
    await page.dispatchEvent('#replay-seconds', 'change');
    await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
    await page.waitForFunction(`Number(document.querySelector('#scrub')?.max) <= 2.01`, null, WAIT);
    const download = page.waitForEvent('download', WAIT);
    await page.click('#record');
    await page.waitForFunction(
      `/^Recording the replay: /.test(document.querySelector('#record-status').textContent)`,
      null,
      WAIT,
    );
    await page.waitForSelector('#record-link:not([hidden])', WAIT);
    expect((await download).suggestedFilename()).toBe('walker.webm');
    const video = await page.evaluate(`(async () => {
      const href = document.querySelector('#record-link').href;
      const blob = await (await fetch(href)).blob();
      const video = document.createElement('video');
      video.muted = true;
      video.src = href;
      document.body.append(video);
      await new Promise((resolve, reject) => { video.onloadedmetadata = resolve; video.onerror = () => reject(new Error('the video did not load')); });
      // Chrome's MediaRecorder writes no duration into the WebM: it reads Infinity until a seek past the end.
      if (!Number.isFinite(video.duration)) {
        video.currentTime = 1e9;
        await new Promise((resolve) => { video.ondurationchange = () => Number.isFinite(video.duration) && resolve(); });
        video.currentTime = 0;
      }
      await video.play();
      await new Promise((resolve) => { video.ontimeupdate = () => video.currentTime > 0.1 && resolve(); });
      video.pause();
      return { bytes: blob.size, type: blob.type, duration: video.duration, width: video.videoWidth, height: video.videoHeight, played: video.currentTime };
    })()`);
    const { bytes, type, duration, width, height, played } = video as Record<string, number | string>;
    expect(type).toBe('video/webm');
    expect(bytes).toBeGreaterThan(1000);
    expect(duration).toBeGreaterThan(0.5);
    // The chosen size (1280×720 by default), not the view's (about 930×400 here).
    expect([width, height]).toEqual([1280, 720]);
    expect(await page.locator('#view canvas').evaluate((c: HTMLCanvasElement) => c.width)).toBeLessThan(1280);
    expect(played).toBeGreaterThan(0.1);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says clearly why it cannot record where MediaRecorder is missing', async () => {
    const page = await context.newPage();
    const errors = recordErrors(page);
    await page.addInitScript('delete window.MediaRecorder');
    await page.goto(built.server.url);
    await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
    await page.click('#record');
    expect(await page.textContent('#record-status')).toBe(
      'Cannot record: this browser has no MediaRecorder, so it cannot record video.',
    );
    expect(await page.textContent('#notices')).toContain('Cannot record a video');
    expect(await page.textContent('#record')).toBe('Record video');
    expect(errors).toEqual([]);
    await page.close();
  });
});
