import { describe, expect, it } from 'vitest';
import { createRun } from '../../src/core/evolution.ts';
import { randomGenes } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { PageStorage, type KeyValueStore } from '../../src/app/storage.ts';

function memoryStore(): KeyValueStore & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}

const run = createRun({
  type: 4,
  optimizer: 'cmaes',
  optimizerSettings: {},
  simulation: resolveSettings({ seconds: 2 }),
  seed: 5,
});

describe('the page storage', () => {
  it('saves and restores a run exactly, one per type', () => {
    const store = memoryStore();
    const storage = new PageStorage(store);
    expect(storage.saveRun(run)).toBeNull();
    expect(new PageStorage(store).loadRun(4)).toEqual(run);
    expect(new PageStorage(store).loadRun(3)).toBeNull();
    expect([...new PageStorage(store).loadAllRuns().keys()]).toEqual([4]);
  });

  it('sets aside a corrupt or foreign run under the rejected key, keeping its text, and says so', () => {
    const store = memoryStore();
    store.setItem('walker.v1.run.type4', '{not json');
    store.setItem('walker.v1.run.type2', JSON.stringify(run));
    const storage = new PageStorage(store);
    expect(storage.loadRun(4)).toBeNull();
    expect(storage.loadRun(2)).toBeNull();
    expect(storage.rejected.map((r) => r.reason)).toEqual([
      'not valid JSON (fault at character 1)',
      'settings.type: a type-4 run under the type-2 key',
    ]);
    expect(store.data.has('walker.v1.run.type4')).toBe(false);
    const kept = JSON.parse(store.data.get('walker.v1.rejected')!) as { key: string; text: string }[];
    expect(kept.map((r) => [r.key, r.text])).toEqual([
      ['walker.v1.run.type4', '{not json'],
      ['walker.v1.run.type2', JSON.stringify(run)],
    ]);
    // The export holds them; a later reader finds the same list, and nothing more to set aside.
    expect(JSON.parse(new PageStorage(store).rejectedJson()).entries).toHaveLength(2);
    expect(new PageStorage(store).loadAllRuns().size).toBe(0);
  });

  it('leaves an entry where it is when the rejected list cannot be written', () => {
    const store = memoryStore();
    store.setItem('walker.v1.run.type4', 'garbage');
    const refusing: KeyValueStore = {
      ...store,
      getItem: store.getItem,
      removeItem: store.removeItem,
      setItem: () => {
        throw new DOMException('full', 'QuotaExceededError');
      },
    };
    const storage = new PageStorage(refusing);
    expect(storage.loadRun(4)).toBeNull();
    expect(storage.stuck).toEqual(['walker.v1.run.type4']);
    expect(store.data.get('walker.v1.run.type4')).toBe('garbage');
  });

  it('keeps the page memory and reports a full store instead of throwing', () => {
    const store = memoryStore();
    const walk = { type: 1 as const, settings: resolveSettings(), genes: randomGenes(1, new Random(1)) };
    const storage = new PageStorage(store);
    storage.savePage({ activeType: 1, onScreen: walk });
    expect(new PageStorage(store).loadPage()).toEqual({ activeType: 1, onScreen: walk });
    const full: KeyValueStore = {
      ...store,
      setItem: () => {
        throw new DOMException('full', 'QuotaExceededError');
      },
    };
    expect(new PageStorage(full).saveRun(run)).toMatch(/QuotaExceededError.*reload would lose it/);
  });
});
