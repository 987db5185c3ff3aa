import { describe, expect, it } from 'vitest';
import type { EvolutionRecord } from '../../src/core/evolution.ts';
import type { GaitDiagnostics, IndividualType } from '../../src/core/types.ts';
import { balanceFigure, compareFigure, fitnessFigure, pelvisFigure, type LineConfig } from '../../src/report/charts.ts';
import {
  bestRunPerType,
  classifyRun,
  runFileProblem,
  type ConfigRuns,
  type ReplaySummary,
  type RunEntry,
  type RunFile,
  type SummaryEntry,
} from '../../src/report/runs.ts';
import {
  bestSoFar,
  bestSoFarSeries,
  firstWalkingGait,
  medianByIndex,
  medianStepSeries,
  stepValueAt,
  thin,
  whenFinalBestFound,
} from '../../src/report/series.ts';
import {
  compareTables,
  configTable,
  hasSeedSpread,
  replayLookup,
  runKey,
  seedSpreadTable,
  thesisRankingTest,
} from '../../src/report/tables.ts';

const MODULES = { H: 1, V: 1, D: 1, S: 1, PA: 1 };

function history(bests: number[], perGeneration = 10, secondsPerGeneration = 2): EvolutionRecord[] {
  return bests.map((best, generation) => ({
    generation,
    evaluations: (generation + 1) * perGeneration,
    best,
    mean: best / 2,
    bestModules: MODULES,
    elapsed: (generation + 1) * secondsPerGeneration,
  }));
}

function runFile(
  type: IndividualType,
  seed: number,
  bests: number[],
  optimizer: 'ga' | 'cmaes' = 'cmaes',
  perGeneration = 10,
): RunFile {
  const h = history(bests, perGeneration);
  return {
    version: 1,
    settings: {
      type,
      seed,
      optimizer,
      optimizerSettings: {},
      simulation: {
        dt: 1 / 120,
        seconds: 10,
        solverIterations: 10,
        torqueMode: 'segment',
        phaseMode: 'seed',
        knee: 'anatomical',
        stopAtFall: true,
        gaitReward: true,
        limits: 'motor',
        pelvis: 'locked',
        contact: 'height',
        actuation: 'force',
        pelvisPd: 'explicit',
        jointPd: 'activated',
        pushes: [],
        slope: 0,
        targetSpeed: 0.7,
        slipWeight: 1,
        alternationWeight: 0,
        trials: [],
        trialScore: 'mean',
        contactForces: 'bullet',
        effortWeight: 0,
        smoothnessWeight: 0,
        limitWeight: 0,
      },
      workers: 2,
    },
    history: h,
    best: { type, genes: [], fitness: Math.max(...bests), modules: MODULES, diagnostics: {} as never },
    state: { evaluations: h.at(-1)!.evaluations },
  };
}

const H0 = 0.888;
const WALKING: GaitDiagnostics = {
  distance: 5,
  meanSpeed: 0.5,
  steps: 12,
  leftTouchdowns: 6,
  rightTouchdowns: 6,
  alternatingSteps: 11,
  airborneFootFraction: 0.5,
  flightFraction: 0,
  stanceSlip: 1,
  strides: 5,
  stridesWithDoubleSupport: 5,
  stridesWithFlight: 0,
  longestFlight: 0,
  fallTime: null,
  minPelvisHeight: 0.8,
  duration: 10,
  samples: 1200,
  nonFinite: false,
};
const FALLEN: GaitDiagnostics = { ...WALKING, fallTime: 2 };

const REPLAY: ReplaySummary = {
  seconds: 30,
  fitness: 0.5,
  distance: 20,
  steps: 50,
  alternatingSteps: 49,
  fallTime: null,
  minPelvisHeight: 0.8,
  stanceSlip: 3,
  strides: 24,
  stridesWithDoubleSupport: 24,
  stridesWithFlight: 0,
  gait: 'walking',
};

function summaryOf(run: RunFile, replay: ReplaySummary = REPLAY): SummaryEntry {
  return {
    type: run.settings.type,
    seed: run.settings.seed,
    fitness: run.best!.fitness,
    evaluations: run.state.evaluations,
    generations: run.history.length,
    wallSeconds: run.history.at(-1)!.elapsed!,
    workers: 2,
    replay,
  };
}

