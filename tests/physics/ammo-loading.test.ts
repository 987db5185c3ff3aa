import { describe, expect, it } from 'vitest';
import { silenceProfilerClock, silencedImports } from '../../src/physics/ammo.ts';
import { ammoPromise } from './ammo.ts';

describe('loading ammo.js', () => {
  it("replaces exactly the imports that read the wall clock for Bullet's profiler", () => {
    // Function expressions, as emscripten writes its imports: the silencer reads their source.
    // biome-ignore lint/complexity/useArrowFunction: the source text is what is tested
    const clock = function () {
      return Date.now();
    };
    // biome-ignore lint/complexity/useArrowFunction: the source text is what is tested
    const other = function () {
      return 42;
    };
    // biome-ignore lint/complexity/useArrowFunction: the source text is what is tested
    const withArgument = function (a: number) {
      return Date.now() + a;
    };
    const imports = { a: { d: clock, e: other, f: withArgument, g: 7 } };
    expect(silenceProfilerClock(imports)).toEqual(['a.d']);
    expect((imports.a.d as () => number)()).toBe(0);
    // A wasm function (native code), so the clock read stays inside wasm.
    expect(String(imports.a.d)).toMatch(/\[native code\]/);
    expect(imports.a.e).toBe(other);
    expect(imports.a.f).toBe(withArgument);
    expect(imports.a.g).toBe(7);
  });

  it('finds the one profiler clock in the shipped ammo.js', async () => {
    await ammoPromise;
    expect(silencedImports).toHaveLength(1);
  });
});
