import { defineConfig } from 'vitest/config';

// Slow checks run on demand (`npm run test:slow`), not in `npm test`: the optimisers' benchmarks.
export default defineConfig({
  test: {
    include: ['tests/**/*.slow.test.ts'],
    testTimeout: 600_000,
  },
});
