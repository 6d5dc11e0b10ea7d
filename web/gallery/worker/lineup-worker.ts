// A module worker drawing the lineup (several walks side by side) into an OffscreenCanvas, so
// its WebGL work stays off the page's main thread, like walker/worker/render-worker.ts for the main view.
import * as Comlink from 'comlink';
import { LineupScene } from '../shared/lineup-scene';
import type { FrameLayout } from '../../lib/kernel-facts';
import { frameSeconds, nextFrame } from '../../walker/shared/next-frame';

let scene: LineupScene | null = null;
let last = 0;
let minFrameMs = 0;
/** Off while the lineup is scrolled out of sight or empty: no frames, no CPU taken from the GA. */
let visible = true;

function loop(now: number): void {
  if (!scene) return;
  if (visible && now - last >= minFrameMs) {
    scene.advance(frameSeconds(now, last));
    last = now;
  } else if (!visible) {
    last = now;
  }
  nextFrame(loop);
}

function need(): LineupScene {
  if (!scene) throw new Error('lineup worker used before init()');
  return scene;
}

const api = {
  init(canvas: OffscreenCanvas, width: number, height: number, pixelRatio: number): void {
    scene = new LineupScene(canvas);
    scene.setSize(width, height, pixelRatio);
    // Several walkers under software WebGL: a lower rate still reads as walking.
    minFrameMs = scene.softwareRendered ? 50 : 0;
    last = performance.now();
    nextFrame(loop);
  },
  resize(width: number, height: number, pixelRatio: number): void {
    need().setSize(width, height, pixelRatio);
  },
  show(walks: { frames: Float64Array; fps: number; label: string }[], layout: FrameLayout): void {
    need().show(walks, layout);
  },
  pick(index: number): void {
    need().pick(index);
  },
  setPlaying(playing: boolean): void {
    need().setPlaying(playing);
  },
  setVisible(on: boolean): void {
    visible = on;
  },
};

export type LineupWorkerApi = typeof api;

Comlink.expose(api);
