// The best gait's view on the page: a canvas with playback controls (play/pause, speed,
// replay) and a line of text over it. The scene itself renders in a worker through an
// OffscreenCanvas when the browser can, and on the page otherwise.
import * as Comlink from 'comlink';
import { onLangChange, t } from '../../lib/i18n';
import type { RenderWorkerApi } from '../worker/render-worker';
import { kernelFacts, type FrameLayout } from '../../lib/kernel-facts';
import type { Playback, ViewReport, WalkerPart } from '../shared/playback';
import { startCanvasView } from '../../lib/canvas-worker';
import { forwardPointerEvents } from '../shared/pointer-proxy';
import { frameSeconds } from '../shared/next-frame';
import { mountViewBar, type ViewBar } from './view-bar';
import { listenViewKeys, type ViewMove } from '../shared/view-keys';
import './view.css';

declare global {
  interface Window {
    /** The main view's camera and framing, as last reported by its scene (tests read it). */
    readonly __sanwalkView: ViewReport | null;
  }
}

const SPEEDS = [0.25, 0.5, 1, 2, 4] as const;

/** The same calls whether the scene lives in a worker or on the page. */
interface SceneBackend {
  resize(width: number, height: number, pixelRatio: number): Promise<void> | void;
  setLayout(layout: FrameLayout): Promise<void> | void;
  show(frames: Float64Array, fps: number, steps: Float64Array, layout: FrameLayout): Promise<void> | void;
  replay(): Promise<void> | void;
  setPlaying(playing: boolean): Promise<void> | void;
  setSpeed(speed: number): Promise<void> | void;
  playback(): Promise<Playback> | Playback;
  resetView(): Promise<void> | void;
  nudge(move: ViewMove): Promise<void> | void;
  seekPhase(phase: number): Promise<void> | void;
  setTrail(on: boolean): Promise<void> | void;
  setMark(part: WalkerPart | null): Promise<void> | void;
  dispose(): void;
}

function workerBackend(canvas: HTMLCanvasElement, api: Comlink.Remote<RenderWorkerApi>, stop: () => void): SceneBackend {
  const stopForwarding = forwardPointerEvents(canvas, (event) => void api.pointer(event));
  return {
    resize: (w, h, r) => api.resize(w, h, r),
    setLayout: (layout) => api.setLayout(layout),
    show: (frames, fps, steps, layout) => api.show(Comlink.transfer(frames, [frames.buffer as ArrayBuffer]), fps, steps, layout),
    replay: () => api.replay(),
    setPlaying: (p) => api.setPlaying(p),
    setSpeed: (s) => api.setSpeed(s),
    playback: () => api.playback(),
    resetView: () => api.resetView(),
    nudge: (move) => api.nudge(move),
    seekPhase: (phase) => api.seekPhase(phase),
    setTrail: (on) => api.setTrail(on),
    setMark: (part) => api.setMark(part),
    dispose: () => {
      stopForwarding();
      stop();
    },
  };
}

async function pageBackend(canvas: HTMLCanvasElement, width: number, height: number): Promise<SceneBackend> {
  // Loaded only where the scene cannot go to a worker, so three.js stays out of the page bundle.
  const { WalkerScene } = await import('../shared/scene');
  // On the page the orbit controls listen on the canvas itself.
  const scene = new WalkerScene(canvas, canvas);
  scene.setSize(width, height, devicePixelRatio || 1);
  let last = performance.now();
  let raf = 0;
  const loop = (now: number): void => {
    scene.advance(frameSeconds(now, last));
    last = now;
    raf = requestAnimationFrame(loop);
  };
  raf = requestAnimationFrame(loop);
  return {
    resize: (w, h, r) => scene.setSize(w, h, r),
    setLayout: (layout) => scene.setLayout(layout),
    show: (frames, fps, steps, layout) => scene.show(frames, fps, steps, layout),
    replay: () => scene.replay(),
    setPlaying: (p) => scene.setPlaying(p),
    setSpeed: (s) => scene.setSpeed(s),
    playback: () => scene.playback(),
    resetView: () => scene.resetView(),
    nudge: (move) => scene.nudge(move),
    seekPhase: (phase) => scene.seekPhase(phase),
    setTrail: (on) => scene.setTrail(on),
    setMark: (part) => scene.setMark(part),
    dispose: () => {
      cancelAnimationFrame(raf);
      scene.dispose();
    },
  };
}

