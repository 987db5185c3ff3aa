// The evolution panel: one run per individual type (kept in the page's storage), the form that sets
// a run up, Start/Pause, Reset, the history charts and the CSV. The loop drives the active run.
import { createRun, type EvolutionRun, type GenerationEvaluator } from '../core/evolution.ts';
import type { Evaluation, IndividualType } from '../core/types.ts';
import type { EvaluatorPool } from '../../workers/pool.ts';
import type { PageCharts } from './charts.ts';
import { byId, EvolutionForm } from './controls.ts';
import { EvolutionLoop, type LoopState } from './evolution-loop.ts';
import { historyCsv, type PresetSetup } from './files.ts';
import type { Notices } from './notices.ts';
import type { Walk } from './share.ts';
import type { StatusLine } from './status-line.ts';
import type { RunLocks } from './run-locks.ts';
import type { PageStorage } from './storage.ts';
import type { PopulationSink } from './population-view.ts';

/** Least time between two saves of a running evolution, ms. */
const SAVE_INTERVAL_MS = 1500;

export interface EvolutionPanelParts {
  pool: EvaluatorPool;
  storage: PageStorage;
  charts: PageCharts;
  notices: Notices;
  status: StatusLine;
  locks: RunLocks;
  download(name: string, type: string, text: string): void;
  /** The population view: while it is on, each generation is evaluated with its poses, for it. */
  population?: PopulationSink;
  /** Told each generation's wall time, s (fast-forward compares the rates with and without drawing). */
  generationTimed?(seconds: number): void;
}

export interface EvolutionPanelEvents {
  /** The active run found a better walker. */
  bestChanged(run: EvolutionRun): void;
  /** A run was started afresh: the walker on screen follows its best from now on. */
  started(): void;
  /** The active run was reset (deleted); it had `generations`. */
  reset(type: IndividualType, generations: number): void;
}

export class EvolutionPanel {
  readonly form = new EvolutionForm();
  private readonly loop: EvolutionLoop;
  private readonly storedRuns: Map<IndividualType, EvolutionRun>;
  private active: IndividualType = 3;
  private lastSaved = 0;
  /** The type whose run this tab is evolving (and holds the lock of), if any. */
  private evolving: IndividualType | null = null;

  constructor(
    private readonly parts: EvolutionPanelParts,
    private readonly events: EvolutionPanelEvents,
  ) {
    this.storedRuns = parts.storage.loadAllRuns();
    this.loop = new EvolutionLoop((run, ...batch) => this.evaluate(run, ...batch), {
      generation: (run, seconds) => this.onGeneration(run, seconds),
      state: (state) => this.onLoopState(state),
      trouble: (message) => parts.notices.show(`Evolution: ${message}.`, 'warning', 'evolution'),
    });
    byId<HTMLFormElement>('evolution-form').addEventListener('submit', (event) => {
      event.preventDefault();
      void this.startOrPause();
    });
    byId('reset').addEventListener('click', () => void this.resetRun());
    byId('download-csv').addEventListener('click', () => this.downloadCsv());
  }

  /** A generation's evaluations; with the poses too while the population view wants them (the
   *  generation's own genomes, not its leader remeasured). */
  private async evaluate(
    run: EvolutionRun,
    ...[genomes, simulation, part]: Parameters<GenerationEvaluator>
  ): Promise<Evaluation[]> {
    const { type } = run.settings;
    const population = part === 'generation' ? this.parts.population : undefined;
    const posesEvery = population?.posesEvery(simulation) ?? null;
    if (!population || posesEvery === null) return this.parts.pool.evaluate(type, simulation, genomes);
    const { evaluations, poses } = await this.parts.pool.evaluateWithPoses(type, simulation, genomes, posesEvery);
    population.show(run, genomes, evaluations, poses);
    return evaluations;
  }

  get activeType(): IndividualType {
    return this.active;
  }

  get run(): EvolutionRun | null {
    return this.loop.run;
  }

  get state(): LoopState {
    return this.loop.state;
  }

