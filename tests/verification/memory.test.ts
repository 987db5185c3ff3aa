// Every run frees what it creates: a leaked world costs about 3.5 MiB (docs/MODEL.md §11), so hundreds of
// runs would grow the wasm heap; with everything freed it stays the same size.
import { beforeAll, expect, it } from 'vitest';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { runFrictionCase } from '../../src/verification/friction.ts';
import { runRestitutionCase } from '../../src/verification/restitution.ts';

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await loadAmmoNode();
});

it('keeps the wasm heap flat over 300 runs', () => {
  const run = (): void => {
    runRestitutionCase(ammo, { initialVelocity: -10, restitution: 0.5 }, { startGap: 0.1 });
    runFrictionCase(ammo, { initialSpeed: 1, friction: 0.75 });
  };
  for (let warmUp = 0; warmUp < 20; warmUp++) run();
  const heapBefore = ammo.HEAP8.length;
  for (let index = 0; index < 300; index++) run();
  expect(ammo.HEAP8.length).toBe(heapBefore);
});
