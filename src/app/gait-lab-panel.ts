// The gait lab for the walker on screen (docs/page.md): opened, it replays the walker 30 s with
// Bullet's contact points recorded, as `npm run gait` does, and shows what a biomechanist reads from
// the trace — its timing, contacts, torques and effort beside a person's, and its hip, knee and
// ankle over the gait cycle against the published curves (mean ± SD). Measured only while open,
// the latest walker only: it costs one 30 s simulation in a worker.
import { Chart, Filler, Legend, LinearScale, LineController, LineElement, PointElement, Tooltip } from 'chart.js';
import { CYCLE_POINTS, gaitLab, gaitLabInput, type CycleCurve, type GaitLabReport } from '../core/gait-lab.ts';
import { REFERENCE_CURVES, REFERENCE_SOURCE, referenceCorrelations, type ReferenceCurve } from '../core/gait-reference.ts';
import { bodyOf, INDIVIDUAL_TYPE_TABLE } from '../core/individual-types.ts';
import type { Walk } from '../core/walk-files.ts';
import { REPLAY_SECONDS } from '../physics/replay.ts';
import type { SimulationResult } from '../physics/simulate.ts';
import { byId, element } from './controls.ts';
import { encodeShareLink } from './share.ts';

Chart.register(LineController, LineElement, PointElement, LinearScale, Legend, Tooltip, Filler);

/** The start of the replay left out of the figures, s (the CLI's default --skip). */
const SKIP_SECONDS = 3;

export interface GaitLabParts {
  /** A simulation in a worker, with the trace. */
  simulate(walk: Walk): Promise<SimulationResult>;
  /** The walker on screen, or null while there is none. */
  onScreen(): Walk | null;
}

type Point = { x: number; y: number };
const JOINTS = ['hip', 'knee', 'ankle'] as const;
type JointName = (typeof JOINTS)[number];
const JOINT_WORDS: Record<JointName, string> = {
  hip: 'Hip flexion (+) and extension (−)',
  knee: 'Knee flexion',
  ankle: 'Ankle dorsiflexion (+, toe up) and plantarflexion (−)',
};

const percent = (k: number) => (100 * k) / (CYCLE_POINTS - 1);
const curvePoints = (curve: readonly number[]): Point[] => curve.map((y, k) => ({ x: percent(k), y }));

/** One row of the figures: what it is, the walker's value, a person's, and whether it is within. */
interface Figure {
  name: string;
  value: string;
  person: string;
  within: boolean | null;
}

