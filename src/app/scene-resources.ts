// GPU resources of a three.js scene: geometries, materials and their textures live on the GPU until
// disposed, whatever becomes of the objects that use them.
import { Mesh, type Material, type Object3D, type Texture } from 'three';

function texturesOf(material: Material): Texture[] {
  return Object.values(material).filter((value): value is Texture => (value as Texture | null)?.isTexture === true);
}

/**
 * Disposes every geometry, material and material texture under `root` (each once, however many meshes
 * share it) and returns how many resources were disposed.
 */
export function disposeSceneResources(root: Object3D): number {
  const resources = new Set<{ dispose(): void }>();
  root.traverse((object) => {
    if (!(object instanceof Mesh)) return;
    resources.add(object.geometry);
    const materials: Material[] = Array.isArray(object.material) ? object.material : [object.material];
    for (const material of materials) {
      resources.add(material);
      for (const texture of texturesOf(material)) resources.add(texture);
    }
  });
  for (const resource of resources) resource.dispose();
  return resources.size;
}
