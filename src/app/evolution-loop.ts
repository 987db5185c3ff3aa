// Drives an evolution run one generation at a time on the worker pool, with pause, resume and reset.
// The run stays plain data (src/core/evolution.ts): the loop only swaps it for the next one.
import { evolveGeneration, type EvolutionRun, type GenerationEvaluator } from '../core/evolution.ts';
import type { Evaluation } from '../core/types.ts';

export type LoopState = 'idle' | 'running' | 'pausing' | 'paused';

export interface LoopEvents {
  /** After each generation, with the new run and the wall time it took, s. */
  generation(run: EvolutionRun, seconds: number): void;
  state(state: LoopState): void;
  /** A generation could not be evaluated even after the pool's retries; the loop tries again. */
  trouble(message: string): void;
}

/** Pause between tries of a generation that failed (the pool has already retried each request). */
const RETRY_DELAY_MS = 2000;
const MAX_GENERATION_TRIES = 5;

export class EvolutionLoop {
  private current: EvolutionRun | null = null;
  private loopState: LoopState = 'idle';
  /** Bumped on reset/replace, so that a generation in flight for an older run is dropped. */
  private epoch = 0;
  private started = 0;
  private elapsedBefore = 0;

  constructor(
    private readonly evaluate: (run: EvolutionRun, ...batch: Parameters<GenerationEvaluator>) => Promise<Evaluation[]>,
    private readonly events: LoopEvents,
  ) {}

  get run(): EvolutionRun | null {
    return this.current;
  }

  get state(): LoopState {
    return this.loopState;
  }

  /** Takes a run (new or restored) without starting it; drops any generation in flight. */
  load(run: EvolutionRun | null): void {
    this.epoch++;
    this.current = run;
    this.elapsedBefore = run?.history[run.history.length - 1]?.elapsed ?? 0;
    this.setState(run && run.history.length > 0 ? 'paused' : 'idle');
  }

  start(): void {
    if (!this.current || this.loopState === 'running') return;
    if (this.loopState === 'pausing') {
      this.setState('running'); // the generation in flight goes on
      return;
    }
    this.setState('running');
    void this.loop(this.epoch);
  }

  /** Stops after the generation in flight. */
  pause(): void {
    if (this.loopState === 'running') this.setState('pausing');
  }

  private async loop(epoch: number): Promise<void> {
    this.started = performance.now();
    let tries = 0;
    while (epoch === this.epoch && this.loopState === 'running' && this.current) {
      const run = this.current;
      const begun = performance.now();
      try {
        const elapsedAtStart = this.elapsedBefore;
        const next = await evolveGeneration(
          run,
          (...batch) => this.evaluate(run, ...batch),
          () => elapsedAtStart + (performance.now() - this.started) / 1000,
        );
        if (epoch !== this.epoch) return;
        tries = 0;
        this.current = next;
        this.events.generation(next, (performance.now() - begun) / 1000);
      } catch (error) {
        if (epoch !== this.epoch) return;
        tries++;
        const reason = error instanceof Error ? error.message : String(error);
        if (tries >= MAX_GENERATION_TRIES) {
          this.events.trouble(`generation failed ${tries} times (${reason}); paused`);
          break;
        }
        this.events.trouble(`a generation failed (${reason}); trying again`);
        await new Promise((resolve) => setTimeout(resolve, RETRY_DELAY_MS));
      }
      // Yield to the page between generations: input, rendering.
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
    if (epoch !== this.epoch) return;
    this.elapsedBefore += (performance.now() - this.started) / 1000;
    this.setState(this.current && this.current.history.length > 0 ? 'paused' : 'idle');
  }

  private setState(state: LoopState): void {
    if (state === this.loopState) return;
    this.loopState = state;
    this.events.state(state);
  }
}
