// verify.html: runs the thesis's verification experiments (§2.1.2) in the page and shows the
// friction charts (thesis Figs. 2–4) and the restitution table beside the thesis's Table 1.
import {
  Chart,
  Legend,
  LinearScale,
  LineController,
  LineElement,
  PointElement,
  Tooltip,
  type ChartDataset,
} from 'chart.js';
import { loadAmmoBrowser } from '../physics/ammo-browser.ts';
import type { AmmoModule } from '../physics/ammo.ts';
import { fixed, formatVelocity } from '../verification/format.ts';
import { slidingPosition } from '../verification/analytic.ts';
import type { FrictionResult } from '../verification/friction.ts';
import {
  runFrictionVerification,
  runRestitutionVerification,
  type RestitutionComparison,
  type RestitutionVerification,
} from '../verification/report.ts';
import { DEFAULT_RESTITUTION_SETTINGS, type RestitutionSettings } from '../verification/restitution.ts';
import { THESIS_FRICTION } from '../verification/thesis-reference.ts';

Chart.register(LineController, LineElement, PointElement, LinearScale, Legend, Tooltip);

/** One colour per μ_d, the same in every chart. */
const FRICTION_COLOURS: Record<number, string> = { 0.25: '#1f6fb2', 0.5: '#d9730d', 0.75: '#2e8540' };

function element<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, className?: string): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

function byId(id: string): HTMLElement {
  const node = document.getElementById(id);
  if (!node) throw new Error(`verify.html has no #${id}`);
  return node;
}

interface Cell {
  text: string;
  className?: string;
}

/** A table from header rows and body rows; a cell is a string or a {text, className}. */
function table(headerRows: Array<Array<Cell & { span?: number }>>, rows: Array<Array<string | Cell>>): HTMLTableElement {
  const result = element('table');
  const head = result.createTHead();
  for (const headerRow of headerRows) {
    const tr = head.insertRow();
    for (const cell of headerRow) {
      const th = element('th', cell.text, cell.className);
      if (cell.span) th.colSpan = cell.span;
      tr.append(th);
    }
  }
  const body = result.createTBody();
  for (const row of rows) {
    const tr = body.insertRow();
    for (const cell of row) {
      const { text, className } = typeof cell === 'string' ? { text: cell, className: undefined } : cell;
      tr.append(element('td', text, className));
    }
  }
  return result;
}

function frictionChart(figure: HTMLElement, results: FrictionResult[]): void {
  const canvas = figure.querySelector('canvas');
  if (!canvas) throw new Error(`#${figure.id} has no canvas`);
  const datasets: ChartDataset<'line', Array<{ x: number; y: number }>>[] = [];
  for (const result of results) {
    const mu = result.frictionCase.friction;
    const colour = FRICTION_COLOURS[mu] ?? '#444';
    const { initialSpeed } = result.frictionCase;
    const end = result.samples.at(-1)?.time ?? 0;
    // Eq. 4 drawn finely (it is a parabola); Bullet only where it was sampled, every 0.1 s.
    const curve = Array.from({ length: 201 }, (_, index) => {
      const time = (index / 200) * end;
      return { x: time, y: slidingPosition(time, initialSpeed, mu, result.settings.gravity) };
    });
    datasets.push({
      label: `μ_d = ${mu}`,
      data: result.samples.map((sample) => ({ x: sample.time, y: sample.simulated })),
      borderColor: colour,
      backgroundColor: colour,
      showLine: false,
      pointRadius: 3,
      pointStyle: 'circle',
    });
    datasets.push({
      label: `μ_d = ${mu} eq. 4`,
      data: curve,
      borderColor: colour,
      backgroundColor: colour,
      borderWidth: 1.5,
      pointRadius: 0,
      pointHitRadius: 0,
    });
  }
  new Chart(canvas, {
    type: 'line',
    data: { datasets },
    options: {
      animation: false,
      maintainAspectRatio: false,
      parsing: false,
      interaction: { mode: 'nearest', intersect: false },
      scales: {
        x: { type: 'linear', title: { display: true, text: 't (s)' }, min: 0 },
        y: { type: 'linear', title: { display: true, text: 'x (m)' }, min: 0 },
      },
      plugins: {
        // One entry per μ_d (the simulated points); the caption says that lines are eq. 4.
        legend: {
          position: 'bottom',
          labels: {
            usePointStyle: true,
            pointStyleWidth: 8,
            boxHeight: 7,
            padding: 14,
            font: { size: 12 },
            filter: (item) => !item.text.endsWith('eq. 4'),
          },
        },
        tooltip: { callbacks: { label: (item) => `${item.dataset.label}: ${(item.parsed.y ?? 0).toFixed(3)} m` } },
      },
    },
  });
}