function figures(r: GaitLabReport, fallTime: number | null): Figure[] {
  const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
  const n = (x: number | null, digits = 2) => (x === null || !Number.isFinite(x) ? '—' : x.toFixed(digits));
  const correlations = referenceCorrelations(r.curves);
  const rOf = (joint: JointName) => correlations[joint];
  return [
    {
      name: 'falls',
      value: fallTime === null ? 'no' : `at ${fallTime.toFixed(1)} s`,
      person: 'no',
      within: fallTime === null,
    },
    { name: 'speed', value: `${n(r.speed)} m/s`, person: '≈ 1.0–1.4 m/s', within: null },
    {
      name: 'duty factor',
      value: n(r.dutyFactor, 3),
      person: '≈ 0.6',
      within: r.dutyFactor >= 0.55 && r.dutyFactor <= 0.65,
    },
    {
      name: 'double support',
      value: `${pct(r.doubleSupport)}, in ${r.stridesWithDoubleSupport} of ${r.strides} strides`,
      person: '≈ 20 %, every stride',
      within: r.doubleSupport >= 0.1 && r.doubleSupport <= 0.3 && r.stridesWithDoubleSupport === r.strides,
    },
    {
      name: 'both feet off',
      value: `${pct(r.flight)}, in ${r.stridesWithFlight} strides (longest ${(1000 * r.longestFlight).toFixed(0)} ms)`,
      person: 'never',
      within: r.stridesWithFlight === 0,
    },
    {
      name: 'first contact on the heel',
      value: r.heelFirst === null ? '— (no ankle)' : pct(r.heelFirst),
      person: 'every step',
      within: r.heelFirst === null ? null : r.heelFirst >= 0.8,
    },
    {
      name: 'centre of pressure rolls',
      value: `${n(100 * r.copTravel, 1)} cm a stance`,
      person: '≈ 20 cm',
      within: r.copTravel >= 0.1,
    },
    {
      name: 'step length · cadence',
      value: `${n(r.stepLengthLegs)} leg lengths · ${n(r.cadence)} steps/s`,
      person: '≈ 0.7 · 1.7–1.9',
      within: r.stepLengthLegs >= 0.65 && r.cadence >= 1.6 && r.cadence <= 2.1,
    },
    {
      name: 'stance knee · swing knee peak',
      value: `${n(r.midStanceKnee, 1)}° · ${n(r.swingKneePeak, 1)}°`,
      person: '0–20° · ≈ 60°',
      within: r.midStanceKnee <= 25 && r.swingKneePeak >= 45 && r.swingKneePeak <= 75,
    },
    {
      name: 'torque change a step (RMS)',
      value: `${n(r.torqueChangeRms, 1)} N·m`,
      person: 'smooth',
      within: r.torqueChangeRms <= 5,
    },
    {
      name: 'time at a torque cap · on a joint limit',
      value: `${pct(r.timeAtTorqueCap)} · ${pct(r.timeAtJointLimit)}`,
      person: 'rarely',
      within: r.timeAtTorqueCap <= 0.05 && r.timeAtJointLimit <= 0.05,
    },
    {
      name: 'cost of transport',
      value: n(r.costOfTransport, 3),
      person: '≈ 0.05–0.1 (mechanical)',
      within: r.costOfTransport <= 0.2,
    },
    {
      name: 'r with the published hip · knee · ankle',
      value: JOINTS.map((j) => n(rOf(j))).join(' · '),
      person: '1',
      within: (rOf('hip') ?? 0) >= 0.9 && (rOf('knee') ?? 0) >= 0.9,
    },
  ];
}

/** The reference band (mean ± SD) and mean, and the walker's curve, for one joint. */
function jointChart(canvas: HTMLCanvasElement, joint: JointName, reference: ReferenceCurve): Chart<'line', Point[]> {
  const band = (sign: number) => reference.mean.map((m, k) => ({ x: percent(k), y: m + sign * reference.sd[k]! }));
  const grey = 'rgba(120, 120, 120, 0.25)';
  return new Chart(canvas, {
    type: 'line',
    data: {
      datasets: [
        { label: 'people ± SD', data: band(1), borderWidth: 0, pointRadius: 0, backgroundColor: grey, fill: '+1' },
        { label: '', data: band(-1), borderWidth: 0, pointRadius: 0, backgroundColor: grey, fill: false },
        {
          label: 'people',
          data: curvePoints(reference.mean),
          borderColor: '#777',
          borderWidth: 1.5,
          pointRadius: 0,
          borderDash: [4, 3],
        },
        { label: 'this walker', data: [], borderColor: '#2f6db5', borderWidth: 2, pointRadius: 0 },
      ],
    },
    options: {
      parsing: false,
      responsive: true,
      maintainAspectRatio: false,
      animation: false,
      plugins: {
        legend: { labels: { boxWidth: 10, boxHeight: 2, filter: (item) => item.text !== '' } },
        tooltip: { enabled: false },
      },
      scales: {
        x: {
          type: 'linear',
          min: 0,
          max: 100,
          title: { display: true, text: '% of the gait cycle (heel strike to heel strike)' },
        },
        y: { type: 'linear', title: { display: true, text: `${joint}, degrees` } },
      },
    },
  });
}

export class GaitLabPanel {
  private readonly charts: Record<JointName, Chart<'line', Point[]>>;
  /** The link of the walker measured last (or being measured), so that it is measured once. */
  private measured: string | null = null;
  private running = false;

