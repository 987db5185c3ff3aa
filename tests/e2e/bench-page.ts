// npm run bench:page — the built page in headless Chromium: frame times while the walker walks live
// and while every worker evolves (requestAnimationFrame deltas), what the live walker costs the
// main thread per frame (physics and charts, the page's own measure), where the main thread's time
// goes (a V8 CPU profile: the page's script, ammo.js's wasm, garbage collection, the browser's own
// work, idle), and the latency from a slider move to the new F and replay, with the evolution
// running and paused. Prints the figures; asserts nothing (shared machine).
// Then the crowd's figures: frames while evolving with the population shown and hidden, and racing.
//   tsx tests/e2e/bench-page.ts [--seconds 15] [--moves 12] [--crowd-only]
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import type { CDPSession, Page } from 'playwright-core';
import { launchChromium } from './browser.ts';
import { serveStatic } from './static-server.ts';

const { values } = parseArgs({
  options: {
    seconds: { type: 'string', default: '15' },
    moves: { type: 'string', default: '12' },
    'crowd-only': { type: 'boolean', default: false },
  },
});
const FRAME_SECONDS = Number(values.seconds);
const MOVES = Number(values.moves);
const WAIT = { timeout: 120_000 };

function quantile(sorted: readonly number[], q: number): number {
  if (sorted.length === 0) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
}

function summary(values: number[]): string {
  const sorted = [...values].sort((a, b) => a - b);
  const f = (x: number) => x.toFixed(1);
  return `n ${sorted.length}, median ${f(quantile(sorted, 0.5))} ms, p95 ${f(quantile(sorted, 0.95))} ms, max ${f(sorted[sorted.length - 1] ?? NaN)} ms`;
}

/** requestAnimationFrame deltas over `seconds`, ms. (In-page code as text: tsx would wrap named
 *  functions in a helper that the page does not have.) */
function frameDeltas(page: Page, seconds: number): Promise<{ deltas: number[]; longTasks: number[] }> {
  return page.evaluate(`new Promise((done) => {
    const deltas = [];
    const longTasks = [];
    // Main-thread tasks over 50 ms (the page's own blocking, as opposed to a slow renderer).
    const observer = new PerformanceObserver((list) => list.getEntries().forEach((e) => longTasks.push(e.duration)));
    observer.observe({ type: 'longtask' });
    let last = null;
    const end = performance.now() + ${seconds * 1000};
    const frame = (now) => {
      if (last !== null) deltas.push(now - last);
      last = now;
      if (now < end) requestAnimationFrame(frame);
      else {
        observer.disconnect();
        done({ deltas, longTasks });
      }
    };
    requestAnimationFrame(frame);
  })`);
}

function frameSummary({ deltas, longTasks }: { deltas: number[]; longTasks: number[] }, seconds: number): string {
  const blocked = longTasks.reduce((a, b) => a + b, 0);
  return `${summary(deltas)}; main-thread tasks > 50 ms: ${longTasks.length} (${((100 * blocked) / (seconds * 1000)).toFixed(1)} % of the time, longest ${Math.max(0, ...longTasks).toFixed(0)} ms)`;
}

/** The live walker's own per-frame costs over the last frames (the page's test hook), ms. */
function liveCosts(page: Page): Promise<{ physicsMs: number[]; chartMs: number[]; stepsPerFrame: number[] }> {
  return page.evaluate(`(() => {
    const c = window.walkerLive.costs();
    return { physicsMs: [...c.physicsMs], chartMs: [...c.chartMs], stepsPerFrame: [...c.stepsPerFrame] };
  })()`);
}

function costSummary(costs: { physicsMs: number[]; chartMs: number[]; stepsPerFrame: number[] }): string {
  const physics = [...costs.physicsMs].sort((a, b) => a - b);
  const charts = costs.chartMs.filter((ms) => ms > 0).sort((a, b) => a - b);
  const steps = costs.stepsPerFrame.reduce((a, b) => a + b, 0) / Math.max(1, costs.stepsPerFrame.length);
  const f = (x: number) => x.toFixed(2);
  return (
    `physics per frame median ${f(quantile(physics, 0.5))} ms, p95 ${f(quantile(physics, 0.95))} ms (${steps.toFixed(2)} steps a frame); ` +
    `chart redraws (${charts.length} of ${costs.chartMs.length} frames) median ${f(quantile(charts, 0.5))} ms, p95 ${f(quantile(charts, 0.95))} ms`
  );
}

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string };
}

