// The camera keeps what is shown in frame: every walker of the population over 20 s, and a walker
// that falls on a −20° slope. Read back from the view's data-framed ("seen/framed" pelvises or
// bodies, projected through the camera after each frame's move), sampled on every frame.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { parsePresets } from '../../src/app/files.ts';
import { encodeShareLink } from '../../src/app/share.ts';
import { recordErrors, startThesisGa } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 150_000 };
const built = useBuiltPage();
const unexpected = (errors: string[]) => errors.filter((e) => !/Failed to load resource: .*404/.test(e));
/** The gallery's type-7 walker: the thesis's humanoid, whose pelvis is its top body. */
const THESIS_WALKER = parsePresets(
  JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')),
).presets.find((p) => p.type === 7)!;

/** Every frame's data-framed for `seconds` of real time: the frames that left something out, and how many frames. */
function watchFraming(
  page: Page,
  seconds: number,
): Promise<{ frames: number; missed: string[]; framed: number; lowestPelvis: number }> {
  return page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const view = document.querySelector<HTMLElement>('#view')!;
        const start = performance.now();
        const missed: string[] = [];
        let frames = 0;
        let framed = 0;
        let lowestPelvis = Infinity;
        const look = () => {
          const clearance = Number(document.querySelector<HTMLElement>('#live-status')?.dataset.pelvisClearance);
          if (Number.isFinite(clearance)) lowestPelvis = Math.min(lowestPelvis, clearance);
          const [seen, all] = (view.dataset.framed ?? '0/0').split('/').map(Number) as [number, number];
          frames++;
          framed = Math.max(framed, all);
          if (seen !== all || all === 0) missed.push(`${((performance.now() - start) / 1000).toFixed(1)} s: ${seen}/${all}`);
          if (performance.now() - start < ms) requestAnimationFrame(look);
          else resolve({ frames, missed, framed, lowestPelvis });
        };
        requestAnimationFrame(look);
      }),
    seconds * 1000,
  );
}

/** Opens the page at 1366×768 (on `hash`'s walker if given) until `ready` (an expression in the
 *  page) holds, runs `test`, and checks that no page error came but the gallery's 404s. */
async function onPage(ready: string, test: (page: Page) => Promise<void>, hash = ''): Promise<void> {
  const context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
  try {
    const page = await context.newPage();
    const errors = recordErrors(page);
    await page.goto(`${built.server.url}${hash}`);
    await page.waitForFunction(ready, null, WAIT);
    await test(page);
    expect(unexpected(errors)).toEqual([]);
  } finally {
    await context.close();
  }
}

const walkerEvaluated = `document.querySelector('#walker-fitness')?.dataset.current === 'true'`;
const liveStepsOver = (n: number) => `Number(document.querySelector('#live-status')?.dataset.steps) > ${n}`;

describe('the camera', () => {
  it('with the population on, keeps every walker of the generation in the view over 20 s', () =>
    onPage(walkerEvaluated, async (page) => {
      await startThesisGa(page, 10, 4, () => page.setChecked('#population-toggle', true));
      await page.waitForFunction(
        () => Number(document.querySelector<HTMLElement>('#view')?.dataset.populationGeneration) >= 1,
        null,
        WAIT,
      );
      await page.click('#start'); // pause the run: the generation shown walks on
      const watched = await watchFraming(page, 20);
      expect(watched.framed).toBeGreaterThanOrEqual(10);
      expect(watched.frames).toBeGreaterThan(20);
      expect(watched.missed).toEqual([]);
    }));

  // The gallery's type-7 walker: the type-8 opener, on this slope, sank only to 0.6 m in one run.
  it("on a −20° slope, keeps the gallery's walker in the view as it falls and slides", () =>
    onPage(
      liveStepsOver(10),
      async (page) => {
        await page.locator('#live-slope').evaluate((input: HTMLInputElement) => {
          input.value = '-20';
          input.dispatchEvent(new Event('input'));
          input.dispatchEvent(new Event('change'));
        });
        await page.waitForFunction(() => /\/sl=-20\//.test(location.hash), null, WAIT);
        const watched = await watchFraming(page, 20);
        // It fell: the pelvis came within half a metre of the ground (standing, it is at about 0.9 m).
        expect(watched.lowestPelvis).toBeLessThan(0.5);
        expect(watched.frames).toBeGreaterThan(20);
        expect(watched.missed).toEqual([]);
      },
      `#${encodeShareLink(THESIS_WALKER)}`,
    ));

  it('shows an arrow at each push, lists every push with its time, and grabs the walker from beside it', () =>
    onPage(
      liveStepsOver(60),
      async (page) => {
        await page.click('#push-forward');
        expect(Number(await page.getAttribute('#view', 'data-push-arrows'))).toBeGreaterThanOrEqual(1);
        await page.waitForFunction(
          () => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.time) > 2,
          null,
          WAIT,
        );
        await page.click('#push-back');
        expect(await page.getAttribute('#push-log', 'data-count')).toBe('2');
        expect(await page.textContent('#push-log')).toMatch(
          /^Pushes \(2\): \d+\.\d\d s ◀ back 150 N · \d+\.\d\d s forward ▶ 150 N$/,
        );
        // A drag that starts 40 px above the pelvis centre (off every body: the pelvis is the top one,
        // about 20 px in radius here, on the thesis's humanoid of this link) still grabs and pushes the walker.
        await page.click('#play'); // pause, so that the walker stays where the drag starts
        const [x, y] = (await page.getAttribute('#view', 'data-pelvis-on-screen'))!.split(',').map(Number) as [number, number];
        const box = (await page.locator('#view canvas').boundingBox())!;
        await page.mouse.move(box.x + x, box.y + y - 40);
        await page.mouse.down();
        await page.mouse.move(box.x + x + 120, box.y + y - 40, { steps: 5 });
        await page.mouse.up();
        await page.waitForFunction(() => document.querySelector<HTMLElement>('#push-log')?.dataset.count === '3', null, WAIT);
      },
      `#${encodeShareLink(THESIS_WALKER)}`,
    ));

  it('fast-forward: while evolving the view neither draws nor steps, the page times both modes; paused, it draws again', () =>
    onPage(walkerEvaluated, async (page) => {
      await startThesisGa(page, 6, 1, () => page.setChecked('#fast-forward', true));
      await page.waitForFunction(
        () => Number(document.querySelector<HTMLElement>('#status')?.dataset.generation) >= 3,
        null,
        WAIT,
      );
      expect(await page.getAttribute('#view', 'data-drawing')).toBe('false');
      const steps = () => page.getAttribute('#live-status', 'data-steps').then(Number);
      const before = await steps();
      await page.waitForTimeout(1000);
      expect(await steps()).toBe(before);
      await page.waitForFunction(
        () => document.querySelector<HTMLElement>('#fast-forward-note')?.dataset.fastPerMinute !== '',
        null,
        WAIT,
      );
      expect(await page.textContent('#fast-forward-note')).toMatch(
        /^Fast-forward: the view is not drawn while the evolution runs; \d+\.\d generations\/min without drawing/,
      );
      await page.click('#start'); // pause: drawn again, the walker walks on
      await page.waitForFunction(() => document.querySelector<HTMLElement>('#view')?.dataset.drawing === 'true', null, WAIT);
      await page.waitForFunction(
        (n) => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > n,
        before,
        WAIT,
      );
    }));
});
