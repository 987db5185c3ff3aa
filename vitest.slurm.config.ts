import { defineConfig } from 'vitest/config';

// The Slurm job-array test, on the single-node cluster that `npm run test:slurm` starts around it
// (deploy/slurm/local-cluster.sh run …). Not part of `vitest run`: it needs root, slurm-wlm and munge.
export default defineConfig({
  test: {
    include: ['tests/deploy/*.cluster.ts'],
    fileParallelism: false,
    testTimeout: 300_000,
    hookTimeout: 180_000,
  },
});