/** Main-thread time by kind over `seconds`, from a V8 CPU profile (Chromium's Profiler domain). */
async function mainThreadShares(cdp: CDPSession, seconds: number): Promise<string> {
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 1000 });
  await cdp.send('Profiler.start');
  await new Promise((done) => setTimeout(done, seconds * 1000));
  const { profile } = (await cdp.send('Profiler.stop')) as unknown as {
    profile: { nodes: ProfileNode[]; samples: number[]; timeDeltas: number[] };
  };
  await cdp.send('Profiler.disable');
  const kindOf = new Map<number, string>();
  for (const node of profile.nodes) {
    const { functionName, url } = node.callFrame;
    const kind =
      functionName === '(idle)'
        ? 'idle'
        : functionName === '(garbage collector)'
          ? 'garbage collection'
          : functionName === '(program)' || functionName === '(root)'
            ? 'browser (style, layout, paint, GL calls)'
            : url.startsWith('wasm://') || /^\$?wasm-function|^\$/.test(functionName)
              ? 'ammo.js wasm (physics)'
              : url.includes('/walker/')
                ? "page script (own code, three.js, chart.js, ammo's glue)"
                : 'other script';
    kindOf.set(node.id, kind);
  }
  const time = new Map<string, number>();
  let total = 0;
  profile.samples.forEach((id, i) => {
    const dt = profile.timeDeltas[i + 1] ?? 0;
    total += dt;
    const kind = kindOf.get(id) ?? 'other script';
    time.set(kind, (time.get(kind) ?? 0) + dt);
  });
  const busy = total - (time.get('idle') ?? 0);
  const page =
    (time.get("page script (own code, three.js, chart.js, ammo's glue)") ?? 0) + (time.get('ammo.js wasm (physics)') ?? 0);
  const parts = [...time.entries()]
    .sort((a, b) => b[1] - a[1])
    .map(([kind, us]) => `${kind} ${((100 * us) / total).toFixed(1)} %`);
  return `${parts.join(', ')}; the page's code (script + wasm) ${((100 * page) / Math.max(1, busy)).toFixed(1)} % of the busy time`;
}

/** Moves one gene slider one step `moves` times; the page's own measure of each, from the input
 *  event to the frame that shows the new F, and to the frame that shows the new walk, ms. */
async function sliderLatencies(page: Page, moves: number): Promise<{ fitness: number[]; walk: number[] }> {
  const fitness: number[] = [];
  const walk: number[] = [];
  const slider = page.locator('#gene-sliders input[type=range]').first();
  for (let i = 0; i < moves; i++) {
    await page.evaluate(`(() => {
      const panel = document.querySelector('#walker-panel');
      delete panel.dataset.latencyMs;
      delete panel.dataset.fitnessLatencyMs;
    })()`);
    await slider.focus();
    await page.keyboard.press(i % 2 === 0 ? 'ArrowRight' : 'ArrowLeft');
    await page.waitForFunction(
      `(() => {
      const panel = document.querySelector('#walker-panel');
      return panel.dataset.latencyMs !== undefined && panel.dataset.fitnessLatencyMs !== undefined;
    })()`,
      null,
      WAIT,
    );
    fitness.push(Number(await page.getAttribute('#walker-panel', 'data-fitness-latency-ms')));
    walk.push(Number(await page.getAttribute('#walker-panel', 'data-latency-ms')));
    await page.waitForTimeout(300);
  }
  return { fitness, walk };
}

// --- The population view and the race (src/app/population-view.ts, race-view.ts). ---

function generationOf(page: Page): Promise<number> {
  return page.getAttribute('#status', 'data-generation').then(Number);
}

