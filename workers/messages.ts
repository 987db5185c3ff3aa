// The worker protocol's messages as schemas: the worker checks every request before it simulates,
// the pool every response before it trusts it (a bad one counts as a failed worker and is retried).
import * as v from 'valibot';
import {
  check,
  diagnosticsSchema,
  finiteNumber,
  individualTypeSchema,
  modulesSchema,
  simulationSettingsSchema,
  type Checked,
} from '../src/core/schemas.ts';
import type { WorkerRequest, WorkerResponse } from './protocol.ts';

const id = v.pipe(v.number(), v.integer(), v.minValue(0));
const genes = v.array(finiteNumber);

const requestSchema = v.variant('op', [
  v.strictObject({
    op: v.literal('evaluate'),
    id,
    type: individualTypeSchema,
    settings: simulationSettingsSchema,
    genomes: v.array(genes),
    posesEvery: v.optional(v.pipe(v.number(), v.integer(), v.minValue(1))),
  }),
  v.strictObject({
    op: v.literal('simulate'),
    id,
    type: individualTypeSchema,
    genes,
    settings: simulationSettingsSchema,
    trace: v.optional(v.boolean()),
    posesEvery: v.optional(v.pipe(v.number(), v.integer(), v.minValue(1))),
  }),
]) as unknown as v.GenericSchema<unknown, WorkerRequest>;

const evaluationSchema = v.strictObject({
  fitness: finiteNumber,
  modules: modulesSchema,
  diagnostics: diagnosticsSchema,
  error: v.optional(v.string()),
});

const responseSchema = v.variant('op', [
  v.strictObject({
    op: v.literal('evaluated'),
    id,
    evaluations: v.array(evaluationSchema),
    poses: v.optional(v.array(v.instance(Float32Array))),
  }),
  v.strictObject({
    op: v.literal('simulated'),
    id,
    // The trace's samples are the physics' own output, not re-checked one by one (thousands a replay).
    result: v.looseObject({
      fitness: finiteNumber,
      modules: modulesSchema,
      diagnostics: diagnosticsSchema,
      poses: v.optional(v.instance(Float32Array)),
      trace: v.optional(v.array(v.unknown())),
    }),
  }),
  v.strictObject({ op: v.literal('error'), id, message: v.string() }),
]) as unknown as v.GenericSchema<unknown, WorkerResponse>;

export function checkRequest(data: unknown): Checked<WorkerRequest> {
  return check(requestSchema, data);
}

export function checkResponse(data: unknown): Checked<WorkerResponse> {
  return check(responseSchema, data);
}
