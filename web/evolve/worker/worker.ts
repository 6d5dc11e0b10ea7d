// The kernel worker: a module Web Worker holding one wasm kernel instance for its whole life,
// exposing the kernel facade (facade.ts) with comlink. The page starts it as each pool worker
// and as the one service instance (service.ts); the same facade, one readiness path: every call
// waits for the wasm, and a trap comes back as a `KernelTrap` carrying the kernel's panic message.
import * as Comlink from 'comlink';
import wasmUrl from '../../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import { KERNEL_TRAP } from '../../lib/errors';
import { facade, type KernelApi } from './facade';
import * as kernel from './kernel';

let ready: Promise<void> | null = null;

function whenReady(): Promise<void> {
  ready ??= kernel.initKernel(new URL(wasmUrl, self.location.href));
  return ready;
}

/** A trap as a readable error: the panic's message, not "unreachable". */
function readable(error: unknown): unknown {
  if (!(error instanceof WebAssembly.RuntimeError)) return error;
  const trap = new Error(`the kernel stopped: ${kernel.lastPanic() || error.message}`);
  trap.name = KERNEL_TRAP;
  return trap;
}

const api = Object.fromEntries(
  Object.entries(facade).map(([name, call]) => [
    name,
    async (...args: unknown[]) => {
      await whenReady();
      try {
        return await (call as (...a: unknown[]) => Promise<unknown>)(...args);
      } catch (error) {
        throw readable(error);
      }
    },
  ]),
) as KernelApi;

Comlink.expose(api);
