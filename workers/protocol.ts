// Messages between the main side and the evaluator workers (the same in browsers and in Node).
import type { SimulationSettings } from '../src/core/settings.ts';
import type { Evaluation, IndividualType } from '../src/core/types.ts';
import type { SimulationResult } from '../src/physics/simulate.ts';

/** Evaluate genomes of one type under one setting, each in a fresh world. */
export interface EvaluateRequest {
  op: 'evaluate';
  id: number;
  type: IndividualType;
  settings: SimulationSettings;
  genomes: number[][];
  /** Record body poses every this many steps of each evaluation (the page's population view). */
  posesEvery?: number;
}

/** One full simulation, with trace and poses on request (the page's replay and sliders). */
export interface SimulateRequest {
  op: 'simulate';
  id: number;
  type: IndividualType;
  genes: number[];
  settings: SimulationSettings;
  trace?: boolean;
  posesEvery?: number;
}

export type WorkerRequest = EvaluateRequest | SimulateRequest;

export type { Evaluation };

export interface EvaluateResponse {
  op: 'evaluated';
  id: number;
  evaluations: Evaluation[];
  /** With `posesEvery`: each evaluation's poses (POSE_BODIES × POSE_STRIDE floats a frame), in order. */
  poses?: Float32Array[];
}

export interface SimulateResponse {
  op: 'simulated';
  id: number;
  result: SimulationResult;
}

/** The request as a whole failed (e.g. ammo.js could not load). */
export interface ErrorResponse {
  op: 'error';
  id: number;
  message: string;
}

export type WorkerResponse = EvaluateResponse | SimulateResponse | ErrorResponse;
