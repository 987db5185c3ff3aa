// Fast-forward: while the evolution runs, the 3D view stops drawing (and the live walker stops
// stepping), so that the main thread is free to hand the workers their next genomes. The page
// times its generations with drawing and without and says how much faster it runs.
import { byId } from './controls.ts';
import type { LoopState } from './evolution-loop.ts';
import type { WalkerView } from './view3d.ts';

/** How often the mode is checked against the loop's state, ms. */
const CHECK_MS = 250;

interface Timing {
  generations: number;
  seconds: number;
}

/** Generations per minute from a timing, or null before any. */
function perMinute(t: Timing): number | null {
  return t.generations > 0 && t.seconds > 0 ? (60 * t.generations) / t.seconds : null;
}

export class FastForward {
  private readonly toggle = byId<HTMLInputElement>('fast-forward');
  private readonly note = byId('fast-forward-note');
  private readonly timing: Record<'drawing' | 'fast', Timing> = {
    drawing: { generations: 0, seconds: 0 },
    fast: { generations: 0, seconds: 0 },
  };
  /** Whether drawing was off for the whole of the generation under way. */
  private fastSince: number | null = null;

  constructor(
    private readonly view: WalkerView,
    private readonly state: () => LoopState,
  ) {
    this.toggle.addEventListener('change', () => this.apply());
    setInterval(() => this.apply(), CHECK_MS);
    this.render();
  }

  /** Whether the view is not drawing now. */
  get fast(): boolean {
    return this.toggle.checked && this.state() === 'running';
  }

  /** A generation took `seconds`: counted for the mode it ran in whole (one that straddles a
   *  switch counts for neither). */
  recordGeneration(seconds: number): void {
    const now = performance.now();
    const wholeFast = this.fast && this.fastSince !== null && now - this.fastSince >= seconds * 1000;
    const wholeDrawing = !this.fast && this.fastSince === null && now - this.drawingSince >= seconds * 1000;
    if (wholeFast) this.add('fast', seconds);
    else if (wholeDrawing) this.add('drawing', seconds);
    this.render();
  }

  private drawingSince = performance.now();

  private add(mode: 'drawing' | 'fast', seconds: number): void {
    this.timing[mode].generations++;
    this.timing[mode].seconds += seconds;
  }

  private apply(): void {
    const fast = this.fast;
    if (fast === (this.fastSince !== null)) return;
    if (fast) this.fastSince = performance.now();
    else {
      this.fastSince = null;
      this.drawingSince = performance.now();
    }
    this.view.setDrawing(!fast);
    this.render();
  }

  private render(): void {
    const drawing = perMinute(this.timing.drawing);
    const fast = perMinute(this.timing.fast);
    const figures = [
      fast === null ? null : `${fast.toFixed(1)} generations/min without drawing`,
      // "…without drawing, Y with" beside the fast figure; alone it names its unit.
      drawing === null
        ? null
        : fast === null
          ? `${drawing.toFixed(1)} generations/min with drawing`
          : `${drawing.toFixed(1)} with`,
    ].filter((f) => f !== null);
    const ratio = fast !== null && drawing !== null ? ` (${(fast / drawing).toFixed(2)}× as fast)` : '';
    this.note.textContent = this.fast
      ? `Fast-forward: the view is not drawn while the evolution runs${figures.length > 0 ? `; ${figures.join(', ')}${ratio}` : ''}.`
      : figures.length > 0
        ? `This run: ${figures.join(', ')}${ratio}.`
        : '';
    this.note.title = this.note.textContent;
    const d = this.note.dataset;
    d.fastPerMinute = fast === null ? '' : String(fast);
    d.drawingPerMinute = drawing === null ? '' : String(drawing);
    d.fast = String(this.fast);
  }
}
