// The page's service instances of the kernel worker (worker.ts), apart from the pool, so a
// replaced pool worker cannot lose a run and opening a link never waits behind a generation:
// the replay kernel's (a walk seen: the example, links, saved gaits; the first screen's only
// kernel) and the whole kernel's (the runs' `Evolution`s and so the gallery's archive, exports,
// paper mode's checks). Each is started on first use; every call also fails, rather than waits
// for ever, if the worker dies. A kernel that trapped is not trusted again (its memory may be
// half-written): the call fails with the panic's message and the next request starts a fresh
// worker.
import * as Comlink from 'comlink';
import { KERNEL_TRAP, NEEDS_WHOLE_KERNEL } from '../../lib/errors';
import { WorkerError, startKernelWorker } from './kernel-worker';
import type { KernelApi } from '../worker/facade';
import { REPLAY_CALLS, REPLAY_WORKER } from '../shared/replay-kernel';
import { setKernelFacts, setMetricNames } from '../../lib/kernel-facts';
import { Lifeline } from './lifeline';

/** What the service needs of its worker: comlink's endpoint, its error event, terminate(). */
export type KernelWorker = Comlink.Endpoint & Pick<Worker, 'terminate'>;

/** The service instance, started on demand and started again after it died or trapped. */
export class KernelService {
  private current: Promise<KernelApi> | null = null;
  /** Workers started so far (the first is 1). */
  started = 0;

  /** `makeWorker` starts one kernel worker (the unit tests pass a stand-in). */
  constructor(private readonly makeWorker: () => KernelWorker) {}

  /** The live instance; rejects with the reason if the worker or its wasm fails to start. */
  get(): Promise<KernelApi> {
    this.current ??= this.start();
    return this.current;
  }

  private start(): Promise<KernelApi> {
    let worker: KernelWorker;
    try {
      worker = this.makeWorker();
    } catch (error) {
      return Promise.reject(error);
    }
    this.started++;
    const lifeline = new Lifeline();
    // This start's promise: what `current` holds while this worker is the live one.
    let self: Promise<KernelApi> | null = null;
    /** This worker is done: its calls in flight fail and the next get() starts a fresh one. */
    const retire = (error: Error): void => {
      if (this.current === self) this.current = null;
      lifeline.fail(error);
      worker.terminate();
    };
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      retire(new WorkerError(`the kernel service worker failed: ${(e as ErrorEvent).message || 'could not load it or its wasm'}`));
    });
    const remote = Comlink.wrap<KernelApi>(worker);
    const call = async (name: keyof KernelApi, args: unknown[]): Promise<unknown> => {
      try {
        return await lifeline.guard((remote[name] as (...a: unknown[]) => Promise<unknown>)(...args));
      } catch (error) {
        if (error instanceof Error && error.name === KERNEL_TRAP) retire(new WorkerError(`the kernel service restarted after: ${error.message}`));
        throw error;
      }
    };
    // Every facade call by its name, built as asked: the page never loads the facade itself (it
    // would bring the kernel's wrappers onto the main thread, which has no kernel). Not a
    // thenable: the client is what the promise resolves to.
    const client = new Proxy({} as KernelApi, {
      get: (_, name) => (typeof name !== 'string' || name === 'then' ? undefined : (...args: unknown[]) => call(name as keyof KernelApi, args)),
    });
    self = (async () => {
      try {
        const sizes = await client.init();
        setMetricNames(sizes.metricNames);
        setKernelFacts(sizes.facts);
      } catch (error) {
        retire(error instanceof Error ? error : new WorkerError(String(error)));
        throw error;
      }
      return client;
    })();
    return self;
  }
}

/** The whole kernel's service instance: the runs, their archives, exports, seeded populations. */
const whole = new KernelService(() => startKernelWorker('sanwalk-service'));
/** The replay kernel's (shared/replay-kernel.ts): a walk seen, and the facts. */
const replaying = new KernelService(() => startKernelWorker(REPLAY_WORKER));

/** Every facade call by its name, made on the instance that has it: a walk's replay on the
 *  replay kernel (the first screen loads only that), the rest on the whole kernel, started when
 *  first asked. Each call rejects with the reason if its worker or wasm fails. */
const router = new Proxy({} as KernelApi, {
  get: (_, name) =>
    typeof name !== 'string' || name === 'then'
      ? undefined
      : async (...args: unknown[]) => {
          const on = async (instance: KernelService): Promise<unknown> => ((await instance.get())[name as keyof KernelApi] as (...a: unknown[]) => Promise<unknown>)(...args);
          if (!REPLAY_CALLS.has(name as keyof KernelApi)) return on(whole);
          try {
            return await on(replaying);
          } catch (error) {
            // A walk on the body with feet, which only the whole kernel has.
            if (error instanceof Error && error.name === NEEDS_WHOLE_KERNEL) return on(whole);
            throw error;
          }
        },
});

/** The kernel's service: its calls go to the replay kernel or the whole kernel, as above. */
export function service(): Promise<KernelApi> {
  return Promise.resolve(router);
}

/** Starts the whole kernel's service instance ahead of its first call (a run reached for), so a
 *  run's start does not wait for its wasm; resolves once it is up, rejects if it fails. */
export function warmService(): Promise<void> {
  return whole.get().then(() => undefined);
}
