// An evolution run as plain data: the optimiser's state plus what the hosts show (fitness history
// with the best's modules, the best genome). The CLI and the page both drive it, one generation at a
// time, with their own way of evaluating a batch.
import { typeInfo } from './genome.ts';
import type { Bounds, OptimizerKind } from './optimizers/optimizer.ts';
import { anyOptimizer, initOptimizer, type AnyOptimizerState, type SettingsOf } from './optimizers/registry.ts';
import type { SimulationSettings } from './settings.ts';
import type { Evaluation, FitnessModules, GaitDiagnostics, IndividualType } from './types.ts';

export const RUN_FORMAT_VERSION = 1;

export interface EvolutionRecord {
  generation: number;
  /** Evaluations so far. */
  evaluations: number;
  /** Best and mean F of the generation's population. */
  best: number;
  mean: number;
  /** Modules of the best individual found so far. */
  bestModules: FitnessModules;
  /** Gait diagnostics of the best individual found so far, over its evaluation (tells when a
   *  walking gait first appeared; see classifyGait). */
  bestDiagnostics?: GaitDiagnostics;
  /** CMA-ES step size (normalised gene space), when the optimiser has one. */
  sigma?: number;
  /** Wall time since the run started, s (as measured by the host; not part of determinism). */
  elapsed?: number;
}

export interface BestWalker {
  type: IndividualType;
  genes: number[];
  fitness: number;
  modules: FitnessModules;
  diagnostics: GaitDiagnostics;
}

export interface EvolutionSettings {
  type: IndividualType;
  optimizer: OptimizerKind;
  optimizerSettings: Partial<SettingsOf[OptimizerKind]>;
  simulation: SimulationSettings;
  seed: number;
}

export interface EvolutionRun {
  version: typeof RUN_FORMAT_VERSION;
  settings: EvolutionSettings;
  state: AnyOptimizerState;
  history: EvolutionRecord[];
  best: BestWalker | null;
}

export function geneBounds(type: IndividualType): Bounds {
  const genes = typeInfo(type).genes;
  return { min: genes.map((g) => g.min), max: genes.map((g) => g.max) };
}

export function createRun(settings: EvolutionSettings): EvolutionRun {
  const state = initOptimizer(settings.optimizer, geneBounds(settings.type), settings.optimizerSettings as never, settings.seed);
  return { version: RUN_FORMAT_VERSION, settings, state, history: [], best: null };
}

/** The genomes the current generation still needs evaluated (asking twice gives the same). */
export function pendingGenomes(run: EvolutionRun): number[][] {
  return anyOptimizer.ask(run.state).genomes;
}

/** Advances the run by one generation given the evaluations of pendingGenomes(run), in order. */
export function completeGeneration(run: EvolutionRun, evaluations: readonly Evaluation[], elapsed?: number): EvolutionRun {
  const asked = anyOptimizer.ask(run.state);
  if (evaluations.length !== asked.genomes.length) {
    throw new RangeError(`generation needs ${asked.genomes.length} evaluations, got ${evaluations.length}`);
  }
  const state = anyOptimizer.tell(
    asked.state,
    evaluations.map((e) => e.fitness),
  );
  let best = run.best;
  evaluations.forEach((e, i) => {
    if (Number.isFinite(e.fitness) && (best === null || e.fitness > best.fitness)) {
      best = {
        type: run.settings.type,
        genes: [...asked.genomes[i]!],
        fitness: e.fitness,
        modules: e.modules,
        diagnostics: e.diagnostics,
      };
    }
  });
  const record = state.history[state.history.length - 1]!;
  const entry: EvolutionRecord = {
    generation: record.generation,
    evaluations: record.evaluations,
    best: record.best ?? 0,
    mean: record.mean ?? 0,
    bestModules: best?.modules ?? { H: 0, V: 0, D: 0, S: 0, PA: 0 },
  };
  if (best) entry.bestDiagnostics = best.diagnostics;
  if ('sigma' in record && typeof record.sigma === 'number') entry.sigma = record.sigma;
  if (elapsed !== undefined) entry.elapsed = elapsed;
  return { ...run, state, best, history: [...run.history, entry] };
}

/** Runs one generation with a host's batch evaluator. */
export async function evolveGeneration(
  run: EvolutionRun,
  evaluate: (genomes: number[][]) => Promise<Evaluation[]>,
  elapsed?: () => number,
): Promise<EvolutionRun> {
  const evaluations = await evaluate(pendingGenomes(run));
  return completeGeneration(run, evaluations, elapsed?.());
}

/** The generation count of a run (history length). */
export function generationsDone(run: EvolutionRun): number {
  return run.history.length;
}
