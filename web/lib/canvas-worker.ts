// Starting a worker that draws into OffscreenCanvases: shared by the main view, the gallery
// lineup and the chart. The worker itself is made at the call site (`new Worker(new URL(...))`) so
// the bundler sees and builds it.
import * as Comlink from 'comlink';

/** A worker API whose first call hands it the canvas (or, given several, the list of them). */
export interface CanvasWorkerApi {
  init(canvas: OffscreenCanvas | OffscreenCanvas[], width: number, height: number, pixelRatio: number, ...rest: never[]): unknown;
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
