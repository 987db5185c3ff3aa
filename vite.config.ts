import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

// tests/e2e: the browser (vitest.e2e.config.ts); *.slow.test.ts: on demand (vitest.slow.config.ts).
const UNIT_EXCLUDE = ['tests/e2e/**', 'tests/**/*.slow.test.ts'];
/** Test files that measure their own process (its CPU clock). */
const OWN_PROCESS = ['tests/cli/thread-clock.test.ts'];

// base './' so that the static build works from any server and under any sub-path.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    sourcemap: true,
    // Two pages: the walker (index.html) and the physics verification (verify.html).
    // rolldownOptions: Vite 8's name for rollupOptions (which it keeps as a deprecated alias).
    rolldownOptions: {
      input: {
        main: fileURLToPath(new URL('./index.html', import.meta.url)),
        verify: fileURLToPath(new URL('./verify.html', import.meta.url)),
      },
    },
  },
  test: {
    // Both cores: the suite's files run two at a time (vitest's default here is one).
    maxWorkers: 2,
    // Threads start faster than processes; the files that read the process's own CPU clock run
    // in a process of their own, where no other file's thread adds to it.
    projects: [
      {
        extends: true,
        test: { name: 'unit', pool: 'threads', include: ['tests/**/*.test.ts'], exclude: [...UNIT_EXCLUDE, ...OWN_PROCESS] },
      },
      { extends: true, test: { name: 'own-process', pool: 'forks', include: OWN_PROCESS } },
    ],
    testTimeout: 60_000,
    hookTimeout: 60_000,
  },
});
