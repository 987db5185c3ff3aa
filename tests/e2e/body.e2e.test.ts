// The page draws a body from its description (?body=NAME, src/app/body-preview.ts): the welded-knee
// humanoid of src/core/bodies.ts, simulated in the page and drawn with one mesh per part.
import { describe, expect, it } from 'vitest';
import { fixedKneeHumanoid } from '../../src/core/bodies.ts';
import { resolveSettings } from '../../src/core/settings.ts';
import { canvasColourCount, recordErrors } from './browser.ts';
import { useBuiltPage } from './built-page.ts';

const WAIT = { timeout: 90_000 };

const built = useBuiltPage();

interface Preview {
  body: string;
  bodies?: number;
  meshes?: number;
  frames?: number;
  finite?: boolean;
  error?: string;
}

async function preview(name: string): Promise<{ preview: Preview; colours: number; errors: string[] }> {
  const page = await built.browser.newPage({ viewport: { width: 1024, height: 768 } });
  const errors = recordErrors(page);
  try {
    await page.goto(`${built.server.url}?body=${name}`);
    await page.waitForSelector('body[data-body-preview]', WAIT);
    const preview = JSON.parse((await page.getAttribute('body', 'data-body-preview'))!) as Preview;
    // A few frames drawn after the replay was set.
    await page.waitForTimeout(500);
    return { preview, colours: await canvasColourCount(page), errors };
  } finally {
    await page.close();
  }
}

describe('the page with ?body=', () => {
  it('simulates and draws the welded-knee humanoid from its description', async () => {
    const description = fixedKneeHumanoid(resolveSettings({}));
    const parts = description.segments.reduce((count, s) => count + s.parts.length, 0);
    const { preview: drawn, colours, errors } = await preview('fixed-knee');
    expect(drawn).toMatchObject({ body: 'fixed-knee', bodies: description.segments.length, meshes: parts, finite: true });
    expect(drawn.frames).toBeGreaterThan(100);
    // Ground, sky, marks and the body's three colours, shaded.
    expect(colours).toBeGreaterThan(10);
    expect(errors.filter((e) => !/Failed to load resource: .*404/.test(e))).toEqual([]);
  });

  it('names a body it does not know', async () => {
    const { preview: drawn } = await preview('no-such-body');
    expect(drawn.error).toMatch(/body 'no-such-body' is not one of thesis, fixed-knee/);
  });
});

describe('a body in 3D in the page', () => {
  it('type 9 evolves from Start, its best drawn from its description, without an error', { timeout: 180_000 }, async () => {
    const page = await built.browser.newPage({ viewport: { width: 1366, height: 768 } });
    const errors = recordErrors(page);
    try {
      await page.goto(built.server.url);
      await page.waitForFunction(
        () => document.querySelector<HTMLElement>('#walker-fitness')?.dataset.current === 'true',
        null,
        WAIT,
      );
      await page.selectOption('#type', '9');
      await page.click('#start');
      // A few generations, and the view showing the run's best: the 3D person, seven bodies.
      await page.waitForFunction(
        () => /generation ([3-9]|\d\d)/.test(document.querySelector('#status')?.textContent ?? ''),
        null,
        WAIT,
      );
      await page.waitForFunction(
        () => document.querySelector<HTMLElement>('#view')?.dataset.walkerBody === 'person-3d/7',
        null,
        WAIT,
      );
      await page.click('#start'); // pause
      expect(await page.textContent('#status')).toMatch(/^Type 9 · generation \d+ · best F \d/);
      expect(await canvasColourCount(page)).toBeGreaterThan(10);
      expect(errors.filter((e) => !/Failed to load resource: .*404/.test(e))).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
