// The gallery's presets replay with the F, distance and steps that they (and docs/RESULTS.md) state.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { FALL_HEIGHT_FRACTION } from '../src/core/constants.ts';
import { validateGenes } from '../src/core/genome.ts';
import { EXPERIMENTS } from '../src/core/experiments.ts';
import { presetOptimizer } from '../src/app/files.ts';
import { curate, FEATURED, featuredInOrder, openingPreset, type Preset } from '../src/core/presets.ts';
import { replayWalker } from '../src/physics/replay.ts';
import { resolveSettings } from '../src/core/settings.ts';
import type { AmmoModule } from '../src/physics/ammo.ts';
import { simulate } from '../src/physics/simulate.ts';
import { ammoPromise } from './physics/ammo.ts';

const presets = JSON.parse(readFileSync(new URL('../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

describe('public/presets.json', () => {
  // The file's lead goes forward on its feet; by the strides' phases (classifyGait) it may run rather
  // than walk, as the type-7 lead does (a flight in every stride). The opener (the body with a trunk
  // and smooth joints) walks, and walkers that walk come first after the lead.
  it('is not empty, opens on a walker that steps forward, and has walkers that walk', () => {
    expect(presets.length).toBeGreaterThan(0);
    expect(['walking', 'walk-run', 'running']).toContain(presets[0]!.replay.gait);
    expect(presets[1]!.replay.gait).toBe('walking');
    expect(openingPreset(presets)!.replay.gait).toBe('walking');
  });

  it('opens on the body with a trunk, set up as walk-person-smooth finds it: Start evolves walkers like it', () => {
    const opener = openingPreset(presets)!;
    expect(opener.name).toBe('A body with a trunk and smooth joints (type 8)');
    expect(featuredInOrder(presets)[0]).toBe(opener);
    const config = EXPERIMENTS['walk-person-smooth']!;
    expect(config.types).toEqual([opener.type]);
    expect(resolveSettings(opener.settings)).toEqual(config.simulation);
    expect(presetOptimizer(opener.type)).toBe(config.optimizer);
  });

  it("is curated: a handful featured, named for what they do, the file's first walker among them", () => {
    // What npm run presets writes: regenerating applies the curation again and changes nothing.
    expect(curate(presets)).toEqual(presets);
    const featured = presets.filter((p) => p.featured !== undefined);
    expect(featured.map((p) => p.name).sort()).toEqual(FEATURED.map((f) => f.preset).sort());
    expect(featured.length).toBeGreaterThanOrEqual(3);
    expect(featured.length).toBeLessThanOrEqual(6);
    expect(presets[0]!.featured).toBeDefined();
  });

  for (const preset of presets) {
    it(`${preset.name} replays with its stated F, distance and steps`, () => {
      const settings = resolveSettings(preset.settings);
      const genes = validateGenes(preset.type, preset.genes);
      expect(simulate(ammo, preset.type, genes, settings).fitness).toBe(preset.fitness);
      expect(replayWalker(ammo, preset.type, genes, settings).summary).toEqual(preset.replay);
    });
  }

  // The bar for "it walks": 20 m in 30 s without falling, at least 20 touch-downs, left and
  // right alternating, each foot off the ground between its touch-downs (the hysteresis that counts
  // a touch-down needs the foot to lift 1.5 cm first).
  it("has a walker (the file's first) that goes 20 m in 30 s with at least 20 alternating steps and never falls", () => {
    const walker = presets[0]!;
    const replay = simulate(ammo, walker.type, walker.genes, {
      ...resolveSettings(walker.settings),
      seconds: 30,
      stopAtFall: false,
    });
    const d = replay.diagnostics;
    expect(d.distance).toBeGreaterThanOrEqual(20);
    expect(d.minPelvisHeight).toBeGreaterThan(FALL_HEIGHT_FRACTION * replay.reference.pelvisHeight);
    expect(d.fallTime).toBeNull();
    expect(d.steps).toBeGreaterThanOrEqual(20);
    expect(d.alternatingSteps).toBe(d.steps - 1);
    expect(d.leftTouchdowns + d.rightTouchdowns).toBe(d.steps);
    expect(Math.abs(d.leftTouchdowns - d.rightTouchdowns)).toBeLessThanOrEqual(1);
  });
});
