// Renders the verification page's charts to docs/verification/*.png for docs/verification.md:
// serves verify.html with Vite, opens it in headless Chromium (playwright-core, Debian's
// /usr/bin/chromium) at 1366×768 and screenshots each figure and table once the page is ready.
// Run: npx tsx src/verification/render-charts.ts [--chromium PATH] [--out DIR]
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { DEFAULT_CHROMIUM_PATH, launchChromium } from '../headless/chromium.ts';
import { createServer } from 'vite';

/** Page element id → PNG file name. */
const SHOTS: Record<string, string> = {
  'friction-v10': 'friction-v10.png',
  'friction-v3': 'friction-v3.png',
  'friction-v1': 'friction-v1.png',
};

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      chromium: { type: 'string', default: DEFAULT_CHROMIUM_PATH },
      out: { type: 'string', default: 'docs/verification' },
      page: { type: 'boolean', default: false },
    },
    strict: true,
  });
  const outDir = resolve(values.out);
  mkdirSync(outDir, { recursive: true });
  const server = await createServer({ root: process.cwd(), logLevel: 'warn', server: { port: 5180, strictPort: false } });
  await server.listen();
  const browser = await launchChromium(values.chromium);
  try {
    const base = server.resolvedUrls?.local[0];
    if (!base) throw new Error('Vite did not report a URL');
    const page = await browser.newPage({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: 2 });
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto(new URL('verify.html', base).href);
    await page.waitForSelector('body[data-state]', { timeout: 120_000 });
    const state = await page.getAttribute('body', 'data-state');
    if (state !== 'ready') throw new Error(`page state ${state}: ${await page.textContent('#status')} ${errors.join('; ')}`);
    for (const [id, file] of Object.entries(SHOTS)) {
      await page.locator(`#${id}`).screenshot({ path: resolve(outDir, file) });
      console.log(`wrote ${resolve(outDir, file)}`);
    }
    // The whole page, 1366 px wide, for checking the layout (not used by the docs).
    if (values.page) await page.screenshot({ path: resolve(outDir, 'page.png'), fullPage: true });
  } finally {
    await browser.close();
    await server.close();
  }
}

main().catch((error: unknown) => {
  console.error(`render-charts: ${error instanceof Error ? error.message : String(error)}`);
  process.exitCode = 1;
});
