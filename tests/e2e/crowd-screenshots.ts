// Screenshots of the population view, the race and the recorder, at 1366×768 and on a phone
// (390×844), for docs/screenshots/ (npm run build first):
//   tsx tests/e2e/crowd-screenshots.ts [--out docs/screenshots]
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import type { Browser, Page } from 'playwright-core';
import { launchChromium, useThesisGa } from './browser.ts';
import { serveStatic } from './static-server.ts';

const { values } = parseArgs({ options: { out: { type: 'string', default: 'docs/screenshots' } } });
const OUT = values.out;
const WAIT = { timeout: 300_000 };
mkdirSync(OUT, { recursive: true });

const VIEWPORTS = [
  { suffix: '', width: 1366, height: 768 },
  { suffix: '-phone', width: 390, height: 844 },
];

async function open(browser: Browser, url: string, viewport: { width: number; height: number }): Promise<Page> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  return page;
}

const server = await serveStatic(fileURLToPath(new URL('../../dist/', import.meta.url)), '/walker/');
const browser = await launchChromium();
try {
  const url = `${server.url}?full-resolution`;
  for (const { suffix, width, height } of VIEWPORTS) {
    // The population: type 3, the thesis's GA, 20 walkers of 3 s.
    const page = await open(browser, url, { width, height });
    await page.selectOption('#type', '3');
    await useThesisGa(page);
    await page.fill('#population', '20');
    await page.fill('#seconds', '3');
    await page.setChecked('#population-toggle', true);
    await page.click('#start');
    await page.waitForFunction(`Number(document.querySelector('#view')?.dataset.populationGeneration) >= 4`, null, WAIT);
    await page.waitForTimeout(1200);
    // On a phone the stage is laid out by its parts (its own box is not visible): the view's top at the top.
    const stage = suffix ? '#view' : '.stage';
    await page.locator(stage).scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(OUT, `population${suffix}.png`) });
    console.log(`population${suffix}.png:`, await page.textContent('#population-status'));
    await page.click('#start');
    await page.context().close();

    // The population of the opener's own run: type 8 (a trunk, feet on ankles), CMA-ES, 3 s evaluations.
    const person = await open(browser, url, { width, height });
    await person.fill('#seconds', '3');
    await person.setChecked('#population-toggle', true);
    await person.click('#start');
    await person.waitForFunction(`Number(document.querySelector('#view')?.dataset.populationGeneration) >= 3`, null, WAIT);
    await person.waitForTimeout(1500);
    await person.locator(stage).scrollIntoViewIfNeeded();
    await person.screenshot({ path: join(OUT, `population-person${suffix}.png`) });
    console.log(`population-person${suffix}.png:`, await person.textContent('#population-status'));
    await person.click('#start');
    await person.context().close();

    // The race: the gallery's first three featured (the type-8 body with a trunk first) and the
    // thesis's type 3, in one lane.
    const race = await open(browser, url, { width, height });
    await race.click('#race-panel summary');
    await race.waitForFunction(`document.querySelectorAll('#race-walkers input').length > 1`, null, WAIT);
    await race.locator('#race-walkers label', { hasText: 'Thesis type 3' }).locator('input').check();
    await race.click('#race-start');
    await race.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) >= 6`, null, WAIT);
    // The view and the standings do not fit together (the gallery lists 14 walkers): the view's top at the top.
    await race.evaluate(`document.querySelector('#view').scrollIntoView()`);
    await race.screenshot({ path: join(OUT, `race${suffix}.png`) });
    if (suffix === '') await race.screenshot({ path: join(OUT, `race-full-page.png`), fullPage: true });
    console.log(`race${suffix}.png:`, await race.textContent('#race-clock'));
    await race.click('#race-start');
    if (suffix === '') {
      await race.selectOption('#race-lanes', 'lanes');
      await race.click('#race-start');
      await race.waitForFunction(`Number(document.querySelector('#view')?.dataset.raceTime) >= 6`, null, WAIT);
      await race.screenshot({ path: join(OUT, 'race-lanes.png') });
      console.log('race-lanes.png:', await race.textContent('#race-clock'));
      await race.click('#race-start');
    }

    // Recording the replay: the progress.
    await race.click('#record');
    await race.waitForFunction(`Number(document.querySelector('#record-status')?.dataset.progress) > 0.3`, null, WAIT);
    await race.screenshot({ path: join(OUT, `recording${suffix}.png`) });
    console.log(`recording${suffix}.png:`, await race.textContent('#record-status'));
    await race.click('#record');
    await race.context().close();
  }
} finally {
  await browser.close();
  await server.close();
}
