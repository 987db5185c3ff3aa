// npm run bench:start — the time from Start to the first generation on the built page, with ammo.js's
// wasm compiled once by the page and handed to each worker (the default) or compiled by each worker
// (?wasm=per-worker), for 1 worker and for several. Start is clicked as soon as the page's form is
// up (the workers are still loading then), in a fresh browser context each time (no code cache).
// Prints medians; asserts nothing (shared machine).
//   tsx tests/e2e/bench-start.ts [--repeats 3] [--workers 1,3]
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { launchChromium } from './browser.ts';
import { serveStatic } from './static-server.ts';

const { values } = parseArgs({
  options: { repeats: { type: 'string', default: '3' }, workers: { type: 'string', default: '1,3' } },
});
const REPEATS = Number(values.repeats);
const WORKERS = values.workers.split(',').map(Number);
const WAIT = { timeout: 180_000 };

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
}

const server = await serveStatic(fileURLToPath(new URL('../../dist/', import.meta.url)), '/walker/');
const browser = await launchChromium();
try {
  for (const workers of WORKERS) {
    const results: Record<string, { fromStart: number[]; fromOpen: number[] }> = {
      shared: { fromStart: [], fromOpen: [] },
      'per-worker': { fromStart: [], fromOpen: [] },
    };
    for (let r = 0; r < REPEATS; r++) {
      for (const mode of r % 2 === 0 ? ['shared', 'per-worker'] : ['per-worker', 'shared']) {
        const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
        const page = await context.newPage();
        await page.goto(`${server.url}?workers=${workers}&wasm=${mode}`);
        await page.waitForFunction(`document.querySelectorAll('#type option').length > 0`, null, WAIT);
        // Type 3, the thesis's GA, a small generation: the same work in both modes.
        await page.evaluate(`(() => {
          const status = document.querySelector('#status');
          window.__bench = {};
          new MutationObserver(() => {
            if (status.dataset.generation === '1' && window.__bench.first === undefined) window.__bench.first = performance.now();
          }).observe(status, { attributes: true });
          const set = (id, value) => { const e = document.getElementById(id); e.value = value; e.dispatchEvent(new Event('change')); };
          set('type', '3');
          set('optimizer', 'ga');
          set('population', '8');
          set('seconds', '1');
          window.__bench.click = performance.now();
          document.getElementById('start').click();
        })()`);
        await page.waitForFunction(`window.__bench.first !== undefined`, null, WAIT);
        const t = (await page.evaluate(`window.__bench`)) as { click: number; first: number };
        results[mode]!.fromStart.push(t.first - t.click);
        results[mode]!.fromOpen.push(t.first);
        await context.close();
      }
    }
    for (const [mode, r] of Object.entries(results)) {
      console.log(
        `${workers} worker(s), wasm ${mode.padEnd(10)}: Start → first generation median ${median(r.fromStart).toFixed(0)} ms ` +
          `(${r.fromStart.map((x) => x.toFixed(0)).join(', ')}); page open → first generation ${median(r.fromOpen).toFixed(0)} ms`,
      );
    }
  }
} finally {
  await browser.close();
  await server.close();
}
