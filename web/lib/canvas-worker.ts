// The one way a view that draws into canvases starts: the main view, the gallery lineup, the
// run's charts and the population view. Where the browser has OffscreenCanvas the canvases go to
// a worker that draws them, so the drawing never blocks the page; otherwise (or, for the 2D
// charts, when the worker cannot start) the view draws on the page with the same calls. The
// worker itself is made at the call site (`new Worker(new URL(...))`) so the bundler sees and
// builds it.
import * as Comlink from 'comlink';

/** A worker API whose first call hands it the canvas (or, given several, the list of them). */
export interface CanvasWorkerApi {
  init(canvas: OffscreenCanvas | OffscreenCanvas[], width: number, height: number, pixelRatio: number, ...rest: never[]): unknown;
}

/** Whether this browser can hand a canvas to a worker. */
export function canDrawOffscreen(): boolean {
  return typeof HTMLCanvasElement !== 'undefined' && 'transferControlToOffscreen' in HTMLCanvasElement.prototype && typeof OffscreenCanvas !== 'undefined';
}

/** Transfers `canvas` (or each of a list) to `worker` and waits for its `init`, which is also
 *  given `rest`; rejects (and ends the worker) if the worker cannot start, so the caller can
 *  fall back to drawing on the page. */
export async function startCanvasWorker<T extends CanvasWorkerApi>(
  worker: Worker,
  canvas: HTMLCanvasElement | readonly HTMLCanvasElement[],
  width: number,
  height: number,
  what: string,
  ...rest: unknown[]
): Promise<Comlink.Remote<T>> {
  const failed = new Promise<never>((_, reject) =>
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      reject(new Error(e.message || `the ${what} worker could not start`));
    }),
  );
  failed.catch(() => undefined);
  const api = Comlink.wrap<T>(worker);
  const offscreen = Array.isArray(canvas) ? canvas.map((c) => c.transferControlToOffscreen()) : (canvas as HTMLCanvasElement).transferControlToOffscreen();
  try {
    const init = api.init as unknown as (c: OffscreenCanvas | OffscreenCanvas[], w: number, h: number, r: number, ...rest: unknown[]) => Promise<unknown>;
    const transfer = Array.isArray(offscreen) ? offscreen : [offscreen];
    await Promise.race([init(Comlink.transfer(offscreen, transfer), width, height, devicePixelRatio || 1, ...rest), failed]);
  } catch (error) {
    worker.terminate();
    throw error;
  }
  return api;
}

/** How a canvas view starts: its worker (made by the caller), what the worker's `init` is given
 *  beside the canvases and size, and the view's calls in the worker or on the page. */
export interface CanvasStart<T extends CanvasWorkerApi, B> {
  /** The worker's name in messages ("render", "chart"). */
  what: string;
  /** The view's canvases: one is handed to the worker's `init` as itself, several as a list. */
  canvases: HTMLCanvasElement[];
  width: number;
  height: number;
  /** Makes the worker: `new Worker(new URL('./x.ts', import.meta.url), ...)` at the call site. */
  worker: () => Worker;
  /** What the worker's `init` is given after the canvases and size. */
  rest?: unknown[];
  /** The view's calls through a started worker; `stop` releases and ends it. */
  inWorker: (api: Comlink.Remote<T>, stop: () => void) => B;
  /** The view's calls drawn on the page, on these canvases. */
  onPage: (canvases: HTMLCanvasElement[]) => Promise<B>;
  /** When the worker cannot start, draw on the page on fresh canvases (the handed-over ones are
   *  the worker's), told to `replaced`; without it, the failure is the caller's. */
  fallBack?: (fresh: HTMLCanvasElement[]) => void;
}

/** Starts a canvas view in its worker where the browser can, else on the page. */
export async function startCanvasView<T extends CanvasWorkerApi, B>(start: CanvasStart<T, B>): Promise<B> {
  if (!canDrawOffscreen()) return start.onPage(start.canvases);
  const worker = start.worker();
  try {
    const handed = start.canvases.length === 1 ? start.canvases[0]! : start.canvases;
    const api = await startCanvasWorker<T>(worker, handed, start.width, start.height, start.what, ...(start.rest ?? []));
    return start.inWorker(api, () => {
      api[Comlink.releaseProxy]();
      worker.terminate();
    });
  } catch (error) {
    if (!start.fallBack) throw error;
    const fresh = start.canvases.map((c) => {
      const copy = c.cloneNode() as HTMLCanvasElement;
      c.replaceWith(copy);
      return copy;
    });
    start.fallBack(fresh);
    return start.onPage(fresh);
  }
}
