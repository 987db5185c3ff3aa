// Renders FigureSpecs to PNG: chart.js in one headless Chromium (playwright-core, Debian's
// /usr/bin/chromium; never `playwright install`), one page reused for every figure.
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../headless/chromium.ts';
import type { FigureSpec } from './charts.ts';

const PAGE = `<!doctype html>
<html><head><meta charset="utf-8"><style>
  html, body { margin: 0; background: #fff; color: #222; font-family: 'DejaVu Sans', 'Liberation Sans', sans-serif; }
  #figure { display: inline-block; background: #fff; padding: 14px 16px 10px; }
  #figure h1 { font-size: 17px; margin: 0 0 4px; font-weight: bold; }
  #figure p { font-size: 12.5px; margin: 0 0 8px; color: #444; line-height: 1.35; }
  .legend { font-size: 13px; margin: 0 0 6px; display: flex; gap: 22px; justify-content: center; }
  .legend span { display: inline-flex; align-items: center; gap: 6px; }
  #grid { display: grid; gap: 6px 14px; }
  canvas { display: block; background: #fff; }
</style></head><body><div id="figure"></div></body></html>`;

// The in-page half, as plain JavaScript text: a function passed to page.evaluate would go through
// tsx's transform first, which may add helpers (__name) that do not exist in the page.
const IN_PAGE = `
window.renderFigure = function (spec) {
  for (const chart of window.charts || []) chart.destroy();
  window.charts = [];
  const figure = document.getElementById('figure');
  figure.innerHTML = '';
  figure.style.width = (spec.columns * spec.panelWidth + (spec.columns - 1) * 14) + 'px';
  const h1 = document.createElement('h1');
  h1.textContent = spec.title;
  figure.appendChild(h1);
  if (spec.subtitle) {
    const p = document.createElement('p');
    p.textContent = spec.subtitle;
    figure.appendChild(p);
  }
  if (spec.legend) {
    const legend = document.createElement('div');
    legend.className = 'legend';
    for (const item of spec.legend) {
      const entry = document.createElement('span');
      const svg = item.dot
        ? '<svg width="14" height="12"><circle cx="7" cy="6" r="5" fill="' + item.colour + '"/></svg>'
        : '<svg width="34" height="10"><line x1="2" y1="5" x2="32" y2="5" stroke="' + item.colour +
          '" stroke-width="' + Math.max(item.width, 1.5) + '"' + (item.dash ? ' stroke-dasharray="' + item.dash.join(' ') + '"' : '') + '/></svg>';
      entry.innerHTML = svg;
      entry.appendChild(document.createTextNode(item.label));
      legend.appendChild(entry);
    }
    figure.appendChild(legend);
  }
  const grid = document.createElement('div');
  grid.id = 'grid';
  grid.style.gridTemplateColumns = 'repeat(' + spec.columns + ', ' + spec.panelWidth + 'px)';
  figure.appendChild(grid);
  const white = { id: 'whiteBackground', beforeDraw(chart) {
    const ctx = chart.ctx; ctx.save(); ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, chart.width, chart.height); ctx.restore();
  } };
  Chart.defaults.font.family = "'DejaVu Sans', 'Liberation Sans', sans-serif";
  Chart.defaults.color = '#222';
  for (const config of spec.panels) {
    const canvas = document.createElement('canvas');
    canvas.width = spec.panelWidth;
    canvas.height = spec.panelHeight;
    canvas.style.width = spec.panelWidth + 'px';
    canvas.style.height = spec.panelHeight + 'px';
    grid.appendChild(canvas);
    config.plugins = [white];
    config.options.plugins.legend.labels.filter = (item) => item.text !== '';
    // The legend in the datasets' order, whatever their drawing order.
    config.options.plugins.legend.labels.sort = (a, b) => a.datasetIndex - b.datasetIndex;
    // A fixed width for the y axis, so that stacked panels line up.
    config.options.scales.y.afterFit = (scale) => { scale.width = 72; };
    window.charts.push(new Chart(canvas, config));
  }
  return true;
};`;

export interface RendererOptions {
  executablePath?: string;
}

export class FigureRenderer {
  private constructor(
    private readonly browser: Browser,
    private readonly page: Page,
  ) {}

  static async launch(options: RendererOptions = {}): Promise<FigureRenderer> {
    const browser = await launchChromium(options.executablePath);
    try {
      const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 2 });
      const errors: string[] = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.setContent(PAGE);
      await page.addScriptTag({ path: chartJsUmdPath() });
      await page.addScriptTag({ content: IN_PAGE });
      const ready = await page.evaluate('typeof Chart === "function" && typeof renderFigure === "function"');
      if (!ready) throw new Error(`chart.js did not load in the page ${errors.join('; ')}`);
      return new FigureRenderer(browser, page);
    } catch (error) {
      await browser.close();
      throw error;
    }
  }

  /** Draws the figure and writes its PNG to `path`. */
  async render(figure: FigureSpec, path: string): Promise<void> {
    await this.page.evaluate(`renderFigure(${JSON.stringify(figure)})`);
    await this.page.locator('#figure').screenshot({ path, animations: 'disabled' });
  }

  async close(): Promise<void> {
    await this.browser.close();
  }
}

/** chart.js's UMD bundle (the package's exports do not expose dist/ by path, so go through its main). */
export function chartJsUmdPath(): string {
  const require = createRequire(import.meta.url);
  return join(dirname(require.resolve('chart.js')), 'chart.umd.js');
}
