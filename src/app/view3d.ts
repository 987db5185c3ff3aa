// The three.js view: the walker's five bodies replayed from recorded poses, on a ground marked every
// metre, lit with shadows, the camera keeping what is shown in frame (OrbitControls for the rest),
// an arrow at each push.
// Rendering only; the page's wiring (main.ts) hands it poses and reads the replay clock.
import {
  ArrowHelper,
  Box3,
  CanvasTexture,
  CapsuleGeometry,
  Color,
  DirectionalLight,
  Fog,
  Group,
  HemisphereLight,
  Matrix4,
  BufferGeometry,
  Float32BufferAttribute,
  Mesh,
  MeshStandardMaterial,
  PCFShadowMap,
  PerspectiveCamera,
  Plane,
  PlaneGeometry,
  Quaternion,
  Raycaster,
  Vector2,
  Scene,
  SphereGeometry,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
  type BufferGeometry as Geometry,
  type Material,
  type Object3D,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { median } from '../core/statistics.ts';
import { disposeSceneResources } from './scene-resources.ts';
import { POSE_STRIDE, poseFrameCount, THESIS_GEOMETRY, type BodyGeometry, type ShapePlacement } from './body-geometry.ts';

/** Replay speeds offered, × real time. */
export const REPLAY_SPEEDS = [0.25, 0.5, 1, 2, 4] as const;

const COLOURS = {
  sky: 0xdfe8f1,
  ground: 0xc9d2bb,
  groundLine: 0x7d8a6c,
  pelvis: 0x6b7280,
  left: 0x2f6db5,
  right: 0xd0722a,
};

/** Ground strip: half-width in X and how far ahead (+Z) marks are laid beyond the walker, m. */
const GROUND_HALF_WIDTH = 4;
const MARKS_AHEAD = 25;
/** Width of a metre mark along Z, m. */
const MARK_WIDTH = 0.02;

/** Renderer names of WebGL without a GPU (CPU rasterisers): there, every pixel costs main-thread time. */
const SOFTWARE_RENDERERS = /SwiftShader|llvmpipe|softpipe|Software/i;

/** Whether WebGL here draws on the CPU (asked of a throwaway context, before the real one is made). */
export function softwareWebGL(): boolean {
  const probe = document.createElement('canvas').getContext('webgl2');
  if (!probe) return false;
  const info = probe.getExtension('WEBGL_debug_renderer_info');
  const name = String(probe.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : probe.RENDERER));
  probe.getExtension('WEBGL_lose_context')?.loseContext();
  return SOFTWARE_RENDERERS.test(name);
}

/** Dynamic resolution: the drawing-buffer scales tried when frames are slow, finest first. */
const RESOLUTION_SCALES = [1, 0.75, 0.5] as const;
/** Frames slower than this (median over a window), ms, lower the resolution one step. */
const SLOW_FRAME_MS = 30;
const FRAME_WINDOW = 45;
/** Frames per second of a sparing layer on a CPU rasteriser (chosen: the population's ghosts stay
 *  readable; measured in docs/page.md, "The population, the race and the video"). */
const SPARING_FPS = 10;

export interface ViewOptions {
  /** Lower the resolution while frames are slow (a CPU rasteriser); off for full-quality captures. */
  adaptiveResolution: boolean;
}

/** Something else the view draws (the population's walkers, a race: src/app/crowd-figures.ts). While
 *  one is active, the view's own walker is hidden and the camera follows what the layer says. */
export interface ViewLayer {
  readonly object: Object3D;
  readonly active: boolean;
  /** Drawn at most SPARING_FPS on a CPU rasteriser, where each frame of it takes main-thread time
   *  that the evolution's workers wait on (their answers are handled between frames). */
  readonly sparing?: boolean;
  /** The layer's own clock, s: the replay bar shows it while the layer is on screen. */
  readonly time: number;
  readonly duration: number;
  /** Where the camera looks from when the layer comes on (a direction from what it frames), if
   *  it has a view of its own (side-by-side lanes are seen from behind, across the view). */
  readonly viewFrom?: Vector3 | null;
  /** Around each point update() returns, what the camera keeps in frame (the thesis's reach if absent). */
  readonly reach?: Reach;
  /** Called on every frame while active, with the walk time to advance by, s (the replay bar's
   *  pause and speed applied; 0 while paused); returns the pelvis of each of its walkers, which
   *  the camera keeps in frame. */
  update(walkSeconds: number): readonly Vector3[];
  /** The replay bar's scrubber moved to `seconds` (a layer that cannot go back may ignore it). */
  seek?(seconds: number): void;
}

