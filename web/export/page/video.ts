// The walker view recorded to WebM for slides. The scene renders in a worker into the
// OffscreenCanvas behind the page's canvas; the page's canvas still receives every frame the
// worker commits, so its captureStream() records exactly what is shown, with no second
// renderer competing for the CPU. The walk is replayed from its start and recorded until its
// end (at the speed chosen in the view), plus a moment for the last footprints.
import type { Playback } from '../../walker/shared/playback';

const TYPES = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'] as const;
/** Frames per second asked of the canvas stream (the view draws at most ~30 under software WebGL). */
const CAPTURE_FPS = 30;
/** Seconds recorded after the walk ends: the view holds its last frame with the footprints. */
const TAIL_S = 0.8;

/** What recording needs of the view (WalkerView has it). */
export interface RecordableView {
  readonly canvas: HTMLCanvasElement;
  replay(): Promise<void>;
  playback(): Promise<Playback>;
}

/** Why video cannot be recorded in this browser, or null if it can. */
export function videoUnavailable(canvas: HTMLCanvasElement | null): string | null {
  if (typeof MediaRecorder === 'undefined') return 'MediaRecorder is missing';
  if (!canvas || typeof canvas.captureStream !== 'function') return 'canvas.captureStream is missing';
  if (!TYPES.some((t) => MediaRecorder.isTypeSupported(t))) return 'WebM recording is not supported';
  return null;
}

export interface Recording {
  /** Resolves with the WebM once the walk has been recorded, or stop() was called. */
  readonly done: Promise<Blob>;
  /** Ends the recording early; what was recorded so far is kept. */
  stop(): void;
}

/** Replays the shown walk and records it; `progress` gets the fraction of the walk recorded. */
export function recordWalk(view: RecordableView, progress: (fraction: number) => void): Recording {
  const reason = videoUnavailable(view.canvas);
  if (reason) throw new Error(reason);
  const mimeType = TYPES.find((t) => MediaRecorder.isTypeSupported(t))!;
  const stream = view.canvas.captureStream(CAPTURE_FPS);
  const recorder = new MediaRecorder(stream, { mimeType, videoBitsPerSecond: 4_000_000 });
  const chunks: Blob[] = [];
  recorder.addEventListener('dataavailable', (e) => {
    if (e.data.size > 0) chunks.push(e.data);
  });
  let timer = 0;
  let stopped = false;
  const stop = (): void => {
    if (stopped) return;
    stopped = true;
    window.clearTimeout(timer);
    if (recorder.state !== 'inactive') recorder.stop();
  };
  const done = new Promise<Blob>((resolve, reject) => {
    recorder.addEventListener('stop', () => {
      for (const track of stream.getTracks()) track.stop();
      const blob = new Blob(chunks, { type: mimeType.split(';')[0] });
      if (blob.size === 0) reject(new Error('no frames were recorded'));
      else resolve(blob);
    });
    recorder.addEventListener('error', (e) => {
      stop();
      reject(new Error(String((e as ErrorEvent).message ?? 'the recorder failed')));
    });
  });
  void (async () => {
    await view.replay();
    if (stopped) return;
    recorder.start(500);
    let last = -1;
    const poll = async (): Promise<void> => {
      if (stopped) return;
      const p = await view.playback();
      // The view loops: a clock that went back means the walk was played to its end.
      const ended = p.time >= p.duration || p.time < last;
      last = p.time;
      progress(p.duration > 0 ? Math.min(1, p.time / p.duration) : 1);
      if (ended || !p.hasGait) timer = window.setTimeout(stop, TAIL_S * 1000);
      else timer = window.setTimeout(() => void poll(), 150);
    };
    await poll();
  })().catch(() => stop());
  return { done, stop };
}
