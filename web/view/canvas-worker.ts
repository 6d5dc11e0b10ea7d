// Starting a scene worker that draws into an OffscreenCanvas: shared by the main view and the
// gallery lineup. The worker itself is made at the call site (`new Worker(new URL(...))`) so
// the bundler sees and builds it.
import * as Comlink from 'comlink';

/** A worker API whose first call hands it the canvas. */
export interface CanvasWorkerApi {
  init(canvas: OffscreenCanvas, width: number, height: number, pixelRatio: number): unknown;
}

/** Transfers `canvas` to `worker` and waits for its `init`; rejects (and ends the worker) if
 *  the worker cannot start, so the caller can fall back to drawing on the page. */
export async function startCanvasWorker<T extends CanvasWorkerApi>(
  worker: Worker,
  canvas: HTMLCanvasElement,
  width: number,
  height: number,
  what: string,
): Promise<Comlink.Remote<T>> {
  const failed = new Promise<never>((_, reject) =>
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      reject(new Error(e.message || `the ${what} worker could not start`));
    }),
  );
  failed.catch(() => undefined);
  const api = Comlink.wrap<T>(worker);
  const offscreen = canvas.transferControlToOffscreen();
  try {
    const init = api.init as unknown as (c: OffscreenCanvas, w: number, h: number, r: number) => Promise<unknown>;
    await Promise.race([init(Comlink.transfer(offscreen, [offscreen]), width, height, devicePixelRatio || 1), failed]);
  } catch (error) {
    worker.terminate();
    throw error;
  }
  return api;
}
