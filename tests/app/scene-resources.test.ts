import { BoxGeometry, Group, Mesh, MeshStandardMaterial, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { disposeSceneResources } from '../../src/app/scene-resources.ts';

type Disposable = BoxGeometry | MeshStandardMaterial | Texture;

/** Counts three.js 'dispose' events per resource. */
function watch<T extends Disposable>(resource: T, log: Map<Disposable, number>): T {
  log.set(resource, 0);
  (resource as Texture).addEventListener('dispose', () => log.set(resource, log.get(resource)! + 1));
  return resource;
}

describe('disposeSceneResources', () => {
  it('disposes every geometry, material and texture in the tree once, shared or nested', () => {
    const log = new Map<Disposable, number>();
    const shared = watch(new MeshStandardMaterial(), log);
    const texture = watch(new Texture(), log);
    const labelled = watch(new MeshStandardMaterial({ map: texture }), log);
    const geometries = [0, 1, 2].map(() => watch(new BoxGeometry(), log));
    const root = new Group();
    const limb = new Group();
    limb.add(new Mesh(geometries[0]!, shared), new Mesh(geometries[1]!, shared));
    root.add(limb, new Mesh(geometries[2]!, [labelled, shared]));

    expect(disposeSceneResources(root)).toBe(6);
    expect([...log.values()]).toEqual([1, 1, 1, 1, 1, 1]);
  });

  it('leaves an empty tree alone', () => {
    expect(disposeSceneResources(new Group())).toBe(0);
  });
});
