import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createRun, completeGeneration, pendingGenomes } from '../../src/core/evolution.ts';
import { randomGenes, typeInfo } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { ABSENT_SETTINGS, resolveSettings } from '../../src/core/settings.ts';
import { INDIVIDUAL_TYPES } from '../../src/core/types.ts';
import { genomeJson, historyCsv, parseGenomeJson, parsePresets, presetSetup } from '../../src/app/files.ts';

const genes = randomGenes(2, new Random(3));

describe('the presets loader', () => {
  it('reads good entries and skips bad ones with a reason', () => {
    const { presets, skipped, ignored } = parsePresets([
      {
        name: 'Good',
        type: 2,
        settings: { seconds: 10, knee: 'anatomical', futureSetting: 1 },
        genes,
        fitness: 0.5,
        description: 'x',
      },
      { name: 'Bad type', type: 99, genes },
      { name: 'Short', type: 2, genes: genes.slice(0, 3) },
      'nonsense',
      { type: 2, genes },
    ]);
    expect(presets.map((p) => p.name)).toEqual(['Good', 'Preset 5']);
    expect(presets[0]!.settings).toEqual(resolveSettings({ seconds: 10, knee: 'anatomical' }));
    expect(presets[0]!.fitness).toBe(0.5);
    expect(presets[1]!.settings).toEqual(ABSENT_SETTINGS);
    expect(skipped).toHaveLength(3);
    expect(skipped[0]).toBe(`preset 2: type: expected one of ${INDIVIDUAL_TYPES.join(', ')}, got 99`);
    expect(skipped[1]).toMatch(/preset 3: genes: type 2 needs 36 genes, the file has 3/);
    // A setting of a newer writer is dropped, and said so.
    expect(ignored).toEqual(['preset 1: settings.futureSetting (not a setting this page knows; ignored)']);
  });

  it('gives none for a file that is not a list, or empty', () => {
    expect(parsePresets({ hello: 1 }).presets).toEqual([]);
    expect(parsePresets({ hello: 1 }).skipped[0]).toMatch(/not a list/);
    expect(parsePresets([])).toEqual({ presets: [], skipped: [], ignored: [] });
    expect(parsePresets(null).presets).toEqual([]);
  });
});

describe('the run a preset was found by', () => {
  it('is its type and settings, with CMA-ES for type 6 and the GA for types 1–5', () => {
    const settings = { seconds: 10, knee: 'anatomical', stopAtFall: true, gaitReward: true, solverIterations: 20 };
    const { presets } = parsePresets([
      { name: 'Six', type: 6, settings, genes: randomGenes(6, new Random(1)) },
      { name: 'Two', type: 2, settings, genes },
    ]);
    expect(presetSetup(presets[0]!)).toEqual({ type: 6, optimizer: 'cmaes', simulation: resolveSettings(settings) });
    expect(presetSetup(presets[1]!)).toEqual({ type: 2, optimizer: 'ga', simulation: resolveSettings(settings) });
  });

  it('is read, settings and all, from the gallery the page ships', () => {
    const data = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as {
      settings: object;
    }[];
    const { presets, skipped } = parsePresets(data);
    expect(skipped).toEqual([]);
    presets.forEach((preset, i) => expect(presetSetup(preset).simulation).toEqual(resolveSettings(data[i]!.settings)));
  });
});

describe('genome files', () => {
  const walk = { type: 2 as const, settings: resolveSettings({ seconds: 7, gaitReward: true }), genes };

  it('round-trip exactly', () => {
    expect(parseGenomeJson(genomeJson(walk, 0.25))).toEqual({ walk, ignored: [] });
  });

  it('read an evolve output file and a preset entry', () => {
    const evolveFile = JSON.stringify({ settings: { simulation: walk.settings }, best: { type: 2, genes } });
    expect(parseGenomeJson(evolveFile).walk).toEqual(walk);
    expect(parseGenomeJson(JSON.stringify({ name: 'p', type: 2, settings: walk.settings, genes })).walk).toEqual(walk);
  });

  it('say why a file is refused', () => {
    expect(() => parseGenomeJson('{')).toThrow(/not valid JSON/);
    expect(() => parseGenomeJson('[1,2]')).toThrow(/expected an object/);
    expect(() => parseGenomeJson(JSON.stringify({ type: 2, genes: genes.map(() => 'x') }))).toThrow(/gene 0 .* not a number/);
  });
});

describe('the history CSV', () => {
  it('has a header and one exact row per generation', () => {
    let run = createRun({
      type: 1,
      optimizer: 'ga',
      optimizerSettings: { populationSize: 4 },
      simulation: resolveSettings(),
      seed: 1,
    });
    const modules = { H: 0.5, V: 0.25, D: 1, S: 0.125, PA: 0.75 };
    const diagnostics = {} as never;
    for (let g = 0; g < 2; g++) {
      const evaluations = pendingGenomes(run).map((_, i) => ({ fitness: 0.1 + i / 3, modules, diagnostics }));
      run = completeGeneration(run, evaluations, g + 0.5);
    }
    const lines = historyCsv(run).trimEnd().split('\n');
    expect(lines[0]).toBe('generation,evaluations,best,mean,best_H,best_V,best_D,best_S,best_PA,sigma,elapsed_s');
    expect(lines).toHaveLength(3);
    const first = lines[1]!.split(',');
    expect(Number(first[2])).toBe(run.history[0]!.best);
    expect(first[4]).toBe('0.5');
    expect(first[10]).toBe('0.5');
    expect(typeInfo(1).geneCount).toBe(12);
  });
});
