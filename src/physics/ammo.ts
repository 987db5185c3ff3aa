// The only place that initialises ammo.js. Hosts (Node, page, worker) say where the wasm is.
import AmmoInit from 'ammojs-typed/wasm';

export type AmmoModule = typeof AmmoInit;

export interface AmmoSource {
  /** The .wasm bytes (Node: read from disk; Node's fetch cannot read a file path). */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** URL of the emitted .wasm asset (page and workers). */
  wasmUrl?: string;
  /** The .wasm compiled already (the page compiles it once and hands it to every worker). */
  wasmModule?: WebAssembly.Module;
}

let loading: Promise<AmmoModule> | undefined;

/** Loads ammo.js once per realm (thread); later calls return the same module. */
export function loadAmmo(source: AmmoSource): Promise<AmmoModule> {
  if (!loading) {
    const options: Record<string, unknown> = {};
    if (source.wasmBinary) options.wasmBinary = source.wasmBinary;
    if (source.wasmModule) {
      const module = source.wasmModule;
      // Emscripten's hook: instantiate from the module given instead of fetching and compiling.
      options.instantiateWasm = (imports: WebAssembly.Imports, receive: (instance: WebAssembly.Instance) => void) => {
        void WebAssembly.instantiate(module, imports).then(receive);
        return {};
      };
    }
    if (source.wasmUrl) {
      const url = source.wasmUrl;
      options.locateFile = (path: string) => (path.endsWith('.wasm') ? url : path);
    }
    // ammo.js reads its module options from its argument; `this` must be an object in strict mode.
    loading = (AmmoInit as unknown as (this: object, module: object) => Promise<AmmoModule>).call(options, options).catch((error: unknown) => {
      loading = undefined;
      throw error;
    });
  }
  return loading;
}
