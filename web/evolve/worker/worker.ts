// The kernel worker: a module Web Worker holding one wasm kernel instance for its whole life,
// exposing the kernel facade (facade.ts) with comlink. The page starts it as each pool worker
// and as the one service instance (service.ts); the same facade, one readiness path: every call
// waits for the wasm, and a trap comes back as a `KernelTrap` carrying the kernel's panic message.
// Started as the page's replay service (named REPLAY_WORKER), it holds the replay kernel instead
// (shared/replay-kernel.ts): the same glue drives it, its imports being a subset of the whole
// kernel's (tests/unit/replay-kernel.test.ts), and it answers only the calls it has.
import * as Comlink from 'comlink';
import replayWasmUrl from '../../../wasm/pkg-replay/sanwalk_wasm_bg.wasm?url';
import wasmUrl from '../../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import { KERNEL_TRAP, NEEDS_WHOLE_KERNEL } from '../../lib/errors';
import { REPLAY_CALLS, REPLAY_WORKER } from '../shared/replay-kernel';
import { facade, type KernelApi } from './facade';
import * as kernel from './kernel';

const replayOnly = self.name === REPLAY_WORKER;
let ready: Promise<void> | null = null;

function whenReady(): Promise<void> {
  ready ??= kernel.initKernel(new URL(replayOnly ? replayWasmUrl : wasmUrl, self.location.href));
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
      if (replayOnly && !REPLAY_CALLS.has(name as keyof KernelApi)) throw new Error(`the replay kernel has no ${name}(): it is the whole kernel's`);
      await whenReady();
      // A walk on the body with feet: the replay kernel has no such body, the whole kernel does.
      if (replayOnly && args[0] instanceof Uint8Array && !kernel.walksHere(args[0])) {
        const elsewhere = new Error(`the replay kernel walks only the paper's body (asked ${name}())`);
        elsewhere.name = NEEDS_WHOLE_KERNEL;
        throw elsewhere;
      }
      try {
        return await (call as (...a: unknown[]) => Promise<unknown>)(...args);
      } catch (error) {
        throw readable(error);
      }
    },
  ]),
) as KernelApi;

Comlink.expose(api);
