// verify.html, built, in headless Chromium: the thesis's friction and restitution experiments run in
// the page and show the same numbers as `npm run verify` (one flow, src/verification/report.ts).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { loadAmmoNode } from '../../src/physics/ammo-node.ts';
import { fixed } from '../../src/verification/format.ts';
import { runRestitutionVerification } from '../../src/verification/report.ts';
import { canvasColourCount, recordErrors } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 150_000 };

const built = useBuiltPage();

/** The text of every body cell of a table, row by row. */
function tableCells(page: Page, selector: string): Promise<string[][]> {
  return page.$$eval(`${selector} tbody tr`, (rows) =>
    rows.map((row) => Array.from(row.querySelectorAll('td'), (cell) => cell.textContent ?? '')),
  );
}

describe('verify.html', () => {
  it('runs both experiments, draws the friction charts and shows what npm run verify computes', async () => {
    const page = await built.browser.newPage({ viewport: { width: 1366, height: 768 } });
    const errors = recordErrors(page);
    await page.goto(`${built.server.url}verify.html`);
    await page.waitForSelector('body[data-state]', WAIT);
    expect(await page.getAttribute('body', 'data-state')).toBe('ready');
    expect(await page.textContent('#status')).toMatch(/^Done in /);

    // Each chart drawn: the three μ_d colours, grid and axes (a blank canvas reads as at most one colour).
    for (const id of ['friction-v10', 'friction-v3', 'friction-v1'])
      expect(await canvasColourCount(page, `#${id} canvas`)).toBeGreaterThan(5);
    // 3 speeds × 3 friction coefficients; 5 speeds × 3 restitutions; one loss speed per restitution.
    expect(await tableCells(page, '#friction-table')).toHaveLength(9);
    const restitution = await tableCells(page, '#restitution-table');
    expect(restitution).toHaveLength(15);
    expect(await tableCells(page, '#loss-speed')).toHaveLength(3);

    // The same numbers as the command line's flow, in Node (ammo.js is deterministic across hosts).
    const ammo = await loadAmmoNode();
    const expected = runRestitutionVerification(ammo);
    expect(restitution.map((row) => [row[0], row[1], row[3]])).toEqual(
      expected.restitution.map(({ result }) => [
        `${result.restitutionCase.initialVelocity}`,
        `${result.restitutionCase.restitution}`,
        fixed(result.measuredRestitution, 4),
      ]),
    );
    const lossSpeeds = await tableCells(page, '#loss-speed');
    expect(lossSpeeds.map((row) => row[1])).toEqual(
      expected.lossSpeeds.map(({ search }) => (search.status === 'found' ? fixed(search.lossSpeed, 2) : search.status)),
    );

    // The form runs the restitution experiment again with its settings; bad input gets a message.
    await page.fill('input[name="timeStep"]', '0.002');
    await page.click('#restitution-form button[type="submit"]');
    await page.waitForFunction(() => document.querySelector('#status')?.textContent === 'Done.', null, WAIT);
    expect(await page.textContent('#loss-speed')).toContain('Δt = 0.002 s');
    // (The browser refuses to submit a negative gap, min="0"; the page checks again for itself.)
    await page.fill('input[name="startGap"]', '-1');
    await page.$eval('#restitution-form', (form) => form.dispatchEvent(new Event('submit', { cancelable: true })));
    await page.waitForFunction(() => document.querySelector('#status')?.textContent?.startsWith('Error: '), null, WAIT);
    expect(await page.textContent('#status')).toBe('Error: Δt must be positive and the start gap not negative');
    expect(errors).toEqual([]);
    await page.close();
  });
});