/** Around a framed point, what the camera keeps in frame, m: ±sideways and along, down, up. */
export interface Reach {
  side: number;
  down: number;
  up: number;
}
/** Around each framed pelvis of the thesis's humanoid, the body's reach, m: ±sideways and along,
 *  down to the feet, up to the head. */
const BODY_REACH: Reach = { side: 0.45, down: 1.0, up: 0.35 };

/** Around each framed root of these bodies, their reach: the thesis's, grown by as much as a body
 *  reaches further from its root (the person's trunk sits higher above its soles). */
export function crowdReach(geometries: readonly BodyGeometry[]): Reach {
  const thesis = THESIS_GEOMETRY.extent;
  const further = (side: 'down' | 'up') => Math.max(0, ...geometries.map((g) => g.extent[side] - thesis[side]));
  return { side: BODY_REACH.side, down: BODY_REACH.down + further('down'), up: BODY_REACH.up + further('up') };
}
/** Around each of the walker's own bodies' centres, m (the bodies themselves are framed). */
const PART_REACH = { side: 0.25, down: 0.15, up: 0.25 } as const;
/** Share of the way the camera moves to its aim each frame (smooth), unless something is out of frame. */
const CAMERA_EASE = 0.15;
/** How long a push arrow stays, s of real time, and its length per newton, m. */
const PUSH_ARROW = { seconds: 1.2, metresPerNewton: 0.004, colour: 0xc0392b } as const;
/** A drag that starts this close to a body, in pixels on the screen, grabs it (a thin leg is hard to hit). */
export const GRAB_RADIUS_PX = 48;

/** A walker simulated as it is drawn (the page's live mode): the view advances it by each frame's
 *  time × speed while playing and draws its pose; seeking is its business. */
export interface LiveSource {
  /** Simulates on by `seconds` of walk time (whole physics steps; the remainder carries over). */
  advance(seconds: number): void;
  /** Goes to walk time `seconds` (the live source decides how: e.g. from the start again). */
  seek(seconds: number): void;
  /** One frame of POSE_BODIES × POSE_STRIDE floats: the bodies now. */
  readonly pose: Float32Array | Float64Array;
  /** Walk time now and the walk's length, s. */
  readonly time: number;
  readonly duration: number;
}

export interface ReplayClock {
  /** Replay time, s. */
  time: number;
  duration: number;
  playing: boolean;
  speed: number;
}

export class WalkerView {
  readonly canvas: HTMLCanvasElement;
  private readonly renderer: WebGLRenderer;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(40, 1, 0.05, 200);
  private readonly controls: OrbitControls;
  private readonly sun = new DirectionalLight(0xffffff, 2.2);
  private readonly bodies: Group[] = [];
  private readonly marks = new Group();
  private marksUpTo = -3;
  private poses: Float32Array | null = null;
  /** The live walker, when the view draws one instead of recorded poses. */
  private live: LiveSource | null = null;
  /** Ground and metre marks: tilted with the slope. */
  private readonly terrain = new Group();
  private frameDt = 1 / 60;
  private readonly clock: ReplayClock = { time: 0, duration: 0, playing: true, speed: 1 };
  private lastFrame: number | null = null;
  private frameRequest = 0;
  /** The pelvises the camera keeps in frame (the walker's own, or a layer's walkers). */
  private framedPoints: readonly Vector3[] = [];
  /** The camera's distance from what it frames as the user last left it (zoom), m. */
  private preferredDistance = 0;
  private layerOnScreen: ViewLayer | null = null;
  private readonly pushArrows: { arrow: ArrowHelper; born: number }[] = [];
  private disposed = false;
  private readonly layers: ViewLayer[] = [];
  private readonly resizeObserver: ResizeObserver;
  /** Called when the user drags the walker itself (not the scene around it): how far the drag went
   *  along the walk (+Z), m, in the walker's plane. Orbiting is off during such a drag. */
  onWalkerDrag: ((alongWalkMetres: number) => void) | null = null;
  /** Called on every animation frame with the replay clock (main.ts throttles what it does with it). */
  onFrame: ((clock: Readonly<ReplayClock>) => void) | null = null;
  followCamera = true;

