// Page and Web Worker host: Vite emits the .wasm as an asset and gives its URL.
import wasmUrl from 'ammojs-typed/ammo.wasm.wasm?url';
import { loadAmmo, type AmmoModule } from './ammo.ts';

/** ammo.js, from the module compiled already when given, else fetched and compiled here. */
export function loadAmmoBrowser(wasmModule?: WebAssembly.Module): Promise<AmmoModule> {
  return loadAmmo(wasmModule ? { wasmModule, wasmUrl } : { wasmUrl });
}

let compiled: Promise<WebAssembly.Module> | null = null;

/** Compiles the ammo.js wasm once per realm (the page hands the module to each worker and to its
 *  own live walker); a failed compile is tried again on the next call. */
export function compileAmmoWasm(): Promise<WebAssembly.Module> {
  compiled ??= compile().catch((error: unknown) => {
    compiled = null;
    throw error;
  });
  return compiled;
}

async function compile(): Promise<WebAssembly.Module> {
  try {
    return await WebAssembly.compileStreaming(fetch(wasmUrl));
  } catch {
    // A server that does not send application/wasm: compile from the bytes.
    return WebAssembly.compile(await (await fetch(wasmUrl)).arrayBuffer());
  }
}
