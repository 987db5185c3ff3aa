// The bench's single-thread clock counts the calling thread's work and not another thread's.
import { Worker } from 'node:worker_threads';
import { describe, expect, it } from 'vitest';
import { processCpuMilliseconds, singleThreadClock, threadCpuMilliseconds } from '../../src/cli/thread-clock.ts';

const hasThreadClock = threadCpuMilliseconds() !== null;

/** Spins this thread until the process has used `ms` more CPU time. */
function spin(ms: number): void {
  const until = processCpuMilliseconds() + ms;
  while (processCpuMilliseconds() < until);
}

describe('the single-thread clock', () => {
  it.skipIf(!hasThreadClock)("advances with this thread's work, never faster than the process's clock", () => {
    const thread = threadCpuMilliseconds()!;
    const processMs = processCpuMilliseconds();
    spin(120);
    const threadUsed = threadCpuMilliseconds()! - thread;
    const processUsed = processCpuMilliseconds() - processMs;
    expect(processUsed).toBeGreaterThanOrEqual(120);
    // The spinning thread did most of the process's work; V8's helpers may have done a little.
    expect(threadUsed).toBeGreaterThan(0.5 * processUsed);
    expect(threadUsed).toBeLessThanOrEqual(processUsed + 1);
  });

  it.skipIf(!hasThreadClock)("does not count another thread's work, which the process's clock does", async () => {
    // The worker spins for 150 ms of process CPU while this thread sleeps in Atomics.wait.
    const done = new Int32Array(new SharedArrayBuffer(4));
    const worker = new Worker(
      `const { workerData } = require('node:worker_threads');
       const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
       const until = cpu() + 150;
       while (cpu() < until);
       Atomics.store(workerData, 0, 1);
       Atomics.notify(workerData, 0);`,
      { eval: true, workerData: done },
    );
    try {
      await new Promise((resolve) => worker.once('online', resolve));
      const thread = threadCpuMilliseconds()!;
      const processMs = processCpuMilliseconds();
      while (Atomics.load(done, 0) === 0) Atomics.wait(done, 0, 0, 10_000);
      const threadUsed = threadCpuMilliseconds()! - thread;
      const processUsed = processCpuMilliseconds() - processMs;
      expect(processUsed).toBeGreaterThan(100);
      expect(threadUsed).toBeLessThan(0.2 * processUsed);
    } finally {
      await worker.terminate();
    }
  });

  it("names the clock it reads, and reads the thread's where there is one", () => {
    const clock = singleThreadClock();
    expect(clock.name).toBe(hasThreadClock ? 'thread' : 'process');
    const first = clock.read();
    spin(5);
    expect(clock.read()).toBeGreaterThan(first);
  });
});
