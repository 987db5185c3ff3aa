// The gallery's other balancing walkers meet every bar of their issue, as its first does (its test
// is in the unit suite, tests/physics/robustness.test.ts): three robustness reports of 6 s each,
// run on demand (npm run test:slow).
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Preset } from '../../src/core/presets.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { missedBars, robustnessReport } from '../../src/physics/robustness.ts';
import { ammoPromise } from './ammo.ts';

const presets = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

describe('the gallery', () => {
  it.each([
    ['trained pushed at fixed times', 'Walker that balances on its own (type 7)'],
    ['trained with drawn pushes', 'Walker that balances on its own, pushes drawn (type 7)'],
  ])(
    'the gallery holds another such walker, %s, that meets every bar too',
    (_, name) => {
      const walker = presets.find((p) => p.name === name);
      expect(walker).toBeDefined();
      const settings = resolveSettings(walker!.settings);
      expect([walker!.type, settings.pelvis, settings.torqueMode, settings.knee]).toEqual([7, 'free', 'joint', 'anatomical']);
      expect(walker!.genes).not.toEqual(presets[0]!.genes);
      expect(missedBars(robustnessReport(ammo, walker!.type, walker!.genes, settings))).toEqual([]);
    },
    120_000,
  );
});
