// Time to a walker: a first visit (empty storage), one click on Start with the page's defaults, until
// the walker on screen is the run's best and its 30 s replay classifies as walking; that first
// walking best goes forward (walking is forward progress, with double support in its strides and no
// flight: a best that runs does not count). Logs the seconds (docs/page.md, "Live mode"); asserts
// no timing. Bounded: if no best walks by then, the test fails saying so and what the page showed,
// rather than passing.
import { describe, expect, it } from 'vitest';
import { recordErrors } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

/** How long to wait for a walking best, s (the gallery's walker took 46 s of search with 2 workers). */
const BOUND_SECONDS = 480;
const built = useBuiltPage();

describe('time to a walker', () => {
  it('from a first visit, Start with the defaults: the status shows a best that walks over a 30 s replay', {
    timeout: (BOUND_SECONDS + 120) * 1000,
  }, async () => {
    const context = await built.browser.newContext({ viewport: { width: 1366, height: 768 } });
    try {
      const page = await context.newPage();
      const errors = recordErrors(page);
      await page.goto(built.server.url);
      await page.waitForFunction(() => document.querySelector<HTMLElement>('#walker-fitness')?.dataset.current === 'true', null, {
        timeout: 120_000,
      });
      const setup = `type ${await page.inputValue('#type')}, ${await page.inputValue('#optimizer')}, ${await page.inputValue('#seconds')} s evaluations`;
      const started = Date.now();
      await page.click('#start');
      const walking = await page
        .waitForFunction(
          () => {
            const status = document.querySelector<HTMLElement>('#status')!.dataset;
            return status.bestGait === 'walking' && status.bestGaitSeconds === '30';
          },
          null,
          { timeout: BOUND_SECONDS * 1000, polling: 250 },
        )
        .then(
          () => true,
          () => false,
        );
      const seconds = (Date.now() - started) / 1000;
      const distance = Number(await page.getAttribute('#status', 'data-best-distance'));
      const status = await page.textContent('#status');
      const gait = await page.textContent('#walker-gait');
      await page.click('#start'); // pause the run
      if (walking) console.log(`time to a walker: ${seconds.toFixed(1)} s from Start (${setup}); status: ${status}`);
      else
        console.log(`time to a walker: no walking best within ${BOUND_SECONDS} s (${setup}); status: ${status}; gait: ${gait}`);
      expect(walking, `no best walked within ${BOUND_SECONDS} s; the page showed: ${status}; gait ${gait}`).toBe(true);
      expect(distance, `the first best called walking went ${distance} m; the page showed: ${status}`).toBeGreaterThan(0);
      expect(status).toMatch(/best walking \d+\.\d\d m forward \(30 s replay\)/);
      expect(errors.filter((e) => !/Failed to load resource: .*404/.test(e))).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
