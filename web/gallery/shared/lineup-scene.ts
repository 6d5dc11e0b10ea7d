// Several walks side by side in one three.js scene: the gallery's walks of one run, or paper
// mode's five step lengths. Each walker walks on its own treadmill (the scene follows each hip,
// and the ground marks under it slide by at its speed) so gaits of different speeds stay next
// to each other and can be compared stride for stride. Free of the DOM like walker/shared/scene.ts, so
// it renders into an OffscreenCanvas in a worker (lineup-worker.ts) or on the page.
import * as THREE from 'three';
import type { FrameLayout } from '../../lib/kernel-facts';
import { BODY_COLOR, LEFT_LEG_COLOR, RIGHT_LEG_COLOR } from '../../walker/shared/colors';
import { buildUpperBody, upperBody } from '../../walker/shared/figure';
import { disposeSprite, labelSprite, lightScene, makeRenderer, placeSegment, sampleTrace, setFrameLayout, type AnyCanvas, type Leg } from '../../walker/shared/scene-parts';

const PICKED_COLOR = 0x1f6feb;
const LEG_DEPTH = 0.09;
/** Metres between two walkers' hips across the view, and the tick spacing of their ground marks. */
const SLOT = 0.95;
const TICK = 0.25;
/** Ground marks show this far either side of a walker's hip. */
const LANE_HALF = 0.35;

/** One walker in its slot: body, ground marks, label, and its walk's frames. */
interface Walker {
  group: THREE.Group;
  /** Pelvis, torso and head, as the main view draws them (figure.ts). */
  upper: THREE.Group;
  legs: [Leg, Leg];
  ticks: THREE.LineSegments;
  ring: THREE.Mesh;
  label: THREE.Sprite;
  frames: Float64Array;
  fps: number;
  duration: number;
}

export class LineupScene {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(30, 16 / 9, 0.05, 100);
  // The main view's figure (one look): the left leg blue, the right orange, the upper
  // body grey.
  private readonly near = new THREE.MeshLambertMaterial({ color: LEFT_LEG_COLOR });
  private readonly far = new THREE.MeshLambertMaterial({ color: RIGHT_LEG_COLOR });
  private readonly body = new THREE.MeshLambertMaterial({ color: BODY_COLOR });
  private readonly joint = new THREE.MeshLambertMaterial({ color: 0x2b3442 });
  private readonly ringMaterial = new THREE.MeshBasicMaterial({ color: PICKED_COLOR });
  private readonly tickMaterial = new THREE.LineBasicMaterial({ color: 0x5b6b80 });
  /** The kernel's frame layout and the legs cut to its body (set by the first `show`). */
  private layout: FrameLayout | null = null;
  private thighGeometry: THREE.CapsuleGeometry | null = null;
  private shinGeometry: THREE.CapsuleGeometry | null = null;
  private readonly jointGeometry = new THREE.SphereGeometry(0.05, 12, 8);
  private walkers: Walker[] = [];
  private time = 0;
  private playing = true;
  private aspect = 16 / 9;
  private dirty = true;

