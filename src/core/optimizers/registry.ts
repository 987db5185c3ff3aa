// Every optimiser by kind, and ask/tell for a saved state of either kind.
import type { AskResult, Bounds, Optimizer, OptimizerKind, OptimizerStepper } from './optimizer.ts';
import { geneticAlgorithm } from './ga.ts';
import type { GaSettings, GaState } from './ga.ts';
import { cmaes } from './cmaes.ts';
import type { CmaesSettings, CmaesState } from './cmaes.ts';

export type AnyOptimizerState = GaState | CmaesState;

export interface SettingsOf {
  ga: GaSettings;
  cmaes: CmaesSettings;
}

export interface StateOf {
  ga: GaState;
  cmaes: CmaesState;
}

export const OPTIMIZERS: { readonly [K in OptimizerKind]: Optimizer<StateOf[K], SettingsOf[K]> } = {
  ga: geneticAlgorithm,
  cmaes,
};

export const OPTIMIZER_KINDS: readonly OptimizerKind[] = ['ga', 'cmaes'];

/** The optimiser of a kind. */
export function createOptimizer<K extends OptimizerKind>(kind: K): Optimizer<StateOf[K], SettingsOf[K]> {
  if (!Object.hasOwn(OPTIMIZERS, kind))
    throw new RangeError(`unknown optimizer '${String(kind)}'; one of ${OPTIMIZER_KINDS.join(', ')}`);
  return OPTIMIZERS[kind];
}

/** A new run of a kind. */
export function initOptimizer<K extends OptimizerKind>(
  kind: K,
  bounds: Bounds,
  settings: Partial<SettingsOf[K]>,
  seed: number,
): StateOf[K] {
  return createOptimizer(kind).init(bounds, settings, seed);
}

/** ask/tell dispatched on the state's kind: continues any saved run (e.g. JSON.parse of a saved state). */
export const anyOptimizer: OptimizerStepper<AnyOptimizerState> = {
  ask(state): AskResult<AnyOptimizerState> {
    return state.kind === 'ga' ? geneticAlgorithm.ask(state) : cmaes.ask(state);
  },
  tell(state, fitness) {
    return state.kind === 'ga' ? geneticAlgorithm.tell(state, fitness) : cmaes.tell(state, fitness);
  },
};
