// The browser tests' shared setup: the built page (dist/, from `npm run build`) served under a
// sub-path, and one headless Chromium for the test file, both closed after its tests.
import { fileURLToPath } from 'node:url';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { launchChromium } from './browser.ts';
import { serveStatic, type StaticServer } from './static-server.ts';

const DIST = fileURLToPath(new URL('../../dist/', import.meta.url));

export interface BuiltPage {
  /** Serves dist/ at `${server.url}` (…/walker/). */
  readonly server: StaticServer;
  readonly browser: Browser;
}

/** Registers the file's beforeAll/afterAll; the fields are set once beforeAll has run. */
export function useBuiltPage(): BuiltPage {
  const built = {} as { server: StaticServer; browser: Browser };
  beforeAll(async () => {
    built.server = await serveStatic(DIST, '/walker/');
    built.browser = await launchChromium();
  });
  afterAll(async () => {
    await built.browser?.close();
    await built.server?.close();
  });
  return built;
}
