// The page's gait lab: opened on the gallery's type-8 walker, it shows the figures that `npm run
// gait` reads from the same 30 s replay (the same physics in Node and in the browser), and the
// walker's hip, knee and ankle curves over the gait cycle beside the published ones.
import { mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { encodeShareLink } from '../../src/app/share.ts';
import { CYCLE_POINTS, gaitLab, gaitLabInput } from '../../src/core/gait-lab.ts';
import { bodyOf, INDIVIDUAL_TYPE_TABLE } from '../../src/core/individual-types.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import { replayWalker } from '../../src/physics/replay.ts';
import { recordErrors } from './browser.ts';
import { galleryWalker } from '../gallery.ts';
import { useBuiltPage } from './built-page.ts';

const built = useBuiltPage();
/** Where the test leaves its screenshots, to be looked at. */
const SHOTS = join(tmpdir(), 'walker-screenshots');

const person = galleryWalker(8);

describe('the gait lab', () => {
  it("opened, shows the CLI's figures for the walker on screen and its joint curves", { timeout: 240_000 }, async () => {
    const walk = { type: person.type, settings: resolveSettings(person.settings), genes: person.genes };
    const ammo = await loadAmmoNode();
    const { result } = replayWalker(ammo, walk.type, walk.genes, { ...walk.settings, contact: 'manifold' }, { trace: true });
    const expected = gaitLab({
      ...gaitLabInput(bodyOf(walk.type, walk.settings), result.trace!, INDIVIDUAL_TYPE_TABLE[walk.type].torqueCaps),
      from: 3,
    });
    expect(expected.strides).toBeGreaterThan(10);

    const page = await built.browser.newPage({ viewport: { width: 1366, height: 768 } });
    const errors = recordErrors(page);
    try {
      await page.goto(`${built.server.url}#${encodeShareLink(walk)}`);
      await page.waitForFunction(() => document.querySelector<HTMLElement>('#walker-gait')?.dataset.current === 'true', null, {
        timeout: 120_000,
      });
      await page.click('#gait-lab summary');
      await page.waitForFunction(() => document.querySelector<HTMLElement>('#gait-lab')?.dataset.state === 'measured', null, {
        timeout: 120_000,
      });
      expect(await page.getAttribute('#gait-lab', 'data-strides')).toBe(String(expected.strides));
      const rows = await page.$$eval('#gait-lab-figures tr', (trs) =>
        trs.map((tr) => Array.from(tr.children, (cell) => cell.textContent ?? '')),
      );
      const row = (name: string) => rows.find((r) => r[0] === name);
      expect(row('duty factor')?.[1]).toBe(expected.dutyFactor.toFixed(3));
      expect(row('double support')?.[1]).toContain(`in ${expected.stridesWithDoubleSupport} of ${expected.strides} strides`);
      expect(row('cost of transport')?.[1]).toBe(expected.costOfTransport.toFixed(3));
      expect(row('torque change a step (RMS)')?.[1]).toBe(`${expected.torqueChangeRms.toFixed(1)} N·m`);
      // Each row says whether it is within a person's range.
      for (const r of rows) expect(['✓', '✗', '']).toContain(r[3]);
      for (const joint of ['hip', 'knee', 'ankle'])
        expect(await page.getAttribute(`#gait-lab-${joint}`, 'data-points')).toBe(String(CYCLE_POINTS));
      mkdirSync(SHOTS, { recursive: true });
      await page.locator('#gait-lab').screenshot({ path: join(SHOTS, 'gait-lab-1366.png') });
      await page.setViewportSize({ width: 390, height: 844 });
      await page.locator('#gait-lab').screenshot({ path: join(SHOTS, 'gait-lab-phone.png') });
      expect(errors.filter((e) => !/Failed to load resource: .*404/.test(e))).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
