import { describe, expect, it } from 'vitest';
import { randomGenes, typeInfo } from '../../src/core/genome.ts';
import { Random } from '../../src/core/random.ts';
import { ABSENT_SETTINGS, resolveSettings, type SimulationSettings } from '../../src/core/settings.ts';
import { settingsForType } from '../../src/core/individual-types.ts';
import { INDIVIDUAL_TYPES } from '../../src/core/types.ts';
import { decodeShareLink, encodeShareLink, isShareLink, type Walk } from '../../src/app/share.ts';
import { declarationOf, exactDecimal, parseDecimal, SETTING_NAMES } from '../../src/core/settings.ts';

function walkOf(type: Walk['type'], seed = 1, settings = ABSENT_SETTINGS): Walk {
  return { type, settings: { ...settings }, genes: randomGenes(type, new Random(seed)) };
}

const fallback = walkOf(3, 99);

describe('share links', () => {
  it('round-trip every type, every setting and every gene bit for bit', () => {
    const rng = new Random(7);
    for (const type of INDIVIDUAL_TYPES) {
      for (let k = 0; k < 20; k++) {
        const settings = resolveSettings({
          seconds: 1 + rng.next() * 29,
          dt: 1 / (60 + rng.int(200)),
          solverIterations: 1 + rng.int(30),
          torqueMode: rng.next() < 0.5 ? 'segment' : 'joint',
          phaseMode: rng.next() < 0.5 ? 'seed' : 'half-period',
          knee: rng.next() < 0.5 ? 'thesis' : 'anatomical',
          stopAtFall: rng.next() < 0.5,
          gaitReward: rng.next() < 0.5,
        });
        const walk: Walk = { type, settings, genes: randomGenes(type, rng) };
        const decoded = decodeShareLink(`#${encodeShareLink(walk)}`, fallback);
        expect(decoded.problems).toEqual([]);
        expect(decoded.walk).toEqual(walk);
        decoded.walk.genes.forEach((g, i) => expect(Object.is(g, walk.genes[i])).toBe(true));
      }
    }
  });

  it('carry every simulation setting there is (a setting added later is not left out)', () => {
    const link = encodeShareLink(walkOf(2));
    const fields = link.split('/').length - 3; // version, type, genes
    expect(fields).toBe(Object.keys(ABSENT_SETTINGS).length);
  });

  it('read links made before a setting existed with that setting at its default', () => {
    const walk = walkOf(2);
    const old = encodeShareLink(walk).replace('/it=10', '').replace('/gr=0', '');
    const decoded = decodeShareLink(old, {
      ...fallback,
      settings: { ...fallback.settings, gaitReward: true, solverIterations: 20 },
    });
    expect(decoded.problems).toEqual([]);
    expect(decoded.walk).toEqual(walk);
  });

  it('keep the range bounds, −0 and awkward floats exact', () => {
    const info = typeInfo(1);
    const genes = info.genes.map((g, i) => (i === 0 ? -0 : i === 1 ? 0.1 + 0.2 : i % 2 ? g.min : g.max));
    genes[2] = 5e-324 + 0.01; // a frequency
    const walk: Walk = { type: 1, settings: { ...ABSENT_SETTINGS }, genes };
    const decoded = decodeShareLink(encodeShareLink(walk), fallback);
    expect(decoded.problems).toEqual([]);
    expect(Object.is(decoded.walk.genes[0], -0)).toBe(true);
    decoded.walk.genes.forEach((g, i) => expect(Object.is(g, genes[i])).toBe(true));
  });

  it('are compact and readable: the type, every setting under its key in declaration order, then the genes', () => {
    const link = encodeShareLink(walkOf(1));
    const fields = link.split('/');
    expect(fields.slice(0, 2)).toEqual(['v1', 't=1']);
    const keys = SETTING_NAMES.map((name) => declarationOf(name).linkKey);
    expect(fields.slice(2, 2 + keys.length).map((field) => field.split('=')[0])).toEqual(keys);
    expect(fields).toEqual(expect.arrayContaining(['dt=0.008333333333333333', 's=4', 'tq=segment', 'fall=0', 'push=', 'tr=']));
    expect(fields.at(-1)).toMatch(/^g=/);
    // Shorter than the walk written as JSON, by a good margin.
    expect(link.length).toBeLessThan(0.8 * JSON.stringify(walkOf(1)).length);
  });

  it('made before the limit and pelvis modes replay with the motor guard and locked pelvis they were made with', () => {
    const walk = walkOf(3);
    const old = encodeShareLink(walk).replace('/lim=motor/pv=locked/push=/sl=0', '');
    const decoded = decodeShareLink(old, walkOf(3, 2, resolveSettings({ limits: 'speculative', pelvis: 'free' })));
    expect(decoded.problems).toEqual([]);
    expect(decoded.walk.settings).toEqual(walk.settings);
    expect(decoded.walk.settings.limits).toBe('motor');
    expect(decoded.walk.settings.pelvis).toBe('locked');
  });

  // Settings added after v1 links: a link made before one lacks its key and replays with the value
  // it was made with; a new value goes into the link and back; a bad value is named.
  const LATER_SETTINGS: {
    name: string;
    setting: keyof SimulationSettings;
    type: 6 | 7;
    old: string;
    made: unknown;
    newer: Partial<SimulationSettings>;
    written: string;
    bad?: string;
  }[] = [
    {
      name: 'made before the contact mode replay with the height contact they were made with; new ones carry manifold',
      setting: 'contact',
      type: 6,
      old: 'ct=height',
      made: 'height',
      newer: { contact: 'manifold' },
      written: 'ct=manifold',
    },
    {
      name: 'made before the slip weight replay with weight 1; a new weight goes into the link and back',
      setting: 'slipWeight',
      type: 7,
      old: 'sw=1',
      made: 1,
      newer: { slipWeight: 3.5 },
      written: 'sw=3.5',
      bad: 'sw=-2',
    },
    {
      name: 'made before the alternation weight replay with weight 0; a new weight goes into the link and back',
      setting: 'alternationWeight',
      type: 7,
      old: 'aw=0',
      made: 0,
      newer: { alternationWeight: 4 },
      written: 'aw=4',
      bad: 'aw=11',
    },
    {
      name: "made before the pelvis's PD setting replay with the explicit PD; a stable one goes into the link and back",
      setting: 'pelvisPd',
      type: 7,
      old: 'pp=explicit',
      made: 'explicit',
      newer: { pelvisPd: 'stable' },
      written: 'pp=stable',
      bad: 'pp=wobbly',
    },
    {
      name: 'made before the trial score replay with the mean of the trials; the worst goes into the link and back',
      setting: 'trialScore',
      type: 7,
      old: 'ts=mean',
      made: 'mean',
      newer: { trialScore: 'worst' },
      written: 'ts=worst',
      bad: 'ts=best',
    },
    {
      name: 'made before the actuation setting replay with torques as forces; new ones carry impulses',
      setting: 'actuation',
      type: 7,
      old: 'ac=force',
      made: 'force',
      newer: settingsForType(7),
      written: 'ac=impulse',
    },
  ];
  for (const c of LATER_SETTINGS) {
    it(c.name, () => {
      const walk = walkOf(c.type);
      const key = c.old.split('=')[0]!;
      const old = encodeShareLink(walk).replace(`/${c.old}`, '');
      expect(old).not.toMatch(new RegExp(`${key}=`));
      // The fallback walker carries the newer value: the link's absence of the key must win over it.
      const decoded = decodeShareLink(old, walkOf(c.type, 2, resolveSettings(c.newer)));
      expect(decoded.problems).toEqual([]);
      expect(decoded.walk.settings[c.setting]).toBe(c.made);
      const newer: Walk = { ...walk, settings: resolveSettings(c.newer) };
      expect(encodeShareLink(newer)).toContain(`/${c.written}/`);
      expect(decodeShareLink(encodeShareLink(newer), walk).walk).toEqual(newer);
      if (c.bad) {
        const bad = decodeShareLink(encodeShareLink(newer).replace(c.written, c.bad), walk);
        expect(bad.problems.join(' ')).toMatch(new RegExp(c.setting));
      }
    });
  }

  it('carry pushes and a slope exactly', () => {
    const walk: Walk = {
      ...walkOf(7),
      settings: resolveSettings({ pelvis: 'free', pushes: '5:150:0.2,12.5:-150:0.2', slope: -5 }),
    };
    const decoded = decodeShareLink(encodeShareLink(walk), walkOf(3));
    expect(decoded.problems).toEqual([]);
    expect(decoded.walk).toEqual(walk);
  });

  it('read decimals strictly', () => {
    expect(parseDecimal('1.5e-3')).toBe(0.0015);
    expect(parseDecimal('-0')).toBe(-0);
    for (const bad of ['', ' ', '0x10', 'Infinity', 'NaN', '1e999', '1,5', '--1', '1.2.3'])
      expect(parseDecimal(bad)).toBeUndefined();
    expect(exactDecimal(-0)).toBe('-0');
  });

  it('tell an empty hash from a link', () => {
    expect(isShareLink('')).toBe(false);
    expect(isShareLink('#')).toBe(false);
    expect(isShareLink('#v1/t=1')).toBe(true);
  });
});

