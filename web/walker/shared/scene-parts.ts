// The pieces every sanwalk 3D scene is built from (the main view's and the gallery lineup's):
// the kernel's frame layout as the page gave it, the renderer, the lights, text labels as
// sprites, and a leg's meshes placed from the trajectory's frames.
import * as THREE from 'three';
import type { FrameLayout } from '../../lib/kernel-facts';

const BACKGROUND = 0xeef3f8;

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

export function layout(): FrameLayout {
  if (!frameLayout) throw new Error('the frame layout is not known yet (setFrameLayout first)');
  return frameLayout;
}
export type AnyCanvas = HTMLCanvasElement | OffscreenCanvas;

/** A canvas to draw a label's text on: offscreen where there is one (a worker has no DOM). */
export function makeTextCanvas(width: number, height: number): HTMLCanvasElement | OffscreenCanvas {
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