function showFriction(results: FrictionResult[]): void {
  for (const speed of THESIS_FRICTION.initialSpeeds) {
    frictionChart(
      byId(`friction-v${speed}`),
      results.filter((result) => result.frictionCase.initialSpeed === speed),
    );
  }
  const rows = results.map((result) => [
    { text: `${result.frictionCase.initialSpeed}`, className: 'left' },
    result.frictionCase.friction.toFixed(2),
    { text: fixed(result.stopTime, 3), className: 'split' },
    result.analyticStopTime.toFixed(3),
    { text: result.stopDistance.toFixed(4), className: 'split' },
    result.analyticStopDistance.toFixed(4),
    (result.stopDistance - result.analyticStopDistance).toFixed(4),
    { text: result.maxGap.toFixed(4), className: 'split' },
  ]);
  byId('friction-table').replaceChildren(
    table(
      [
        [
          { text: '', span: 2 },
          { text: 'stop time (s)', span: 2, className: 'group split' },
          { text: 'stop distance (m)', span: 3, className: 'group split' },
          { text: 'samples', className: 'group split' },
        ],
        [
          { text: 'v_i (m/s)', className: 'left' },
          { text: 'μ_d' },
          { text: 'simulated', className: 'split' },
          { text: 'eq. 4' },
          { text: 'simulated', className: 'split' },
          { text: 'eq. 4' },
          { text: 'difference' },
          { text: 'max |x_sim − x_eq4| (m)', className: 'split' },
        ],
      ],
      rows,
    ),
  );
}

function showRestitution(comparisons: readonly RestitutionComparison[]): void {
  const rows = comparisons.map(({ result, thesis }) => [
    { text: `${result.restitutionCase.initialVelocity}`, className: 'left' },
    `${result.restitutionCase.restitution}`,
    { text: formatVelocity(result.finalVelocity), className: 'split' },
    { text: fixed(result.measuredRestitution, 4), className: result.bounced ? 'kept' : 'lost' },
    fixed(result.relativeError, 3),
    { text: thesis ? `${thesis.finalVelocity}` : '—', className: 'split' },
    thesis ? `${thesis.measuredRestitution}` : '—',
    thesis ? `${thesis.relativeError}` : '—',
    { text: fixed(result.firstContactGap === undefined ? undefined : result.firstContactGap * 1000, 1), className: 'split' },
  ]);
  byId('restitution-table').replaceChildren(
    table(
      [
        [
          { text: '', span: 2 },
          { text: 'ours', span: 3, className: 'group split' },
          { text: 'thesis Table 1', span: 3, className: 'group split' },
          { text: 'Bullet', className: 'group split' },
        ],
        [
          { text: 'v_i (m/s)', className: 'left' },
          { text: 'e' },
          { text: 'v_f (m/s)', className: 'split' },
          { text: 'e_meas' },
          { text: 'ε_rel' },
          { text: 'v_f (m/s)', className: 'split' },
          { text: 'e_meas' },
          { text: 'ε_rel' },
          { text: 'contact gap (mm)', className: 'split' },
        ],
      ],
      rows,
    ),
  );
}

function showLossSpeeds(verification: RestitutionVerification, timeStep: number): void {
  const rows = verification.lossSpeeds.map(({ search: result, modelSpeed }) => [
    { text: `${result.search.restitution}`, className: 'left' },
    result.status === 'found' ? fixed(result.lossSpeed, 2) : result.status,
    modelSpeed.toFixed(2),
  ]);
  const threshold = verification.contactBreakingThreshold;
  byId('loss-speed').replaceChildren(
    element('p', `Below this speed the sphere loses e from every start position (bisection over v_i, Δt = ${timeStep} s):`),
    table([[{ text: 'e', className: 'left' }, { text: 'loss speed (m/s)' }, { text: 'B/((1+e)·Δt) (m/s)' }]], rows),
    element(
      'p',
      `Why: Bullet finds the contact point up to B = ${(threshold * 1000).toFixed(1)} mm before the sphere touches, and ` +
        'for a contact found at a gap d the solver asks for a velocity e·u − d/Δt: the sphere only bounces if d < e·u·Δt. ' +
        'A sphere started touching the ground keeps e at any speed.',
    ),
  );
}

/** The restitution experiment with the form's settings, shown: the same flow as `npm run verify`. */
function showRestitutionExperiment(ammo: AmmoModule, overrides: Partial<RestitutionSettings>): void {
  const verification = runRestitutionVerification(ammo, { restitution: overrides });
  showRestitution(verification.restitution);
  showLossSpeeds(verification, overrides.timeStep ?? DEFAULT_RESTITUTION_SETTINGS.timeStep);
}

function readRestitutionForm(form: HTMLFormElement): Partial<RestitutionSettings> {
  const data = new FormData(form);
  const timeStep = Number(data.get('timeStep'));
  const startGap = Number(data.get('startGap'));
  if (!(timeStep > 0) || !(startGap >= 0)) throw new Error('Δt must be positive and the start gap not negative');
  return { timeStep, startGap };
}

const nextFrame = (): Promise<void> => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

async function main(): Promise<void> {
  const status = byId('status');
  const ammo = await loadAmmoBrowser();
  status.textContent = 'Running the friction experiment…';
  await nextFrame();
  const started = performance.now();
  showFriction(runFrictionVerification(ammo));
  status.textContent = 'Running the restitution experiment…';
  await nextFrame();
  const form = byId('restitution-form') as HTMLFormElement;
  const runRestitution = (): void => showRestitutionExperiment(ammo, readRestitutionForm(form));
  runRestitution();
  status.textContent = `Done in ${((performance.now() - started) / 1000).toFixed(1)} s.`;
  document.body.dataset.state = 'ready';
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    status.textContent = 'Running the restitution experiment…';
    void nextFrame().then(() => {
      try {
        runRestitution();
        status.textContent = 'Done.';
      } catch (error) {
        status.textContent = `Error: ${error instanceof Error ? error.message : String(error)}`;
      }
    });
  });
}

main().catch((error: unknown) => {
  byId('status').textContent = `Error: ${error instanceof Error ? error.message : String(error)}`;
  document.body.dataset.state = 'error';
});
