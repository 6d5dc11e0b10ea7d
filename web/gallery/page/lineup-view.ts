// The lineup on the page: a canvas showing several walks side by side (lineup-scene.ts),
// rendered in a worker through an OffscreenCanvas where the browser can, on the page otherwise.
// It draws only while on screen, so a gallery below the fold costs the GA nothing.
import * as Comlink from 'comlink';
import type { LineupWorkerApi } from '../worker/lineup-worker';
import { startCanvasView } from '../../lib/canvas-worker';
import { kernelFacts, type FrameLayout } from '../../lib/kernel-facts';
import { frameSeconds } from '../../walker/shared/next-frame';

export interface LineupWalk {
  frames: Float64Array;
  fps: number;
  label: string;
}

interface Backend {
  resize(width: number, height: number, pixelRatio: number): unknown;
  show(walks: LineupWalk[], layout: FrameLayout): unknown;
  pick(index: number): unknown;
  setPlaying(playing: boolean): unknown;
  setVisible(on: boolean): unknown;
  dispose(): void;
}

function workerBackend(api: Comlink.Remote<LineupWorkerApi>, stop: () => void): Backend {
  return {
    resize: (w, h, r) => api.resize(w, h, r),
    show: (walks, layout) =>
      api.show(
        Comlink.transfer(
          walks,
          walks.map((w) => w.frames.buffer as ArrayBuffer),
        ),
        layout,
      ),
    pick: (i) => api.pick(i),
    setPlaying: (p) => api.setPlaying(p),
    setVisible: (v) => api.setVisible(v),
    dispose: stop,
  };
}

async function pageBackend(canvas: HTMLCanvasElement, width: number, height: number): Promise<Backend> {
  const { LineupScene } = await import('../shared/lineup-scene');
  const scene = new LineupScene(canvas);
  scene.setSize(width, height, devicePixelRatio || 1);
  let visible = true;
  let last = performance.now();
  let raf = 0;
  const loop = (now: number): void => {
    if (visible) scene.advance(frameSeconds(now, last));
    last = now;
    raf = requestAnimationFrame(loop);
  };
  raf = requestAnimationFrame(loop);
  return {
    resize: (w, h, r) => scene.setSize(w, h, r),
    show: (walks, layout) => scene.show(walks, layout),
    pick: (i) => scene.pick(i),
    setPlaying: (p) => scene.setPlaying(p),
    setVisible: (v) => (visible = v),
    dispose: () => {
      cancelAnimationFrame(raf);
      scene.dispose();
    },
  };
}

export class LineupView {
  private readonly observers: { disconnect(): void }[] = [];

  private constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly backend: Backend,
  ) {}

  /** Builds the lineup canvas in `container`; rejects (with the reason) if WebGL cannot start. */
  static async create(container: HTMLElement): Promise<LineupView> {
    const canvas = document.createElement('canvas');
    canvas.className = 'lineup-canvas';
    container.append(canvas);
    const width = Math.max(1, container.clientWidth);
    const height = Math.max(1, container.clientHeight);
    let backend: Backend;
    try {
      backend = await startCanvasView<LineupWorkerApi, Backend>({
        what: 'lineup',
        canvases: [canvas],
        width,
        height,
        worker: () => new Worker(new URL('../worker/lineup-worker.ts', import.meta.url), { type: 'module', name: 'sanwalk-lineup' }),
        inWorker: workerBackend,
        onPage: () => pageBackend(canvas, width, height),
      });
    } catch (error) {
      canvas.remove();
      throw error;
    }
    const view = new LineupView(canvas, backend);
    const resize = new ResizeObserver(() => void backend.resize(container.clientWidth, container.clientHeight, devicePixelRatio || 1));
    resize.observe(container);
    const seen = new IntersectionObserver((entries) => {
      for (const e of entries) void backend.setVisible(e.isIntersecting);
    });
    seen.observe(container);
    view.observers.push(resize, seen);
    return view;
  }

  /** Shows these walks side by side, left to right (their frames are handed over). */
  show(walks: LineupWalk[]): void {
    // The kernel's frame layout and body (the page has it from its kernel workers by now).
    void this.backend.show(walks, kernelFacts().layout);
  }

  pick(index: number): void {
    void this.backend.pick(index);
  }

  setPlaying(playing: boolean): void {
    void this.backend.setPlaying(playing);
  }

  dispose(): void {
    for (const o of this.observers) o.disconnect();
    this.backend.dispose();
  }
}
