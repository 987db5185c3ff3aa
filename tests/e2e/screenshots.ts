// Screenshots of the built page at work, for docs/screenshots/ (npm run build first):
//   tsx tests/e2e/screenshots.ts [--out docs/screenshots] [--generations 12]
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { launchChromium, useThesisGa } from './browser.ts';
import { serveStatic } from './static-server.ts';

const { values } = parseArgs({
  options: { out: { type: 'string', default: 'docs/screenshots' }, generations: { type: 'string', default: '12' } },
});
const OUT = values.out;
const WAIT = { timeout: 300_000 };
mkdirSync(OUT, { recursive: true });

const server = await serveStatic(fileURLToPath(new URL('../../dist/', import.meta.url)), '/walker/');
const browser = await launchChromium();
try {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await context.newPage();
  // Full resolution: no dynamic resolution on this GPU-less machine.
  const url = `${server.url}?full-resolution`;
  await page.goto(url);
  await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  await page.waitForTimeout(3500); // into the walk
  await page.screenshot({ path: join(OUT, 'first-open-preset.png') });
  console.log('first-open-preset.png:', await page.textContent('#walker-source'));

  await page.selectOption('#type', '3');
  await useThesisGa(page); // the form opens set up as the opener was evolved (type 8, CMA-ES)
  await page.fill('#population', '20');
  await page.fill('#seconds', '2');
  await page.click('#start');
  await page.waitForFunction(
    `Number(document.querySelector('#status')?.dataset.generation) >= ${Number(values.generations)}`,
    null,
    WAIT,
  );
  await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  await page.waitForTimeout(2500);
  await page.screenshot({ path: join(OUT, 'evolving.png') });
  await page.screenshot({ path: join(OUT, 'evolving-full-page.png'), fullPage: true });
  console.log('evolving.png:', await page.textContent('#status'));
  await page.click('#start');

  const bad = await context.newPage();
  await bad.goto(`${url}#v1/t=3/s=4/dt=0.008333333333333333/tq=segment/ph=seed/kn=thesis/fall=0/g=1,2,oops`);
  await bad.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  await bad.waitForTimeout(1500);
  await bad.screenshot({ path: join(OUT, 'malformed-link.png') });
  console.log('malformed-link.png');
} finally {
  await browser.close();
  await server.close();
}
