// The walker's 3D scene and its playback clock, free of the DOM so it can render into an
// OffscreenCanvas inside a worker (keeping WebGL work off the page's main thread) or, where
// that is unavailable, into a canvas on the page. Planar model drawn in 3D: x forward, y up,
// the two legs offset in depth. Footprints are the kernel's landings: each step with its step
// length, each fault (stumble, scuff, stutter) as a small red mark.
import * as THREE from 'three';
import type { FrameLayout } from '../engine/kernel';
import { footprintCounts, footprintsOf, type Footprint } from './footprints';

/** The walker's colour; the e2e test looks for pixels of this hue on the canvas. */
export const WALKER_COLOR = 0xff5a1f;
/** The far leg's colour, a shade darker so the legs read apart side-on. */
export const WALKER_FAR_COLOR = 0xe0450f;
const FOOTPRINT_COLOR = 0x34435a;
/** A faulty landing's mark (stumble, scuff, stutter): not a step, but not hidden either. */
export const FAULT_COLOR = 0xd0342c;
const BACKGROUND = 0xeef3f8;
const LEG_DEPTH = 0.11;

let frameLayout: FrameLayout | null = null;

/** The kernel's frame columns and body (kernel.ts `FrameLayout`): given by the page, which has
 *  it from its kernel workers, before the first walker is drawn (a render worker has no kernel). */
export function setFrameLayout(layout: FrameLayout): void {
  frameLayout = layout;
}

/** The layout set, or null before the page gave it. */
export function currentLayout(): FrameLayout | null {
  return frameLayout;
}

function layout(): FrameLayout {
  if (!frameLayout) throw new Error('the frame layout is not known yet (setFrameLayout first)');
  return frameLayout;
}
/** Pause at the end of a walk before it loops, so the last footprints can be read. */
const LOOP_HOLD_S = 1.5;

export type AnyCanvas = HTMLCanvasElement | OffscreenCanvas;

/** What the page shows over the view (time, stance foot), sent back from the scene. */
export interface Playback {
  hasGait: boolean;
  time: number;
  duration: number;
  stance: 'L' | 'R';
  playing: boolean;
  /** The shown walk's footprints in all (the kernel's steps and faults), and how many are down. */
  footprints: { steps: number; faults: number; shown: number };
}

function makeTextCanvas(width: number, height: number): AnyCanvas {
  if (typeof OffscreenCanvas !== 'undefined') return new OffscreenCanvas(width, height);
  const c = document.createElement('canvas');
  c.width = width;
  c.height = height;
  return c;
}

/** A text label as a sprite (also the gallery's lineup labels). */
export function labelSprite(text: string, color: string, scale: number): THREE.Sprite {
  const canvas = makeTextCanvas(256, 96);
  const ctx = canvas.getContext('2d') as CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D | null;
  if (ctx) {
    ctx.font = '600 52px system-ui, -apple-system, "Segoe UI", sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = color;
    ctx.fillText(text, 128, 50);
  }
  const texture = new THREE.CanvasTexture(canvas as OffscreenCanvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, transparent: true, depthWrite: false }));
  sprite.scale.set(scale * 2.67, scale, 1);
  return sprite;
}

export function disposeSprite(sprite: THREE.Sprite): void {
  sprite.material.map?.dispose();
  sprite.material.dispose();
}

/** One leg's meshes, placed each frame from the pose (also the gallery lineup's). */
export interface Leg {
  thigh: THREE.Mesh;
  shin: THREE.Mesh;
  knee: THREE.Mesh;
  foot: THREE.Mesh;
  z: number;
}

/** Column c of trajectory frames (at fps) at time s, interpolated between frames. */
export function sampleTrace(frames: Float64Array, fps: number, s: number, c: number): number {
  const columns = layout().columns;
  const n = Math.floor(frames.length / columns);
  if (n === 0) return 0;
  const f = Math.min(Math.max(s * fps, 0), n - 1);
  const i = Math.floor(f);
  const j = Math.min(i + 1, n - 1);
  const a = frames[i * columns + c]!;
  return a + (frames[j * columns + c]! - a) * (f - i);
}