export class WalkerView {
  private playing = true;
  private title = '';
  private hudTimer = 0;
  private readonly resizeObserver: ResizeObserver;
  private last: Playback | null = null;
  private readonly playbackListeners = new Set<(p: Playback) => void>();
  private readonly stopKeys: () => void;
  bar: ViewBar | null = null;
  /** Whether a shared link's walk is on its way (the page was opened with one, and it has not
   *  failed to load): the line over the empty view says so rather than promise a run's best. */
  linkPending = new URLSearchParams(location.hash.slice(1)).has('g') || new URLSearchParams(location.search).has('code');

  private constructor(
    private readonly container: HTMLElement,
    readonly canvas: HTMLCanvasElement,
    private readonly backend: SceneBackend,
    private readonly hud: HTMLElement,
    private readonly relabel: () => void,
  ) {
    this.resizeObserver = new ResizeObserver(() => {
      void this.backend.resize(this.container.clientWidth, this.container.clientHeight, devicePixelRatio || 1);
    });
    this.resizeObserver.observe(container);
    // The line over the view, the scrubber and the gait-cycle chart's cursor need the playback
    // clock ten times a second, not every frame.
    this.hudTimer = window.setInterval(() => void this.updateHud(), 100);
    // The keys do what the pointer does, and 0 or Home what the Reset view button does.
    this.stopKeys = listenViewKeys(canvas, (action) => void (action === 'reset' ? backend.resetView() : backend.nudge(action)));
  }

  /** Builds the view in `container`; rejects (with the reason) if WebGL cannot start. */
  static async create(container: HTMLElement): Promise<WalkerView> {
    const canvas = document.createElement('canvas');
    canvas.className = 'walker-canvas';
    // Focusable and worked by keys (view-keys.ts): an application to screen readers, which then
    // pass the arrow keys to it rather than read on with them.
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.setAttribute('aria-label', t('viewCanvasLabel'));
    // The keys, said to screen readers and shown over the view while it has the keyboard's focus.
    const keysHint = document.createElement('p');
    keysHint.className = 'view-keys';
    keysHint.id = 'view-keys';
    canvas.setAttribute('aria-describedby', keysHint.id);
    container.append(canvas, keysHint);
    const width = Math.max(1, container.clientWidth);
    const height = Math.max(1, container.clientHeight);
    let backend: SceneBackend;
    try {
      backend = await startCanvasView<RenderWorkerApi, SceneBackend>({
        what: 'render',
        canvases: [canvas],
        width,
        height,
        worker: () => new Worker(new URL('../worker/render-worker.ts', import.meta.url), { type: 'module', name: 'sanwalk-render' }),
        inWorker: (api, stop) => workerBackend(canvas, api, stop),
        onPage: () => pageBackend(canvas, width, height),
      });
    } catch (error) {
      canvas.remove();
      keysHint.remove();
      throw error;
    }

    const hud = document.createElement('div');
    hud.className = 'view-hud';
    const controls = document.createElement('div');
    controls.className = 'view-controls';
    const playButton = document.createElement('button');
    playButton.type = 'button';
    playButton.className = 'view-play';
    const replayButton = document.createElement('button');
    replayButton.type = 'button';
    replayButton.className = 'view-replay';
    const speedLabel = document.createElement('label');
    speedLabel.className = 'view-speed';
    const speedText = document.createElement('span');
    const speedSelect = document.createElement('select');
    for (const s of SPEEDS) {
      const option = document.createElement('option');
      option.value = String(s);
      option.textContent = `${s}×`;
      option.selected = s === 1;
      speedSelect.append(option);
    }
    speedLabel.append(speedText, speedSelect);
    const resetButton = document.createElement('button');
    resetButton.type = 'button';
    resetButton.className = 'view-reset';
    controls.append(playButton, replayButton, speedLabel, resetButton);
    container.append(hud);

    let view: WalkerView | null = null;
    const relabel = (): void => {
      playButton.textContent = view?.playing === false ? t('play') : t('pauseView');
      replayButton.textContent = t('replay');
      speedText.textContent = t('speed');
      resetButton.textContent = t('viewReset');
      resetButton.title = t('viewResetHint');
      canvas.setAttribute('aria-label', t('viewCanvasLabel'));
      keysHint.textContent = t('viewKeys');
      void view?.updateHud();
    };
    view = new WalkerView(container, canvas, backend, hud, relabel);
    const shown = view;
    Object.defineProperty(window, '__sanwalkView', { get: () => shown.last?.view ?? null, configurable: true, enumerable: true });
    view.bar = mountViewBar(container, controls, {
      scrub: (phase) => {
        shown.setPlaying(false);
        void backend.seekPhase(phase);
      },
      trail: (on) => void backend.setTrail(on),
    });
    view.onPlayback((p) => view?.bar?.update(p));
    relabel();
    onLangChange(relabel);
    const v = view;
    playButton.addEventListener('click', () => v.setPlaying(!v.playing));
    replayButton.addEventListener('click', () => void backend.replay());
    resetButton.addEventListener('click', () => void backend.resetView());
    speedSelect.addEventListener('change', () => void backend.setSpeed(Number(speedSelect.value)));
    return view;
  }

