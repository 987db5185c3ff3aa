// deploy/kubernetes: the Indexed Job manifest's shape, and that the Dockerfile's image holds what
// the experiment needs. No cluster and no container engine are reachable here, so neither is applied
// nor built: the manifest is checked against the fields an Indexed Job needs and against the
// experiment CLI it starts, and the image's files are copied as the Dockerfile does and run.
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readFileSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, describe, expect, it } from 'vitest';
import { parseAllDocuments } from 'yaml';
import { EXPERIMENTS } from '../../src/core/experiments.ts';

const run = promisify(execFile);
const directory = 'deploy/kubernetes';
const scratch = mkdtempSync(join(tmpdir(), 'walker-k8s-'));
afterAll(() => rmSync(scratch, { recursive: true, force: true }));

interface Container {
  name: string;
  image: string;
  command?: string[];
  args: string[];
  env: { name: string; value?: string }[];
  resources: { requests: { cpu: string } };
  volumeMounts: { name: string; mountPath: string }[];
}
interface Manifest {
  apiVersion: string;
  kind: string;
  metadata: { name: string };
  spec: Record<string, unknown>;
}

function manifests(): Manifest[] {
  const documents = parseAllDocuments(readFileSync(join(directory, 'experiment-job.yaml'), 'utf8'));
  if (!Array.isArray(documents)) throw new Error('experiment-job.yaml holds no documents');
  for (const d of documents) expect(d.errors).toEqual([]);
  return documents.map((d) => d.toJS() as Manifest);
}

const job = () => manifests().find((m) => m.kind === 'Job')!;
const podSpec = () => (job().spec.template as { spec: Record<string, unknown> }).spec;
const container = () => (podSpec().containers as Container[])[0]!;
const option = (args: string[], name: string) => args[args.indexOf(name) + 1];
/** The container's arguments as the kubelet expands $(VAR) for the pod of completion index `index`. */
const expandedArgs = (index: number) => {
  const env = new Map(container().env.map((e) => [e.name, e.value ?? '']));
  env.set('JOB_COMPLETION_INDEX', String(index));
  return container().args.map((a) => a.replace(/\$\(([A-Z_][A-Z0-9_]*)\)/g, (_, name: string) => env.get(name) ?? `$(${name})`));
};

describe('deploy/kubernetes/experiment-job.yaml', () => {
  it('is an Indexed batch/v1 Job with one completion per shard and a per-index retry', () => {
    const j = job();
    expect(j.apiVersion).toBe('batch/v1');
    expect(j.metadata.name).toMatch(/^[a-z0-9]([-a-z0-9]{0,61}[a-z0-9])?$/);
    expect(j.spec.completionMode).toBe('Indexed');
    const completions = j.spec.completions as number;
    expect(Number.isInteger(completions) && completions >= 1).toBe(true);
    expect(j.spec.parallelism as number).toBeLessThanOrEqual(completions);
    // backoffLimitPerIndex needs restartPolicy Never.
    expect(Number.isInteger(j.spec.backoffLimitPerIndex)).toBe(true);
    expect(podSpec().restartPolicy).toBe('Never');
  });

  it('gives each pod the shard JOB_COMPLETION_INDEX of as many shards as completions', () => {
    const c = container();
    expect(c.command).toBeUndefined();
    expect(option(c.args, '--shard')).toBe('$(JOB_COMPLETION_INDEX)/$(SHARDS)');
    expect(c.env.find((e) => e.name === 'SHARDS')?.value).toBe(String(job().spec.completions));
    expect(c.env.some((e) => e.name === 'JOB_COMPLETION_INDEX')).toBe(false);
    expect(Object.keys(EXPERIMENTS)).toContain(option(c.args, '--config'));
    // As many workers as CPUs requested.
    expect(option(c.args, '--workers')).toBe(c.resources.requests.cpu);
  });

  it('writes the runs to a volume shared by all pods: a ReadWriteMany claim of the same file', () => {
    const c = container();
    const mount = c.volumeMounts.find((m) => m.mountPath === option(c.args, '--runs'));
    expect(mount).toBeDefined();
    const volume = (podSpec().volumes as { name: string; persistentVolumeClaim?: { claimName: string } }[]).find(
      (v) => v.name === mount!.name,
    );
    const claim = manifests().find(
      (m) => m.kind === 'PersistentVolumeClaim' && m.metadata.name === volume?.persistentVolumeClaim?.claimName,
    );
    expect(claim?.apiVersion).toBe('v1');
    expect(claim?.spec.accessModes).toEqual(['ReadWriteMany']);
    // The image's user can write to it.
    expect(podSpec().securityContext).toMatchObject({ runAsUser: 1000, fsGroup: 1000 });
    expect(readFileSync(join(directory, 'Dockerfile'), 'utf8')).toMatch(/^USER node$/m);
  });

  it('runs the image of the Dockerfile, whose arguments the experiment CLI accepts, for the first and the last index', async () => {
    const dockerfile = readFileSync(join(directory, 'Dockerfile'), 'utf8');
    const tag = /docker build -f deploy\/kubernetes\/Dockerfile -t (\S+) \./.exec(dockerfile)?.[1];
    expect(container().image).toBe(tag);
    const runs = join(scratch, 'runs');
    for (const index of [0, (job().spec.completions as number) - 1]) {
      const args = expandedArgs(index).map((a) => (a === '/runs' ? runs : a));
      const { stdout } = await run('node', ['--import', 'tsx', 'src/cli/experiment.ts', ...args, '--status'], {
        encoding: 'utf8',
      });
      expect(stdout.split('\n')[0]).toContain(
        `shard ${index}/${job().spec.completions}: 5 of 150 runs; 0 done, 0 partial, 5 missing`,
      );
    }
  });
});

describe('deploy/kubernetes/Dockerfile', () => {
  it('copies what the experiment needs: its files, laid out as the image has them, run a small sweep', async () => {
    const dockerfile = readFileSync(join(directory, 'Dockerfile'), 'utf8');
    const image = join(scratch, 'image');
    const copies = [...dockerfile.matchAll(/^COPY (.+)$/gm)].map((m) => m[1]!.trim().split(/\s+/));
    expect(copies.length).toBeGreaterThan(0);
    for (const parts of copies) {
      const target = parts.at(-1)!;
      for (const source of parts.slice(0, -1)) {
        expect(existsSync(source), `COPY ${source}`).toBe(true);
        // Into a directory (a target ending in /) under the file's name, else as the target.
        cpSync(source, join(image, target.endsWith('/') ? join(target, basename(source)) : target), { recursive: true });
      }
    }
    // `npm ci` in the image installs the lockfile's packages; here they are the checkout's.
    symlinkSync(resolve('node_modules'), join(image, 'node_modules'));
    const entrypoint = JSON.parse(/^ENTRYPOINT (\[.*\])$/m.exec(dockerfile)![1]!) as string[];
    const runs = join(image, 'runs');
    const { stdout } = await run(
      entrypoint[0]!,
      [
        ...entrypoint.slice(1),
        '--config',
        'smoke',
        '--types',
        '1',
        '--seeds',
        '1',
        '--evaluations',
        '8',
        '--workers',
        '1',
        '--shard',
        '0/1',
        '--runs',
        runs,
      ],
      { cwd: image, encoding: 'utf8' },
    );
    expect(stdout).toContain('smoke type 1 seed 1: best F');
    expect(existsSync(join(runs, 'smoke', 'summary.json'))).toBe(true);
    // Only the copied files are there: nothing from tests/, public/ or docs/ is needed.
    expect(existsSync(join(image, 'tests'))).toBe(false);
  });
});