/** Frame times over `seconds` and the generations evaluated meanwhile, with the wall time. */
async function evolvingWindow(
  page: Page,
  seconds: number,
): Promise<{ deltas: number[]; longTasks: number[]; generations: number; minutes: number }> {
  const before = await generationOf(page);
  const started = performance.now();
  const frames = await frameDeltas(page, seconds);
  return { ...frames, generations: (await generationOf(page)) - before, minutes: (performance.now() - started) / 60_000 };
}

/** Windows per condition, alternated (off, on, off, on, …) so that the machine's changing load
 *  falls on both alike. */
const CROWD_WINDOWS = 3;

/** Frame times while evolving with the population view off and on, alternated (with the evolution's
 *  rate in each: what recording and drawing the population costs it), then while three gallery
 *  walkers race. */
async function crowdFigures(page: Page): Promise<void> {
  await page.click('#start');
  await page.waitForFunction(`document.querySelector('#status')?.dataset.state === 'running'`, null, WAIT);
  await page.waitForTimeout(2000);
  const seconds = FRAME_SECONDS / CROWD_WINDOWS;
  const joined = {
    off: { deltas: [] as number[], longTasks: [] as number[], generations: 0, minutes: 0 },
    on: { deltas: [] as number[], longTasks: [] as number[], generations: 0, minutes: 0 },
  };
  let ghosts: string | null = null;
  for (let w = 0; w < 2 * CROWD_WINDOWS; w++) {
    const on = w % 2 === 1;
    await page.setChecked('#population-toggle', on);
    if (on) await page.waitForFunction(`document.querySelector('#view')?.dataset.ghosts !== undefined`, null, WAIT);
    const window = await evolvingWindow(page, seconds);
    if (on) ghosts = await page.getAttribute('#view', 'data-ghosts');
    const into = joined[on ? 'on' : 'off'];
    into.deltas.push(...window.deltas);
    into.longTasks.push(...window.longTasks);
    into.generations += window.generations;
    into.minutes += window.minutes;
  }
  await page.setChecked('#population-toggle', false);
  const total = seconds * CROWD_WINDOWS;
  console.log(`frame time, evolving, population off: ${frameSummary(joined.off, total)}`);
  console.log(`frame time, evolving, population on:  ${frameSummary(joined.on, total)} (${ghosts} walkers drawn)`);
  const rate = (x: { generations: number; minutes: number }) => (x.generations / x.minutes).toFixed(1);
  console.log(
    `generations/min while evolving, population off · on: ${rate(joined.off)} · ${rate(joined.on)} (${CROWD_WINDOWS} alternated windows of ${seconds.toFixed(0)} s each)`,
  );
  await page.click('#start');
  await page.waitForFunction(`document.querySelector('#status')?.dataset.state === 'paused'`, null, WAIT);

  // The race's default: the gallery's first three featured walkers in one lane, collisions on.
  await page.click('#race-panel summary');
  await page.waitForFunction(`document.querySelectorAll('#race-walkers input').length > 1`, null, WAIT);
  await page.click('#race-start');
  await page.waitForFunction(`document.querySelector('#view')?.dataset.raceWalkers !== undefined`, null, WAIT);
  await page.waitForTimeout(1000);
  const raceBefore = Number(await page.getAttribute('#view', 'data-race-time'));
  const raceFrames = await frameDeltas(page, FRAME_SECONDS);
  const raced = Number(await page.getAttribute('#view', 'data-race-time')) - raceBefore;
  console.log(
    `frame time, racing (${await page.getAttribute('#view', 'data-race-walkers')} walkers, evolution paused): ${frameSummary(raceFrames, FRAME_SECONDS)}`,
  );
  console.log(`  race: ${raced.toFixed(1)} simulated s in ${FRAME_SECONDS} s (about; the standings update every 0.25 s)`);
  await page.click('#race-start');
}