  /** The best walker of the active run, if any. */
  bestWalk(): Walk | null {
    const run = this.loop.run;
    if (!run?.best) return null;
    return { type: run.best.type, settings: run.settings.simulation, genes: run.best.genes };
  }

  /** Makes `type` the active type: its stored run (if any) in the loop, the form and the charts. */
  switchRun(type: IndividualType): void {
    if (this.loop.run && this.loop.run.history.length > 0) this.save(this.loop.run, true);
    this.active = type;
    if (this.parts.locks.heldElsewhere(type)) this.tellHeldElsewhere(type);
    else this.parts.notices.clear('elsewhere');
    const run = this.storedRuns.get(type) ?? null;
    this.loop.load(run);
    if (run) this.form.write(run.settings);
    else this.form.type.value = String(type);
    this.parts.status.resetRate();
    this.showRunCharts();
    this.onLoopState(this.loop.state);
  }

  /**
   * Makes the evolution form follow the walker shown (`name`): its type, and, unless that type has a
   * run in progress (which keeps its own settings), its model options, evaluation seconds and
   * optimiser, so that Start evolves walkers like it. A running evolution is never interrupted: the
   * hint then says how to evolve the walker shown.
   */
  followWalker(setup: PresetSetup, name: string): void {
    const hint = byId('form-hint');
    if (this.loop.state === 'running' || this.loop.state === 'pausing') {
      if (setup.type !== this.active)
        hint.textContent = `Evolving type ${this.active}; ${name} is type ${setup.type}: pause, then pick type ${setup.type} to evolve walkers like it.`;
      return;
    }
    if (setup.type !== this.active) this.switchRun(setup.type);
    if (inProgress(this.loop.run)) {
      hint.textContent = `The type-${setup.type} run in progress keeps its own settings (reset it to evolve as ${name} was set up).`;
      return;
    }
    this.form.writeSetup(setup);
    this.onLoopState(this.loop.state);
    hint.textContent = `Set up like ${name} (type ${setup.type}, ${setup.optimizer === 'ga' ? 'GA' : 'CMA-ES'}, ${setup.simulation.seconds} s evaluations): Start evolves walkers like it.`;
  }

  /** Saves the active run now (the page is going away). */
  flush(): void {
    if (this.loop.run && this.loop.run.history.length > 0) this.save(this.loop.run, true);
  }

  /** Another tab saved a run: this tab's copy follows it (unless this tab is its writer). */
  storedRunChanged(type: IndividualType): void {
    if (this.evolving === type) return; // this tab is its writer
    const previousBest = this.storedRuns.get(type)?.best?.fitness ?? null;
    const run = this.parts.storage.loadRun(type);
    if (run) this.storedRuns.set(type, run);
    else this.storedRuns.delete(type);
    if (type === this.active) {
      this.loop.load(run);
      if (run) this.form.write(run.settings);
      this.onLoopState(this.loop.state);
      if (run?.best && run.best.fitness !== previousBest) this.events.bestChanged(run);
    }
    this.showRunCharts();
  }

  /** Another tab asks for the run this tab evolves: it pauses, saves and lets go. */
  handOver(type: IndividualType): void {
    if (this.evolving !== type) {
      this.parts.locks.release(type);
      return;
    }
    this.handingOver = true;
    this.loop.pause();
  }

  /** Whether another tab holds a run changed: the buttons and the status say so. */
  remoteChanged(type: IndividualType): void {
    if (type !== this.active) return;
    if (this.parts.locks.heldElsewhere(type)) this.tellHeldElsewhere(type);
    else if (this.evolving !== type && !this.parts.locks.owns(type)) {
      // The writing tab let it go (or closed): this tab follows its last save and may go on with it.
      this.storedRunChanged(type);
      this.parts.notices.show(`No other tab evolves the type-${type} run now: Start goes on with it here.`, 'info', 'elsewhere');
    } else this.parts.notices.clear('elsewhere');
    this.onLoopState(this.loop.state);
  }

