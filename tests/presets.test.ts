// The gallery's presets replay with the F, distance and steps that they (and docs/RESULTS.md) state.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { FALL_HEIGHT_FRACTION } from '../src/core/constants.ts';
import { validateGenes } from '../src/core/genome.ts';
import { curate, FEATURED, type Preset } from '../src/core/presets.ts';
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
  // The opener balances and goes forward on its feet; by the strides' phases (classifyGait) it may
  // run rather than walk, as the type-7 opener does (a flight in every stride): the lead sets which
  // gait the page opens on. Walkers that walk come first after it.
  it('is not empty, opens on a walker that steps forward, and has walkers that walk', () => {
    expect(presets.length).toBeGreaterThan(0);
    expect(['walking', 'walk-run', 'running']).toContain(presets[0]!.replay.gait);
    expect(presets[1]!.replay.gait).toBe('walking');
  });

  it("is curated: a handful featured, named for what they do, the page's first walker among them", () => {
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
  it('opens on a walker that goes 20 m in 30 s with at least 20 alternating steps and never falls', () => {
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