  /** Shows a new gait from its trajectory frames and the kernel's landings of the same replay
   *  (its footprints), from its beginning. */
  show(frames: Float64Array, fps: number, steps: Float64Array, title: string): void {
    this.title = title;
    this.playing = true;
    this.relabel();
    void this.backend.show(frames, fps, steps, kernelFacts().layout);
  }

  /** Marks a joint or foot on the walker (the network view's node pointed at), or nothing. */
  mark(part: WalkerPart | null): void {
    void this.backend.setMark(part);
  }

  /** The kernel's frame layout and body: the standing walker is drawn once it is given. */
  setLayout(layout: FrameLayout): void {
    void this.backend.setLayout(layout);
  }

  setPlaying(playing: boolean): void {
    this.playing = playing;
    void this.backend.setPlaying(playing);
    this.relabel();
  }

  /** Back to the gait's beginning, playing (the Export menu records the walk from there). */
  async replay(): Promise<void> {
    this.setPlaying(true);
    await this.backend.replay();
  }

  /** The playback clock of the scene, wherever it renders. */
  async playback(): Promise<Playback> {
    return this.backend.playback();
  }

  /** Called with the playback clock ten times a second (the gait-cycle chart's cursor). */
  onPlayback(listener: (p: Playback) => void): void {
    this.playbackListeners.add(listener);
  }

  private async updateHud(): Promise<void> {
    const p = await this.backend.playback();
    this.last = p;
    for (const listener of this.playbackListeners) listener(p);
    // Before any gait: a shared link's walk is on its way, else the run's best will walk here.
    this.hud.textContent = p.hasGait ? `${this.title}  ·  t = ${p.time.toFixed(1)} s  ·  ${t('stance')} ${p.stance}` : t(this.linkPending ? 'loadingSharedWalk' : 'noGaitYet');
  }

  dispose(): void {
    window.clearInterval(this.hudTimer);
    this.stopKeys();
    this.resizeObserver.disconnect();
    this.bar?.dispose();
    this.backend.dispose();
  }
}