  /** Whether the active run is being evolved in another tab. */
  get elsewhere(): boolean {
    return this.parts.locks.heldElsewhere(this.active);
  }

  private handingOver = false;

  private tellHeldElsewhere(type: IndividualType): void {
    const text =
      this.handedOver === type
        ? `Another tab took the type-${type} run over: here it is read-only now, and follows that tab.`
        : `The type-${type} run is evolving in another tab of this page: here it is read-only and follows that tab's progress. Take it over to evolve it here (the other tab pauses and hands it over, nothing is lost).`;
    this.parts.notices.show(text, 'warning', 'elsewhere', [
      { label: this.handedOver === type ? 'Take it back' : 'Take over', run: () => void this.takeOver() },
    ]);
  }

  /** The type whose run this tab last handed over to another tab (for the wording). */
  private handedOver: IndividualType | null = null;

  private async takeOver(): Promise<void> {
    const type = this.active;
    this.parts.notices.show(`Taking the type-${type} run over from the other tab…`, 'info', 'elsewhere');
    await this.parts.locks.takeOver(type);
    if (type !== this.active || this.loop.state === 'running') {
      this.parts.locks.release(type);
      return;
    }
    this.reloadOwnedRun(type);
    this.parts.notices.show(
      `Took the type-${type} run over at generation ${this.loop.run?.history.length ?? 0}; it goes on here.`,
      'info',
      'elsewhere',
    );
    this.startLoop(type);
  }

  /** The run as the last writer saved it: this tab's copy may be behind. */
  private reloadOwnedRun(type: IndividualType): void {
    const stored = this.parts.storage.loadRun(type);
    if (stored) this.storedRuns.set(type, stored);
    const run = stored ?? (this.loop.run && this.loop.run.history.length === 0 ? this.loop.run : null);
    this.loop.load(run);
    if (stored) this.form.write(stored.settings);
    this.showRunCharts();
  }

  private comparisonRuns(): Map<IndividualType, { label: string; history: EvolutionRun['history'] }> {
    const runs = new Map<IndividualType, { label: string; history: EvolutionRun['history'] }>();
    for (const [type, run] of this.storedRuns) {
      if (run.history.length > 0)
        runs.set(type, { label: `type ${type} (${run.settings.optimizer === 'ga' ? 'GA' : 'CMA-ES'})`, history: run.history });
    }
    return runs;
  }

  private showRunCharts(): void {
    this.parts.charts.showHistory(this.loop.run?.history ?? []);
    this.parts.charts.showComparison(this.comparisonRuns());
  }

  private save(run: EvolutionRun, force = false): void {
    if (!this.parts.locks.owns(run.settings.type)) return; // another tab is its writer
    const now = performance.now();
    if (!force && now - this.lastSaved < SAVE_INTERVAL_MS) return;
    this.lastSaved = now;
    const problem = this.parts.storage.saveRun(run);
    if (problem) this.parts.notices.show(`Saving the run: ${problem}.`, 'warning', 'save');
  }

  private onGeneration(run: EvolutionRun, seconds: number): void {
    const previousBest = this.storedRuns.get(run.settings.type)?.best?.fitness ?? null;
    this.storedRuns.set(run.settings.type, run);
    this.parts.status.recordGeneration(run, seconds);
    this.parts.generationTimed?.(seconds);
    this.save(run);
    this.showRunCharts();
    if (run.best && run.best.fitness !== previousBest) this.events.bestChanged(run);
  }

