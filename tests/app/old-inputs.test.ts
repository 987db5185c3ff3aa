// Inputs written before the schemas (tests/fixtures/inputs-before-schemas.json, made at commit 4aa2295)
// still load, and replay exactly: a saved run goes on to the same next generation, a share link of
// each preset gives the preset's F, the page memory reads back.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { evolveGeneration, type EvolutionRecord, type BestWalker } from '../../src/core/evolution.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { simulate } from '../../src/physics/simulate.ts';
import type { GaitDiagnostics } from '../../src/core/types.ts';
import { decodeShareLink } from '../../src/app/share.ts';
import { PageStorage, type KeyValueStore } from '../../src/app/storage.ts';
import { ammoPromise } from '../physics/ammo.ts';

interface Fixture {
  savedRuns: { key: string; text: string; nextGeneration: EvolutionRecord; nextBest: BestWalker }[];
  shareLinks: { name: string; link: string; fitness: number }[];
  pageMemory: string;
}

const fixture = JSON.parse(readFileSync(new URL('../fixtures/inputs-before-schemas.json', import.meta.url), 'utf8')) as Fixture;

function storeWith(entries: Record<string, string>): KeyValueStore {
  const data = new Map(Object.entries(entries));
  return { getItem: (k) => data.get(k) ?? null, setItem: (k, v) => void data.set(k, v), removeItem: (k) => void data.delete(k) };
}

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

describe('inputs written before the schemas', () => {
  for (const saved of fixture.savedRuns) {
    it(`the saved run ${saved.key} loads unchanged and evolves on to the same generation`, async () => {
      const storage = new PageStorage(storeWith({ [saved.key]: saved.text }));
      const type = Number(saved.key.slice(-1)) as 3 | 6;
      const run = storage.loadRun(type)!;
      expect(storage.rejected).toEqual([]);
      // As saved, with any setting added since at its default (which held when it was saved).
      const written = JSON.parse(saved.text);
      expect(run).toEqual({
        ...written,
        settings: { ...written.settings, simulation: resolveSettings(written.settings.simulation) },
      });
      const next = await evolveGeneration(
        run,
        async (genomes) =>
          genomes
            .map((g) => simulate(ammo, type, g, run.settings.simulation))
            .map(({ fitness, modules, diagnostics }) => ({ fitness, modules, diagnostics })),
        () => 2.25,
      );
      // The record as it was recorded, and now also the hall of fame's genes when the best changed
      // and the strides' figures that the diagnostics have gained since (every older figure as it was).
      const olderFigures = (d: GaitDiagnostics) => {
        const { strides, stridesWithDoubleSupport, stridesWithFlight, longestFlight, ...older } = d;
        expect([strides, stridesWithDoubleSupport, stridesWithFlight, longestFlight].every(Number.isFinite)).toBe(true);
        return older;
      };
      const { newBest, bestDiagnostics, ...record } = next.history[2]!;
      expect({ ...record, bestDiagnostics: olderFigures(bestDiagnostics!) }).toEqual(saved.nextGeneration);
      expect({ ...next.best!, diagnostics: olderFigures(next.best!.diagnostics) }).toEqual(saved.nextBest);
      if (newBest) expect(newBest).toEqual(saved.nextBest.genes);
    });
  }

  for (const shared of fixture.shareLinks) {
    it(`the share link of “${shared.name}” reads exactly and gives its F`, () => {
      const decoded = decodeShareLink(shared.link, { type: 1, settings: {} as never, genes: [] });
      expect(decoded.problems).toEqual([]);
      expect(simulate(ammo, decoded.walk.type, decoded.walk.genes, decoded.walk.settings).fitness).toBe(shared.fitness);
    });
  }

  it('the page memory reads back', () => {
    const storage = new PageStorage(storeWith({ 'walker.v1.page': fixture.pageMemory }));
    const written = JSON.parse(fixture.pageMemory);
    expect(storage.loadPage()).toEqual({
      ...written,
      onScreen: { ...written.onScreen, settings: resolveSettings(written.onScreen.settings) },
    });
    expect(storage.rejected).toEqual([]);
  });
});