describe('series', () => {
  it('keeps the best so far (CMA-ES generation bests can drop)', () => {
    expect(bestSoFar(history([0.1, 0.3, 0.2, 0.4, 0.35]))).toEqual([0.1, 0.3, 0.3, 0.4, 0.4]);
    expect(bestSoFarSeries(history([0.1, 0.3, 0.2]), 'evaluations')).toEqual([
      { x: 10, y: 0.1 },
      { x: 20, y: 0.3 },
      { x: 30, y: 0.3 },
    ]);
  });

  it('takes step values', () => {
    const steps = [
      { x: 0, y: 1 },
      { x: 10, y: 2 },
      { x: 20, y: 3 },
    ];
    expect(stepValueAt(steps, -1)).toBeUndefined();
    expect(stepValueAt(steps, 0)).toBe(1);
    expect(stepValueAt(steps, 15)).toBe(2);
    expect(stepValueAt(steps, 99)).toBe(3);
  });

  it('draws the median over seeds only where every seed has data', () => {
    const a = [
      { x: 0, y: 0.1 },
      { x: 10, y: 0.5 },
      { x: 20, y: 0.6 },
    ];
    const b = [
      { x: 5, y: 0.2 },
      { x: 15, y: 0.3 },
    ];
    const c = [
      { x: 0, y: 0.0 },
      { x: 12, y: 0.9 },
      { x: 30, y: 1 },
    ];
    // x from 5 (the latest start) to 15 (the earliest end).
    expect(medianStepSeries([a, b, c])).toEqual([
      { x: 5, y: 0.1 },
      { x: 10, y: 0.2 },
      { x: 12, y: 0.5 },
      { x: 15, y: 0.5 },
    ]);
    expect(medianByIndex([a, c])).toEqual([
      { x: 0, y: 0.05 },
      { x: 10, y: 0.7 },
      { x: 20, y: 0.8 },
    ]);
  });

  it('finds when the final best was found', () => {
    expect(whenFinalBestFound(history([0.1, 0.4, 0.2, 0.4]))).toEqual({ generation: 1, evaluations: 20, elapsed: 4 });
    expect(whenFinalBestFound([])).toBeNull();
  });

  it('finds the first generation whose best walks, when the history records it', () => {
    const h = history([0.1, 0.2, 0.3]);
    expect(firstWalkingGait(h, H0)).toEqual({ known: false, at: null });
    h.forEach((r, i) => (r.bestDiagnostics = i === 0 ? FALLEN : WALKING));
    expect(firstWalkingGait(h, H0)).toEqual({ known: true, at: { generation: 1, evaluations: 20, elapsed: 4 } });
    h.forEach((r) => (r.bestDiagnostics = FALLEN));
    expect(firstWalkingGait(h, H0)).toEqual({ known: true, at: null });
    // Recorded before the strides' figures: a walk is not told from a run.
    const { strides: _, ...beforeStrides } = WALKING;
    h.forEach((r) => (r.bestDiagnostics = beforeStrides));
    expect(firstWalkingGait(h, H0)).toEqual({ known: false, at: null });
  });

  it('thins long lines, keeping the last point', () => {
    const points = Array.from({ length: 10 }, (_, i) => i);
    expect(thin(points, 20)).toEqual(points);
    expect(thin(points, 4)).toEqual([0, 3, 6, 9]);
    expect(thin(points, 3)).toEqual([0, 4, 8, 9]);
  });
});

describe('run status', () => {
  it('tells complete, partial and missing runs apart', () => {
    const full = runFile(6, 1, Array(24).fill(0.5));
    expect(classifyRun('walk', 6, 1, full, 240, undefined).status).toBe('complete');
    const part = runFile(6, 2, [0.1, 0.2]);
    expect(classifyRun('walk', 6, 2, part, 240, undefined)).toMatchObject({ status: 'partial', note: '20 of 240 evaluations' });
    // A run listed in summary.json with the same evaluations is complete (a smaller --evaluations).
    const listed = classifyRun('walk', 6, 2, part, 240, summaryOf(part));
    expect(listed).toMatchObject({ status: 'complete', note: "a smaller budget (20 of the config's 240 evaluations)" });
    expect(listed.summary?.replay.gait).toBe('walking');
    // A stale summary entry (another evaluation count) is not used.
    const stale = classifyRun('walk', 6, 2, part, 240, { ...summaryOf(part), evaluations: 10 });
    expect(stale.status).toBe('partial');
    expect(stale.summary).toBeUndefined();
    expect(classifyRun('walk', 6, 3, undefined, 240, undefined).status).toBe('missing');
    expect(runFileProblem({ version: 2 })).toMatch(/version/);
    expect(runFileProblem(full)).toBeNull();
  });

  it('picks the best complete run of each type', () => {
    const entries: RunEntry[] = [
      classifyRun('c', 1, 1, runFile(1, 1, [0.2, 0.3]), 20, undefined),
      classifyRun('c', 1, 2, runFile(1, 2, [0.2, 0.5]), 20, undefined),
      classifyRun('c', 2, 1, runFile(2, 1, [0.9]), 20, undefined), // partial
    ];
    const config: ConfigRuns = { config: 'c', description: '', optimizer: 'cmaes', budget: 20, runs: entries, hasSummary: false };
    expect(bestRunPerType(config).map((e) => [e.type, e.seed])).toEqual([[1, 2]]);
    expect(bestRunPerType(config, true).map((e) => [e.type, e.seed])).toEqual([
      [1, 2],
      [2, 1],
    ]);
  });
});