const server = await serveStatic(fileURLToPath(new URL('../../dist/', import.meta.url)), '/walker/');
const browser = await launchChromium();
try {
  const idleSeconds = Math.min(8, FRAME_SECONDS);
  // Live mode at full resolution (no dynamic resolution, which would change the scale between the
  // figures): playing with the follow camera, paused (drawing only), playing with the camera still.
  {
    const full = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    await full.goto(`${server.url}?full-resolution`);
    await full.waitForFunction(`Number(document.querySelector('#live-status')?.dataset.steps) > 10`, null, WAIT);
    const fullCdp = await full.context().newCDPSession(full);
    const shortSeconds = Math.min(5, FRAME_SECONDS);
    console.log(`live, full resolution, evolution idle:`);
    console.log(`  frame time, playing (follow camera): ${frameSummary(await frameDeltas(full, idleSeconds), idleSeconds)}`);
    console.log(`  live walker's own cost: ${costSummary(await liveCosts(full))}`);
    console.log(`  main thread (CPU profile, ${idleSeconds} s): ${await mainThreadShares(fullCdp, idleSeconds)}`);
    await full.click('#play');
    console.log(`  frame time, paused (drawing only): ${frameSummary(await frameDeltas(full, shortSeconds), shortSeconds)}`);
    await full.setChecked('#follow', false);
    await full.click('#play');
    console.log(`  frame time, playing, camera still: ${frameSummary(await frameDeltas(full, shortSeconds), shortSeconds)}`);
    console.log(`  live walker's own cost: ${costSummary(await liveCosts(full))}`);
    await full.close();
  }

  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(server.url);
  await page.waitForFunction(`document.querySelector('#walker-fitness')?.dataset.current === 'true'`, null, WAIT);
  const workers = await page.evaluate('navigator.hardwareConcurrency');
  console.log(`Chromium headless (SwiftShader WebGL), ${workers} logical cores, viewport 1366×768`);

  if (values['crowd-only']) {
    await page.selectOption('#type', '3');
    await crowdFigures(page);
    await browser.close();
    await server.close();
    process.exit(0);
  }

  // The page as it opens (dynamic resolution on).
  const cdp = await page.context().newCDPSession(page);
  const idleFrames = await frameDeltas(page, idleSeconds);
  console.log(`frame time, live walker, evolution idle: ${frameSummary(idleFrames, idleSeconds)}`);
  console.log(`  live walker's own cost: ${costSummary(await liveCosts(page))}`);
  console.log(`  3D view resolution scale: ${(await page.getAttribute('#view', 'data-resolution-scale')) ?? '1'}`);

  // Type 3, the thesis's settings (population 50, 4 s evaluations).
  await page.selectOption('#type', '3');
  await page.click('#start');
  await page.waitForFunction(`document.querySelector('#status')?.dataset.state === 'running'`, null, WAIT);
  await page.waitForTimeout(2000);
  const busyFrames = await frameDeltas(page, FRAME_SECONDS);
  const status = await page.textContent('#status');
  console.log(`frame time, live walker, all workers evolving: ${frameSummary(busyFrames, FRAME_SECONDS)}`);
  console.log(`  live walker's own cost: ${costSummary(await liveCosts(page))}`);
  console.log(`  main thread (CPU profile, ${idleSeconds} s): ${await mainThreadShares(cdp, idleSeconds)}`);
  console.log(`  status then: ${status}`);
  console.log(`  3D view resolution scale: ${(await page.getAttribute('#view', 'data-resolution-scale')) ?? '1'}`);

  // The on-screen walker leaves the best: edits no longer follow it.
  const running = await sliderLatencies(page, MOVES);
  console.log(`slider → new F,    evolution running: ${summary(running.fitness)}`);
  console.log(`slider → new walk, evolution running: ${summary(running.walk)}`);

  await page.click('#start');
  await page.waitForFunction(`document.querySelector('#status')?.dataset.state === 'paused'`, null, WAIT);
  const paused = await sliderLatencies(page, MOVES);
  console.log(`slider → new F,    evolution paused:  ${summary(paused.fitness)}`);
  console.log(`slider → new walk, evolution paused:  ${summary(paused.walk)}`);
  console.log(`3D view resolution scale at the end: ${(await page.getAttribute('#view', 'data-resolution-scale')) ?? '1'}`);
  await crowdFigures(page);
} finally {
  await browser.close();
  await server.close();
}
