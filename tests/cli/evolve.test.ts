// The headless runner: its output replays with `simulate` (same F), and Ctrl-C writes what it has.
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const directory = mkdtempSync(join(tmpdir(), 'walker-evolve-'));
// Its own process group, so that SIGINT reaches every process of the command, as a terminal's Ctrl-C does.
const tsx = (args: string[]) =>
  spawn('node', ['--import', 'tsx', ...args], { stdio: ['ignore', 'pipe', 'pipe'], detached: true });

describe('npm run evolve', () => {
  it('writes a run whose best genome `simulate --from` replays with the same F', () => {
    const out = join(directory, 'run.json');
    execFileSync('node', [
      '--import',
      'tsx',
      'src/cli/evolve.ts',
      '--type',
      '3',
      '--generations',
      '3',
      '--population',
      '8',
      '--seconds',
      '1',
      '--workers',
      '1',
      '--quiet',
      '--out',
      out,
    ]);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.history).toHaveLength(3);
    expect(Object.keys(file.history[0])).toEqual(expect.arrayContaining(['generation', 'best', 'mean', 'bestModules']));
    const replay = JSON.parse(
      execFileSync('node', ['--import', 'tsx', 'src/cli/simulate.ts', '--from', out, '--json'], { encoding: 'utf8' }),
    );
    expect(replay.fitness).toBe(file.best.fitness);
  });

  it('on Ctrl-C (SIGINT) writes the generations it has and exits', async () => {
    const out = join(directory, 'interrupted.json');
    const child = tsx([
      'src/cli/evolve.ts',
      '--type',
      '1',
      '--generations',
      '500',
      '--population',
      '10',
      '--seconds',
      '1',
      '--workers',
      '1',
      '--out',
      out,
    ]);
    let lines = 0;
    const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
    await new Promise<void>((resolve) => {
      child.stdout.on('data', (chunk: Buffer) => {
        lines += chunk
          .toString()
          .split('\n')
          .filter((l) => l.startsWith('gen ')).length;
        if (lines >= 3) resolve();
      });
    });
    process.kill(-child.pid!, 'SIGINT');
    const code = await exited;
    expect(code).not.toBe(0);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.history.length).toBeGreaterThanOrEqual(3);
    expect(file.history.length).toBeLessThan(500);
    expect(file.best.genes).toHaveLength(12);
  }, 120_000);
});
