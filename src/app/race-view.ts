// The race: the gallery's walkers (and the walker on screen) in one ammo.js world (src/physics/race.ts),
// simulated here on the main thread in real time, a few humanoids being cheap (about 25 µs a step
// each), drawn in the 3D view. In one lane the gallery starts in reverse order (it lists the best
// first), so the best start at the back and must get past the others; side by side they never touch.
import { Group, Vector3 } from 'three';
import { loadAmmoBrowser } from '../physics/ammo-browser.ts';
import type { AmmoModule } from '../physics/ammo.ts';
import { MAX_RACERS, RaceWorld, type LaneMode, type RaceEntrant } from '../physics/race.ts';
import { featuredInOrder } from '../core/presets.ts';
import { byId, element } from './controls.ts';
import { bodyGeometry, type BodyGeometry } from './body-geometry.ts';
import { WalkerFigures } from './crowd-figures.ts';
import { parsePresets } from './files.ts';
import type { Notices } from './notices.ts';
import type { Walk } from './share.ts';
import { crowdReach, type Reach, type ViewLayer } from './view3d.ts';

/** Longest race, simulated s (then it holds its last state until stopped). */
export const RACE_SECONDS = 60;
/** Most physics steps in one frame (a slow frame does not make the next one slower still). */
const MAX_STEPS_PER_FRAME = 24;
/** Least time between two updates of the standings, ms. */
const STANDINGS_MS = 250;
/** Each runner's pelvis colour, in start order. */
export const RACE_COLOURS = [0x1b9e77, 0xd95f02, 0x7570b3, 0xe7298a, 0x66a61e, 0xe6ab02, 0xa6761d, 0x444444] as const;

export interface RaceParts {
  notices: Notices;
  /** The view's container: carries the test hooks data-race-* (walkers, time, contacts). */
  host: HTMLElement;
  /** The walker on screen, offered as a runner. */
  onScreen(): Walk | null;
  /** A race begins (the population view steps aside). */
  starting(): void;
}

interface Candidate {
  name: string;
  walk: () => Walk | null;
  box: HTMLInputElement;
}

export class RaceView implements ViewLayer {
  readonly object = new Group();
  /** One set of figures per body in the race (a race may mix the thesis's humanoid and the person). */
  private figures: WalkerFigures[] = [];
  private race: RaceWorld | null = null;
  private ammo: Promise<AmmoModule> | null = null;
  private candidates: Candidate[] = [];
  private listed = false;
  private accumulator = 0;
  private lastStandings = 0;
  private poses = new Float64Array(0);
  /** Where each runner's poses start in `poses`, and which figures (and instance) draw it. */
  private drawnBy: { at: number; figures: WalkerFigures; instance: number }[] = [];
  private readonly pelvises: Vector3[] = Array.from({ length: MAX_RACERS }, () => new Vector3());
  reach: Reach | undefined;
  /** Side by side, the lanes are seen from behind and above, across the view; in one lane, from the side. */
  viewFrom: Vector3 | null = null;
  private readonly button = byId<HTMLButtonElement>('race-start');
  private readonly status = byId('race-status');
  private readonly standings = byId('race-standings');

  constructor(private readonly parts: RaceParts) {
    const panel = byId<HTMLDetailsElement>('race-panel');
    panel.addEventListener('toggle', () => {
      if (panel.open) void this.listWalkers();
    });
    this.button.addEventListener('click', () => (this.race ? this.stop() : void this.start()));
  }

  get active(): boolean {
    return this.race !== null;
  }

  /** The race's own clock, s. */
  get time(): number {
    return this.race?.time ?? 0;
  }

  get duration(): number {
    return RACE_SECONDS;
  }

  /** The runners offered: the walker on screen, then the gallery; the gallery's first three featured
   *  walkers (its first row, the type-8 opener first) ticked. */
  async listWalkers(): Promise<void> {
    if (this.listed) return;
    this.listed = true;
    const list = byId('race-walkers');
    let presets: ReturnType<typeof parsePresets>['presets'] = [];
    try {
      const response = await fetch('./presets.json', { cache: 'no-cache' });
      if (response.ok) presets = parsePresets(await response.json()).presets;
    } catch {
      // no gallery: the walker on screen can still race (alone)
    }
    const offer = (name: string, walk: () => Walk | null, checked: boolean): Candidate => {
      const box = element('input', { type: 'checkbox' });
      box.checked = checked;
      list.append(element('label', {}, ''));
      list.lastElementChild!.append(box, ` ${name}`);
      return { name, walk, box };
    };
    const ticked = new Set(featuredInOrder(presets).slice(0, 3));
    this.candidates = [
      offer('the walker on screen', () => this.parts.onScreen(), false),
      ...presets.map((preset) => offer(preset.name, () => preset, ticked.has(preset))),
    ];
  }

