// Page and Web Worker host: Vite emits the .wasm as an asset and gives its URL.
import wasmUrl from 'ammojs-typed/ammo.wasm.wasm?url';
import { loadAmmo, type AmmoModule } from './ammo.ts';

/** ammo.js, from the module compiled already when given, else fetched and compiled here. */
export function loadAmmoBrowser(wasmModule?: WebAssembly.Module): Promise<AmmoModule> {
  return loadAmmo(wasmModule ? { wasmModule, wasmUrl } : { wasmUrl });
}

/** Compiles the ammo.js wasm once (the page hands the module to each worker). */
export async function compileAmmoWasm(): Promise<WebAssembly.Module> {
  try {
    return await WebAssembly.compileStreaming(fetch(wasmUrl));
  } catch {
    // A server that does not send application/wasm: compile from the bytes.
    return WebAssembly.compile(await (await fetch(wasmUrl)).arrayBuffer());
  }
}
