// Several humanoids in one world (src/physics/race.ts): one humanoid raced alone moves bit for bit as
// simulate() moves it; two in one lane collide (contacts read from the manifolds, and a momentum
// exchange that is not there with collisions off); walkers in their own lanes never touch.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { randomGenes } from '../../src/core/genome.ts';
import type { Preset } from '../../src/core/presets.ts';
import { Random } from '../../src/core/random.ts';
import { resolveSettings, type SimulationSettings } from '../../src/core/settings.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import type { IndividualType, TraceSample } from '../../src/core/types.ts';
import type { AmmoModule } from '../../src/physics/ammo.ts';
import { RaceWorld, type RaceEntrant, type RaceOptions } from '../../src/physics/race.ts';
import { simulate } from '../../src/physics/simulate.ts';
import { ammoPromise } from './ammo.ts';

const presets = JSON.parse(readFileSync(new URL('../../public/presets.json', import.meta.url), 'utf8')) as Preset[];

let ammo: AmmoModule;
beforeAll(async () => {
  ammo = await ammoPromise;
});

function entrant(name: string, type: IndividualType, genes: readonly number[], settings: SimulationSettings): RaceEntrant {
  return { name, type, genes, settings };
}

/** The state that matters of a sample, as plain numbers. */
function state(s: Readonly<TraceSample>): number[] {
  return [...s.pelvis, ...s.pelvisVelocity, s.pelvisPitch, ...s.leftFoot, ...s.rightFoot, ...Object.values(s.joints)];
}

/** Runs a race for `seconds`; returns every step's states of each walker, and the contact count. */
function race(entrants: RaceEntrant[], options: RaceOptions, seconds: number) {
  const world = new RaceWorld(ammo, entrants, options);
  try {
    const states: number[][][] = entrants.map(() => []);
    const momentum: number[][] = entrants.map(() => []);
    const steps = Math.round(seconds / world.dt);
    for (let step = 0; step < steps; step++) {
      world.step();
      entrants.forEach((_, i) => {
        states[i]!.push(state(world.sampleOf(i)));
        momentum[i]!.push(world.momentumZ(i));
      });
    }
    return { states, momentum, contacts: world.contactsBetweenHumanoids, notes: world.notes };
  } finally {
    world.destroy();
  }
}

describe('a race world of one humanoid', () => {
  const cases: [string, IndividualType, () => SimulationSettings][] = [
    ['type 3, motor limits, locked pelvis (the thesis gallery)', 3, () => resolveSettings({ seconds: 3 })],
    [
      'type 6, speculative limits, anatomical knee',
      6,
      () => settingsForType(6, { seconds: 3, knee: 'anatomical', limits: 'speculative' }),
    ],
    ['type 7, free pelvis, internal torques', 7, () => settingsForType(7, { seconds: 3 })],
    ['type 8, the body with a trunk and ankles', 8, () => settingsForType(8, { seconds: 3 })],
  ];
  for (const [name, type, settingsOf] of cases) {
    it(`moves bit for bit as simulate() does: ${name}`, () => {
      const settings = settingsOf();
      const genes = randomGenes(type, new Random(7));
      const alone = simulate(ammo, type, genes, { ...settings, stopAtFall: false }, { trace: true });
      const raced = race([entrant('one', type, genes, settings)], { lanes: 'lanes', collide: true }, settings.seconds);
      expect(raced.states[0]!.length).toBe(alone.trace!.length);
      expect(raced.states[0]).toEqual(alone.trace!.map(state));
      expect(raced.contacts).toBe(0);
      expect(raced.notes).toEqual([]);
    });
  }
});

