// What goes on screen, from where: the run's best, a preset of the gallery, a share link, an
// imported genome file, a random genome; and the share/export/import buttons. Keeps the gallery.
import { randomGenes, typeInfo } from '../core/genome.ts';
import { featuredInOrder, openingPreset } from '../core/presets.ts';
import { Random } from '../core/random.ts';
import { parseJsonText } from '../core/schemas.ts';
import { message } from '../core/walk-files.ts';
import type { IndividualType } from '../core/types.ts';
import { byId, element } from './controls.ts';
import type { EvolutionPanel } from './evolution-panel.ts';
import { genomeJson, MAX_FILE_CHARACTERS, parseGenomeJson, parsePresets, presetSetup, type Preset } from './files.ts';
import type { Notices } from './notices.ts';
import { decodeShareLink, isShareLink, type Walk } from './share.ts';
import type { PageMemory } from './storage.ts';
import { sameWalk, type WalkerPanel } from './walker-panel.ts';

export interface WalkChooserParts {
  walker: WalkerPanel;
  evolution: EvolutionPanel;
  notices: Notices;
  download(name: string, type: string, text: string): void;
}

export class WalkChooser {
  private presets: Preset[] = [];

  constructor(private readonly parts: WalkChooserParts) {
    byId('show-best').addEventListener('click', () => this.showBest());
    byId('copy-link').addEventListener('click', () => this.copyLink());
    byId('export-genome').addEventListener('click', () => {
      const walk = parts.walker.screen.walk;
      parts.download(`walker-type${walk.type}.json`, 'application/json', genomeJson(walk, parts.walker.shownFitness()));
    });
    byId<HTMLInputElement>('import-genome').addEventListener(
      'change',
      (event) => void this.importFile(event.target as HTMLInputElement),
    );
    window.addEventListener('hashchange', () => this.applyHash(parts.walker.screen.walk));
    const hall = byId<HTMLSelectElement>('hall-of-fame');
    for (const event of ['focus', 'pointerdown'] as const) hall.addEventListener(event, () => this.listHallOfFame());
    hall.addEventListener('change', () => this.showHallOfFame(hall.value));
  }

  /** The hall of fame: every generation of the active run that found a new best. */
  listHallOfFame(): void {
    const hall = byId<HTMLSelectElement>('hall-of-fame');
    const run = this.parts.evolution.run;
    const chosen = hall.value;
    hall.replaceChildren(element('option', { value: '' }, run?.history.some((r) => r.newBest) ? 'choose a generation' : '—'));
    run?.history.forEach((record, i) => {
      if (record.newBest)
        hall.append(element('option', { value: String(i) }, `generation ${i + 1}: F ${record.best.toFixed(4)}`));
    });
    hall.value = [...hall.options].some((o) => o.value === chosen) ? chosen : '';
  }

  private showHallOfFame(value: string): void {
    const run = this.parts.evolution.run;
    const record = value === '' ? undefined : run?.history[Number(value)];
    if (!run || !record?.newBest) return;
    const walk: Walk = { type: run.settings.type, settings: run.settings.simulation, genes: record.newBest };
    this.parts.walker.show(walk, 'kept', `the run's best as it was at generation ${Number(value) + 1} (hall of fame)`);
  }

  showBest(): void {
    const best = this.parts.evolution.bestWalk();
    if (best) this.parts.walker.show(best, 'best', `generation ${this.parts.evolution.run!.history.length}`);
  }

  showPreset(preset: Preset): void {
    this.parts.evolution.followWalker(presetSetup(preset), `“${preset.name}”`);
    this.parts.walker.show(preset, 'preset', preset.name);
  }

  /** Start: the view follows the run's best from its first generation on; the walker it replaces is
   *  one click away. */
  followRun(): void {
    const { walker, notices, evolution } = this.parts;
    const before = walker.screen;
    walker.place({ ...before, source: 'best' });
    if (before.source === 'best') return;
    const name = before.source === 'preset' ? `“${before.detail}”` : 'the walker shown before';
    notices.show(
      `The view now follows the type-${evolution.activeType} run's best walker; ${name} is one click away.`,
      'info',
      'follow',
      [
        {
          label: `Show ${before.source === 'preset' ? before.detail : 'it'}`,
          run: () => {
            notices.clear('follow');
            walker.show(before.walk, before.source, before.detail);
          },
        },
      ],
    );
  }

  /** After the user picked another type: its run's best, else its first preset, else a random genome. */
  typeSelected(type: IndividualType): void {
    const { walker } = this.parts;
    if (walker.screen.walk.type !== type || walker.screen.source === 'best') {
      if (this.parts.evolution.bestWalk()) this.showBest();
      else {
        const preset = this.presets.find((p) => p.type === type);
        if (preset) this.showPreset(preset);
        else
          walker.show(
            { type, settings: walker.screen.walk.settings, genes: randomGenes(type, new Random(Date.now() >>> 0)) },
            'random',
            '',
          );
      }
    }
  }

  /** The first walker on screen: the link's, else the one remembered, else the run's best, else the
   *  gallery's opener (its first featured walker: the body with a trunk). */
  async open(memory: PageMemory | null): Promise<void> {
    const { walker, evolution } = this.parts;
    const fallback: Walk = memory?.onScreen ??
      evolution.bestWalk() ?? {
        type: evolution.activeType,
        settings: evolution.form.read().simulation,
        genes: randomGenes(evolution.activeType, new Random(1)),
      };
    walker.place({ walk: fallback, source: 'random', detail: '' });
    // The presets first: a walker on screen that is one is shown as it (and sets up the form).
    this.presets = await this.loadPresets();
    this.renderPresets();
    if (this.applyHash(fallback)) return;
    const remembered = memory?.onScreen ? this.presetOf(memory.onScreen) : undefined;
    const opener = openingPreset(this.presets);
    if (remembered) this.showPreset(remembered);
    else if (memory?.onScreen) walker.show(memory.onScreen, 'edited', '');
    else if (evolution.bestWalk()) this.showBest();
    else if (opener)
      this.showPreset(opener); // first open: the evolution panel starts on the preset's type and settings too
    else walker.show({ ...fallback, genes: randomGenes(fallback.type, new Random(Date.now() >>> 0)) }, 'random', '');
  }

