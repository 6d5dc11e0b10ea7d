// Starting one kernel worker (worker.ts), for the pool and the service instances alike, and the
// error that says a worker, not its input, failed. Apart from the pool, so the first screen's
// replay service starts its worker without loading the pool (run-controller.ts loads it when a
// run is first reached for).
import { WORKER_FAULT } from '../../lib/errors';

export class WorkerError extends Error {
  override name = WORKER_FAULT;
}

/** One kernel worker (worker.ts): a pool worker or a service instance, told apart by `name`
 *  (shared/replay-kernel.ts's `REPLAY_WORKER` holds the replay kernel). */
export function startKernelWorker(name: string): Worker {
  return new Worker(new URL('../worker/worker.ts', import.meta.url), { type: 'module', name });
}