describe('two humanoids in one world', () => {
  // The gallery's best type-6 walker twice: the one behind is pushed forward into the one ahead.
  const walker = presets.find((p) => p.type === 6)!;
  const settings = resolveSettings(walker.settings);
  const front = entrant('front', walker.type, walker.genes, settings);
  const pushed = entrant('behind, pushed', walker.type, walker.genes, {
    ...settings,
    pushes: [{ time: 0.5, force: 500, duration: 0.4 }],
  });
  const SECONDS = 3;

  it('collide in one lane: contacts between their bodies, and the one ahead is shoved forward', () => {
    const on = race([front, pushed], { lanes: 'one-lane', collide: true }, SECONDS);
    const off = race([front, pushed], { lanes: 'one-lane', collide: false }, SECONDS);
    expect(off.contacts).toBe(0);
    expect(on.contacts).toBeGreaterThan(0);
    // With collisions the walker ahead gains forward momentum from the one that runs into it, which
    // loses some (kg·m/s, against the same race without collisions; measured: +96 and −75).
    const change = (i: number) => on.momentum[i]!.map((p, k) => p - off.momentum[i]![k]!);
    expect(Math.max(...change(0))).toBeGreaterThan(10);
    expect(Math.min(...change(1))).toBeLessThan(-10);
  });

  it('in lanes side by side never touch, and say what the shared world changed', () => {
    const thesis = presets.find((p) => p.type === 3)!;
    const type6AtOwnStep = entrant('type 6 at 1/100 s', 6, walker.genes, { ...settings, dt: 1 / 100 });
    const result = race(
      [front, entrant('thesis type 3', 3, thesis.genes, resolveSettings(thesis.settings)), type6AtOwnStep],
      { lanes: 'lanes', collide: true },
      SECONDS,
    );
    expect(result.contacts).toBe(0);
    expect(result.notes).toEqual(['type 6 at 1/100 s steps at 1/120 s here (its own: 1/100 s)']);
  });
});

describe('a race of two bodies', () => {
  // The gallery's type-8 walker (a trunk, feet on ankles) beside its type-7 walker: each walks its
  // own body, and the poses come walker after walker, each its body's bodies.
  const person = presets.find((p) => p.type === 8)!;
  const thesis = presets.find((p) => p.type === 7)!;
  const SECONDS = 5;

  it("walks each body as its own, and lays out each one's poses", () => {
    const entrants = [
      entrant('person', 8, person.genes, resolveSettings(person.settings)),
      entrant('thesis', 7, thesis.genes, resolveSettings(thesis.settings)),
    ];
    const world = new RaceWorld(ammo, entrants, { lanes: 'lanes', collide: true });
    try {
      expect([world.bodyOf(0).name, world.bodyOf(1).name]).toEqual(['person', 'thesis']);
      expect([world.poseOffset(0), world.poseOffset(1), world.poseFloats]).toEqual([0, 7 * 7, 7 * 7 + 5 * 7]);
      const steps = Math.round(SECONDS / world.dt);
      for (let step = 0; step < steps; step++) world.step();
      const poses = new Float64Array(world.poseFloats);
      world.bodyPoses(poses);
      // Each walker's root (its first body) is where its sample's pelvis is.
      for (const i of [0, 1])
        expect([...poses.subarray(world.poseOffset(i), world.poseOffset(i) + 3)]).toEqual(world.sampleOf(i).pelvis);
      // Both walk forward and stay up (the person's trunk centre sits higher than the thesis's pelvis).
      for (const i of [0, 1]) {
        const sample = world.sampleOf(i);
        expect(sample.pelvis[2] - (world.referenceOf(i).pelvisStartZ ?? 0)).toBeGreaterThan(2);
        expect(sample.pelvis[1]).toBeGreaterThan(0.7);
      }
      // One ground: the type-7 walker meets the person's (only touching points push), and is told so.
      expect(world.notes).toEqual(['thesis meets a ground that pushes only where it touches here']);
    } finally {
      world.destroy();
    }
  });

  it('says once how many walkers meet a ground other than their own', () => {
    const settings = resolveSettings(thesis.settings);
    const world = new RaceWorld(
      ammo,
      [
        entrant('person', 8, person.genes, resolveSettings(person.settings)),
        entrant('a', 7, thesis.genes, settings),
        entrant('b', 7, thesis.genes, settings),
      ],
      { lanes: 'lanes', collide: false },
    );
    try {
      expect(world.notes).toEqual(['2 walkers meet a ground that pushes only where it touches here']);
    } finally {
      world.destroy();
    }
  });
});
