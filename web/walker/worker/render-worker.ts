// A module worker that owns the 3D scene and draws it into an OffscreenCanvas, so WebGL work
// (slow under software rendering) never blocks the page's main thread. Typed comlink API.
import * as Comlink from 'comlink';
import type { FrameLayout } from '../../lib/kernel-facts';
import { WalkerScene, type Playback } from '../shared/scene';
import { ElementProxy, type ForwardedEvent } from '../shared/pointer-proxy';
import type { ViewMove } from '../shared/view-keys';
import type { WalkerPart } from '../shared/playback';
import { frameSeconds, nextFrame } from '../shared/next-frame';

let scene: WalkerScene | null = null;
/** What the orbit controls listen on: the page forwards the canvas's pointer events to it. */
const events = new ElementProxy();
let last = 0;
/** Shortest time between two drawn frames (ms): 0 on a GPU, ~30 fps under software WebGL. */
let minFrameMs = 0;

function loop(now: number): void {
  if (!scene) return;
  if (now - last >= minFrameMs) {
    const dt = frameSeconds(now, last);
    last = now;
    scene.advance(dt);
  }
  nextFrame(loop);
}

function need(): WalkerScene {
  if (!scene) throw new Error('render worker used before init()');
  return scene;
}

const api = {
  init(canvas: OffscreenCanvas, width: number, height: number, pixelRatio: number): void {
    events.setSize(width, height);
    scene = new WalkerScene(canvas, events);
    scene.setSize(width, height, pixelRatio);
    minFrameMs = scene.softwareRendered ? 30 : 0;
    last = performance.now();
    nextFrame(loop);
  },
  resize(width: number, height: number, pixelRatio: number): void {
    events.setSize(width, height);
    need().setSize(width, height, pixelRatio);
  },
  pointer(event: ForwardedEvent): void {
    events.dispatch(event);
  },
  resetView(): void {
    need().resetView();
  },
  nudge(move: ViewMove): void {
    need().nudge(move);
  },
  seekPhase(phase: number): void {
    need().seekPhase(phase);
  },
  setMark(part: WalkerPart | null): void {
    need().setMark(part);
  },
  setTrail(on: boolean): void {
    need().setTrail(on);
  },
  setLayout(layout: FrameLayout): void {
    need().setLayout(layout);
  },
  show(frames: Float64Array, fps: number, steps: Float64Array, layout: FrameLayout): void {
    need().show(frames, fps, steps, layout);
  },
  replay(): void {
    need().replay();
  },
  setPlaying(playing: boolean): void {
    need().setPlaying(playing);
  },
  setSpeed(speed: number): void {
    need().setSpeed(speed);
  },
  playback(): Playback {
    return need().playback();
  },
};

export type RenderWorkerApi = typeof api;

Comlink.expose(api);
