// Headless Chromium for the page's tests, the chart renderers (src/report/render.ts,
// src/verification/render-charts.ts) and the page benchmark: Debian's chromium driven by playwright-core
// (never `playwright install`: no browser is downloaded here). Node only; a layer beside the others,
// so that nothing needs to import from src/cli/.
import { chromium, type Browser } from 'playwright-core';

export const DEFAULT_CHROMIUM_PATH = '/usr/bin/chromium';

/** SwiftShader gives WebGL without a GPU; --enable-unsafe-swiftshader keeps newer Chromium from refusing it. */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-swiftshader',
];

/** Launches Chromium from `executablePath`, else $CHROMIUM_PATH, else Debian's. */
export function launchChromium(executablePath?: string): Promise<Browser> {
  return chromium.launch({
    executablePath: executablePath ?? process.env.CHROMIUM_PATH ?? DEFAULT_CHROMIUM_PATH,
    args: CHROMIUM_ARGS,
  });
}
