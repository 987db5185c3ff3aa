// The page's chart.js charts: the run's fitness history (thesis Fig. 15; for a CMA-ES run also its
// step size σ) and the modules of its best;
// for the walker on screen, pelvis speed and height (Figs. 16–17) and the actuator torques
// (Figs. 9–12); and the five types compared. Charting only: main.ts hands in plain data.
import {
  Chart,
  Legend,
  LinearScale,
  LineController,
  LogarithmicScale,
  LineElement,
  PointElement,
  Tooltip,
  type ChartConfiguration,
  type ChartDataset,
} from 'chart.js';
import type { EvolutionRecord } from '../core/evolution.ts';
import type { IndividualType, TraceSample } from '../core/types.ts';
import { typeInfo } from '../core/genome.ts';

Chart.register(LineController, LineElement, PointElement, LinearScale, LogarithmicScale, Legend, Tooltip);
Chart.defaults.font.size = 11;
Chart.defaults.animation = false;

type Point = { x: number; y: number };

/** What the walker charts read of a trace sample (the live walker keeps only this). */
export type ChartSample = Pick<TraceSample, 't' | 'pelvis' | 'pelvisVelocity' | 'torques'>;
type LineChart = Chart<'line', Point[]>;

const MODULE_COLOURS = { H: '#1f6fb2', V: '#d9730d', D: '#2e8540', S: '#8e44ad', PA: '#b3261e' } as const;
/** Each torque channel's colour: left blue, right orange, lighter down the leg (a body with ankles has the last two). */
const TORQUE_COLOURS = {
  leftThigh: '#2f6db5',
  rightThigh: '#d0722a',
  leftShin: '#7fa8da',
  rightShin: '#ecb07a',
  leftFoot: '#b9cfe9',
  rightFoot: '#f4d3b5',
} as const;
type TorqueChannel = keyof typeof TORQUE_COLOURS;

function torqueLine(channel: TorqueChannel): ChartDataset<'line', Point[]> {
  const dash = channel.endsWith('Shin') ? { borderDash: [4, 3] } : channel.endsWith('Foot') ? { borderDash: [1, 2] } : {};
  return line(channel.replace(/([A-Z])/, ' $1').toLowerCase(), TORQUE_COLOURS[channel], dash);
}

/** Most points drawn per line: long traces are thinned (every n-th sample), which is plenty to read. */
const MAX_TRACE_POINTS = 600;

function line(label: string, colour: string, extra: Partial<ChartDataset<'line', Point[]>> = {}): ChartDataset<'line', Point[]> {
  return { label, data: [], borderColor: colour, backgroundColor: colour, borderWidth: 1.5, pointRadius: 0, ...extra };
}

function lineChart(
  canvas: HTMLCanvasElement,
  datasets: ChartDataset<'line', Point[]>[],
  x: string,
  y: string,
  extra: {
    yMin?: number;
    yMax?: number;
    y2?: string;
    /** Further axes, by id. */
    scales?: NonNullable<ChartConfiguration<'line', Point[]>['options']>['scales'];
  } = {},
): LineChart {
  const config: ChartConfiguration<'line', Point[]> = {
    type: 'line',
    data: { datasets },
    options: {
      parsing: false,
      normalized: true,
      responsive: true,
      maintainAspectRatio: false,
      interaction: { mode: 'nearest', axis: 'x', intersect: false },
      plugins: { legend: { labels: { boxWidth: 10, boxHeight: 2 } } },
      scales: {
        x: { type: 'linear', title: { display: true, text: x } },
        y: { type: 'linear', title: { display: true, text: y }, min: extra.yMin, max: extra.yMax },
        ...(extra.y2
          ? {
              y2: {
                type: 'linear' as const,
                position: 'right' as const,
                title: { display: true, text: extra.y2 },
                grid: { drawOnChartArea: false },
              },
            }
          : {}),
        ...extra.scales,
      },
    },
  };
  return new Chart(canvas, config);
}

/** Marks how many points a chart holds, for the page's tests (which cannot read a canvas's lines). */
function markPoints(chart: LineChart): void {
  const count = chart.data.datasets[0]?.data.length ?? 0;
  chart.canvas.dataset.points = String(count);
}

function thin(trace: readonly ChartSample[], value: (s: ChartSample) => number): Point[] {
  const every = Math.max(1, Math.ceil(trace.length / MAX_TRACE_POINTS));
  const points: Point[] = [];
  for (let i = 0; i < trace.length; i += every) points.push({ x: trace[i]!.t, y: value(trace[i]!) });
  return points;
}

export interface ChartCanvases {
  fitness: HTMLCanvasElement;
  modules: HTMLCanvasElement;
  motion: HTMLCanvasElement;
  torques: HTMLCanvasElement;
  comparison: HTMLCanvasElement;
}

