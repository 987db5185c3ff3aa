// The replay bar under the 3D view: play/pause (and Space on the view), the time scrubber, speed,
// follow camera and the replay's length. Owns no walk: a new replay length asks for one.
import { REPLAY_SECONDS } from '../physics/replay.ts';
import { byId } from './controls.ts';
import type { WalkerView } from './view3d.ts';

/** Replay lengths the page accepts, s. */
const REPLAY_SECONDS_RANGE = { min: 1, max: 120 } as const;
/** Least time between two clock updates of the bar, ms (the DOM needs no more than 10 a second). */
const CLOCK_UPDATE_MS = 100;

export class ReplayControls {
  /** Simulated time of the replay, s (at least the evaluation's): by default the judging replay's,
   *  so that the gait shown is the classifier's over it. */
  seconds: number = REPLAY_SECONDS;
  private scrubbing = false;
  private lastClockShown = 0;
  private readonly playButton = byId<HTMLButtonElement>('play');
  private readonly scrub = byId<HTMLInputElement>('scrub');
  private readonly time = byId('replay-time');

  /** `onLength()` when the user sets another replay length. */
  constructor(
    private readonly view: WalkerView,
    onLength: () => void,
  ) {
    this.playButton.addEventListener('click', () => this.togglePlay());
    view.canvas.addEventListener('keydown', (event) => {
      if (event.key === ' ') {
        event.preventDefault();
        this.togglePlay();
      }
    });
    this.scrub.addEventListener('pointerdown', () => (this.scrubbing = true));
    this.scrub.addEventListener('pointerup', () => (this.scrubbing = false));
    this.scrub.addEventListener('input', () => view.seek(Number(this.scrub.value)));
    byId<HTMLSelectElement>('speed').addEventListener('change', (event) =>
      view.setSpeed(Number((event.target as HTMLSelectElement).value)),
    );
    byId<HTMLInputElement>('follow').addEventListener(
      'change',
      (event) => (view.followCamera = (event.target as HTMLInputElement).checked),
    );
    byId<HTMLInputElement>('replay-seconds').addEventListener('change', (event) => {
      const input = event.target as HTMLInputElement;
      const value = Number(input.value);
      if (!Number.isFinite(value) || value < REPLAY_SECONDS_RANGE.min || value > REPLAY_SECONDS_RANGE.max) {
        input.value = String(this.seconds);
        return;
      }
      this.seconds = value;
      onLength();
    });
    view.onFrame = (clock) => {
      const now = performance.now();
      if (now - this.lastClockShown < CLOCK_UPDATE_MS) return;
      this.lastClockShown = now;
      if (!this.scrubbing) {
        this.scrub.max = String(clock.duration);
        this.scrub.value = String(Math.min(clock.time, clock.duration));
      }
      this.time.textContent = `${Math.min(clock.time, clock.duration).toFixed(2)} s`;
    };
  }

  private togglePlay(): void {
    this.view.setPlaying(!this.view.replay.playing);
    this.playButton.textContent = this.view.replay.playing ? 'Pause' : 'Play';
  }
}
