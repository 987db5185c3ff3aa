// What every controller shares: the genes it reads and the call that turns a step's state into the
// four segments' torques. Each individual type pairs a gene layout with one controller
// (src/core/individual-types.ts); the controllers stand side by side in this folder.
import type { ControllerKind, SegmentTorques, TraceSample } from '../types.ts';

export type Segment = 'thigh' | 'shin';
/** The body part a gene acts on (the page groups and colours sliders by it). */
export type GeneSegment = Segment | 'foot' | 'trunk';

/** The four actuated segments, in the start function's gene order (docs/MODEL.md §5). */
export type SegmentName = Exclude<keyof SegmentTorques, 'leftFoot' | 'rightFoot'>;

/** One gene: where it sits, what it means, its range (thesis Table 4 or 5, or chosen for type 6). */
export interface GeneSpec {
  /** Unique and human readable: "start.leftThigh.a1", "thigh.w1", "shin.b3", "sm.hip.kp". */
  readonly name: string;
  /** For grouping sliders: "Start function · left thigh", "Thigh actuator". */
  readonly group: string;
  readonly segment: GeneSegment;
  readonly actuator: 'startFunction' | ControllerKind;
  readonly min: number;
  readonly max: number;
  /** What it does, in a newcomer's words (the page's slider tooltip). */
  readonly description: string;
  /** Its unit: "N·m", "1/s", "rad", "s", "N·m/rad", "N·m·s/rad" or "" for a plain number. */
  readonly unit: string;
}

/** A controller's gene builder: each gene under `actuator`, its name prefixed "`prefix`.". */
export function geneBuilder(actuator: ControllerKind, prefix: string = actuator) {
  return (
    name: string,
    group: string,
    segment: GeneSegment,
    min: number,
    max: number,
    unit: string,
    description: string,
  ): GeneSpec => ({ actuator, name: `${prefix}.${name}`, group, segment, min, max, unit, description });
}

/** What the simulation asks of any controller: torques for the step starting at t, s, given the state then. */
export interface WalkerController {
  /** Called once per physics step, in order. Returns a reused object: copy it before the next call. */
  torquesAt(t: number, state?: TraceSample): SegmentTorques;
}

/** A controller that takes new genes in the middle of a walk (the page's live mode). */
export interface RetunableController extends WalkerController {
  /** From the next torquesAt call on, torques come from `genes` (already checked, see validateGenes).
   *  The controller's state carries on: nothing restarts (each controller says what it keeps). */
  retune(genes: readonly number[]): void;
}