  private onLoopState(state: LoopState): void {
    const start = byId<HTMLButtonElement>('start');
    const elsewhere = this.elsewhere && state !== 'running' && state !== 'pausing';
    start.textContent = elsewhere
      ? 'Take over'
      : { idle: 'Start', running: 'Pause', pausing: 'Pausing…', paused: 'Resume' }[state];
    start.disabled = state === 'pausing';
    byId<HTMLButtonElement>('reset').disabled = elsewhere;
    const hasGenerations = inProgress(this.loop.run);
    this.form.lockRunFields(hasGenerations || state === 'running' || state === 'pausing');
    this.form.lockType(state === 'running' || state === 'pausing');
    byId('form-hint').textContent = hasGenerations
      ? 'This run keeps its settings; reset it to change them, or pick another type (each type keeps its own run).'
      : state === 'running'
        ? ''
        : 'Set up the run, then start it.';
    if ((state === 'paused' || state === 'idle') && this.evolving !== null) {
      // Stopped: saved, then the run is free for another tab.
      const type = this.evolving;
      if (this.loop.run) this.save(this.loop.run, true);
      this.evolving = null;
      this.parts.locks.release(type);
      if (this.handingOver) {
        this.handingOver = false;
        this.handedOver = type;
        this.tellHeldElsewhere(type);
      }
    } else if (state === 'paused' && this.loop.run) this.save(this.loop.run, true);
    this.parts.status.schedule();
  }

  private async startOrPause(): Promise<void> {
    const state = this.loop.state;
    if (state === 'running') {
      this.loop.pause();
      return;
    }
    if (state === 'pausing') return;
    const type = this.active;
    if (this.elsewhere) {
      await this.takeOver();
      return;
    }
    if (!(await this.parts.locks.tryAcquire(type))) {
      this.tellHeldElsewhere(type);
      this.onLoopState(this.loop.state);
      return;
    }
    if (type !== this.active || this.loop.state === 'running') {
      this.parts.locks.release(type);
      return;
    }
    // Another tab may have saved generations since this tab read the run.
    const stored = this.parts.storage.loadRun(type);
    if (stored && stored.history.length > (this.loop.run?.history.length ?? 0)) {
      this.storedRuns.set(type, stored);
      this.loop.load(stored);
      this.form.write(stored.settings);
      this.showRunCharts();
    }
    this.startLoop(type);
  }

  /** Starts (or resumes) the loop on the active run; this tab holds the run's lock. */
  private startLoop(type: IndividualType): void {
    if (this.handedOver === type) this.handedOver = null;
    if (this.loop.state === 'idle' || !this.loop.run) {
      try {
        const run = createRun(this.form.read());
        this.storedRuns.set(run.settings.type, run);
        this.loop.load(run);
      } catch (error) {
        this.parts.notices.show(`Cannot start: ${error instanceof Error ? error.message : String(error)}.`, 'error', 'form');
        this.parts.locks.release(type);
        return;
      }
      this.parts.notices.clear('form');
      this.events.started();
    }
    this.evolving = type;
    this.loop.start();
  }

  private async resetRun(): Promise<void> {
    const type = this.active;
    const generations = this.loop.run?.history.length ?? 0;
    if (
      generations > 0 &&
      !window.confirm(`Reset the type-${type} run? Its ${generations} generations and its best walker are deleted.`)
    )
      return;
    const ownedBefore = this.evolving === type;
    if (!ownedBefore && !(await this.parts.locks.tryAcquire(type))) {
      this.tellHeldElsewhere(type);
      return;
    }
    if (type !== this.active) {
      if (!ownedBefore) this.parts.locks.release(type);
      return;
    }
    this.evolving = null;
    this.loop.load(null);
    this.storedRuns.delete(this.active);
    this.parts.storage.removeRun(this.active);
    this.parts.status.resetRate();
    this.showRunCharts();
    this.events.reset(this.active, generations);
    this.onLoopState(this.loop.state);
    this.parts.locks.release(type);
  }

  private downloadCsv(): void {
    const run = this.loop.run;
    if (!run || run.history.length === 0) {
      this.parts.notices.show('No history yet: start the evolution first.', 'info', 'csv');
      return;
    }
    this.parts.download(
      `walker-type${run.settings.type}-${run.settings.optimizer}-seed${run.settings.seed}.csv`,
      'text/csv',
      historyCsv(run),
    );
  }
}

/** A run with generations keeps its settings (the form shows them, locked). */
function inProgress(run: EvolutionRun | null | undefined): boolean {
  return (run?.history.length ?? 0) > 0;
}
