// The population view: the generation the optimiser just tried, every individual at once in one
// lane, translucent, the generation's best opaque. The poses are the evaluations' own, recorded by
// the workers while they evaluate (workers/evaluator.ts), so nothing is simulated twice.
import type { EvolutionRun } from '../core/evolution.ts';
import { bodyOf } from '../core/individual-types.ts';
import type { SimulationSettings } from '../core/settings.ts';
import type { Evaluation } from '../core/types.ts';

import { Group, Vector3 } from 'three';
import { bodyGeometry, THESIS_GEOMETRY, type BodyGeometry } from './body-geometry.ts';
import { WalkerFigures, type FigureStyle } from './crowd-figures.ts';
import { crowdReach, type Reach, type ViewLayer } from './view3d.ts';

/** Recorded frames per second of each evaluation (chosen: smooth enough for ghosts, 1/4 of the
 *  physics steps at 1/120 s). */
const GHOST_FRAMES_PER_SECOND = 30;
/** Most translucent walkers drawn (CMA-ES restarts may grow λ to 1024; the best is always drawn). */
export const MAX_GHOSTS = 120;
const GHOST_OPACITY = 0.22;
const GHOST_PELVIS = 0x9aa3ad;
const BEST_PELVIS = 0x3b4250;
const GHOST_STYLE: FigureStyle = { opacity: GHOST_OPACITY, shadows: false, light: true };
const BEST_STYLE: FigureStyle = { opacity: 1, shadows: true };

interface Shown {
  poses: Float32Array[];
  /** Index of the generation's best (highest F) in `poses`. */
  best: number;
  /** The translucent ones, as indices into `poses`. */
  ghosts: number[];
  frameDt: number;
  duration: number;
}

/** What the evolution panel needs of the view (src/app/evolution-panel.ts). */
export interface PopulationSink {
  /** While the view is on: record poses every this many steps; null: do not record. */
  posesEvery(settings: SimulationSettings): number | null;
  /** A generation was evaluated: its genomes, evaluations and poses, in order. */
  show(run: EvolutionRun, genomes: readonly number[][], evaluations: readonly Evaluation[], poses: readonly Float32Array[]): void;
}

export class PopulationView implements ViewLayer, PopulationSink {
  readonly object = new Group();
  readonly sparing = true;
  private ghosts = new WalkerFigures(0, GHOST_STYLE);
  private best = new WalkerFigures(1, BEST_STYLE);
  /** Around each walker's root, what the camera frames (a body with a trunk reaches further). */
  reach: Reach = crowdReach([THESIS_GEOMETRY]);
  private shown: Shown | null = null;
  /** Walk time into the generation shown, s (runs on a second past its end). */
  private clock = 0;
  private readonly pelvises: Vector3[] = [];
  private on = false;
  /** The last generation drawn, by genome: the GA's elites carry over unevaluated (their F is
   *  known, and an evaluation is deterministic), so their poses are the ones recorded then. */
  private recorded = new Map<string, { poses: Float32Array; fitness: number }>();

  constructor(
    private readonly toggle: HTMLInputElement,
    private readonly status: HTMLElement,
    /** Carries the test hooks: data-ghosts, the walkers drawn. */
    private readonly host: HTMLElement,
  ) {
    this.best.setColours(0, BEST_PELVIS);
    this.object.add(this.ghosts.object, this.best.object);
    toggle.addEventListener('change', () => this.setOn(toggle.checked));
    this.describe();
  }

  get active(): boolean {
    return this.on && this.shown !== null;
  }

  get enabled(): boolean {
    return this.on;
  }

  setOn(on: boolean): void {
    this.on = on;
    this.toggle.checked = on;
    if (!on) {
      this.shown = null;
      this.recorded.clear();
      this.ghosts.count = 0;
      this.best.count = 0;
    }
    this.describe();
  }

  posesEvery(settings: SimulationSettings): number | null {
    return this.on ? Math.max(1, Math.round(1 / (GHOST_FRAMES_PER_SECOND * settings.dt))) : null;
  }

