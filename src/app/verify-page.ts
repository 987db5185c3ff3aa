// verify.html: runs the thesis's verification experiments (§2.1.2) in the page and shows the
// friction charts (thesis Figs. 2–4) and the restitution table beside the thesis's Table 1.
import { Chart, Legend, LinearScale, LineController, LineElement, PointElement, Tooltip, type ChartDataset } from 'chart.js';
import { loadAmmoBrowser } from '../physics/ammo-browser.ts';
import type { AmmoModule } from '../physics/ammo.ts';
import { fixed, frictionRows, restitutionRows } from '../verification/format.ts';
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

/** Columns under one heading; the first group (the case's columns) has no heading. */
interface ColumnGroup {
  label: string;
  columns: readonly string[];
}

/**
 * A table of column groups: a heading row over the groups (when there are several), a row of column
 * names, then the body. The first column is left-aligned and a rule (class "split") opens each group
 * after the first, in every row. A body cell is a string or a {text, className}.
 */
function groupedTable(groups: readonly ColumnGroup[], rows: readonly (readonly (string | Cell)[])[]): HTMLTableElement {
  const splits = new Set<number>();
  let column = 0;
  for (const [g, group] of groups.entries()) {
    if (g > 0) splits.add(column);
    column += group.columns.length;
  }
  const classOf = (index: number, own?: string) =>
    [own, index === 0 ? 'left' : '', splits.has(index) ? 'split' : ''].filter(Boolean).join(' ') || undefined;
  const result = element('table');
  const head = result.createTHead();
  if (groups.length > 1) {
    const tr = head.insertRow();
    for (const [g, group] of groups.entries()) {
      const th = element('th', group.label, g > 0 ? 'group split' : undefined);
      th.colSpan = group.columns.length;
      tr.append(th);
    }
  }
  const names = head.insertRow();
  groups.flatMap((group) => group.columns).forEach((name, index) => names.append(element('th', name, classOf(index))));
  const body = result.createTBody();
  for (const row of rows) {
    const tr = body.insertRow();
    row.forEach((cell, index) => {
      const { text, className } = typeof cell === 'string' ? { text: cell, className: undefined } : cell;
      tr.append(element('td', text, classOf(index, className)));
    });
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
  const rows = frictionRows(results);
  const groups: ColumnGroup[] = [
    { label: '', columns: ['v_i (m/s)', 'μ_d'] },
    { label: 'stop time (s)', columns: ['simulated', 'eq. 4'] },
    { label: 'stop distance (m)', columns: ['simulated', 'eq. 4', 'difference'] },
    { label: 'samples', columns: ['max |x_sim − x_eq4| (m)'] },
  ];
  byId('friction-table').replaceChildren(groupedTable(groups, rows));
}

function showRestitution(comparisons: readonly RestitutionComparison[]): void {
  // e_meas marked by whether the sphere kept its restitution or lost it.
  const rows = restitutionRows(comparisons, 'mm').map((row, i): (string | Cell)[] => {
    const marked: (string | Cell)[] = [...row];
    marked[3] = { text: row[3]!, className: comparisons[i]!.result.bounced ? 'kept' : 'lost' };
    return marked;
  });
  const groups: ColumnGroup[] = [
    { label: '', columns: ['v_i (m/s)', 'e'] },
    { label: 'ours', columns: ['v_f (m/s)', 'e_meas', 'ε_rel'] },
    { label: 'thesis Table 1', columns: ['v_f (m/s)', 'e_meas', 'ε_rel'] },
    { label: 'Bullet', columns: ['contact gap (mm)'] },
  ];
  byId('restitution-table').replaceChildren(groupedTable(groups, rows));
}

function showLossSpeeds(verification: RestitutionVerification, timeStep: number): void {
  const rows = verification.lossSpeeds.map(({ search: result, modelSpeed }) => [
    `${result.search.restitution}`,
    result.status === 'found' ? fixed(result.lossSpeed, 2) : result.status,
    modelSpeed.toFixed(2),
  ]);
  const threshold = verification.contactBreakingThreshold;
  byId('loss-speed').replaceChildren(
    element('p', `Below this speed the sphere loses e from every start position (bisection over v_i, Δt = ${timeStep} s):`),
    groupedTable([{ label: '', columns: ['e', 'loss speed (m/s)', 'B/((1+e)·Δt) (m/s)'] }], rows),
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