  /** The preset a walk is, if any (a reload or a link of an unedited preset). */
  private presetOf(walk: Walk): Preset | undefined {
    return this.presets.find((preset) => sameWalk(preset, walk));
  }

  /** Shows the link's walker. A text that is no link of this page at all (another version, not a
   *  link) changes nothing on screen. @returns whether a walker of the link is shown. */
  private applyHash(fallback: Walk): boolean {
    if (!isShareLink(location.hash)) return false;
    const { notices, evolution, walker } = this.parts;
    const decoded = decodeShareLink(location.hash, fallback);
    const unread = decoded.walk === fallback;
    if (decoded.problems.length > 0) {
      notices.show(
        unread
          ? `This link is not one this page reads: ${decoded.problems.join('; ')}. The walker on screen is unchanged.`
          : `This link could not be read as it is: ${decoded.problems.join('; ')}. Showing the nearest valid walker instead (${decoded.repairs.join('; ') || 'nothing changed'}).`,
        'error',
        'link',
      );
    } else {
      notices.clear('link');
    }
    if (unread) {
      if (!walker.hasShown) return false; // first open: the page opens as without a link
      walker.refresh(); // puts the walker's own link back in the address bar
      return true;
    }
    const best = evolution.bestWalk();
    const preset = decoded.problems.length === 0 ? this.presetOf(decoded.walk) : undefined;
    if (best && sameWalk(best, decoded.walk)) walker.show(decoded.walk, 'best', `generation ${evolution.run!.history.length}`);
    else if (preset) this.showPreset(preset);
    else {
      evolution.followWalker(presetSetup(decoded.walk), 'the walker from the link');
      walker.show(decoded.walk, 'link', decoded.problems.length > 0 ? 'repaired: the nearest valid walker' : '');
    }
    return true;
  }

  private async importFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    const { notices, evolution, walker } = this.parts;
    const name = file.name.length > 60 ? `${file.name.slice(0, 57)}…` : file.name;
    try {
      if (file.size > MAX_FILE_CHARACTERS) throw new Error(`too large (${file.size} bytes)`);
      const read = parseGenomeJson(await file.text());
      notices.clear('import');
      if (read.ignored.length > 0) notices.show(`${name}: ${read.ignored.join('; ')}.`, 'warning', 'import');
      evolution.followWalker(presetSetup(read.walk, read.optimizer), `the walker of ${name}`);
      walker.show(read.walk, 'file', name);
    } catch (error) {
      notices.show(
        `${name} is not a genome this page reads: ${error instanceof Error ? error.message : String(error)}.`,
        'error',
        'import',
      );
    }
  }

  private copyLink(): void {
    const { notices } = this.parts;
    const url = location.href;
    navigator.clipboard?.writeText(url).then(
      () => notices.show('Share link copied.', 'info', 'copy'),
      () => notices.show(`Copy this link: ${url}`, 'info', 'copy'),
    ) ?? notices.show(`Copy this link: ${url}`, 'info', 'copy');
  }

  private async loadPresets(): Promise<Preset[]> {
    const { notices } = this.parts;
    const unavailable = (why: string) => {
      notices.show(`The gallery did not load (${why}); the page works without it.`, 'warning', 'presets');
      return [];
    };
    let response: Response;
    try {
      response = await fetch('./presets.json', { cache: 'no-cache' });
    } catch {
      return unavailable('no connection to the server');
    }
    if (!response.ok) return unavailable(`presets.json: HTTP ${response.status}`);
    let data: unknown;
    try {
      data = parseJsonText(await response.text());
    } catch (error) {
      return unavailable(`presets.json is ${message(error)}`);
    }
    const parsed = parsePresets(data);
    const faults = [...parsed.skipped, ...parsed.ignored];
    if (faults.length > 0)
      notices.show(
        `Presets: ${parsed.skipped.length} skipped, ${parsed.ignored.length} fields ignored (${faults[0]}).`,
        'warning',
        'presets',
      );
    return parsed.presets;
  }

  /** The gallery: the featured walkers named for what they do, the research runs behind "more". */
  private renderPresets(): void {
    const button = (preset: Preset, label: string) => {
      const title = [preset.name, preset.description, typeInfo(preset.type).label].filter((t) => t !== '').join(' — ');
      const node = element('button', { type: 'button', title }, label);
      if (preset.fitness !== null) node.append(element('span', { class: 'muted' }, ` F ${preset.fitness.toFixed(3)}`));
      node.addEventListener('click', () => this.showPreset(preset));
      return node;
    };
    const featured = featuredInOrder(this.presets);
    const others = this.presets.filter((p) => p.featured === null);
    byId('presets').replaceChildren(...featured.map((p) => button(p, p.featured!)));
    byId('presets-more-count').textContent = String(others.length);
    byId('presets-more-list').replaceChildren(...others.map((p) => button(p, p.name)));
    byId('presets-more').hidden = others.length === 0;
    byId('presets-section').hidden = this.presets.length === 0;
  }
}