  show(
    run: EvolutionRun,
    genomes: readonly number[][],
    evaluations: readonly Evaluation[],
    poses: readonly Float32Array[],
  ): void {
    if (!this.on || poses.length === 0) return;
    // A generation is of one type, so of one body: the figures are that body's, drawn from its description.
    const body = bodyOf(run.settings.type, run.settings.simulation);
    if (body.name !== this.best.geometry.name) this.drawBody(bodyGeometry(body));
    const members = genomes.map((genes, i) => ({ key: genes.join(','), poses: poses[i]!, fitness: evaluations[i]!.fitness }));
    // The GA's elites: the rest of the generation, evaluated before.
    const carried = run.state.kind === 'ga' ? run.state.population.filter((m) => m.fitness !== null) : [];
    let missing = 0;
    for (const elite of carried) {
      const key = elite.genes.join(',');
      const before = this.recorded.get(key);
      if (before) members.push({ key, ...before });
      else missing++;
    }
    this.recorded = new Map(members.map((m) => [m.key, { poses: m.poses, fitness: m.fitness }]));
    let best = 0;
    members.forEach((m, i) => {
      if (m.fitness > members[best]!.fitness) best = i;
    });
    const ghosts = [...members.keys()].filter((i) => i !== best && members[i]!.poses.length > 0).slice(0, MAX_GHOSTS);
    if (ghosts.length > this.ghosts.capacity) {
      this.ghosts.dispose();
      this.ghosts = new WalkerFigures(
        Math.min(MAX_GHOSTS, Math.max(ghosts.length, 2 * this.ghosts.capacity)),
        GHOST_STYLE,
        this.best.geometry,
      );
      this.object.add(this.ghosts.object);
    }
    for (let i = 0; i < ghosts.length; i++) this.ghosts.setColours(i, GHOST_PELVIS);
    this.ghosts.count = ghosts.length;
    this.best.count = 1;
    const settings = run.settings.simulation;
    const frameDt = (this.posesEvery(settings) ?? 1) * settings.dt;
    const frames = Math.max(...members.map((m) => m.poses.length / this.best.frameFloats));
    this.shown = { poses: members.map((m) => m.poses), best, ghosts, frameDt, duration: (frames - 1) * frameDt };
    this.clock = 0;
    const generation = run.history.length + 1;
    const total = genomes.length + carried.length;
    const undrawn = total - 1 - ghosts.length;
    this.host.dataset.ghosts = String(ghosts.length + 1);
    this.host.dataset.populationGeneration = String(generation);
    const why = missing > 0 ? `, ${missing} elite${missing > 1 ? 's' : ''} evaluated before the view was on` : '';
    this.status.textContent = `Generation ${generation}: ${total} walkers${undrawn > 0 ? ` (${undrawn} not drawn${why})` : ''}, the best opaque (F ${members[best]!.fitness.toFixed(3)}).`;
  }

  get duration(): number {
    return this.shown?.duration ?? 0;
  }

  /** The generation's clock, s (past its end, it holds a moment before walking again). */
  get time(): number {
    return Math.min(this.clock, this.duration);
  }

  seek(seconds: number): void {
    this.clock = Math.max(0, Math.min(seconds, this.duration));
  }

  update(walkSeconds: number): readonly Vector3[] {
    const shown = this.shown!;
    this.clock += walkSeconds;
    // Hold the end a moment, then the generation walks again.
    if (this.clock > shown.duration + 1) this.clock = 0;
    const frame = Math.floor(this.time / shown.frameDt);
    const floats = this.best.frameFloats;
    const at = (poses: Float32Array) => Math.min(frame, poses.length / floats - 1) * floats;
    shown.ghosts.forEach((index, i) => {
      const poses = shown.poses[index]!;
      this.ghosts.place(i, poses, at(poses));
    });
    const best = shown.poses[shown.best]!;
    const bestAt = at(best);
    this.best.place(0, best, bestAt);
    this.ghosts.commit();
    this.best.commit();
    // Every walker drawn is framed: the ghosts' roots (pelvis or trunk) and the best's.
    const drawn = [...shown.ghosts, shown.best];
    while (this.pelvises.length < drawn.length) this.pelvises.push(new Vector3());
    this.pelvises.length = drawn.length;
    drawn.forEach((index, i) => {
      const poses = shown.poses[index]!;
      this.best.rootOf(poses, at(poses), this.pelvises[i]!);
    });
    return this.pelvises;
  }

  /** From now on the figures are of this body (the ghosts' and the best's meshes made anew). */
  private drawBody(geometry: BodyGeometry): void {
    const capacity = this.ghosts.capacity;
    this.ghosts.dispose();
    this.best.dispose();
    this.ghosts = new WalkerFigures(capacity, GHOST_STYLE, geometry);
    this.best = new WalkerFigures(1, BEST_STYLE, geometry);
    this.best.setColours(0, BEST_PELVIS);
    this.object.add(this.ghosts.object, this.best.object);
    this.reach = crowdReach([geometry]);
    this.recorded.clear();
  }

  private describe(): void {
    if (!this.on) {
      this.status.textContent = '';
      delete this.host.dataset.ghosts;
    } else if (!this.shown)
      this.status.textContent = 'The next generation the evolution evaluates is shown here, every walker at once.';
  }
}
