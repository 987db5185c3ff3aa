// The only place that initialises ammo.js. Hosts (Node, page, worker) say where the wasm is.
import AmmoInit from 'ammojs-typed/wasm';

export type AmmoModule = typeof AmmoInit;

export interface AmmoSource {
  /** The .wasm bytes (Node: read from disk; Node's fetch cannot read a file path). */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** URL of the emitted .wasm asset (page and workers). */
  wasmUrl?: string;
  /** The wasm already compiled (e.g. once on the page and posted to each worker): no compile here. */
  wasmModule?: WebAssembly.Module;
}

type ImportTable = Record<string, unknown>;

/** A wasm function `() -> f64` that returns 0: a call from wasm to wasm, not across into JS (which
 *  costs about 1 % of an evaluation at Bullet's rate of clock reads; docs/speed.md "The profile, and the clock"). */
function constantClock(): () => number {
  // The whole module: type () -> f64; one function; exported as "now"; its body `f64.const 0`.
  // biome-ignore format: the module's sections, one a line
  const bytes = new Uint8Array([
    0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00,
    0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7c,
    0x03, 0x02, 0x01, 0x00,
    0x07, 0x07, 0x01, 0x03, 0x6e, 0x6f, 0x77, 0x00, 0x00,
    0x0a, 0x0d, 0x01, 0x0b, 0x00, 0x44, 0, 0, 0, 0, 0, 0, 0, 0, 0x0b,
  ]);
  const instance = new WebAssembly.Instance(new WebAssembly.Module(bytes));
  return instance.exports.now as () => number;
}

/** Bullet's built-in profiler (BT_PROFILE, compiled into ammo.js) reads the wall clock several
 *  times per stepSimulation through a wasm → JS call to Date.now(): 8 % of an evaluation's time,
 *  measured with `node --cpu-prof` (docs/speed.md "The profile, and the clock"). The profile is never read and nothing in the
 *  dynamics depends on it, so those imports are replaced by a constant clock. Returns the names
 *  replaced; ammo.js 1.1.0 has exactly one. */
export function silenceProfilerClock(imports: Record<string, ImportTable>): string[] {
  const replaced: string[] = [];
  for (const [moduleName, table] of Object.entries(imports)) {
    for (const [name, value] of Object.entries(table)) {
      if (
        typeof value === 'function' &&
        value.length === 0 &&
        /^function\s*\(\)\s*\{\s*return Date\.now\(\)\s*;?\s*\}$/.test(String(value))
      ) {
        table[name] = constantClock();
        replaced.push(`${moduleName}.${name}`);
      }
    }
  }
  return replaced;
}

async function instantiate(source: AmmoSource, imports: WebAssembly.Imports): Promise<WebAssembly.Instance> {
  if (source.wasmModule) return WebAssembly.instantiate(source.wasmModule, imports);
  const bytes = (source.wasmBinary ?? (await (await fetch(source.wasmUrl!)).arrayBuffer())) as BufferSource;
  const { instance } = await WebAssembly.instantiate(bytes, imports);
  return instance;
}

let loading: Promise<AmmoModule> | undefined;
/** The profiler-clock imports replaced when this realm's ammo.js was instantiated. */
export let silencedImports: readonly string[] = [];

/** Loads ammo.js once per realm (thread); later calls return the same module. */
export function loadAmmo(source: AmmoSource): Promise<AmmoModule> {
  if (!source.wasmBinary && !source.wasmUrl && !source.wasmModule)
    return Promise.reject(new Error('loadAmmo: no wasm source given'));
  if (!loading) {
    let failed: (error: unknown) => void = () => {};
    const failure = new Promise<never>((_, reject) => (failed = reject));
    const options = {
      // Emscripten's hook: we instantiate, so that the imports can be adjusted first.
      instantiateWasm(imports: Record<string, ImportTable>, receive: (instance: WebAssembly.Instance) => void) {
        silencedImports = silenceProfilerClock(imports);
        instantiate(source, imports as WebAssembly.Imports).then(receive, failed);
        return {};
      },
    };
    // ammo.js reads its module options from its argument; `this` must be an object in strict mode.
    const init = (AmmoInit as unknown as (this: object, module: object) => Promise<AmmoModule>).call(options, options);
    loading = Promise.race([init, failure]).catch((error: unknown) => {
      loading = undefined;
      throw error;
    });
  }
  return loading;
}