  async start(): Promise<void> {
    await this.listWalkers();
    const chosen = this.candidates.filter((c) => c.box.checked);
    if (chosen.length < 1 || chosen.length > MAX_RACERS) {
      this.status.textContent = `Tick 1 to ${MAX_RACERS} walkers to race (${chosen.length} ticked).`;
      return;
    }
    const lanes = byId<HTMLSelectElement>('race-lanes').value as LaneMode;
    // In one lane the gallery's best start at the back (the gallery lists the best first).
    const order = lanes === 'one-lane' ? [...chosen].reverse() : chosen;
    const entrants: RaceEntrant[] = [];
    for (const c of order) {
      const walk = c.walk();
      if (walk) entrants.push({ name: c.name, type: walk.type, genes: walk.genes, settings: walk.settings });
    }
    this.button.disabled = true;
    this.status.textContent = 'Loading the physics…';
    try {
      this.ammo ??= loadAmmoBrowser();
      const ammo = await this.ammo;
      this.parts.starting();
      this.race = new RaceWorld(ammo, entrants, { lanes, collide: byId<HTMLInputElement>('race-collide').checked });
      this.viewFrom = lanes === 'lanes' ? new Vector3(-0.9, 1.1, -1.6) : null;
    } catch (error) {
      this.ammo = null;
      this.status.textContent = '';
      this.parts.notices.show(
        `The race could not start: ${error instanceof Error ? error.message : String(error)}.`,
        'error',
        'race',
      );
      return;
    } finally {
      this.button.disabled = false;
    }
    this.parts.notices.clear('race');
    this.drawRunners(this.race);
    this.accumulator = 0;
    this.lastStandings = 0;
    this.button.textContent = 'Stop the race';
    const notes = this.race.notes.length > 0 ? ` ${this.race.notes.join('; ')}.` : '';
    this.status.textContent = `${entrants.length} walkers in one world at 1/${Math.round(1 / this.race.dt)} s, ${lanes === 'lanes' ? 'side by side' : 'in one lane'}, collisions between them ${this.race.options.collide ? 'on' : 'off'}.${notes}`;
    this.parts.host.dataset.raceWalkers = String(entrants.length);
    this.showStandings();
  }

  stop(): void {
    if (this.race) byId('race-clock').textContent += ` Stopped at ${this.race.time.toFixed(1)} s.`;
    this.race?.destroy();
    this.race = null;
    this.dropFigures();
    this.button.textContent = 'Start the race';
    delete this.parts.host.dataset.raceWalkers;
  }

  /** Steps the race by `walkSeconds` (0 while the replay bar is paused; × its speed). */
  update(walkSeconds: number): readonly Vector3[] {
    const race = this.race!;
    this.accumulator += walkSeconds;
    for (let n = 0; this.accumulator >= race.dt && n < MAX_STEPS_PER_FRAME && race.time < RACE_SECONDS; n++) {
      race.step();
      this.accumulator -= race.dt;
    }
    if (race.time >= RACE_SECONDS) this.accumulator = 0;
    race.bodyPoses(this.poses);
    // The camera keeps every runner in frame, the leader and the last.
    this.drawnBy.forEach(({ at, figures, instance }, i) => {
      figures.place(instance, this.poses, at);
      figures.rootOf(this.poses, at, this.pelvises[i]!);
    });
    for (const figures of this.figures) figures.commit();
    const now = performance.now();
    if (now - this.lastStandings > STANDINGS_MS) {
      this.lastStandings = now;
      this.showStandings();
    }
    return this.pelvises.slice(0, race.size);
  }

  /** Figures for the race's runners, each drawn from its own body: one set per body, an instance
   *  per runner of it, in the runner's colour. */
  private drawRunners(race: RaceWorld): void {
    this.dropFigures();
    const byBody = new Map<string, { geometry: BodyGeometry; runners: number[] }>();
    for (let i = 0; i < race.size; i++) {
      const body = race.bodyOf(i);
      const group = byBody.get(body.name);
      if (group) group.runners.push(i);
      else byBody.set(body.name, { geometry: bodyGeometry(body), runners: [i] });
    }
    this.poses = new Float64Array(race.poseFloats);
    this.drawnBy = new Array(race.size);
    for (const group of byBody.values()) {
      const figures = new WalkerFigures(group.runners.length, { opacity: 1, shadows: true }, group.geometry);
      figures.count = group.runners.length;
      group.runners.forEach((runner, instance) => {
        figures.setColours(instance, RACE_COLOURS[runner % RACE_COLOURS.length]!);
        this.drawnBy[runner] = { at: race.poseOffset(runner), figures, instance };
      });
      this.object.add(figures.object);
      this.figures.push(figures);
    }
    this.reach = crowdReach([...byBody.values()].map((g) => g.geometry));
  }

  private dropFigures(): void {
    for (const figures of this.figures) figures.dispose();
    this.figures = [];
    this.drawnBy = [];
  }

  /** The runners by distance walked, and the test hooks. */
  private showStandings(): void {
    const race = this.race;
    if (!race) return;
    const host = this.parts.host.dataset;
    host.raceTime = race.time.toFixed(2);
    host.raceContacts = String(race.contactsBetweenHumanoids);
    const runners = Array.from({ length: race.size }, (_, i) => ({
      i,
      name: race.entrantName(i),
      distance: race.sampleOf(i).pelvis[2] - (race.referenceOf(i).pelvisStartZ ?? 0),
    })).sort((a, b) => b.distance - a.distance);
    this.standings.replaceChildren(
      ...runners.map((r) => {
        const swatch = element('span', {
          class: 'swatch',
          style: `background:#${RACE_COLOURS[r.i % RACE_COLOURS.length]!.toString(16).padStart(6, '0')}`,
        });
        const item = element('li', {}, '');
        item.append(swatch, ` ${r.name}: ${r.distance.toFixed(1)} m`);
        return item;
      }),
    );
    const finished = race.time >= RACE_SECONDS ? ` Finished (${RACE_SECONDS} s).` : '';
    byId('race-clock').textContent =
      `${race.time.toFixed(1)} s · contact points between walkers: ${race.touching} now, ${race.contactsBetweenHumanoids} summed over the steps.${finished}`;
  }
}
