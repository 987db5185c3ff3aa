// The smoke sweep as a Slurm job array on the single-node cluster of deploy/slurm/local-cluster.sh:
// the merged shards equal the unsharded local run bit for bit, also after one task is killed
// (SIGKILL, mid-run) and resubmitted alone. Run by `npm run test:slurm`, which starts the cluster
// around it and stops it afterwards, whatever the outcome.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { generationsIn, sweepFiles } from './sweep-files.ts';

const exec = promisify(execFile);
const command = async (file: string, ...args: string[]) => (await exec(file, args, { encoding: 'utf8' })).stdout;
const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));
const root = mkdtempSync(join(tmpdir(), 'walker-slurm-test-'));
const reference = join(root, 'local');
const submitted: string[] = [];

async function until<T>(what: string, seconds: number, probe: () => Promise<T | null> | T | null): Promise<T> {
  const end = Date.now() + seconds * 1000;
  for (;;) {
    const value = await probe();
    if (value !== null) return value;
    if (Date.now() > end) throw new Error(`timed out after ${seconds} s waiting for ${what}`);
    await sleep(100);
  }
}

/** Submits the sbatch script as an array; with wait, returns when every task has ended. */
async function submit(array: string, runs: string, options: { wait: boolean; shards?: number }): Promise<string> {
  const args = [`--array=${array}`, `--output=${root}/slurm-%A_%a.out`, '--parsable'];
  if (options.wait) args.push('--wait');
  if (options.shards) args.push(`--export=ALL,WALKER_SHARDS=${options.shards}`);
  const out = await command('sbatch', ...args, 'deploy/slurm/experiment.sbatch', 'smoke', '--runs', runs, '--save-every', '1');
  const job = out.trim().split('\n')[0]!.split(';')[0]!;
  submitted.push(job);
  return job;
}

const taskOutput = (job: string, task: number) => readFileSync(join(root, `slurm-${job}_${task}.out`), 'utf8');
const queued = async (job: string) => (await command('squeue', '-h', '-j', job, '-o', '%i')).trim();

describe('the smoke sweep as a Slurm job array', () => {
  beforeAll(async () => {
    if (!process.env.SLURM_CONF)
      throw new Error('no SLURM_CONF: run this through `npm run test:slurm`, which starts the cluster');
    expect(await command('sinfo', '-h', '-N', '-o', '%T')).toContain('idle');
    await command('npx', 'tsx', 'src/cli/experiment.ts', '--config', 'smoke', '--runs', reference, '--workers', '1');
  }, 180_000);

  afterAll(async () => {
    for (const job of submitted) await command('scancel', job).catch(() => undefined);
    rmSync(root, { recursive: true, force: true });
  });

  it('three array tasks write, between them, exactly what the unsharded run writes', async () => {
    const runs = join(root, 'array');
    const job = await submit('0-2', runs, { wait: true });
    expect(taskOutput(job, 0)).toContain('smoke shard 0/3: 2 of 4 runs: type 1 seed 1, type 3 seed 2');
    expect(taskOutput(job, 1)).toContain('smoke shard 1/3: 1 of 4 runs: type 1 seed 2');
    expect(taskOutput(job, 2)).toContain('smoke shard 2/3: 1 of 4 runs: type 3 seed 1');
    const merged = sweepFiles(join(runs, 'smoke'));
    expect(Object.keys(merged)).toContain('summary.json');
    expect(merged).toEqual(sweepFiles(join(reference, 'smoke')));
  }, 300_000);

  it('a task killed mid-run and resubmitted alone continues from its file, to the same result', async () => {
    const runs = join(root, 'killed');
    const job = await submit('0-2', runs, { wait: false });
    // Task 0's first run is type 1 seed 1; kill the task (SIGKILL: no chance to save) once that run
    // has a few generations saved and before it ends.
    const first = join(runs, 'smoke', 'type1-seed1.json');
    await until('task 0 to save 3 generations', 180, () => ((generationsIn(first) ?? 0) >= 3 ? true : null));
    const jobId = (await command('squeue', '-h', '-j', `${job}_0`, '-o', '%A')).trim();
    const pids = (await command('scontrol', 'listpids', jobId))
      .trim()
      .split('\n')
      .slice(1)
      .map((line) => Number(line.trim().split(/\s+/)[0]));
    expect(pids.length).toBeGreaterThan(0);
    for (const pid of pids) process.kill(pid, 'SIGKILL');
    await until('the array to end', 240, async () => ((await queued(job)) === '' ? true : null));

    expect(await command('scontrol', 'show', 'job', jobId)).toMatch(/JobState=FAILED/);
    const kept = generationsIn(first)!;
    expect(kept).toBeGreaterThanOrEqual(3);
    expect(kept).toBeLessThan(25);
    const status = await command('npx', 'tsx', 'src/cli/experiment.ts', '--config', 'smoke', '--runs', runs, '--status');
    expect(status.split('\n')[0]).toContain('4 runs; 2 done, 1 partial, 1 missing');
    expect(sweepFiles(join(runs, 'smoke'))['summary.json']).toBeUndefined();

    const again = await submit('0', runs, { wait: true, shards: 3 });
    expect(taskOutput(again, 0)).toContain(`smoke type 1 seed 1: resuming at generation ${kept} (`);
    expect(sweepFiles(join(runs, 'smoke'))).toEqual(sweepFiles(join(reference, 'smoke')));
  }, 400_000);
});
