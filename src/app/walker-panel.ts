// The walker on screen: its genome (from the run's best, a preset, a link, a file or the sliders),
// evaluated again on every change, latest wish first; its F, modules and gait over the replay; the
// URL hash that links to it. The 3D view and the walker charts show it live (live-panel.ts); only
// where the live walker cannot start do they show the recorded replay.
import { classifyGait, GAIT_WORDS, type GaitClass, gaitFromTrace, isGaitClass } from '../core/diagnostics.ts';
import { typeInfo } from '../core/genome.ts';
import type { SimulationSettings } from '../core/settings.ts';
import type { SimulationResult } from '../physics/simulate.ts';
import type { EvaluatorPool } from '../../workers/pool.ts';
import type { PageCharts } from './charts.ts';
import type { LivePanel } from './live-panel.ts';
import { byId, element, GeneSliders } from './controls.ts';
import type { Notices } from './notices.ts';
import { encodeShareLink, type Walk } from './share.ts';
import type { WalkerView } from './view3d.ts';

/** Where the walker on screen came from. */
export type Source = 'best' | 'kept' | 'edited' | 'preset' | 'link' | 'random' | 'file';

export interface OnScreen {
  walk: Walk;
  source: Source;
  /** E.g. the preset's name. */
  detail: string;
}

/** What each fitness module rewards (docs/MODEL.md §6), for its tooltip. */
const MODULE_MEANINGS = {
  H: 'height: the pelvis stays at its starting height',
  V: 'velocity: the pelvis moves forward at the target speed',
  D: 'direction: the pelvis heads straight ahead',
  S: 'symmetry: the feet are mirror images about the pelvis',
  PA: 'feet low: the feet stay near the ground and below the pelvis',
} as const;

/** Recorded poses per second of replay. */
const POSES_PER_SECOND = 60;

interface WalkRequest {
  walk: Walk;
  keepTime: boolean;
  editedAt: number | null;
}

export interface WalkerPanelParts {
  pool: EvaluatorPool;
  view: WalkerView;
  charts: PageCharts;
  notices: Notices;
  live: LivePanel;
  /** Simulated seconds of the replay (at least the evaluation's). */
  replaySeconds(): number;
  /** Whether the run's best is there to show, for the "show the best" button. */
  bestAvailable(walk: Walk): boolean;
  /** After every change of the walker on screen (to remember it). */
  shown(screen: OnScreen): void;
  /** After the replay's gait is shown (the status line names the best's). */
  gaitShown(): void;
}

/** A replay's gait as the page shows it. */
export interface ShownGait {
  gait: GaitClass;
  seconds: number;
  /** Along +Z, m (negative: backwards). */
  distance: number;
}

/** "27.41 m forward", "3.20 m backward": how far, and which way. */
export function distanceWords(distance: number): string {
  return `${Math.abs(distance).toFixed(2)} m ${distance >= 0 ? 'forward' : 'backward'}`;
}

export function sameWalk(a: Walk, b: Walk): boolean {
  return encodeShareLink(a) === encodeShareLink(b);
}

export class WalkerPanel {
  private current: OnScreen | null = null;
  /** When the last slider edit happened (for the slider-to-walk latency the page reports). */
  private editedAt: number | null = null;
  private simulating = false;
  private wanted: WalkRequest | null = null;
  private evaluationSummary = '';
  private shownOnce = false;
  private readonly sliders = new GeneSliders(byId('gene-sliders'), (genes) => {
    this.editedAt = performance.now();
    this.show({ ...this.screen.walk, genes }, 'edited', '', { keepTime: true, fromEdit: true });
  });

  constructor(private readonly parts: WalkerPanelParts) {}

  get screen(): OnScreen {
    if (!this.current) throw new Error('no walker on screen yet');
    return this.current;
  }

  get hasWalker(): boolean {
    return this.current !== null;
  }

  /** Whether a walker has been shown (not only placed) yet. */
  get hasShown(): boolean {
    return this.shownOnce;
  }

  /** Sets what is on screen without simulating it (before the first show). */
  place(screen: OnScreen): void {
    this.current = screen;
  }

  /** The walk on screen keeps its genome but is now labelled otherwise (e.g. its run was reset). */
  relabel(source: Source, detail: string): void {
    this.current = { ...this.screen, source, detail };
    this.renderSource();
    this.parts.shown(this.screen);
  }

