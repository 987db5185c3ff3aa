// CPU clocks for the speed figures (npm run bench). Node 20 has no per-thread CPU clock
// (process.threadCpuUsage came in Node 23), and process.cpuUsage counts every thread of the
// process: V8's compiler and garbage-collector helpers as well as the thread being measured.
import { readFileSync } from 'node:fs';

/** Linux's per-thread scheduler statistics; the first field is the time run on a CPU, ns. */
const THREAD_SCHEDSTAT = '/proc/thread-self/schedstat';

/** This process's CPU time (user + system, every thread), ms. */
export function processCpuMilliseconds(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/** The calling thread's own CPU time, ms (nanosecond resolution); null where the system does not
 *  give one (anything but Linux, or a kernel without scheduler statistics). */
export function threadCpuMilliseconds(): number | null {
  try {
    const ns = Number(readFileSync(THREAD_SCHEDSTAT, 'utf8').split(' ')[0]);
    return Number.isFinite(ns) ? ns / 1e6 : null;
  } catch {
    return null;
  }
}

/** The clock the single-thread figures are read on: the thread's own CPU time where the system
 *  gives it, else the process's. */
export function singleThreadClock(): { name: 'thread' | 'process'; read: () => number } {
  return threadCpuMilliseconds() === null
    ? { name: 'process', read: processCpuMilliseconds }
    : { name: 'thread', read: () => threadCpuMilliseconds()! };
}