describe('faulty share links', () => {
  const good = walkOf(3, 5);
  const link = encodeShareLink(good);

  it('name an unknown or old version and keep the walker shown before', () => {
    for (const [hash, words] of [
      [link.replace(/^v1/, 'v2'), /version 'v2'.*reads v1/],
      [link.replace(/^v1/, 'v0'), /version 'v0'/],
      ['hello', /not a share link.*'hello'/],
      ['#', /not a share link.*none/],
    ] as const) {
      const decoded = decodeShareLink(hash, fallback);
      expect(decoded.problems.join('; ')).toMatch(words);
      expect(decoded.walk).toBe(fallback);
      expect(decoded.repairs.join('; ')).toMatch(/walker shown before/);
    }
  });

  it('fill the genes of a truncated link from the walker shown before when the type matches', () => {
    const cut = link.slice(0, link.length - 40);
    const keptCount = cut.split('g=')[1]!.split(',').length;
    const sameType = { ...fallback, type: 3 as const };
    const decoded = decodeShareLink(cut, sameType);
    expect(decoded.problems.join('; ')).toMatch(/type 3 needs 34 genes, the link has \d+ \(truncated\?\)/);
    expect(decoded.walk.type).toBe(3);
    expect(decoded.walk.genes.slice(0, keptCount - 1)).toEqual(good.genes.slice(0, keptCount - 1));
    expect(decoded.walk.genes.slice(keptCount)).toEqual(sameType.genes.slice(keptCount));
    expect(decoded.repairs.join('; ')).toMatch(new RegExp(`genes ${keptCount}–33 taken from the walker shown before`));
  });

  it('fill missing genes with range centres when the type differs from the walker shown before', () => {
    const one = walkOf(1, 3);
    const link1 = encodeShareLink(one);
    const decoded = decodeShareLink(link1.split(',').slice(0, 4).join(','), fallback);
    expect(decoded.walk.type).toBe(1);
    expect(decoded.walk.genes).toHaveLength(12);
    const info = typeInfo(1);
    expect(decoded.walk.genes[11]).toBe((info.genes[11]!.min + info.genes[11]!.max) / 2);
    expect(decoded.repairs.join('; ')).toMatch(/middle of their ranges/);
  });

  it('clamp genes out of range to the nearest bound and say which', () => {
    const genes = [...good.genes];
    genes[24] = 1e6; // thigh amplitude, range ±50
    genes[26] = -3; // a frequency, range 0.01..5
    const decoded = decodeShareLink(encodeShareLink({ ...good, genes }), fallback);
    expect(decoded.problems[0]).toMatch(/gene 24 \(thigh\.amplitude\) = 1000000 is outside -50\.\.50/);
    expect(decoded.problems.join('; ')).toMatch(/1 more genes are out of range/);
    expect(decoded.walk.genes[24]).toBe(50);
    expect(decoded.walk.genes[26]).toBe(0.01);
    expect(decoded.repairs.join('; ')).toMatch(/genes 24, 26 set to the nearest bound/);
    expect(decoded.walk.genes.filter((_, i) => i !== 24 && i !== 26)).toEqual(good.genes.filter((_, i) => i !== 24 && i !== 26));
  });

  it('report unreadable genes, bad settings, an unknown type and unknown fields', () => {
    const mangled = link
      .replace('t=3', 't=99')
      .replace('s=4', 's=-1')
      .replace('tq=segment', 'tq=sideways')
      .replace('ct=height', 'ct=grip')
      .replace(/g=[^,]+,/, 'g=abc,')
      .concat('/zz=1');
    const decoded = decodeShareLink(mangled, fallback);
    const text = decoded.problems.join('; ');
    expect(text).toMatch(/individual type must be one of 1, 2, 3, .*, got '99'/);
    expect(text).toMatch(/seconds must be a positive number, got '-1'/);
    expect(text).toMatch(/torqueMode must be one of segment, joint, got 'sideways'/);
    expect(text).toMatch(/contact must be one of height, manifold, got 'grip'/);
    expect(text).toMatch(/gene 0 not a number/);
    expect(text).toMatch(/unknown field 'zz' ignored/);
    expect(decoded.walk.type).toBe(fallback.type);
    expect(decoded.walk.settings.seconds).toBe(fallback.settings.seconds);
    expect(decoded.walk.settings.torqueMode).toBe(fallback.settings.torqueMode);
    expect(decoded.walk.settings.contact).toBe(fallback.settings.contact);
    expect(decoded.walk.genes[0]).toBe(fallback.genes[0]);
  });

  it('report missing fields and a link cut mid-way', () => {
    const decoded = decodeShareLink('v1/t=3/s=4/d', fallback);
    const text = decoded.problems.join('; ');
    expect(text).toMatch(/field 'd' has no value/);
    expect(text).toMatch(/setting dt \(dt=\) is missing/);
    expect(text).toMatch(/the genes \(g=\) are missing/);
    expect(decoded.walk.settings.dt).toBe(fallback.settings.dt);
    expect(decoded.walk.genes).toEqual(fallback.genes);
  });

  it('read a percent-encoded link as well', () => {
    const decoded = decodeShareLink(`#${encodeURIComponent(link)}`, fallback);
    expect(decoded.problems).toEqual([]);
    expect(decoded.walk).toEqual(good);
  });

  it('never throw on garbage', () => {
    const rng = new Random(11);
    const alphabet = 'v1/t=g,.-e0123456789%xz';
    for (let k = 0; k < 500; k++) {
      const length = rng.int(80);
      let text = '';
      for (let i = 0; i < length; i++) text += alphabet[rng.int(alphabet.length)];
      const decoded = decodeShareLink(text, fallback);
      expect(decoded.walk.genes).toHaveLength(typeInfo(decoded.walk.type).geneCount);
      expect(() => resolveSettings(decoded.walk.settings)).not.toThrow();
    }
  });
});