  show(walk: Walk, source: Source, detail: string, options: { keepTime?: boolean; fromEdit?: boolean } = {}): void {
    this.current = { walk: { type: walk.type, settings: { ...walk.settings }, genes: [...walk.genes] }, source, detail };
    this.shownOnce = true;
    if (!options.fromEdit) this.editedAt = null;
    this.sliders.show(walk.type, walk.genes);
    history.replaceState(null, '', `#${encodeShareLink(this.screen.walk)}`);
    if (options.fromEdit) this.parts.live.edit(this.screen.walk);
    else this.parts.live.show(this.screen.walk, options.keepTime ?? false);
    this.renderSource();
    this.markFitnessStale();
    this.parts.shown(this.screen);
    this.wanted = {
      walk: this.screen.walk,
      keepTime: options.keepTime ?? false,
      editedAt: options.fromEdit ? this.editedAt : null,
    };
    if (!this.simulating) void this.simulateWanted();
  }

  /** The ground tilted live: the walk on screen takes the slope, degrees (its link too). */
  editSlope(degrees: number): void {
    const { walk } = this.screen;
    if (degrees === walk.settings.slope) return;
    this.show({ ...walk, settings: { ...walk.settings, slope: degrees } }, 'edited', '', { keepTime: true, fromEdit: true });
  }

  /** Simulates the walker on screen again (e.g. a longer replay), keeping the replay's time. */
  refresh(): void {
    const { walk, source, detail } = this.screen;
    this.show(walk, source, detail, { keepTime: true });
  }

  /** The gait of the walk on screen over its replay, once classified (null while it is not current):
   *  its class, the replay's length, s, and how far it went along +Z, m. */
  shownGait(): ShownGait | null {
    const shown = byId('walker-gait').dataset;
    return shown.current === 'true' && shown.gait && isGaitClass(shown.gait)
      ? { gait: shown.gait, seconds: Number(shown.seconds), distance: Number(shown.distance) }
      : null;
  }

  /** The F last shown for the walk on screen, if it is current. */
  shownFitness(): number | null {
    const f = byId('walker-fitness').dataset.fitness;
    return f ? Number(f) : null;
  }

  renderSource(): void {
    const { walk, source, detail } = this.screen;
    const label = typeInfo(walk.type).label;
    const text: Record<Source, string> = {
      best: `Best of the type-${walk.type} run${detail ? `, found by ${detail}` : ''}`,
      kept: `Kept on screen: ${detail}`,
      edited: `Edited walker${detail ? `, from ${detail}` : ''}`,
      preset: `Preset: ${detail}`,
      link: `Walker from a share link${detail ? ` (${detail})` : ''}`,
      random: 'A random genome',
      file: `Imported genome${detail ? `: ${detail}` : ''}`,
    };
    byId('walker-source').textContent = `${text[source]} — ${label}`;
    byId('show-best').hidden = source === 'best' || !this.parts.bestAvailable(walk);
  }

  /** Simulates the walker on screen, the latest wish only: edits made meanwhile replace each other. */
  private async simulateWanted(): Promise<void> {
    const { pool, notices } = this.parts;
    this.simulating = true;
    while (this.wanted) {
      const request = this.wanted;
      this.wanted = null;
      const { type, settings, genes } = request.walk;
      // The replay runs on past the evaluation and past a fall, to show what follows.
      const replaySettings: SimulationSettings = {
        ...settings,
        seconds: Math.max(this.parts.replaySeconds(), settings.seconds),
        stopAtFall: false,
      };
      const posesEvery = Math.max(1, Math.round(1 / (POSES_PER_SECOND * settings.dt)));
      try {
        // The F first, then the long replay. Both jump the queue, where the later submitted goes first;
        // but with a worker free, the first submitted starts at once.
        const allBusy = pool.busy === pool.size;
        // The live walker draws the walk; the replay gives its diagnostics (and, without it, the view).
        const drawn = this.parts.live.failed;
        const simulateReplay = () => pool.simulate(type, genes, replaySettings, drawn ? { trace: true, posesEvery } : {});
        const replayFirst = allBusy ? simulateReplay() : null;
        const evaluation = pool.simulate(type, genes, settings);
        const replay = replayFirst ?? simulateReplay();
        this.showEvaluation(request, await evaluation);
        this.showReplay(request, await replay, posesEvery * settings.dt);
      } catch (error) {
        notices.show(
          `Could not simulate the walker on screen: ${error instanceof Error ? error.message : String(error)}.`,
          'error',
          'simulate',
        );
      }
    }
    this.simulating = false;
  }

  private markFitnessStale(): void {
    const shown = byId('walker-fitness');
    shown.dataset.current = String(shown.dataset.link === encodeShareLink(this.screen.walk));
    const gait = byId('walker-gait');
    gait.dataset.current = String(gait.dataset.link === encodeShareLink(this.screen.walk));
    this.parts.gaitShown();
  }

