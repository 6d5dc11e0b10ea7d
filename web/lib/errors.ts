// The one way the page turns something thrown into words for the user, and the names of the
// errors that say a worker, not the input, failed (the pool retries only those).

/** The message of anything thrown: an Error's message, else its text. */
export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message;
  if (typeof error === 'object' && error !== null && 'message' in error && typeof error.message === 'string') return error.message;
  return String(error);
}

/** Anything thrown, as an Error (its message kept). */
export function asError(error: unknown): Error {
  return error instanceof Error ? error : new Error(errorMessage(error));
}

/** A worker died, was killed, or did not answer in time: its work can be redone elsewhere. */
export const WORKER_FAULT = 'WorkerError';
/** The kernel trapped (a panic): its instance is not to be trusted again, so it is replaced. */
export const KERNEL_TRAP = 'KernelTrap';

/** The replay kernel was asked for a walk on a body it does not have: the whole kernel answers. */
export const NEEDS_WHOLE_KERNEL = 'NeedsWholeKernel';

/** Whether `error` is a fault of the worker (death, timeout, trap) rather than the kernel saying
 *  no to its input (a bad target, a damaged code), which fails the same way anywhere. */
export function isWorkerFault(error: unknown): boolean {
  const name = error instanceof Error ? error.name : typeof error === 'object' && error !== null && 'name' in error ? error.name : '';
  return name === WORKER_FAULT || name === KERNEL_TRAP;
}