/** Lays a thigh or shin mesh (modelled along y) from joint a to joint b in the x-y plane. */
export function placeSegment(mesh: THREE.Mesh, ax: number, ay: number, bx: number, by: number, z: number): void {
  mesh.position.set((ax + bx) / 2, (ay + by) / 2, z);
  mesh.rotation.set(0, 0, Math.atan2(by - ay, bx - ax) - Math.PI / 2);
}

/** The renderer every sanwalk scene uses. Throws if WebGL cannot start; the page shows that as
 *  a message and keeps working. */
export function makeRenderer(canvas: AnyCanvas): THREE.WebGLRenderer {
  const renderer = new THREE.WebGLRenderer({ canvas: canvas as HTMLCanvasElement, antialias: true, powerPreference: 'low-power' });
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  return renderer;
}

/** Background and lights shared by the main view and the gallery lineup. */
export function lightScene(scene: THREE.Scene): void {
  scene.background = new THREE.Color(BACKGROUND);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a96a8, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(2, 4, 3);
  scene.add(sun);
}

export class WalkerScene {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(32, 16 / 9, 0.05, 200);
  private readonly walker = new THREE.Group();
  private readonly pelvis: THREE.Mesh;
  private legs: Leg[] = [];
  private readonly materials: { near: THREE.Material; far: THREE.Material; joint: THREE.Material };
  private readonly shadow: THREE.Mesh;
  private readonly footprints = new THREE.Group();
  private readonly footprintGeometry = new THREE.CircleGeometry(1, 20);
  private readonly footprintMaterial = new THREE.MeshBasicMaterial({ color: FOOTPRINT_COLOR, transparent: true, opacity: 0.55 });
  private readonly faultMaterial = new THREE.MeshBasicMaterial({ color: FAULT_COLOR, transparent: true, opacity: 0.8 });
  private frames: Float64Array | null = null;
  private fps = 60;
  private strikes: Footprint[] = [];
  private shownStrikes = 0;
  private time = 0;
  private hold = 0;
  private speed = 1;
  private playing = true;
  private cameraX = 0;
  /** Real seconds since the last frame, for frame-rate independent camera smoothing. */
  private lastDt = 1 / 60;
  /** Set when something changed that the next frame must draw. */
  private dirty = true;

  constructor(canvas: AnyCanvas) {
    this.renderer = makeRenderer(canvas);
    lightScene(this.scene);

    this.buildGround();
    this.scene.add(this.footprints);

    // Lambert shading: lit and shaded like the paper's figures, and cheap enough for software
    // WebGL (phones without a GPU driver, headless test browsers).
    const near = new THREE.MeshLambertMaterial({ color: WALKER_COLOR });
    const far = new THREE.MeshLambertMaterial({ color: WALKER_FAR_COLOR });
    const joint = new THREE.MeshLambertMaterial({ color: 0x2b3442 });
    this.pelvis = new THREE.Mesh(new THREE.CapsuleGeometry(0.075, LEG_DEPTH * 2, 4, 12), near);
    this.pelvis.rotation.x = Math.PI / 2;
    this.walker.add(this.pelvis);
    this.materials = { near, far, joint };
    // The legs are cut to the kernel's body once the page gives its layout (setLayout).
    this.walker.visible = false;
    this.scene.add(this.walker);
    this.shadow = new THREE.Mesh(new THREE.CircleGeometry(0.28, 24), new THREE.MeshBasicMaterial({ color: 0x1d2633, transparent: true, opacity: 0.12, depthWrite: false }));
    this.shadow.rotation.x = -Math.PI / 2;
    this.shadow.position.y = 0.002;
    this.shadow.scale.set(1.2, 0.5, 1);
    this.scene.add(this.shadow);
    this.pose();
    // Compile shaders now, at load, rather than in the middle of a run.
    this.renderer.compile(this.scene, this.camera);
  }

  /**
   * Whether WebGL runs on the CPU (SwiftShader, llvmpipe): then every frame costs CPU time the
   * GA's workers need, so the render loop draws at a lower rate.
   */
  get softwareRendered(): boolean {
    const gl = this.renderer.getContext();
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    return /swiftshader|llvmpipe|software|softpipe/i.test(name);
  }

