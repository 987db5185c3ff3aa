// The status line at the top: the active type's generation, best F, the loop's state, the
// evaluations per second (smoothed) and the busy workers. Redrawn at most once a frame.
import { GAIT_WORDS } from '../core/diagnostics.ts';
import type { EvolutionRun } from '../core/evolution.ts';
import type { IndividualType } from '../core/types.ts';
import type { LoopState } from './evolution-loop.ts';
import { distanceWords, type ShownGait } from './walker-panel.ts';

export interface StatusSource {
  activeType(): IndividualType;
  run(): EvolutionRun | null;
  state(): LoopState;
  /** Whether another tab is evolving the active type's run (this tab shows it read-only). */
  elsewhere(): boolean;
  poolSize(): number;
  /** The gait of the run's best over its replay, when the walker on screen is that best and its
   *  replay has been classified (null otherwise). */
  bestGait(): ShownGait | null;
}

/** Weight of the newest generation's rate in the smoothed evaluations/s. */
const RATE_SMOOTHING = 0.3;

export class StatusLine {
  private evaluationsPerSecond: number | null = null;
  private workersBusy = 0;
  private scheduled = false;

  constructor(
    private readonly node: HTMLElement,
    private readonly source: StatusSource,
  ) {}

  setBusy(busy: number): void {
    this.workersBusy = busy;
    this.schedule();
  }

  /** Folds a generation's rate into the evaluations/s shown. */
  recordGeneration(run: EvolutionRun, seconds: number): void {
    const record = run.history[run.history.length - 1]!;
    const before = run.history[run.history.length - 2]?.evaluations ?? 0;
    const rate = (record.evaluations - before) / Math.max(seconds, 1e-3);
    this.evaluationsPerSecond =
      this.evaluationsPerSecond === null ? rate : (1 - RATE_SMOOTHING) * this.evaluationsPerSecond + RATE_SMOOTHING * rate;
    this.schedule();
  }

  /** Another run (or none): its rate is not yet known. */
  resetRate(): void {
    this.evaluationsPerSecond = null;
    this.schedule();
  }

  schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      this.scheduled = false;
      this.render();
    });
  }

  private render(): void {
    const run = this.source.run();
    const state = this.source.state();
    const generations = run?.history.length ?? 0;
    const best = run?.best?.fitness;
    const parts = [
      `Type ${this.source.activeType()}`,
      `generation ${generations}`,
      `best F ${best === undefined ? '—' : best.toFixed(4)}`,
      this.source.elsewhere() && state !== 'running'
        ? 'evolving in another tab (read-only here)'
        : { idle: 'not started', running: 'running', pausing: 'pausing', paused: 'paused' }[state],
    ];
    const gait = this.source.bestGait();
    if (gait) parts.push(`best ${GAIT_WORDS[gait.gait]} ${distanceWords(gait.distance)} (${gait.seconds} s replay)`);
    if (state === 'running' && this.evaluationsPerSecond !== null)
      parts.push(`${this.evaluationsPerSecond.toFixed(0)} evaluations/s`);
    parts.push(`workers busy ${this.workersBusy}/${this.source.poolSize()}`);
    this.node.textContent = parts.join(' · ');
    // The line is one line wide at most (the page must not jump as it grows): all of it on hover.
    this.node.title = this.node.textContent;
    this.node.dataset.generation = String(generations);
    this.node.dataset.state = state;
    this.node.dataset.elsewhere = String(this.source.elsewhere());
    this.node.dataset.best = best === undefined ? '' : String(best);
    this.node.dataset.bestGait = gait?.gait ?? '';
    this.node.dataset.bestGaitSeconds = gait ? String(gait.seconds) : '';
    this.node.dataset.bestDistance = gait ? String(gait.distance) : '';
    this.node.dataset.evaluationsPerSecond = this.evaluationsPerSecond === null ? '' : String(this.evaluationsPerSecond);
  }
}