describe('charts', () => {
  const complete = (type: IndividualType, seed: number, bests: number[]) =>
    classifyRun('c', type, seed, runFile(type, seed, bests), 0, undefined);

  it('draws best (solid) and mean (dashed) per type for one seed per type', () => {
    const figure = fitnessFigure('thesis', 'd.', [complete(1, 1, [0.1, 0.2]), complete(3, 1, [0.3, 0.1])]);
    const datasets = figure.panels[0]!.data.datasets;
    expect(datasets.map((d) => d.label)).toEqual(['type 1 best', 'type 1 mean', 'type 3 best', 'type 3 mean']);
    expect(datasets[0]!.borderDash).toBeUndefined();
    expect(datasets[1]!.borderDash).toEqual([6, 4]);
    expect(datasets[2]!.data.map((p) => p.y)).toEqual([0.3, 0.3]);
    expect(figure.file).toBe('fitness-thesis.png');
    // Plain data: what render.ts hands to the page survives JSON.
    expect(JSON.parse(JSON.stringify(figure))).toEqual(figure);
  });

  it('uses a colour per seed for one type, and medians for several types and seeds', () => {
    const seeds = fitnessFigure('walk', 'd.', [complete(6, 1, [0.1]), complete(6, 2, [0.2])]);
    expect(seeds.panels[0]!.data.datasets.map((d) => d.label)).toEqual([
      'seed 1 best',
      'seed 1 mean',
      'seed 2 best',
      'seed 2 mean',
    ]);
    const medians = fitnessFigure('compare-ga', 'd.', [
      complete(1, 1, [0.1, 0.2]),
      complete(1, 2, [0.3, 0.3]),
      complete(2, 1, [0.5]),
      complete(2, 2, [0.7]),
    ]);
    const datasets = medians.panels[0]!.data.datasets;
    expect(datasets.map((d) => d.label)).toEqual(['type 1 best', 'type 1 mean', 'type 2 best', 'type 2 mean']);
    expect(datasets[0]!.data.map((p) => p.y)).toEqual([0.2, 0.25]);
  });

  it('compares the optimisers per type, seeds thin and the median thick', () => {
    const ga = [complete(1, 1, [0.1, 0.2]), complete(1, 2, [0.2, 0.2])];
    const cmaes = [complete(1, 1, [0.3])];
    const figure = compareFigure('evaluations', { ga, cmaes }, { ga: 'GA', cmaes: 'CMA-ES' });
    expect(figure.file).toBe('compare-evaluations.png');
    expect(figure.panels).toHaveLength(1);
    const widths = figure.panels[0]!.data.datasets.map((d) => d.borderWidth);
    expect(widths).toEqual([1, 1, 2.75, 1]); // GA seeds, GA median, CMA-ES's single seed
    expect(figure.legend?.map((l) => l.label)).toEqual(['GA, each seed', 'GA, median over seeds', 'CMA-ES, each seed']);
    expect(compareFigure('elapsed', { ga, cmaes }, { ga: 'GA', cmaes: 'CMA-ES' }).file).toBe('compare-walltime.png');
    // With the gait recorded per generation, a dot where a seed's best first walks.
    ga[1]!.run!.history.forEach((h, i) => (h.bestDiagnostics = i === 0 ? FALLEN : WALKING));
    const marked = compareFigure('evaluations', { ga, cmaes }, { ga: 'GA', cmaes: 'CMA-ES' }, H0);
    const dots = marked.panels[0]!.data.datasets.filter((d) => d.showLine === false);
    expect(dots.map((d) => d.data)).toEqual([[{ x: 20, y: 0.2 }]]);
    expect(marked.legend?.at(-1)?.dot).toBe(true);
  });

  it("plots a balancing walker's pitch with the ±0.5 rad bars, and its speed and pitch around a push", () => {
    const entry = complete(7, 1, [0.4]);
    const t = Array.from({ length: 3001 }, (_, i) => i / 100);
    const replay = {
      entry,
      t,
      speed: t.map(() => 0.9),
      height: t.map(() => 0.9),
      pitch: t.map((x) => 0.1 * Math.sin(x)),
      startHeight: 0.9,
      fallHeight: 0.45,
      gait: 'walking',
      distance: 27,
      fallTime: null,
    };
    const pushed = [0, 150, -150].map((force) => ({
      force,
      time: 10,
      duration: 0.2,
      t,
      speed: t.map((x) => (force !== 0 && x > 10 ? 0.9 + force / 1000 : 0.9)),
      pitch: replay.pitch,
      fallTime: force < 0 ? 14.5 : null,
    }));
    const figure = balanceFigure('walk-robust', replay, pushed);
    expect(figure.file).toBe('balance-walk-robust.png');
    expect(figure.panels).toHaveLength(3);
    const [pitch, speed] = figure.panels as [LineConfig, LineConfig];
    const bars = pitch.data.datasets.slice(1).map((d) => d.data.map((p) => p.y));
    expect(bars).toEqual([
      [0.5, 0.5],
      [-0.5, -0.5],
    ]);
    expect(speed.data.datasets.map((d) => d.label)).toEqual([
      'not pushed',
      '150 N forward at 10 s for 0.2 s (walks on)',
      '150 N back at 10 s for 0.2 s (falls at 14.5 s)',
    ]);
    // Around the push only: from 2 s before it to 6 s after.
    const xs = speed.data.datasets[0]!.data.map((p) => p.x);
    expect(Math.min(...xs)).toBe(8);
    expect(Math.max(...xs)).toBe(16);
  });

  it('plots pelvis speed and height with the reference lines', () => {
    const entry = complete(3, 1, [0.4]);
    const figure = pelvisFigure(
      'thesis',
      [
        {
          entry,
          t: [0, 1],
          speed: [0.5, 0.6],
          height: [0.9, 0.8],
          pitch: [0, 0.1],
          startHeight: 0.9,
          fallHeight: 0.45,
          gait: 'fallen',
          distance: 1,
          fallTime: 0.5,
        },
      ],
      0.7,
    );
    const [speed, height] = figure.panels;
    expect(speed!.data.datasets[0]!.data).toEqual([
      { x: 0, y: 0.5 },
      { x: 1, y: 0.6 },
    ]);
    expect(speed!.data.datasets.at(-1)!.data.map((p) => p.y)).toEqual([0.7, 0.7]);
    expect(height!.data.datasets.map((d) => d.label)).toEqual(['', 'start height h0 = 0.900 m', 'fall threshold 0.450 m']);
  });
});