  /** Canvas size in CSS pixels and the device pixel ratio. */
  setSize(width: number, height: number, pixelRatio: number): void {
    this.renderer.setPixelRatio(Math.min(pixelRatio || 1, 2));
    this.renderer.setSize(Math.max(1, width), Math.max(1, height), false);
    this.camera.aspect = Math.max(1, width) / Math.max(1, height);
    // On a narrow (phone) view, widen the lens so a whole stride stays in frame.
    this.camera.fov = this.camera.aspect < 1 ? 52 : 32;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  /** The kernel's frame layout and body: the walker's legs are cut to it (once). */
  setLayout(l: FrameLayout): void {
    setFrameLayout(l);
    if (this.legs.length > 0) return;
    const { near, far, joint } = this.materials;
    const makeLeg = (z: number, material: THREE.Material): Leg => {
      const thigh = new THREE.Mesh(new THREE.CapsuleGeometry(0.058, l.thigh - 0.1, 4, 12), material);
      const shin = new THREE.Mesh(new THREE.CapsuleGeometry(0.046, l.shin - 0.08, 4, 12), material);
      const knee = new THREE.Mesh(new THREE.SphereGeometry(0.052, 16, 10), joint);
      const foot = new THREE.Mesh(new THREE.SphereGeometry(0.048, 16, 10), joint);
      this.walker.add(thigh, shin, knee, foot);
      return { thigh, shin, knee, foot, z };
    };
    // Left leg nearer the camera (the camera looks from +z).
    this.legs = [makeLeg(LEG_DEPTH, near), makeLeg(-LEG_DEPTH, far)];
    this.walker.visible = true;
    this.pose();
    this.dirty = true;
  }

  /** Shows a new gait from its trajectory frames and the kernel's landings of the same replay
   *  (`steps()`), starting at its beginning. */
  show(frames: Float64Array, fps: number, steps: Float64Array, l: FrameLayout): void {
    this.setLayout(l);
    this.frames = frames;
    this.fps = fps;
    this.strikes = footprintsOf(steps);
    this.replay();
    this.playing = true;
  }

  replay(): void {
    this.time = 0;
    this.hold = 0;
    this.clearFootprints();
    this.cameraX = this.frames ? this.frames[layout().at.hipX]! : 0;
    this.dirty = true;
  }

  setPlaying(playing: boolean): void {
    this.playing = playing;
  }

  setSpeed(speed: number): void {
    this.speed = speed;
  }

  get duration(): number {
    if (!this.frames) return 0;
    const { columns, at } = layout();
    const n = Math.floor(this.frames.length / columns);
    return n > 0 ? this.frames[(n - 1) * columns + at.t]! : 0;
  }

  playback(): Playback {
    return {
      hasGait: this.frames !== null,
      time: this.time,
      duration: this.duration,
      stance: this.frames && this.sample(this.time, layout().at.stance) >= 0.5 ? 'R' : 'L',
      playing: this.playing,
      footprints: { ...footprintCounts(this.strikes), shown: this.shownStrikes },
    };
  }

  /** Advances the clock by dt real seconds and draws if anything moved. */
  advance(dt: number): void {
    this.lastDt = dt;
    if (this.frames && this.playing) {
      const end = this.duration;
      if (this.time >= end) {
        this.hold += dt;
        if (this.hold >= LOOP_HOLD_S) this.replay();
      } else {
        this.time = Math.min(end, this.time + dt * this.speed);
      }
      while (this.shownStrikes < this.strikes.length && this.strikes[this.shownStrikes]!.t <= this.time) {
        this.addFootprint(this.strikes[this.shownStrikes]!);
        this.shownStrikes++;
      }
      this.dirty = true;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.pose();
    this.renderer.render(this.scene, this.camera);
  }

  private buildGround(): void {
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(240, 6), new THREE.MeshLambertMaterial({ color: 0xdfe6ee }));
    ground.rotation.x = -Math.PI / 2;
    ground.position.set(100, 0, 0);
    this.scene.add(ground);
    const path = new THREE.Mesh(new THREE.PlaneGeometry(240, 0.6), new THREE.MeshBasicMaterial({ color: 0xcdd6e1 }));
    path.rotation.x = -Math.PI / 2;
    path.position.set(100, 0.0005, 0);
    this.scene.add(path);
    // Metre marks across the walking path with a label at each, and 10 cm ticks along its edge.
    const metre: number[] = [];
    const tick: number[] = [];
    for (let x = -10; x <= 200; x++) {
      metre.push(x, 0.001, -0.45, x, 0.001, 0.45);
      for (let d = 1; d < 10; d++) tick.push(x + d / 10, 0.001, 0.3, x + d / 10, 0.001, d === 5 ? 0.4 : 0.35);
    }
    const lines = (points: number[], color: number, opacity: number): THREE.LineSegments => {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
      return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity }));
    };
    this.scene.add(lines(metre, 0x5b6b80, 0.9), lines(tick, 0x5b6b80, 0.5));
    for (let x = -2; x <= 80; x++) {
      const label = labelSprite(`${x} m`, '#4a5870', 0.12);
      label.position.set(x, 0.02, 0.62);
      this.scene.add(label);
    }
  }

  private clearFootprints(): void {
    for (const child of [...this.footprints.children]) {
      this.footprints.remove(child);
      if (child instanceof THREE.Sprite) disposeSprite(child);
    }
    this.shownStrikes = 0;
  }

  private addFootprint(strike: Footprint): void {
    const z = strike.side === 0 ? LEG_DEPTH : -LEG_DEPTH;
    const print = new THREE.Mesh(this.footprintGeometry, strike.step ? this.footprintMaterial : this.faultMaterial);
    print.rotation.x = -Math.PI / 2;
    if (strike.step) print.scale.set(0.09, 0.045, 1);
    else print.scale.set(0.035, 0.035, 1);
    print.position.set(strike.x + (strike.step ? 0.03 : 0), strike.step ? 0.003 : 0.004, z);
    this.footprints.add(print);
    if (strike.step) {
      const label = labelSprite(`${strike.length.toFixed(2)} m`, '#23324a', 0.1);
      label.position.set(strike.x, 0.06, z + (strike.side === 0 ? 0.14 : -0.14));
      this.footprints.add(label);
    }
  }

  /** Interpolated value of column c at playback time s. */
  private sample(s: number, c: number): number {
    return sampleTrace(this.frames!, this.fps, s, c);
  }

  private placeSegment(mesh: THREE.Mesh, ax: number, ay: number, bx: number, by: number, z: number): void {
    placeSegment(mesh, ax, ay, bx, by, z);
  }

  /** Poses the body at the current time of the shown walk, or standing when there is none. */
  private pose(): void {
    if (!frameLayout || this.legs.length === 0) return;
    const { at: Trace, thigh, shin } = frameLayout;
    const frames = this.frames;
    const get = frames ? (c: number): number => this.sample(this.time, c) : null;
    const hipX = get ? get(Trace.hipX) : 0;
    const hipY = get ? get(Trace.hipY) : thigh + shin;
    this.pelvis.position.set(hipX, hipY, 0);
    const cols: [number, number, number, number][] = [
      [Trace.kneeLX, Trace.kneeLY, Trace.footLX, Trace.footLY],
      [Trace.kneeRX, Trace.kneeRY, Trace.footRX, Trace.footRY],
    ];
    this.legs.forEach((leg, side) => {
      const [kx, ky, fx, fy] = cols[side]!;
      const knee = get ? [get(kx), get(ky)] : [hipX + (side === 0 ? 0.02 : -0.02), shin];
      const foot = get ? [get(fx), get(fy)] : [hipX + (side === 0 ? 0.03 : -0.03), 0];
      this.placeSegment(leg.thigh, hipX, hipY, knee[0]!, knee[1]!, leg.z);
      this.placeSegment(leg.shin, knee[0]!, knee[1]!, foot[0]!, foot[1]!, leg.z);
      leg.knee.position.set(knee[0]!, knee[1]!, leg.z);
      leg.foot.position.set(foot[0]!, Math.max(foot[1]!, 0) + 0.03, leg.z);
    });
    this.shadow.position.x = hipX;
    // Follow the hip smoothly so the walker stays centred without jerks at heel strikes.
    this.cameraX = frames ? this.cameraX + (hipX - this.cameraX) * (1 - Math.exp(-7 * this.lastDt)) : hipX;
    const back = this.camera.aspect < 1 ? 3.4 : 4.2;
    this.camera.position.set(this.cameraX + 0.35, 1.15, back);
    this.camera.lookAt(this.cameraX + 0.15, 0.62, 0);
  }

  dispose(): void {
    this.clearFootprints();
    this.renderer.dispose();
  }
}