  constructor(private readonly parts: GaitLabParts) {
    this.charts = {
      hip: jointChart(byId<HTMLCanvasElement>('gait-lab-hip'), 'hip', REFERENCE_CURVES.hip),
      knee: jointChart(byId<HTMLCanvasElement>('gait-lab-knee'), 'knee', REFERENCE_CURVES.knee),
      ankle: jointChart(byId<HTMLCanvasElement>('gait-lab-ankle'), 'ankle', REFERENCE_CURVES.ankle),
    };
    for (const joint of JOINTS)
      byId(`gait-lab-${joint}`).setAttribute('aria-label', `Chart: ${JOINT_WORDS[joint]} over the gait cycle`);
    byId('gait-lab-source').textContent = `People: ${REFERENCE_SOURCE}.`;
    byId<HTMLDetailsElement>('gait-lab').addEventListener('toggle', () => this.walkerShown());
  }

  /** The walker on screen changed (or the panel opened): measure it if the panel is open. */
  walkerShown(): void {
    if (!byId<HTMLDetailsElement>('gait-lab').open) return;
    void this.measureLatest();
  }

  private async measureLatest(): Promise<void> {
    if (this.running) return;
    this.running = true;
    try {
      for (let walk = this.parts.onScreen(); walk !== null; walk = this.parts.onScreen()) {
        const link = encodeShareLink(walk);
        if (link === this.measured) break;
        this.measured = link;
        await this.measure(walk, link);
      }
    } finally {
      this.running = false;
    }
  }

  private async measure(walk: Walk, link: string): Promise<void> {
    const panel = byId('gait-lab');
    const status = byId('gait-lab-status');
    panel.dataset.state = 'measuring';
    status.textContent = `Replaying the walker ${REPLAY_SECONDS} s with its contacts recorded…`;
    try {
      const result = await this.parts.simulate(walk);
      if (this.parts.onScreen() === null || encodeShareLink(this.parts.onScreen()!) !== link) return;
      const body = bodyOf(walk.type, result.settings);
      const trace = result.trace ?? [];
      const report = gaitLab({ ...gaitLabInput(body, trace, INDIVIDUAL_TYPE_TABLE[walk.type].torqueCaps), from: SKIP_SECONDS });
      this.show(report, result.diagnostics.fallTime);
      status.textContent =
        report.strides > 0
          ? `Read from ${SKIP_SECONDS} s to ${report.to.toFixed(0)} s of a ${REPLAY_SECONDS} s replay: ${report.strides} strides.`
          : `No whole stride from ${SKIP_SECONDS} s on in the ${REPLAY_SECONDS} s replay: nothing to read over the gait cycle.`;
      panel.dataset.state = 'measured';
      panel.dataset.strides = String(report.strides);
      panel.dataset.link = link;
    } catch (error) {
      this.measured = null;
      panel.dataset.state = 'failed';
      status.textContent = `Could not replay the walker for the gait lab: ${error instanceof Error ? error.message : String(error)}.`;
    }
  }

  private show(report: GaitLabReport, fallTime: number | null): void {
    const rows = figures(report, fallTime).map((f) => {
      const mark = f.within === null ? '' : f.within ? '✓' : '✗';
      const row = element('tr', { class: f.within === false ? 'outside' : '' });
      row.append(
        element('th', { scope: 'row' }, f.name),
        element('td', {}, f.value),
        element('td', {}, f.person),
        element('td', {}, mark),
      );
      return row;
    });
    byId('gait-lab-figures').replaceChildren(...rows);
    for (const joint of JOINTS) {
      const curve: CycleCurve | null = report.curves[joint];
      const chart = this.charts[joint];
      chart.data.datasets[3]!.data = curve ? curvePoints(curve) : [];
      chart.update();
      chart.canvas.dataset.points = String(curve?.length ?? 0);
    }
  }
}
