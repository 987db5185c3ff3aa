// Every ammo object made with `new` lives in wasm memory until Ammo.destroy (a world never freed
// leaks about 3.5 MiB: docs/MODEL.md §11). The one owner of what a world creates: it records each
// object and each undo action (removing a body from its world) and undoes them in reverse order, so
// that bodies leave the world before they are freed and the world goes before its dispatcher,
// broadphase, solver and configuration.
import type { AmmoModule } from './ammo.ts';

/** An action to run at release time, told apart from an owned ammo object. */
class ReleaseAction {
  constructor(readonly run: () => void) {}
}

export class AmmoOwner {
  /** Objects and actions in creation order; released from the end. */
  private readonly owned: (object | ReleaseAction)[] = [];

  constructor(private readonly ammo: AmmoModule) {}

  /** Takes ownership of an object made with `new Ammo.X(...)`; returns it. */
  own<T extends object>(object: T): T {
    this.owned.push(object);
    return object;
  }

  /** Registers an action to run at release time, in reverse order with the frees (e.g. removeRigidBody). */
  onRelease(action: () => void): void {
    this.owned.push(new ReleaseAction(action));
  }

  /** Number of pending frees and actions (for tests). */
  get pending(): number {
    return this.owned.length;
  }

  /** Frees everything, last created first. Safe to call twice, and after a release that threw. */
  release(): void {
    for (let item = this.owned.pop(); item !== undefined; item = this.owned.pop()) {
      if (item instanceof ReleaseAction) item.run();
      else this.ammo.destroy(item);
    }
  }
}
