// The walker's 3D scene and its playback clock, free of the DOM so it can render into an
// OffscreenCanvas inside a worker (keeping WebGL work off the page's main thread) or, where
// that is unavailable, into a canvas on the page. Planar model drawn in 3D: x forward, y up,
// the two legs offset in depth. Footprints are the kernel's landings: each step with its step
// length, each fault (stumble, scuff, stutter) as a small red mark.
import * as THREE from 'three';
import type { FrameLayout } from '../../lib/kernel-facts';
import { footprintCounts, footprintsOf, type Footprint } from './footprints';
import { BODY_COLOR, LEFT_LEG_COLOR, RIGHT_LEG_COLOR } from './colors';
import { thinLabels, type LabelBox, type LabelInfo } from './label-layout';
import { LegTrail, STEP_LABEL_TEXT_SHARE, buildUpperBody, sizeStepLabel, stepLabel, stepLabelWidth, upperBody } from './figure';
import type { ElementProxy } from './pointer-proxy';
import { Orbit } from './orbit';
import type { ViewMove } from './view-keys';
import type { Playback, ViewReport, WalkerPart } from './playback';
import { currentLayout, disposeSprite, labelSprite, layout, makeTextCanvas, lightScene, makeRenderer, placeSegment, sampleTrace, setFrameLayout, type AnyCanvas, type Leg } from './scene-parts';

export { currentLayout, setFrameLayout } from './scene-parts';
export type { Playback, ViewReport } from './playback';

/** A faulty landing's mark (stumble, scuff, stutter): not a step, but not hidden either. */
export const FAULT_COLOR = 0xd0342c;
/** Pause at the end of a walk before it loops, so the last footprints can be read. */
const LOOP_HOLD_S = 1.5;

/** The default camera: side-on (looking along -z at the model's x-y plane), a little above the
 *  hips' plane so the footprints read, the whole figure at this share of the view's height. */
const FRAME_SHARE = 0.6;
const DEFAULT_ELEVATION = (7 * Math.PI) / 180;
const FOV = 30;
/** A stride when the walk has no two left steps to measure one from (s). */
const FALLBACK_STRIDE_S = 1.1;
/** One arrow key's turn of the camera about the walker, and one + or - key's change of its
 *  distance (a factor), the same on every screen. */
const ORBIT_STEP = (10 * Math.PI) / 180;
const ZOOM_STEP = 1.1;
/** The step-length labels' height in the world (m), at the least: about a tenth of the figure's. */
const STEP_LABEL_HEIGHT = 0.13;
/** The labels' text at the default framing, at the least (CSS px): in a small view (a phone's) the
 *  labels grow to it, in a large one they keep STEP_LABEL_HEIGHT. */
const STEP_LABEL_MIN_PX = 12;

