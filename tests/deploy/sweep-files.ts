// What a sweep wrote, for comparing two sweeps bit for bit: every run file, replay entry and
// summary.json of a config's directory, parsed, less what the host measures (wall times, worker
// counts), which is not part of determinism. Numbers are compared exactly (JSON keeps every bit).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

type Json = Record<string, unknown>;

function withoutHostFields(entry: Json): Json {
  const { wallSeconds: _wall, workers: _workers, ...rest } = entry;
  return rest;
}

function normalise(name: string, file: Json): Json {
  if (name === 'summary.json') return { ...file, summary: (file.summary as Json[]).map(withoutHostFields) };
  if (name.endsWith('.summary.json')) return withoutHostFields(file);
  const { workers: _workers, ...settings } = file.settings as Json;
  const history = (file.history as Json[]).map(({ elapsed: _elapsed, ...record }) => record);
  return { ...file, settings, history };
}

/** The sweep's files in `directory` by name (temporary files left out). */
export function sweepFiles(directory: string): Record<string, Json> {
  if (!existsSync(directory)) return {};
  const files: Record<string, Json> = {};
  for (const name of readdirSync(directory).sort()) {
    if (!name.endsWith('.json')) continue;
    files[name] = normalise(name, JSON.parse(readFileSync(join(directory, name), 'utf8')) as Json);
  }
  return files;
}

/** Generations written in a run file so far, or null when there is none. */
export function generationsIn(path: string): number | null {
  if (!existsSync(path)) return null;
  try {
    return (JSON.parse(readFileSync(path, 'utf8')) as { history: unknown[] }).history.length;
  } catch {
    return null;
  }
}