  constructor(canvas: AnyCanvas) {
    this.renderer = makeRenderer(canvas);
    lightScene(this.scene);
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(60, 4), new THREE.MeshLambertMaterial({ color: 0xdfe6ee }));
    ground.rotation.x = -Math.PI / 2;
    this.scene.add(ground);
    this.frame();
  }

  get softwareRendered(): boolean {
    const gl = this.renderer.getContext();
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    return /swiftshader|llvmpipe|software|softpipe/i.test(name);
  }

  get count(): number {
    return this.walkers.length;
  }

  setSize(width: number, height: number, pixelRatio: number): void {
    this.renderer.setPixelRatio(Math.min(pixelRatio || 1, 2));
    this.renderer.setSize(Math.max(1, width), Math.max(1, height), false);
    this.aspect = Math.max(1, width) / Math.max(1, height);
    this.frame();
  }

  /** Shows these walks, left to right, each labelled (e.g. "1" or "0.30 m"). */
  show(walks: { frames: Float64Array; fps: number; label: string }[], layout: FrameLayout): void {
    if (!this.layout) {
      setFrameLayout(layout);
      this.layout = layout;
      this.thighGeometry = new THREE.CapsuleGeometry(0.055, layout.thigh - 0.1, 4, 10);
      this.shinGeometry = new THREE.CapsuleGeometry(0.044, layout.shin - 0.08, 4, 10);
    }
    for (const w of this.walkers) this.removeWalker(w);
    this.walkers = walks.map((walk, i) => this.addWalker(walk, i, walks.length));
    this.time = 0;
    this.frame();
  }

  /** Marks one walker (the one shown large), or none with -1. */
  pick(index: number): void {
    this.walkers.forEach((w, i) => {
      w.ring.visible = i === index;
    });
    this.dirty = true;
  }

  setPlaying(playing: boolean): void {
    this.playing = playing;
  }

  advance(dt: number): void {
    if (this.playing && this.walkers.length > 0) {
      this.time += dt;
      this.dirty = true;
    }
    if (!this.dirty) return;
    this.dirty = false;
    for (const w of this.walkers) this.pose(w);
    this.renderer.render(this.scene, this.camera);
  }

  private addWalker(walk: { frames: Float64Array; fps: number; label: string }, index: number, count: number): Walker {
    const group = new THREE.Group();
    group.position.x = (index - (count - 1) / 2) * SLOT;
    const upper = buildUpperBody(this.layout!, this.body, this.joint);
    group.add(upper);
    const leg = (z: number, material: THREE.Material): Leg => {
      const l = {
        thigh: new THREE.Mesh(this.thighGeometry!, material),
        shin: new THREE.Mesh(this.shinGeometry!, material),
        knee: new THREE.Mesh(this.jointGeometry, this.joint),
        foot: new THREE.Mesh(this.jointGeometry, this.joint),
        z,
      };
      group.add(l.thigh, l.shin, l.knee, l.foot);
      return l;
    };
    // Left leg nearer the camera (the camera looks from +z), as in the main view.
    const legs: [Leg, Leg] = [leg(LEG_DEPTH, this.near), leg(-LEG_DEPTH, this.far)];
    const points: number[] = [];
    for (let x = -LANE_HALF - TICK; x <= LANE_HALF + TICK + 1e-9; x += TICK) points.push(x, 0.002, -0.22, x, 0.002, 0.22);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    const ticks = new THREE.LineSegments(geometry, this.tickMaterial);
    group.add(ticks);
    const ring = new THREE.Mesh(new THREE.RingGeometry(0.26, 0.31, 32), this.ringMaterial);
    ring.rotation.x = -Math.PI / 2;
    ring.position.y = 0.004;
    ring.visible = false;
    group.add(ring);
    const label = labelSprite(walk.label, '#23324a', 0.16);
    label.position.set(0, upperBody(this.layout!).height + 0.14, 0);
    group.add(label);
    this.scene.add(group);
    const { columns, at } = this.layout!;
    const n = Math.floor(walk.frames.length / columns);
    const duration = n > 0 ? walk.frames[(n - 1) * columns + at.t]! : 0;
    return { group, upper, legs, ticks, ring, label, frames: walk.frames, fps: walk.fps, duration };
  }

  private removeWalker(w: Walker): void {
    this.scene.remove(w.group);
    w.ticks.geometry.dispose();
    w.ring.geometry.dispose();
    disposeSprite(w.label);
  }

  /** Value of column c at the walker's time (each walk loops on its own length). */
  private sample(w: Walker, c: number): number {
    return sampleTrace(w.frames, w.fps, w.duration > 0 ? this.time % w.duration : 0, c);
  }

  private place(mesh: THREE.Mesh, ax: number, ay: number, bx: number, by: number, z: number): void {
    placeSegment(mesh, ax, ay, bx, by, z);
  }

  private pose(w: Walker): void {
    const Trace = this.layout!.at;
    const hipX = this.sample(w, Trace.hipX);
    const hipY = this.sample(w, Trace.hipY);
    // Everything relative to the hip: the walker stays in its slot, the ground moves under it.
    w.upper.position.set(0, hipY, 0);
    const cols: [number, number, number, number][] = [
      [Trace.kneeLX, Trace.kneeLY, Trace.footLX, Trace.footLY],
      [Trace.kneeRX, Trace.kneeRY, Trace.footRX, Trace.footRY],
    ];
    w.legs.forEach((leg, side) => {
      const [kx, ky, fx, fy] = cols[side]!;
      const knee = [this.sample(w, kx) - hipX, this.sample(w, ky)] as const;
      const foot = [this.sample(w, fx) - hipX, this.sample(w, fy)] as const;
      this.place(leg.thigh, 0, hipY, knee[0], knee[1], leg.z);
      this.place(leg.shin, knee[0], knee[1], foot[0], foot[1], leg.z);
      leg.knee.position.set(knee[0], knee[1], leg.z);
      leg.foot.position.set(foot[0], Math.max(foot[1], 0) + 0.03, leg.z);
    });
    const offset = ((hipX % TICK) + TICK) % TICK;
    w.ticks.position.x = -offset;
  }

  /** Camera far enough back that every slot (and a head of label) fits across the view. */
  private frame(): void {
    const count = Math.max(1, this.walkers.length);
    const width = count * SLOT + 0.2;
    // The figure with its head and a label above it.
    const height = (this.layout ? upperBody(this.layout).height : 1.75) + 0.3;
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const distH = height / 2 / Math.tan(vfov / 2);
    const distW = width / 2 / (Math.tan(vfov / 2) * this.aspect);
    const dist = Math.max(distH, distW) * 1.05;
    this.camera.aspect = this.aspect;
    this.camera.position.set(0, height / 2 + 0.25, dist);
    this.camera.lookAt(0, height / 2 - 0.05, 0);
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  dispose(): void {
    for (const w of this.walkers) this.removeWalker(w);
    this.renderer.dispose();
  }
}