export class WalkerScene {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(FOV, 16 / 9, 0.05, 200);
  private readonly orbit: Orbit;
  private readonly walker = new THREE.Group();
  private upper: THREE.Group | null = null;
  private legs: Leg[] = [];
  private trails: LegTrail[] = [];
  private readonly trailGroup = new THREE.Group();
  private trailOn = true;
  private readonly materials: { left: THREE.Material; right: THREE.Material; body: THREE.Material; joint: THREE.Material };
  private readonly shadow: THREE.Mesh;
  private readonly footprints = new THREE.Group();
  private readonly footprintGeometry = new THREE.CircleGeometry(1, 20);
  private readonly footprintMaterials = [LEFT_LEG_COLOR, RIGHT_LEG_COLOR].map((color) => new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.5 }));
  private readonly faultMaterial = new THREE.MeshBasicMaterial({ color: FAULT_COLOR, transparent: true, opacity: 0.8 });
  private frames: Float64Array | null = null;
  private fps = 60;
  private strikes: Footprint[] = [];
  /** The left leg's heel strikes (s): the strides the scrubber and the gait-cycle chart use. */
  private leftStrikes: number[] = [];
  private shownStrikes = 0;
  private time = 0;
  private hold = 0;
  private speed = 1;
  private playing = true;
  private cameraX = 0;
  /** Real seconds since the last frame, for frame-rate independent camera smoothing. */
  private lastDt = 1 / 60;
  /** The clock (ms) of the frame drawn last: what `playback()` says the walk's time belongs to. */
  private clock = 0;
  /** Set when something changed that the next frame must draw. */
  private dirty = true;
  /** The network view's node pointed at: a bright ring round that joint or foot. */
  private markPart: { leg: 0 | 1; joint: 'hip' | 'knee' | 'foot' } | null = null;
  private readonly marker = new THREE.Mesh(new THREE.TorusGeometry(0.075, 0.014, 8, 32), new THREE.MeshBasicMaterial({ color: 0xffc21a, depthTest: false }));
  /** The step-length labels' height in the world (m), for this view's size (stepLabelHeight). */
  private labelHeight = STEP_LABEL_HEIGHT;
  /** The metre marks' labels, and every label's box on screen as last drawn (thinLabels). */
  private readonly metreLabels: THREE.Sprite[] = [];
  private labelBoxes: LabelBox[] = [];

  /** `events`: the element OrbitControls listens on (the canvas on the page, a stand-in fed
   *  with the page's events in a worker); none, no orbit. */
  constructor(canvas: AnyCanvas, events?: HTMLElement | ElementProxy) {
    this.renderer = makeRenderer(canvas);
    lightScene(this.scene);

    this.buildGround();
    this.scene.add(this.footprints, this.trailGroup);
    this.marker.visible = false;
    this.marker.renderOrder = 10;
    this.scene.add(this.marker);

    // Lambert shading: lit and shaded like the paper's figures, and cheap enough for software
    // WebGL (phones without a GPU driver, headless test browsers).
    this.materials = {
      left: new THREE.MeshLambertMaterial({ color: LEFT_LEG_COLOR }),
      right: new THREE.MeshLambertMaterial({ color: RIGHT_LEG_COLOR }),
      body: new THREE.MeshLambertMaterial({ color: BODY_COLOR }),
      joint: new THREE.MeshLambertMaterial({ color: 0x2b3442 }),
    };
    // The legs and body are cut to the kernel's body once the page gives its layout (setLayout).
    this.walker.visible = false;
    this.scene.add(this.walker);
    this.shadow = new THREE.Mesh(new THREE.CircleGeometry(0.28, 24), new THREE.MeshBasicMaterial({ color: 0x1d2633, transparent: true, opacity: 0.12, depthWrite: false }));
    this.shadow.rotation.x = -Math.PI / 2;
    this.shadow.position.y = 0.002;
    this.shadow.scale.set(1.2, 0.5, 1);
    this.scene.add(this.shadow);
    this.orbit = new Orbit(this.camera, new THREE.Vector3(), events, () => (this.dirty = true));
    this.resetView();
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
    const wasDefault = this.viewReport().isDefault;
    this.renderer.setPixelRatio(Math.min(pixelRatio || 1, 2));
    this.renderer.setSize(Math.max(1, width), Math.max(1, height), false);
    this.camera.aspect = Math.max(1, width) / Math.max(1, height);
    this.camera.updateProjectionMatrix();
    if (wasDefault) this.resetView();
    this.sizeStepLabels();
    this.dirty = true;
  }

  /** The step-length labels' height (m): STEP_LABEL_HEIGHT, or taller where that would put their
   *  text under STEP_LABEL_MIN_PX at the default framing (a small view, a phone's). Tied to the
   *  default framing, not the camera, so zooming still brings them nearer. */
  private stepLabelHeight(): number {
    const viewHeight = this.renderer.getSize(new THREE.Vector2()).y;
    const metresPerPx = (2 * this.framing().distance * Math.tan(THREE.MathUtils.degToRad(FOV / 2))) / Math.max(1, viewHeight);
    return Math.max(STEP_LABEL_HEIGHT, (STEP_LABEL_MIN_PX / STEP_LABEL_TEXT_SHARE) * metresPerPx);
  }

  /** Labels drawn already take the new height too (the view was resized, or the body changed). */
  private sizeStepLabels(): void {
    this.labelHeight = this.stepLabelHeight();
    this.layStepLabels();
  }

  /** Sizes the step-length labels and lays them along the path, in the order the steps were
   *  made: each on the row on the ground unless it would cover the last label there (steps
   *  shorter than a label is wide, as a phone's taller labels are), then on the row above. */
  private layStepLabels(): void {
    const width = stepLabelWidth(this.labelHeight);
    const lastX = [-Infinity, -Infinity];
    for (const child of this.footprints.children) {
      if (!(child instanceof THREE.Sprite)) continue;
      const clear = lastX.findIndex((x) => Math.abs(child.position.x - x) >= width);
      // Both rows taken: the one whose last label is the farther back.
      const row = clear >= 0 ? clear : lastX[0]! <= lastX[1]! ? 0 : 1;
      sizeStepLabel(child, this.labelHeight, row);
      lastX[row] = child.position.x;
    }
  }

  /** The figure's height (m) and the default camera distance that frames it at FRAME_SHARE of
   *  the view's height, or of its width when the view is taller than wide (a phone). */
  private framing(): { height: number; distance: number } {
    const known = currentLayout();
    const height = known ? upperBody(known).height : 1.75;
    const halfTan = Math.tan(THREE.MathUtils.degToRad(FOV / 2));
    const byHeight = height / (FRAME_SHARE * 2 * halfTan);
    // A stride (about the figure's height) must also fit across a narrow view.
    const byWidth = height / (0.9 * 2 * halfTan * Math.min(1, this.camera.aspect));
    return { height, distance: Math.max(byHeight, byWidth) };
  }

  /** Back to the default side view, following the walker. */
  resetView(): void {
    const { height, distance } = this.framing();
    const target = new THREE.Vector3(this.cameraX, height / 2, 0);
    this.orbit.target.copy(target);
    this.camera.position.set(target.x, target.y + distance * Math.sin(DEFAULT_ELEVATION), distance * Math.cos(DEFAULT_ELEVATION));
    this.camera.lookAt(target);
    this.orbit.update();
    this.dirty = true;
  }

  /** One key's move (view-keys.ts): a turn of ORBIT_STEP about the walker or a zoom by ZOOM_STEP,
   *  through the orbit controls, so the pointer's limits hold for the keys too (the polar angles
   *  that keep the camera above the ground, the nearest and farthest distance). */
  nudge(move: ViewMove): void {
    this.orbit.use((controls) => {
      if (move === 'orbitLeft' || move === 'orbitRight') {
        // OrbitControls' own keys turn this way: left moves the camera to its left (azimuth down).
        controls.rotateLeft(move === 'orbitLeft' ? ORBIT_STEP : -ORBIT_STEP);
      } else if (move === 'orbitUp' || move === 'orbitDown') {
        controls.rotateUp(move === 'orbitUp' ? ORBIT_STEP : -ORBIT_STEP);
      } else {
        // Along the line to the target, as the wheel does; update() clamps the distance.
        const offset = this.camera.position.clone().sub(controls.target);
        offset.multiplyScalar(move === 'zoomIn' ? 1 / ZOOM_STEP : ZOOM_STEP);
        this.camera.position.copy(controls.target).add(offset);
        controls.update();
      }
      this.dirty = true;
    });
  }

  /** The kernel's frame layout and body: the walker's legs are cut to it (once). */
  setLayout(l: FrameLayout): void {
    setFrameLayout(l);
    if (this.legs.length > 0) return;
    const { left, right, body, joint } = this.materials;
    const makeLeg = (z: number, material: THREE.Material): Leg => {
      const thigh = new THREE.Mesh(new THREE.CapsuleGeometry(0.058, l.thigh - 0.1, 4, 12), material);
      const shin = new THREE.Mesh(new THREE.CapsuleGeometry(0.046, l.shin - 0.08, 4, 12), material);
      const knee = new THREE.Mesh(new THREE.SphereGeometry(0.052, 16, 10), joint);
      const foot = new THREE.Mesh(new THREE.SphereGeometry(0.048, 16, 10), joint);
      this.walker.add(thigh, shin, knee, foot);
      return { thigh, shin, knee, foot, z };
    };
    // The legs at the kernel's hip joints; the left nearer the camera (it looks from +z).
    this.legs = [makeLeg(l.hipHalfWidth, left), makeLeg(-l.hipHalfWidth, right)];
    this.upper = buildUpperBody(l, body, joint);
    this.walker.add(this.upper);
    this.trails = [new LegTrail(LEFT_LEG_COLOR, l.hipHalfWidth), new LegTrail(RIGHT_LEG_COLOR, -l.hipHalfWidth)];
    for (const trail of this.trails) this.trailGroup.add(trail.group);
    this.walker.visible = true;
    this.resetView();
    this.sizeStepLabels();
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
    this.leftStrikes = this.strikes.filter((s) => s.step && s.side === 0).map((s) => s.t);
    this.replay();
    this.playing = true;
  }

  replay(): void {
    this.seek(0);
    this.cameraX = this.frames ? this.frames[layout().at.hipX]! : 0;
    this.resetView();
  }

  setPlaying(playing: boolean): void {
    this.playing = playing;
  }

  setSpeed(speed: number): void {
    this.speed = speed;
  }

  /** Marks one leg's hip, knee or foot (the network view's node pointed at), or nothing. */
  setMark(part: WalkerPart | null): void {
    this.markPart = part;
    this.marker.visible = part !== null;
    this.dirty = true;
    this.pose();
  }

  /** Whether the trail of the last stride (paths and earlier poses) is drawn. */
  setTrail(on: boolean): void {
    this.trailOn = on;
    this.dirty = true;
  }

  /** Playback to `phase` (0..1) of the left leg's stride on show (the first whole one if none
   *  is), paused: the scrubber. */
  seekPhase(phase: number): void {
    const stride = this.strideAt(this.time) ?? this.firstStride();
    if (!stride) return;
    this.playing = false;
    this.seek(stride[0] + Math.min(1, Math.max(0, phase)) * (stride[1] - stride[0]));
  }

  get duration(): number {
    if (!this.frames) return 0;
    const { columns, at } = layout();
    const n = Math.floor(this.frames.length / columns);
    return n > 0 ? this.frames[(n - 1) * columns + at.t]! : 0;
  }

  playback(): Playback {
    const stride = this.strideAt(this.time);
    return {
      hasGait: this.frames !== null,
      time: this.time,
      clock: this.clock,
      duration: this.duration,
      stance: this.frames && this.sample(this.time, layout().at.stance) >= 0.5 ? 'R' : 'L',
      playing: this.playing,
      speed: this.speed,
      footprints: { ...footprintCounts(this.strikes), shown: this.shownStrikes },
      phase: stride ? (this.time - stride[0]) / (stride[1] - stride[0]) : null,
      view: this.viewReport(),
    };
  }

  /** Advances the clock by dt real seconds and draws if anything moved. */
  advance(dt: number, now = performance.now()): void {
    this.lastDt = dt;
    this.clock = now;
    if (this.frames && this.playing) {
      const end = this.duration;
      if (this.time >= end) {
        this.hold += dt;
        if (this.hold >= LOOP_HOLD_S) this.replay();
      } else {
        this.time = Math.min(end, this.time + dt * this.speed);
      }
      this.dropFootprints();
      this.dirty = true;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.pose();
    const size = this.renderer.getSize(new THREE.Vector2());
    this.labelBoxes = thinLabels(
      this.metreLabels,
      this.footprints.children.filter((c): c is THREE.Sprite => c instanceof THREE.Sprite),
      this.camera,
      size.x,
      size.y,
    );
    this.renderer.render(this.scene, this.camera);
  }

  /** Playback to time s, with the footprints made by then. */
  private seek(s: number): void {
    this.time = Math.min(Math.max(0, s), this.duration);
    this.hold = 0;
    this.clearFootprints();
    this.dropFootprints();
    this.dirty = true;
  }

  private dropFootprints(): void {
    while (this.shownStrikes < this.strikes.length && this.strikes[this.shownStrikes]!.t <= this.time) {
      this.addFootprint(this.strikes[this.shownStrikes]!);
      this.shownStrikes++;
    }
  }

  /** The left stride [heel strike, next heel strike] holding time s, if any. */
  private strideAt(s: number): [number, number] | null {
    const l = this.leftStrikes;
    for (let i = 0; i + 1 < l.length; i++) if (l[i]! <= s && s < l[i + 1]!) return [l[i]!, l[i + 1]!];
    return null;
  }

  private firstStride(): [number, number] | null {
    const l = this.leftStrikes;
    return l.length >= 2 ? [l[0]!, l[1]!] : null;
  }

  /** The last stride's duration at time s (s): the left stride's, else the typical one. */
  private strideSeconds(s: number): number {
    const stride = this.strideAt(s) ?? this.firstStride();
    return stride ? stride[1] - stride[0] : FALLBACK_STRIDE_S;
  }

  private viewReport(): ViewReport {
    this.camera.updateMatrixWorld();
    const offset = this.camera.position.clone().sub(this.orbit.target);
    const distance = offset.length();
    const azimuth = Math.atan2(offset.x, offset.z);
    const elevation = Math.asin(Math.min(1, Math.max(-1, offset.y / Math.max(1e-9, distance))));
    const frame = this.framing();
    const isDefault =
      Math.abs(distance - frame.distance) < 1e-3 &&
      Math.abs(azimuth) < 1e-3 &&
      Math.abs(elevation - DEFAULT_ELEVATION) < 1e-3 &&
      Math.abs(this.orbit.target.x - this.cameraX) < 1e-3 &&
      Math.abs(this.orbit.target.y - frame.height / 2) < 1e-3;
    return {
      walkerHeightFraction: this.walkerHeightFraction(),
      distance,
      azimuth,
      elevation,
      isDefault,
      stepLabelPx: this.stepLabelPx(),
      stepLabelsOverWalker: this.stepLabelsOverWalker(),
      labels: this.labelBoxes,
      mark: this.markPart ? `${this.markPart.leg}:${this.markPart.joint}` : null,
    };
  }

  /** The text height on screen (CSS px) of the smallest step-length label whose centre is in view:
   *  a sprite faces the camera, so its height shrinks only with its depth. */
  private stepLabelPx(): number | null {
    const viewHeight = this.renderer.getSize(new THREE.Vector2()).y;
    const halfTan = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const v = new THREE.Vector3();
    let least: number | null = null;
    for (const child of this.footprints.children) {
      // Only the labels shown (thinLabels leaves out those that do not fit).
      if (!(child instanceof THREE.Sprite) || !child.visible) continue;
      const depth = -v.copy(child.position).applyMatrix4(this.camera.matrixWorldInverse).z;
      v.copy(child.position).project(this.camera);
      if (depth <= this.camera.near || Math.abs(v.x) > 1 || Math.abs(v.y) > 1) continue;
      const px = (child.scale.y * STEP_LABEL_TEXT_SHARE * viewHeight) / (2 * depth * halfTan);
      least = least === null ? px : Math.min(least, px);
    }
    return least;
  }

  /** Labels whose projected rectangle meets the walker's projected box (normalised device units). */
  private stepLabelsOverWalker(): number {
    if (!this.walker.visible) return 0;
    this.camera.updateMatrixWorld();
    // From the meshes' vertices: the bounding boxes of the tilted capsules reach below the feet.
    const box = new THREE.Box3().setFromObject(this.walker, true);
    if (box.isEmpty()) return 0;
    const w = { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
    const v = new THREE.Vector3();
    for (let i = 0; i < 8; i++) {
      v.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).project(this.camera);
      w.x0 = Math.min(w.x0, v.x);
      w.x1 = Math.max(w.x1, v.x);
      w.y0 = Math.min(w.y0, v.y);
      w.y1 = Math.max(w.y1, v.y);
    }
    let over = 0;
    for (const child of this.footprints.children) {
      if (!(child instanceof THREE.Sprite) || !child.visible) continue;
      // A sprite faces the camera: its corners are its centre's projection plus its half size.
      const c = v.copy(child.position).project(this.camera);
      if (Math.abs(c.x) > 1 || Math.abs(c.y) > 1) continue;
      const top = new THREE.Vector3(child.position.x, child.position.y + child.scale.y / 2, child.position.z).project(this.camera);
      const half = { y: Math.abs(top.y - c.y), x: Math.abs(top.y - c.y) * (child.scale.x / child.scale.y) * (this.camera.aspect > 0 ? 1 / this.camera.aspect : 1) };
      if (c.x + half.x > w.x0 && c.x - half.x < w.x1 && c.y + half.y > w.y0 && c.y - half.y < w.y1) over++;
    }
    return over;
  }

  /** The walker's projected height over the view's (0..1), from its bounding box's corners. */
  private walkerHeightFraction(): number {
    if (!this.walker.visible) return 0;
    this.camera.updateMatrixWorld();
    const box = new THREE.Box3().setFromObject(this.walker);
    if (box.isEmpty()) return 0;
    let lo = Infinity;
    let hi = -Infinity;
    const v = new THREE.Vector3();
    for (let i = 0; i < 8; i++) {
      v.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).project(this.camera);
      lo = Math.min(lo, v.y);
      hi = Math.max(hi, v.y);
    }
    return (Math.min(1, hi) - Math.max(-1, lo)) / 2;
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
      // The text's share of its 256 x 96 canvas (52 px type, about 0.6 em a character).
      label.userData.label = { text: `${x} m`, widthShare: Math.min(1, (`${x} m`.length * 32) / 256), heightShare: 0.6 } satisfies LabelInfo;
      this.metreLabels.push(label);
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
    const z = (strike.side === 0 ? 1 : -1) * layout().hipHalfWidth;
    const print = new THREE.Mesh(this.footprintGeometry, strike.step ? this.footprintMaterials[strike.side]! : this.faultMaterial);
    print.rotation.x = -Math.PI / 2;
    if (strike.step) print.scale.set(0.09, 0.045, 1);
    else print.scale.set(0.035, 0.035, 1);
    print.position.set(strike.x + (strike.step ? 0.03 : 0), strike.step ? 0.003 : 0.004, z);
    this.footprints.add(print);
    if (strike.step) {
      // Readable at the default framing (stepLabelHeight), just above the ground at the print,
      // rimmed in the leg's colour.
      const label = stepLabel(`${strike.length.toFixed(2)} m`, strike.side === 0 ? LEFT_LEG_COLOR : RIGHT_LEG_COLOR, this.labelHeight, makeTextCanvas);
      // The rimmed box's share of its 176 x 64 canvas.
      label.userData.label = { text: `${strike.length.toFixed(2)} m`, widthShare: 170 / 176, heightShare: 58 / 64 } satisfies LabelInfo;
      label.position.x = strike.x;
      label.position.z = z;
      this.footprints.add(label);
      this.layStepLabels();
    }
  }

  /** Interpolated value of column c at playback time s. */
  private sample(s: number, c: number): number {
    return sampleTrace(this.frames!, this.fps, s, c);
  }

  /** One leg's joints at time s: [hipX, hipY, kneeX, kneeY, footX, footY]. */
  private legAt(s: number, side: number): number[] {
    const at = layout().at;
    const [kx, ky, fx, fy] = side === 0 ? [at.kneeLX, at.kneeLY, at.footLX, at.footLY] : [at.kneeRX, at.kneeRY, at.footRX, at.footRY];
    return [this.sample(s, at.hipX), this.sample(s, at.hipY), this.sample(s, kx), this.sample(s, ky), this.sample(s, fx), this.sample(s, fy)];
  }

  /** Poses the body at the current time of the shown walk, or standing when there is none. */
  private pose(): void {
    const known = currentLayout();
    if (!known || this.legs.length === 0) return;
    const { thigh, shin } = known;
    const frames = this.frames;
    this.legs.forEach((leg, side) => {
      const [hipX, hipY, kneeX, kneeY, footX, footY] = frames ? this.legAt(this.time, side) : [0, thigh + shin, side === 0 ? 0.02 : -0.02, shin, side === 0 ? 0.03 : -0.03, 0];
      placeSegment(leg.thigh, hipX!, hipY!, kneeX!, kneeY!, leg.z);
      placeSegment(leg.shin, kneeX!, kneeY!, footX!, footY!, leg.z);
      leg.knee.position.set(kneeX!, kneeY!, leg.z);
      leg.foot.position.set(footX!, Math.max(footY!, 0) + 0.03, leg.z);
      if (side === 0) this.upper?.position.set(hipX!, hipY!, 0);
      if (this.markPart?.leg === side) {
        const j = this.markPart.joint;
        const [x, y] = j === 'hip' ? [hipX!, hipY!] : j === 'knee' ? [kneeX!, kneeY!] : [footX!, Math.max(footY!, 0) + 0.03];
        // Facing the side-on camera, a little nearer than the leg so it reads over it.
        this.marker.position.set(x, y, leg.z + (side === 0 ? 0.06 : -0.06));
      }
    });
    const hipX = this.upper?.position.x ?? 0;
    this.shadow.position.x = hipX;
    this.trailGroup.visible = this.trailOn && frames !== null;
    if (frames) {
      const from = Math.max(0, this.time - this.strideSeconds(this.time));
      this.trails.forEach((trail, side) => {
        trail.update(from, this.time, (s) => this.legAt(s, side));
      });
    }
    // Follow the hip smoothly so the walker stays in frame without jerks at heel strikes; the
    // camera and its orbit target move together, so an orbited or zoomed view keeps following.
    const next = frames ? this.cameraX + (hipX - this.cameraX) * (1 - Math.exp(-7 * this.lastDt)) : hipX;
    const dx = next - this.cameraX;
    this.cameraX = next;
    if (dx !== 0) {
      this.camera.position.x += dx;
      this.orbit.target.x += dx;
      this.orbit.update();
    }
  }

  dispose(): void {
    this.clearFootprints();
    this.orbit.dispose();
    this.renderer.dispose();
  }
}
