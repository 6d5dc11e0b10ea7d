// Whether this thread's kernel is instantiated (kernel.ts `initKernel*`): every wrapper asks
// before it calls the wasm, so a call made too early says so instead of trapping.
import { asError } from '../../../lib/errors';

let ready = false;

export function markReady(): void {
  ready = true;
}

export function isReady(): boolean {
  return ready;
}

export function assertReady(): void {
  if (!ready) throw new Error('sanwalk kernel used before initKernel()/initKernelSync()');
}

/** A kernel call whose error, a plain string or a JsError, reaches the caller as an Error. */
export function said<T>(call: () => T): T {
  assertReady();
  try {
    return call();
  } catch (error) {
    throw asError(error);
  }
}