  /** Records, on the next frame (the one that shows it), how long after the edit a result appeared. */
  private markLatency(request: WalkRequest, attribute: 'fitnessLatencyMs' | 'latencyMs'): void {
    const editedAtTime = request.editedAt;
    if (editedAtTime === null || !sameWalk(request.walk, this.screen.walk)) return;
    requestAnimationFrame(() => {
      byId('walker-panel').dataset[attribute] = String(Math.round(performance.now() - editedAtTime));
    });
  }

  /** F, its modules and the evaluation's gait, as soon as the evaluation is back. */
  private showEvaluation(request: WalkRequest, evaluated: SimulationResult): void {
    const fitness = byId('walker-fitness');
    fitness.textContent = evaluated.fitness.toFixed(6);
    fitness.title = `F = ${evaluated.fitness}: the fitness, 0 to 1, the product H × V × D × S × PA (higher walks better)`;
    fitness.dataset.fitness = String(evaluated.fitness);
    fitness.dataset.link = encodeShareLink(request.walk);
    fitness.dataset.current = String(sameWalk(request.walk, this.screen.walk));
    const s = evaluated.settings;
    byId('walker-seconds').textContent =
      `(${s.seconds} s evaluation${s.stopAtFall ? ', stops at a fall' : ''}${s.gaitReward ? ', gait term' : ''})`;
    byId('walker-modules').replaceChildren(
      ...(['H', 'V', 'D', 'S', 'PA'] as const).map((m) => {
        const value = evaluated.modules[m];
        const item = element('span', { class: 'module', title: `${m} = ${value}: ${MODULE_MEANINGS[m]}` });
        item.append(
          element('span', {}, m),
          element('meter', { min: '0', max: '1', value: String(value) }),
          element('span', {}, value.toFixed(3)),
        );
        return item;
      }),
    );
    const e = evaluated.diagnostics;
    this.evaluationSummary = `In the ${s.seconds} s evaluation: ${e.distance.toFixed(2)} m, ${e.steps} touch-downs${e.fallTime === null ? ', no fall' : `, fell at ${e.fallTime.toFixed(2)} s`}.`;
    byId('walker-diagnostics').textContent = `${this.evaluationSummary} Replay: simulating…`;
    this.markLatency(request, 'fitnessLatencyMs');
  }

  /** The long replay: the 3D view, the motion and torque charts, the replay's gait. */
  private showReplay(request: WalkRequest, replay: SimulationResult, frameDt: number): void {
    if (replay.poses) {
      this.parts.view.setReplay(replay.poses, frameDt, { keepTime: request.keepTime });
      this.parts.charts.showWalker(replay.trace ?? []);
    }
    const d = replay.diagnostics;
    const gait = classifyGait(d, replay.reference.pelvisHeight);
    byId('walker-diagnostics').textContent =
      `${this.evaluationSummary} In the ${replay.settings.seconds} s replay: ${d.distance.toFixed(2)} m at ${d.meanSpeed.toFixed(2)} m/s, ` +
      `${d.steps} touch-downs (${d.alternatingSteps} alternating), ${d.strides} strides (double support in ${d.stridesWithDoubleSupport}, ` +
      `a flight in ${d.stridesWithFlight})${d.fallTime === null ? ', no fall' : `, fell at ${d.fallTime.toFixed(2)} s`}` +
      `${contactSlipText(replay)}.`;
    const shown = byId('walker-gait');
    shown.textContent = `${GAIT_WORDS[gait]}, ${distanceWords(d.distance)} (${replay.settings.seconds} s replay)`;
    shown.dataset.gait = gait;
    shown.dataset.distance = String(d.distance);
    shown.dataset.seconds = String(replay.settings.seconds);
    shown.dataset.link = encodeShareLink(request.walk);
    shown.dataset.current = String(sameWalk(request.walk, this.screen.walk));
    this.parts.gaitShown();
    this.markLatency(request, 'latencyMs');
  }
}

/** ", feet slid X m at their contact points (Y % of the distance)": measured in the replay with
 *  contact "manifold", else from its trace's manifold contacts (which every trace carries). */
function contactSlipText(replay: SimulationResult): string {
  const d = replay.diagnostics;
  const slip =
    d.contactSlip ?? (replay.trace ? gaitFromTrace(replay.trace, replay.reference, 'manifold').contactSlip : undefined);
  if (slip === undefined) return '';
  const share = Math.abs(d.distance) > 0 ? ` (${((100 * slip) / Math.abs(d.distance)).toFixed(0)} % of the distance)` : '';
  return `, feet slid ${slip.toFixed(2)} m at their contact points${share}`;
}