  private readonly software: boolean;
  private scaleStep = 0;
  private readonly recentFrames: number[] = [];

  constructor(
    private readonly container: HTMLElement,
    private readonly options: ViewOptions = { adaptiveResolution: true },
  ) {
    this.software = softwareWebGL();
    // preserveDrawingBuffer: the page's tests read the canvas's pixels back. Multisampling costs a
    // CPU rasteriser dearly, so it is on only with a GPU.
    this.renderer = new WebGLRenderer({ antialias: !this.software, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(this.pixelRatio());
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = PCFShadowMap;
    this.canvas = this.renderer.domElement;
    this.canvas.setAttribute('aria-label', 'Walker, replayed in 3D: drag to orbit, wheel to zoom, arrow keys to pan');
    container.append(this.canvas);

    this.scene.background = new Color(COLOURS.sky);
    this.scene.fog = new Fog(COLOURS.sky, 12, 40);
    this.scene.add(new HemisphereLight(0xffffff, 0x8a9580, 1.1));
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(this.software ? 512 : 1024, this.software ? 512 : 1024);
    const s = this.sun.shadow.camera;
    s.left = -2.5;
    s.right = 2.5;
    s.top = 2.5;
    s.bottom = -2.5;
    s.near = 0.5;
    s.far = 12;
    this.scene.add(this.sun, this.sun.target);

    this.addGround();
    this.terrain.add(this.marks);
    this.scene.add(this.terrain);
    this.extendMarks(0);
    this.addWalker();

    // From the walker's right (−X), a little ahead and above: the walk (+Z) goes left to right.
    this.camera.position.set(-2.7, 1.35, 0.7);
    // Before OrbitControls' own listener, so that a drag that starts on the walker does not orbit.
    this.canvas.addEventListener('pointerdown', this.walkerDragStart);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.set(0, 0.9, 0);
    this.preferredDistance = this.camera.position.distanceTo(this.controls.target);
    // The user's zoom is kept: the camera comes nearer than this only to keep everything in frame.
    this.controls.addEventListener('end', () => {
      this.preferredDistance = this.camera.position.distanceTo(this.controls.target);
    });
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.minDistance = 0.6;
    this.controls.maxDistance = 30;
    this.controls.listenToKeyEvents(this.canvas);
    this.canvas.tabIndex = 0;

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
    this.frameRequest = requestAnimationFrame(this.animate);
  }

  /** Shows a new replay: frames of POSE_BODIES × POSE_STRIDE floats, `frameDt` s apart. */
  setReplay(poses: Float32Array, frameDt: number, options: { keepTime: boolean }): void {
    this.poses = poses;
    this.frameDt = frameDt;
    this.clock.duration = Math.max(0, (poseFrameCount(poses, this.bodies.length) - 1) * frameDt);
    if (!options.keepTime) this.clock.time = 0;
    this.clock.time = Math.min(this.clock.time, this.clock.duration);
  }

  /** Adds a layer to the scene (shown only while active). */
  addLayer(layer: ViewLayer): void {
    this.layers.push(layer);
    layer.object.visible = false;
    this.scene.add(layer.object);
  }

  /** Whether a layer is shown instead of the replayed walker. */
  get layerActive(): boolean {
    return this.layers.some((layer) => layer.active);
  }

  /** Draws `source` from now on (null: back to the recorded replay). */
  setLive(source: LiveSource | null): void {
    this.live = source;
  }

  get isLive(): boolean {
    return this.live !== null;
  }

  /** Tilts the drawn ground to the slope, degrees about X (+ rises along +Z, as the physics' slope),
   *  and moves it to the plane n·x = `offset` m, where the physics has it. */
  setSlope(degrees: number, offset = 0): void {
    // A rotation by −slope about X takes the up normal (0, 1, 0) to n = (0, cos, −sin), the physics'
    // ground normal; the plane through the origin then moves by offset·n.
    const slope = (degrees * Math.PI) / 180;
    this.terrain.rotation.x = -slope;
    this.terrain.position.set(0, offset * Math.cos(slope), -offset * Math.sin(slope));
  }

  get replay(): Readonly<ReplayClock> {
    return this.clock;
  }

  setPlaying(playing: boolean): void {
    if (playing && this.clock.time >= this.clock.duration && !this.layerActive) {
      if (this.live) this.live.seek(0);
      else this.clock.time = 0;
    }
    this.clock.playing = playing;
  }

  setSpeed(speed: number): void {
    this.clock.speed = speed;
  }

  seek(time: number): void {
    const layer = this.layers.find((l) => l.active);
    if (layer) {
      layer.seek?.(time);
      return;
    }
    if (this.live) {
      this.live.seek(time);
      return;
    }
    this.clock.time = Math.min(Math.max(0, time), this.clock.duration);
  }

  /** Stops drawing and frees what the view holds: its observer, its GPU resources (geometries,
   *  materials, textures, the shadow map), its WebGL context and its canvas. Safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelAnimationFrame(this.frameRequest);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    disposeSceneResources(this.scene);
    this.sun.shadow.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.canvas.remove();
  }

  private readonly raycaster = new Raycaster();
  private readonly pointer = new Vector2();

  /** Where the pointer meets the vertical plane x = `x` (the walker's plane), or null. */
  private pointOnPlane(event: PointerEvent, x: number): Vector3 | null {
    const box = this.canvas.getBoundingClientRect();
    this.pointer.set(((event.clientX - box.left) / box.width) * 2 - 1, -((event.clientY - box.top) / box.height) * 2 + 1);
    this.raycaster.setFromCamera(this.pointer, this.camera);
    return this.raycaster.ray.intersectPlane(new Plane(new Vector3(1, 0, 0), -x), new Vector3());
  }

  /** The X of the body a drag starting at `event` grabs: one under the pointer, else the body whose
   *  centre or ends lie nearest on screen within GRAB_RADIUS_PX; null for none (the drag orbits). */
  private grabbedBodyX(event: PointerEvent): number | null {
    const hit = this.raycaster.intersectObjects(this.bodies, true)[0];
    if (hit) return hit.point.x;
    const box = this.canvas.getBoundingClientRect();
    const px = event.clientX - box.left;
    const py = event.clientY - box.top;
    let nearest: { x: number; d: number } | null = null;
    const point = new Vector3();
    for (const body of this.bodies) {
      if (!body.visible) continue;
      body.updateMatrixWorld();
      for (const mesh of body.children) {
        // The mesh's centre and the ends of its long axis (a capsule's), on screen.
        const geometry = (mesh as Mesh).geometry;
        geometry.computeBoundingBox();
        const bounds = geometry.boundingBox!;
        for (const local of [bounds.getCenter(new Vector3()), bounds.min, bounds.max]) {
          point.copy(local).applyMatrix4(mesh.matrixWorld);
          const world = point.clone();
          point.project(this.camera);
          if (point.z > 1) continue;
          const d = Math.hypot(((point.x + 1) / 2) * box.width - px, ((1 - point.y) / 2) * box.height - py);
          if (d <= GRAB_RADIUS_PX && (!nearest || d < nearest.d)) nearest = { x: world.x, d };
        }
      }
    }
    return nearest?.x ?? null;
  }

  /** Draws an arrow at `at` (world, m) along the push, `force` N along +Z (− backward), for a moment. */
  showPush(at: readonly [number, number, number], force: number): void {
    const length = Math.max(0.25, Math.abs(force) * PUSH_ARROW.metresPerNewton);
    const direction = new Vector3(0, 0, Math.sign(force) || 1);
    // The arrow ends at the point pushed, coming from behind it along the push.
    const origin = new Vector3(...at).addScaledVector(direction, -length);
    const arrow = new ArrowHelper(direction, origin, length, PUSH_ARROW.colour, 0.12, 0.08);
    this.scene.add(arrow);
    this.pushArrows.push({ arrow, born: performance.now() });
    this.container.dataset.pushArrows = String(this.pushArrows.length);
  }

  private fadePushArrows(now: number): void {
    for (let i = this.pushArrows.length - 1; i >= 0; i--) {
      const { arrow, born } = this.pushArrows[i]!;
      if (now - born < PUSH_ARROW.seconds * 1000) continue;
      this.scene.remove(arrow);
      arrow.dispose();
      this.pushArrows.splice(i, 1);
    }
    if (this.pushArrows.length === 0) delete this.container.dataset.pushArrows;
    else this.container.dataset.pushArrows = String(this.pushArrows.length);
  }

  private readonly walkerDragStart = (event: PointerEvent): void => {
    if (!this.onWalkerDrag || event.button !== 0) return;
    const box = this.canvas.getBoundingClientRect();
    this.pointer.set(((event.clientX - box.left) / box.width) * 2 - 1, -((event.clientY - box.top) / box.height) * 2 + 1);
    this.raycaster.setFromCamera(this.pointer, this.camera);
    const x = this.grabbedBodyX(event);
    if (x === null) return;
    event.stopImmediatePropagation();
    const start = this.pointOnPlane(event, x);
    const pointerId = event.pointerId;
    this.canvas.setPointerCapture(pointerId);
    this.canvas.style.cursor = 'grabbing';
    const end = (up: PointerEvent): void => {
      if (up.pointerId !== pointerId) return;
      this.canvas.removeEventListener('pointerup', end);
      this.canvas.removeEventListener('pointercancel', end);
      this.canvas.style.cursor = '';
      const at = up.type === 'pointerup' ? this.pointOnPlane(up, x) : null;
      if (start && at) this.onWalkerDrag?.(at.z - start.z);
    };
    this.canvas.addEventListener('pointerup', end);
    this.canvas.addEventListener('pointercancel', end);
  };

  /** The drawing-buffer scale now in use (1: full resolution). */
  get resolutionScale(): number {
    return RESOLUTION_SCALES[this.scaleStep]!;
  }

  private pixelRatio(): number {
    return Math.min(window.devicePixelRatio, 2) * this.resolutionScale;
  }

  /** Steps the resolution down while the median frame is slow. Only down: frames are slow for a
   *  reason (a CPU rasteriser, a busy machine) that seldom goes away, and flip-flopping shows. */
  private adaptResolution(frameMs: number): void {
    if (!this.options.adaptiveResolution || this.drawingSize || this.scaleStep === RESOLUTION_SCALES.length - 1) return;
    this.recentFrames.push(frameMs);
    if (this.recentFrames.length < FRAME_WINDOW) return;
    const medianFrameMs = median(this.recentFrames);
    this.recentFrames.length = 0;
    if (medianFrameMs > SLOW_FRAME_MS) {
      this.scaleStep++;
      this.renderer.setPixelRatio(this.pixelRatio());
      this.resize();
      this.container.dataset.resolutionScale = String(this.resolutionScale);
    }
  }

  private drawing = true;

  /** Off: the view neither draws nor steps its walker (fast-forward while evolving); on again, it
   *  goes on from where it stopped. */
  setDrawing(on: boolean): void {
    this.drawing = on;
    this.lastFrame = null;
    this.container.dataset.drawing = String(on);
  }

  private readonly animate = (now: number): void => {
    if (this.disposed) return;
    this.frameRequest = requestAnimationFrame(this.animate);
    if (!this.drawing) return;
    const layer = this.layers.find((l) => l.active);
    if (layer?.sparing && this.software && this.lastFrame !== null && now - this.lastFrame < 1000 / SPARING_FPS - 1) return;
    if (this.lastFrame !== null) this.adaptResolution(now - this.lastFrame);
    const elapsed = this.lastFrame === null ? 0 : Math.min(0.1, (now - this.lastFrame) / 1000);
    this.lastFrame = now;
    const clock = this.clock;
    const live = this.live;
    const walkSeconds = clock.playing ? elapsed * clock.speed : 0;
    if (layer !== this.layerOnScreen) {
      this.layerOnScreen = layer ?? null;
      if (layer?.viewFrom) this.lookFrom(layer.viewFrom);
    }
    // A layer on screen has the replay bar (its pause, speed and clock); the hidden walker waits.
    if (layer) {
      this.follow(layer.update(walkSeconds), layer.reach ?? BODY_REACH);
      clock.time = layer.time;
      clock.duration = layer.duration;
    } else if (live) {
      live.advance(walkSeconds);
      clock.time = live.time;
      clock.duration = live.duration;
      this.pose(0, live.pose);
    } else {
      if (clock.playing && this.poses) {
        clock.time += walkSeconds;
        // Hold the last frame a moment, then start over.
        if (clock.time > clock.duration + 1) clock.time = 0;
      }
      this.pose(Math.min(clock.time, clock.duration));
    }
    for (const l of this.layers) l.object.visible = l === layer;
    for (const body of this.bodies) body.visible = !layer;
    this.fadePushArrows(now);
    this.controls.update();
    this.reportFraming();
    this.renderer.render(this.scene, this.camera);
    this.onFrame?.(clock);
  };

  /** Places the bodies at replay time t, between two recorded frames. */
  private readonly qa = new Quaternion();
  private readonly qb = new Quaternion();
  private pose(t: number, poses: Float32Array | Float64Array | null = this.poses): void {
    if (!poses || poses.length === 0) return;
    const frames = poseFrameCount(poses, this.bodies.length);
    const exact = t / this.frameDt;
    const k = Math.min(frames - 1, Math.floor(exact));
    const next = Math.min(frames - 1, k + 1);
    const w = Math.min(1, Math.max(0, exact - k));
    const bodies = this.bodies.length;
    for (let b = 0; b < bodies; b++) {
      const a = (k * bodies + b) * POSE_STRIDE;
      const c = (next * bodies + b) * POSE_STRIDE;
      const body = this.bodies[b]!;
      body.position.set(
        poses[a]! + (poses[c]! - poses[a]!) * w,
        poses[a + 1]! + (poses[c + 1]! - poses[a + 1]!) * w,
        poses[a + 2]! + (poses[c + 2]! - poses[a + 2]!) * w,
      );
      this.qa.set(poses[a + 3]!, poses[a + 4]!, poses[a + 5]!, poses[a + 6]!);
      this.qb.set(poses[c + 3]!, poses[c + 4]!, poses[c + 5]!, poses[c + 6]!);
      body.quaternion.slerpQuaternions(this.qa, this.qb, w);
    }
    this.follow(
      this.bodies.map((body) => body.position),
      PART_REACH,
    );
  }

  /** Puts the camera on the side `direction` points to from what it frames, at its distance. */
  private lookFrom(direction: Vector3): void {
    const distance = this.camera.position.distanceTo(this.controls.target);
    this.camera.position.copy(this.controls.target).addScaledVector(direction.clone().normalize(), distance);
  }

  private readonly framedBox = new Box3();
  private readonly reach = new Box3();

  /** The box around `pelvises` and their bodies' reach. */
  private frameBox(points: readonly Vector3[], r: { side: number; down: number; up: number }): Box3 {
    const box = this.framedBox.makeEmpty();
    for (const p of points) {
      this.reach.min.set(p.x - r.side, p.y - r.down, p.z - r.side);
      this.reach.max.set(p.x + r.side, p.y + r.up, p.z + r.side);
      box.union(this.reach);
    }
    return box;
  }

  /** Lays marks ahead of what is shown and moves the camera (when following) so that all of
   *  `points` (the walkers' pelvises, or the walker's bodies) stay in frame, and the sun with them. */
  private follow(points: readonly Vector3[], reach: Reach = BODY_REACH): void {
    if (points.length === 0) return;
    this.framedPoints = points;
    const box = this.frameBox(points, reach);
    const centre = box.getCenter(new Vector3());
    this.extendMarks(box.max.z);
    if (this.followCamera) {
      // Half the narrower field of view, and the distance at which the box's sphere fits in it.
      const halfVertical = (this.camera.fov * Math.PI) / 180 / 2;
      const half = Math.min(halfVertical, Math.atan(Math.tan(halfVertical) * this.camera.aspect));
      const needed = box.getSize(new Vector3()).length() / 2 / Math.sin(half);
      this.aimAt(centre, Math.max(needed, this.preferredDistance), CAMERA_EASE);
      // Smooth unless that leaves something out of frame (a generation starting over, a fall).
      if (this.framedInside() < points.length) this.aimAt(centre, Math.max(needed, this.preferredDistance), 1);
    }
    this.sun.position.set(centre.x + 2, centre.y + 5, centre.z - 1.5);
    this.sun.target.position.set(centre.x, centre.y, centre.z);
  }

  /** Moves target and camera together by `ease` of the way to `centre` (the user's orbit around it is
   *  kept), at `distance` from it. */
  private aimAt(centre: Vector3, distance: number, ease: number): void {
    const delta = centre.clone().sub(this.controls.target).multiplyScalar(ease);
    this.controls.target.add(delta);
    this.camera.position.add(delta);
    const offset = this.camera.position.clone().sub(this.controls.target);
    const now = offset.length();
    offset.setLength(now + (distance - now) * ease);
    this.camera.position.copy(this.controls.target).add(offset);
    this.camera.updateMatrixWorld();
  }

  /** How many of the framed points the camera sees (inside its view, in front of it). */
  private framedInside(): number {
    this.camera.updateMatrixWorld();
    const p = new Vector3();
    let inside = 0;
    for (const point of this.framedPoints) {
      p.copy(point).project(this.camera);
      if (p.z < 1 && Math.abs(p.x) <= 1 && Math.abs(p.y) <= 1) inside++;
    }
    return inside;
  }

  /** For the page's tests: "seen/framed" pelvises (or bodies) after this frame's camera move. */
  private reportFraming(): void {
    this.container.dataset.framed = `${this.framedInside()}/${this.framedPoints.length}`;
    // And where the walker's pelvis is on the canvas, px (to aim a drag at it).
    const p = this.bodies[0]!.position.clone().project(this.camera);
    this.container.dataset.pelvisOnScreen = `${(((p.x + 1) / 2) * this.canvas.clientWidth).toFixed(0)},${(((1 - p.y) / 2) * this.canvas.clientHeight).toFixed(0)}`;
  }

  /** While set, the view draws at this size, px (a video's), whatever the window; the canvas is
   *  shown letterboxed in the view meanwhile. null: the view's own size again. */
  setDrawingSize(size: { width: number; height: number } | null): void {
    this.drawingSize = size;
    this.renderer.setPixelRatio(size ? 1 : this.pixelRatio());
    this.canvas.classList.toggle('fixed-size', size !== null);
    this.resize();
  }

  private drawingSize: { width: number; height: number } | null = null;

  private resize(): void {
    const width = this.drawingSize?.width ?? Math.max(1, this.container.clientWidth);
    const height = this.drawingSize?.height ?? Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  private addGround(): void {
    const ground = new Mesh(
      new PlaneGeometry(2 * GROUND_HALF_WIDTH, 400),
      // Pushed back in depth, so that the lines and labels painted on it never flicker through.
      new MeshStandardMaterial({
        color: COLOURS.ground,
        roughness: 0.95,
        polygonOffset: true,
        polygonOffsetFactor: 2,
        polygonOffsetUnits: 2,
      }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.position.z = 190;
    ground.receiveShadow = true;
    this.terrain.add(ground);
  }

  /** Lays a line across the walk every metre and a label every metre, up to `z` + MARKS_AHEAD. */
  private extendMarks(z: number): void {
    const upTo = Math.ceil(z) + MARKS_AHEAD;
    if (upTo <= this.marksUpTo) return;
    const from = this.marksUpTo + 1;
    // Each mark a thin strip lying on the ground (GL lines are one pixel wide and, seen at a grazing
    // angle, some rasterisers drop them).
    const positions: number[] = [];
    const half = MARK_WIDTH / 2;
    for (let m = from; m <= upTo; m++) {
      const [x0, x1, z0, z1] = [-GROUND_HALF_WIDTH, GROUND_HALF_WIDTH, m - half, m + half];
      positions.push(x0, 0.001, z0, x0, 0.001, z1, x1, 0.001, z1, x0, 0.001, z0, x1, 0.001, z1, x1, 0.001, z0);
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    geometry.computeVertexNormals();
    const strips = new Mesh(geometry, new MeshStandardMaterial({ color: COLOURS.groundLine, roughness: 1 }));
    strips.receiveShadow = true;
    this.marks.add(strips);
    for (let m = Math.max(0, from); m <= upTo; m++) this.marks.add(this.label(`${m} m`, m));
    this.marksUpTo = upTo;
  }

  /** A distance label painted flat on the ground, on the walker's right (−X, the camera's side),
   *  reading left to right along the walk: it never hides a leg. */
  private label(text: string, z: number): Mesh {
    const canvas = document.createElement('canvas');
    canvas.width = 128;
    canvas.height = 64;
    const context = canvas.getContext('2d')!;
    context.font = 'bold 44px system-ui, sans-serif';
    context.fillStyle = '#3f4a36';
    context.textAlign = 'center';
    context.textBaseline = 'middle';
    context.fillText(text, 64, 34);
    const texture = new CanvasTexture(canvas);
    texture.colorSpace = SRGBColorSpace;
    const label = new Mesh(
      new PlaneGeometry(0.5, 0.25),
      new MeshStandardMaterial({ map: texture, transparent: true, depthWrite: false, roughness: 1 }),
    );
    // Text along +Z, its top towards +X, facing up.
    label.quaternion.setFromRotationMatrix(
      new Matrix4().makeBasis(new Vector3(0, 0, 1), new Vector3(1, 0, 0), new Vector3(0, 1, 0)),
    );
    label.position.set(-0.45, 0.002, z + 0.18); // just past its line
    label.receiveShadow = true;
    return label;
  }

  /** Draws another body (a description's geometry, body-geometry.ts) from now on; poses given
   *  after this have its bodies per frame. */
  setBody(geometry: BodyGeometry): void {
    for (const body of this.bodies.splice(0)) {
      this.scene.remove(body);
      disposeSceneResources(body);
    }
    this.addWalker(geometry);
  }

  /** The walker's meshes drawn now: one per shape of its body (for the page's ?body= test hook). */
  get walkerMeshCount(): number {
    return this.bodies.reduce((count, body) => count + body.children.length, 0);
  }

  private addWalker(geometry: BodyGeometry = THESIS_GEOMETRY): void {
    // For the page's tests: which body the view draws (its name and bodies).
    this.container.dataset.walkerBody = `${geometry.name}/${geometry.bodies.length}`;
    const materials: Record<string, Material> = {
      pelvis: new MeshStandardMaterial({ color: COLOURS.pelvis, roughness: 0.55 }),
      left: new MeshStandardMaterial({ color: COLOURS.left, roughness: 0.5 }),
      right: new MeshStandardMaterial({ color: COLOURS.right, roughness: 0.5 }),
    };
    for (const { name, shapes } of geometry.bodies) {
      const body = new Group();
      const material = name.startsWith('left')
        ? materials.left!
        : name.startsWith('right')
          ? materials.right!
          : materials.pelvis!;
      for (const shape of shapes) {
        const mesh = new Mesh(shapeGeometry(shape), material);
        mesh.position.set(...shape.offset);
        mesh.quaternion.set(...shape.rotation);
        if (shape.kind === 'capsuleZ')
          mesh.quaternion.multiply(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 2));
        mesh.castShadow = true;
        mesh.receiveShadow = true;
        body.add(mesh);
      }
      this.bodies.push(body);
      this.scene.add(body);
    }
  }
}

function shapeGeometry(shape: ShapePlacement): Geometry {
  return shape.kind === 'sphere'
    ? new SphereGeometry(shape.radius, 24, 16)
    : new CapsuleGeometry(shape.radius, shape.segment, 8, 20);
}