describe('tables', () => {
  it('writes a row per run, replays from summary.json or the report (†)', () => {
    const a = runFile(6, 1, Array(24).fill(0.5));
    const b = runFile(6, 2, Array(24).fill(0.6));
    const runs = [
      classifyRun('walk', 6, 1, a, 240, summaryOf(a)),
      classifyRun('walk', 6, 2, b, 240, undefined),
      classifyRun('walk', 6, 3, undefined, 240, undefined),
    ];
    const config: ConfigRuns = { config: 'walk', description: '', optimizer: 'cmaes', budget: 240, runs, hasSummary: true };
    const own = new Map([[runKey(runs[1]!), { ...REPLAY, gait: 'sliding' as const }]]);
    const table = configTable(config, replayLookup(own));
    const lines = table.split('\n');
    expect(lines[2]).toContain('| 6 | 1 | complete | 0.5000 | 240 | 24 | 48 s | 2 |');
    expect(lines[2]).toMatch(/\| walking \|$/);
    expect(lines[3]).toMatch(/\| sliding† \|$/);
    expect(table).toContain('Not started: type 6 seed 3.');
  });

  it("marks a gait that summary.json classified before the strides, and prefers the report's own replay then", () => {
    const a = runFile(6, 1, Array(24).fill(0.5));
    const b = runFile(6, 2, Array(24).fill(0.6));
    const { strides: _, stridesWithDoubleSupport: __, stridesWithFlight: ___, ...oldReplay } = REPLAY;
    const runs = [
      classifyRun('walk', 6, 1, a, 240, summaryOf(a, oldReplay)),
      classifyRun('walk', 6, 2, b, 240, summaryOf(b, oldReplay)),
    ];
    const config: ConfigRuns = { config: 'walk', description: '', optimizer: 'cmaes', budget: 240, runs, hasSummary: true };
    const own = new Map([[runKey(runs[1]!), { ...REPLAY, gait: 'running' as const }]]);
    const lines = configTable(config, replayLookup(own)).split('\n');
    expect(lines[2]).toMatch(/\| walking‡ \|$/);
    expect(lines[3]).toMatch(/\| running† \|$/);
  });

  it('spreads the best F over seeds per type, and tests types 1–3 above 4–5 by rank', () => {
    // Final best F per type × seed (each run's history ends at it); one partial run, not counted.
    const finals: Record<number, number[]> = {
      1: [0.24, 0.2, 0.23],
      2: [0.3, 0.26, 0.28],
      3: [0.25, 0.31, 0.27],
      4: [0.21, 0.19, 0.22],
      5: [0.1, 0.15],
    };
    const runs = Object.entries(finals).flatMap(([type, fs]) =>
      fs.map((f, i) => {
        const run = runFile(Number(type) as IndividualType, i + 1, [f / 2, f]);
        return classifyRun('thesis-3-seeds', Number(type) as IndividualType, i + 1, run, 20, undefined);
      }),
    );
    const partial = runFile(5, 3, [0.9]);
    runs.push(classifyRun('thesis-3-seeds', 5, 3, partial, 20, undefined));
    const config: ConfigRuns = {
      config: 'thesis-3-seeds',
      description: '',
      optimizer: 'ga',
      budget: 20,
      runs,
      hasSummary: false,
    };
    expect(hasSeedSpread(config)).toBe(true);
    const lines = seedSpreadTable(config).split('\n');
    expect(lines).toHaveLength(2 + 5);
    // mean 0.2233, sd of (0.24, 0.2, 0.23) = 0.0208; last generation mean F = best / 2.
    expect(lines[2]).toBe('| 1 | 3 | 0.240 · 0.200 · 0.230 | 0.223 ± 0.021 | 0.200–0.240 | 0.1117 |');
    expect(lines[6]).toBe('| 5 | 2 | 0.100 · 0.150 | 0.125 ± 0.035 | 0.100–0.150 | 0.0625 |');
    const test = thesisRankingTest(config)!;
    // 1–3's nine values against 4–5's five (no ties): U counted pair by pair.
    const higher = [...finals[1]!, ...finals[2]!, ...finals[3]!];
    const lower = [...finals[4]!, ...finals[5]!];
    const u = higher.reduce((s, a) => s + lower.filter((b) => a > b).length, 0);
    expect(test).toContain(`Mann–Whitney U = ${u} of 45 pairs`);
    expect(test).toMatch(/one-sided exact p = 0\.00\d+/);
    // Type 5's two runs are the lowest of the 14: ranks 1 and 2.
    expect(test).toContain('type 5 1.5');
    // A config with one seed per type has no spread, and no test without both groups.
    const single: ConfigRuns = { ...config, runs: runs.filter((r) => r.seed === 1 && r.type <= 3) };
    expect(hasSeedSpread(single)).toBe(false);
    expect(thesisRankingTest(single)).toBeNull();
  });

  it('tells whether the best walker of each compare run walks', () => {
    const g = runFile(1, 1, [0.1, 0.3, 0.3], 'ga');
    const c = runFile(1, 1, [0.2, 0.5, 0.4], 'cmaes');
    const config = (name: string, run: RunFile, replay: ReplaySummary): ConfigRuns => ({
      config: name,
      description: '',
      optimizer: run.settings.optimizer,
      budget: 30,
      runs: [classifyRun(name, 1, 1, run, 30, summaryOf(run, replay))],
      hasSummary: true,
    });
    // The CMA-ES run records its best's gait per generation: it first walks at generation 2.
    c.history.forEach((h, i) => (h.bestDiagnostics = i < 2 ? FALLEN : WALKING));
    const text = compareTables(
      config('compare-ga', g, { ...REPLAY, gait: 'fallen' }),
      config('compare-cmaes', c, REPLAY),
      replayLookup(new Map()),
      { ga: H0, cmaes: H0 },
    );
    expect(text).toContain('| 1 | GA | 1 | ? | – | – | 0 of 1 | 0.3000 | 6 s |');
    expect(text).toContain('| 1 | CMA-ES | 1 | 1 of 1 | 30 | 6 s | 1 of 1 | 0.5000 | 6 s |');
    expect(text).toContain('| 1 | GA | 1 | 0.3000 | ? | ? | fallen | no | 20 | 4 s | 6 s | 2 |');
    expect(text).toContain('| 1 | CMA-ES | 1 | 0.5000 | 30 | 6 s | walking | yes | 20 | 4 s | 6 s | 2 |');
  });
});
