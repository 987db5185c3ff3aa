// Screenshots of live mode for docs/screenshots/ (npm run build first): the view and the gene sliders
// together while tuning, at 1366×768, 800×600 and 390×844, and a live tilt.
//   tsx tests/e2e/screenshots-live.ts [--out docs/screenshots]
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import type { Page } from 'playwright-core';
import { launchChromium, recordErrors } from './browser.ts';
import { serveStatic } from './static-server.ts';

const { values } = parseArgs({ options: { out: { type: 'string', default: 'docs/screenshots' } } });
const OUT = values.out;
const WAIT = { timeout: 120_000 };
mkdirSync(OUT, { recursive: true });

/** Scrolls so that the first gene group sits under the view (as when tuning), and edits one gene. */
async function tune(page: Page): Promise<void> {
  const top = await page.evaluate(() => document.querySelector('#genes-title')!.getBoundingClientRect().top + scrollY);
  const viewHeight = await page.evaluate(() => document.querySelector('#view')!.getBoundingClientRect().height);
  const besideView = (await page.viewportSize())!.width > 1100;
  await page.evaluate((y) => window.scrollTo(0, y), besideView ? top - 320 : top - viewHeight - 40);
  const slider = page.locator('#gene-sliders input[type=range]').nth(2);
  await slider.focus();
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
}

const server = await serveStatic(fileURLToPath(new URL('../../dist/', import.meta.url)), '/walker/');
const browser = await launchChromium();
try {
  for (const [width, height] of [
    [1366, 768],
    [800, 600],
    [390, 844],
  ] as const) {
    const page = await browser.newPage({ viewport: { width, height } });
    const errors = recordErrors(page);
    await page.goto(`${server.url}?full-resolution`);
    await page.waitForFunction(
      () => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > 200,
      null,
      WAIT,
    );
    if (width < 600) await page.screenshot({ path: join(OUT, `live-${width}x${height}.png`) });
    await tune(page);
    await page.waitForTimeout(1500);
    await page.screenshot({ path: join(OUT, `live-tuning-${width}x${height}.png`) });
    console.log(`live-tuning-${width}x${height}.png:`, await page.textContent('#live-status'), errors);
    await page.close();
  }
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(`${server.url}?full-resolution`);
  await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#live-status')?.dataset.steps) > 120, null, WAIT);
  await page.locator('#live-slope').evaluate((input: HTMLInputElement) => {
    input.value = '12';
    input.dispatchEvent(new Event('input'));
    input.dispatchEvent(new Event('change'));
  });
  await page.waitForTimeout(3000);
  await page.screenshot({ path: join(OUT, 'live-tilted-1366x768.png') });
  console.log('live-tilted-1366x768.png:', await page.textContent('#live-status'));
} finally {
  await browser.close();
  await server.close();
}
