// Many walkers of one body drawn at once (the population's ghosts, a race's runners): one instanced
// mesh per shape of the body's drawing (body-geometry.ts, from the description the physics builds),
// an instance per walker, so a crowd of 50 costs a handful of draw calls. Rendering only; poses come
// as the physics' frames (the body's bodies × POSE_STRIDE floats).
import {
  CapsuleGeometry,
  MeshBasicMaterial,
  Color,
  DynamicDrawUsage,
  Group,
  InstancedMesh,
  Matrix4,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type BufferGeometry,
} from 'three';
import { POSE_STRIDE, THESIS_GEOMETRY, type BodyGeometry, type ShapePlacement } from './body-geometry.ts';
import { disposeSceneResources } from './scene-resources.ts';

export interface FigureStyle {
  /** 1: opaque; below: translucent (drawn without writing depth, so ghosts show through each other). */
  opacity: number;
  shadows: boolean;
  /** Fewer triangles and no lighting (flat colours): for crowds of ghosts, which a CPU rasteriser
   *  (no GPU) draws dearly. */
  light?: boolean;
}

/** The walker's colours (as the view's own walker): left side blue, right orange. */
export const SIDE_COLOURS = { left: 0x2f6db5, right: 0xd0722a } as const;

interface ShapeSlot {
  body: number;
  mesh: InstancedMesh;
  /** The shape's placement in its body's frame. */
  local: Matrix4;
  side: 'left' | 'right' | 'middle';
}

export class WalkerFigures {
  readonly object = new Group();
  private readonly slots: ShapeSlot[] = [];
  private readonly bodyMatrix = new Matrix4();
  private readonly matrix = new Matrix4();
  private readonly position = new Vector3();
  private readonly rotation = new Quaternion();
  private readonly unit = new Vector3(1, 1, 1);
  private readonly colour = new Color();
  private shown = 0;
  /** Floats in one walker's pose frame of this body. */
  readonly frameFloats: number;

  constructor(
    readonly capacity: number,
    style: FigureStyle,
    readonly geometry: BodyGeometry = THESIS_GEOMETRY,
  ) {
    this.frameFloats = geometry.bodies.length * POSE_STRIDE;
    const look = { color: 0xffffff, transparent: style.opacity < 1, opacity: style.opacity, depthWrite: style.opacity >= 1 };
    const material = style.light ? new MeshBasicMaterial(look) : new MeshStandardMaterial({ ...look, roughness: 0.55 });
    const detail = style.light ? 0.5 : 1;
    geometry.bodies.forEach(({ name, shapes }, body) => {
      for (const shape of shapes) {
        const mesh = new InstancedMesh(shapeGeometry(shape, detail), material, capacity);
        mesh.instanceMatrix.setUsage(DynamicDrawUsage);
        mesh.castShadow = style.shadows;
        mesh.receiveShadow = style.shadows;
        mesh.frustumCulled = false; // instances move far from the geometry's own bounds
        mesh.count = 0;
        const rotation = new Quaternion(...shape.rotation);
        if (shape.kind === 'capsuleZ') rotation.multiply(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 2));
        const local = new Matrix4().compose(new Vector3(...shape.offset), rotation, this.unit);
        // What is of neither side (the thesis's pelvis, the person's trunk) takes the walker's own colour.
        const side = name.startsWith('left') ? 'left' : name.startsWith('right') ? 'right' : 'middle';
        this.slots.push({ body, mesh, local, side });
        this.object.add(mesh);
      }
    });
  }

  /** Walkers drawn (the first `n` instances). */
  get count(): number {
    return this.shown;
  }

  set count(n: number) {
    this.shown = Math.max(0, Math.min(this.capacity, n));
    for (const slot of this.slots) slot.mesh.count = this.shown;
  }

  /** Walker i's colours: its middle (the pelvis or trunk: telling walkers apart) `own`, its legs as
   *  the view's walker's. */
  setColours(i: number, own: number): void {
    for (const slot of this.slots) {
      this.colour.setHex(slot.side === 'middle' ? own : SIDE_COLOURS[slot.side]);
      slot.mesh.setColorAt(i, this.colour);
      if (slot.mesh.instanceColor) slot.mesh.instanceColor.needsUpdate = true;
    }
  }

  /** Places walker i from a pose frame starting at `at` in `poses`, moved by `shiftX` m (a lane). */
  place(i: number, poses: ArrayLike<number>, at: number, shiftX = 0): void {
    for (const slot of this.slots) {
      const b = at + slot.body * POSE_STRIDE;
      this.position.set(poses[b]! + shiftX, poses[b + 1]!, poses[b + 2]!);
      this.rotation.set(poses[b + 3]!, poses[b + 4]!, poses[b + 5]!, poses[b + 6]!);
      this.bodyMatrix.compose(this.position, this.rotation, this.unit);
      slot.mesh.setMatrixAt(i, this.matrix.multiplyMatrices(this.bodyMatrix, slot.local));
    }
  }

  /** The root body's position (the camera frames it) in a pose frame starting at `at`, into `out`. */
  rootOf(poses: ArrayLike<number>, at: number, out: Vector3, shiftX = 0): Vector3 {
    const b = at + this.geometry.root * POSE_STRIDE;
    return out.set(poses[b]! + shiftX, poses[b + 1]!, poses[b + 2]!);
  }

  /** Hands the placed instances to the GPU (once per frame, after place()). */
  commit(): void {
    for (const slot of this.slots) slot.mesh.instanceMatrix.needsUpdate = true;
  }

  dispose(): void {
    disposeSceneResources(this.object);
    this.object.removeFromParent();
  }
}

/** A shape's mesh; `detail` scales its segments (1: as the view's own walker's, a little coarser). */
function shapeGeometry(shape: ShapePlacement, detail: number): BufferGeometry {
  const n = (segments: number) => Math.max(3, Math.round(segments * detail));
  return shape.kind === 'sphere'
    ? new SphereGeometry(shape.radius, n(16), n(12))
    : new CapsuleGeometry(shape.radius, shape.segment, n(6), n(14));
}