export class PageCharts {
  private readonly fitness: LineChart;
  private readonly modules: LineChart;
  private readonly motion: LineChart;
  private readonly torques: LineChart;
  private readonly comparison: LineChart;
  /** The fitness chart's σ line: among its datasets only when the run has a step size. */
  private readonly sigma: ChartDataset<'line', Point[]>;

  constructor(canvases: ChartCanvases) {
    // A CMA-ES run's step size, on its own log axis at the right; GA runs have none, so neither.
    this.fitness = lineChart(canvases.fitness, [line('best F', '#1f6fb2'), line('mean F', '#d9730d')], 'generation', 'F', {
      yMin: 0,
      scales: {
        sigma: {
          type: 'logarithmic',
          position: 'right',
          display: false,
          title: { display: true, text: 'CMA-ES step size σ' },
          grid: { drawOnChartArea: false },
        },
      },
    });
    this.sigma = line('step size σ', '#5d6d7e', { yAxisID: 'sigma', borderDash: [5, 3] });
    this.modules = lineChart(
      canvases.modules,
      (Object.keys(MODULE_COLOURS) as (keyof typeof MODULE_COLOURS)[]).map((m) => line(m, MODULE_COLOURS[m])),
      'generation',
      'module of the best',
      { yMin: 0, yMax: 1 },
    );
    this.motion = lineChart(
      canvases.motion,
      [line('pelvis speed (m/s)', '#1f6fb2'), line('pelvis height (m)', '#2e8540', { yAxisID: 'y2' })],
      'time (s)',
      'speed along +Z (m/s)',
      { y2: 'height (m)' },
    );
    this.torques = lineChart(
      canvases.torques,
      (['leftThigh', 'rightThigh', 'leftShin', 'rightShin'] as const).map(torqueLine),
      'time (s)',
      'torque (N·m)',
    );
    this.comparison = lineChart(canvases.comparison, [], 'generation', 'best F', { yMin: 0 });
  }

  /** Best and mean F per generation (and a CMA-ES run's step size σ), and the best's modules. */
  showHistory(history: readonly EvolutionRecord[]): void {
    const [best, mean] = this.fitness.data.datasets as [ChartDataset<'line', Point[]>, ChartDataset<'line', Point[]>];
    best.data = history.map((r) => ({ x: r.generation, y: r.best }));
    mean.data = history.map((r) => ({ x: r.generation, y: r.mean }));
    this.sigma.data = history.flatMap((r) => (r.sigma !== undefined && r.sigma > 0 ? [{ x: r.generation, y: r.sigma }] : []));
    const withSigma = this.sigma.data.length > 0;
    this.fitness.data.datasets = withSigma ? [best, mean, this.sigma] : [best, mean];
    this.fitness.options.scales!.sigma!.display = withSigma;
    this.fitness.update('none');
    markPoints(this.fitness);
    this.fitness.canvas.dataset.sigmaPoints = String(this.sigma.data.length);
    const keys = Object.keys(MODULE_COLOURS) as (keyof typeof MODULE_COLOURS)[];
    keys.forEach((m, i) => {
      this.modules.data.datasets[i]!.data = history.map((r) => ({ x: r.generation, y: r.bestModules[m] }));
    });
    this.modules.update('none');
    markPoints(this.modules);
  }

  /** Pelvis speed and height, and the torques (each channel the body has), of the walker on screen over its replay. */
  showWalker(trace: readonly ChartSample[]): void {
    const [speed, height] = this.motion.data.datasets as ChartDataset<'line', Point[]>[];
    speed!.data = thin(trace, (s) => s.pelvisVelocity[2]);
    height!.data = thin(trace, (s) => s.pelvis[1]);
    this.motion.update('none');
    markPoints(this.motion);
    const first = trace[0]?.torques;
    const channels = (Object.keys(TORQUE_COLOURS) as TorqueChannel[]).filter((k) => !first || first[k] !== undefined);
    this.torques.data.datasets = channels.map((k) => ({ ...torqueLine(k), data: thin(trace, (s) => s.torques[k]!) }));
    this.torques.update('none');
    markPoints(this.torques);
  }

  /** The best-F curve of each type's stored run. */
  showComparison(runs: ReadonlyMap<IndividualType, { label: string; history: readonly EvolutionRecord[] }>): void {
    const types = [...runs.keys()].sort((a, b) => a - b);
    this.comparison.data.datasets = types.map((type) => {
      const run = runs.get(type)!;
      return line(run.label, typeInfo(type).colour, {
        data: bestSoFar(run.history),
      });
    });
    this.comparison.update('none');
    markPoints(this.comparison);
  }
}

/** The best F found up to each generation (a generation's best may fall below an earlier one's, e.g. CMA-ES). */
function bestSoFar(history: readonly EvolutionRecord[]): Point[] {
  let best = 0;
  return history.map((r) => {
    best = Math.max(best, r.best);
    return { x: r.generation, y: best };
  });
}
