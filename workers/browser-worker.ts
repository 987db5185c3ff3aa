// Web Worker host of the evaluator. The page may first send {op: 'init', wasm} with ammo.js's wasm
// compiled once for all workers; a worker that gets a request first compiles the wasm itself.
/// <reference lib="webworker" />
import { loadAmmoBrowser } from '../src/physics/ammo-browser.ts';
import type { AmmoModule } from '../src/physics/ammo.ts';
import { respond } from './evaluator.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope;
let ammo: Promise<AmmoModule> | null = null;
scope.onmessage = (event: MessageEvent<unknown>) => {
  const data = event.data as { op?: unknown; wasm?: unknown } | null;
  if (data !== null && typeof data === 'object' && data.op === 'init') {
    ammo ??= loadAmmoBrowser(data.wasm instanceof WebAssembly.Module ? data.wasm : undefined);
    return;
  }
  ammo ??= loadAmmoBrowser();
  void respond(ammo, event.data).then(({ response, transfer }) => scope.postMessage(response, transfer));
};
