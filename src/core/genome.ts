// The genome of thesis §6.1 (docs/MODEL.md §5): a flat vector of genes whose layout, ranges and
// controller each individual type's entry in src/core/individual-types.ts gives. Here: reading a
// type, checking genes against it, drawing and clamping them, and turning them into a controller.

import { GENE_RANGE_TOLERANCE } from './constants.ts';
import type { RetunableController } from './controllers/controller.ts';
import { decodePeriodic, type DecodedGenome } from './controllers/periodic.ts';
import { type ControllerSettings, INDIVIDUAL_TYPE_TABLE, type IndividualTypeSpec } from './individual-types.ts';
import type { Random } from './random.ts';
import { parseDecimal } from './setting-kinds.ts';
import { INDIVIDUAL_TYPES } from './types.ts';
import type { IndividualType } from './types.ts';

export type { GeneSpec, RetunableController, Segment, SegmentName, WalkerController } from './controllers/controller.ts';
export type { DecodedGenome } from './controllers/periodic.ts';

/** A genome, an individual type or a gene is not what the model accepts; the message says why, in one line. */
export class GenomeError extends Error {
  override name = 'GenomeError';
}

/** An individual type's genes, controller and defaults (src/core/individual-types.ts). */
export type TypeInfo = IndividualTypeSpec;

/** The gene layout of an individual type (frozen). */
export function typeInfo(type: IndividualType): TypeInfo {
  return INDIVIDUAL_TYPE_TABLE[parseIndividualType(type)];
}

/** A short, one-line rendering of an unexpected value for error messages. */
function describeValue(value: unknown): string {
  if (typeof value === 'string') return `'${value.length > 40 ? `${value.slice(0, 40)}…` : value}'`;
  if (Array.isArray(value)) return 'an array';
  if (value !== null && typeof value === 'object') return 'an object';
  return String(value);
}

/** Range bounds such as ±π print with 6 significant digits. */
function formatBound(bound: number): string {
  return String(Number(bound.toPrecision(6)));
}

/** An individual type from a number or a digit string (as read from a URL or a command line). */
export function parseIndividualType(value: unknown): IndividualType {
  const candidate = typeof value === 'string' && /^\s*\d\s*$/.test(value) ? Number(value) : value;
  const type = INDIVIDUAL_TYPES.find((t) => t === candidate);
  if (type === undefined) {
    throw new GenomeError(`individual type must be one of ${INDIVIDUAL_TYPES.join(', ')}, got ${describeValue(value)}`);
  }
  return type;
}

function checkGeneCount(info: TypeInfo, genes: readonly unknown[]): void {
  if (!Array.isArray(genes)) throw new GenomeError(`genes must be an array, got ${describeValue(genes)}`);
  if (genes.length !== info.geneCount) {
    throw new GenomeError(`type ${info.type} needs ${info.geneCount} genes, got ${genes.length}`);
  }
}

/** A gene given as a number or a numeric string; undefined for anything else. */
function geneAsNumber(value: unknown): number | undefined {
  if (typeof value === 'number') return value;
  // Text as links and flags write numbers: decimals only, so '0x10' is no gene anywhere.
  if (typeof value === 'string') return parseDecimal(value.trim());
  return undefined;
}

/**
 * The genes of a `type` genome as numbers, checked: the count, each a finite number (numeric strings,
 * as read from a URL, are accepted), each within its range. A gene past a bound by at most
 * GENE_RANGE_TOLERANCE of the range's scale (rounding in a text round trip) is set to the bound.
 * Gene indices in messages count from 0, as in the array.
 * @throws GenomeError naming the first problem.
 */
export function validateGenes(type: IndividualType, genes: readonly unknown[]): number[] {
  const info = typeInfo(type);
  checkGeneCount(info, genes);
  return info.genes.map((spec, i) => {
    const raw = genes[i];
    const value = geneAsNumber(raw);
    const label = `gene ${i} (${spec.name})`;
    if (value === undefined) throw new GenomeError(`${label} is not a number: ${describeValue(raw)}`);
    if (!Number.isFinite(value)) throw new GenomeError(`${label} is not a finite number: ${value}`);
    const slack = GENE_RANGE_TOLERANCE * Math.max(Math.abs(spec.min), Math.abs(spec.max));
    if (value < spec.min - slack || value > spec.max + slack) {
      throw new GenomeError(`${label} = ${value} is outside ${formatBound(spec.min)}..${formatBound(spec.max)}`);
    }
    return Math.min(spec.max, Math.max(spec.min, value));
  });
}

/** A genome drawn uniformly in every gene's range (the GA's initial population, docs/MODEL.md §7). */
export function randomGenes(type: IndividualType, rng: Random): number[] {
  return typeInfo(type).genes.map((spec) => rng.uniform(spec.min, spec.max));
}

/**
 * Each gene moved into its range (for optimisers that sample outside it, such as CMA-ES).
 * @throws GenomeError on a wrong count or a non-finite gene.
 */
export function clampGenes(type: IndividualType, genes: readonly number[]): number[] {
  const info = typeInfo(type);
  checkGeneCount(info, genes);
  return info.genes.map((spec, i) => {
    const value = genes[i]!;
    if (!Number.isFinite(value)) throw new GenomeError(`gene ${i} (${spec.name}) is not a finite number: ${value}`);
    return Math.min(spec.max, Math.max(spec.min, value));
  });
}

/**
 * The actuator parameters of a periodic (thesis) genome, in the layout of docs/MODEL.md §5.
 * @throws GenomeError if the genes are invalid (see validateGenes) or the type is not periodic.
 */
export function decodeGenome(type: IndividualType, genes: readonly unknown[]): DecodedGenome {
  const info = typeInfo(type);
  if (
    info.controller === 'stateMachine' ||
    info.controller === 'balance' ||
    info.controller === 'person' ||
    info.controller === 'person3d'
  )
    throw new GenomeError(`type ${type} has no periodic actuators`);
  return decodePeriodic(type, info.controller, info.hasStartFunction, validateGenes(type, genes));
}

/**
 * The controller of any type, from its entry in src/core/individual-types.ts: the thesis's periodic
 * actuators (1–5) or a state machine (6, 7). It takes new genes mid-walk with `retune` (checked by
 * the caller with validateGenes).
 * @throws GenomeError if the genes are invalid.
 */
export function createWalkerController(
  type: IndividualType,
  genes: readonly unknown[],
  settings: ControllerSettings,
): RetunableController {
  return typeInfo(type).createController(validateGenes(type, genes), settings);
}
