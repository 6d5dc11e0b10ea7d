// The page's one service instance of the kernel worker (worker.ts): the runs' `Evolution`s (and
// so the gallery's archive), replays, exports, links and paper mode's checks, apart from the
// pool, so a replaced pool worker cannot lose a run and opening a link never waits behind a
// generation. Started on first use; every call also fails, rather than waits for ever, if the
// worker dies.
import * as Comlink from 'comlink';
import { WorkerError, startKernelWorker } from './pool';
import { facade, type KernelApi } from './facade';
import { setKernelFacts, setMetricNames } from './kernel';
import { Lifeline } from './lifeline';

let shared: Promise<KernelApi> | null = null;

/** The service instance; rejects with the reason if the worker or its wasm fails. */
export function service(): Promise<KernelApi> {
  shared ??= start();
  return shared;
}

async function start(): Promise<KernelApi> {
  const worker = startKernelWorker('sanwalk-service');
  const lifeline = new Lifeline();
  worker.addEventListener('error', (e) => {
    e.preventDefault();
    shared = null;
    lifeline.fail(new WorkerError(`the kernel service worker failed: ${e.message || 'could not load it or its wasm'}`));
  });
  const remote = Comlink.wrap<KernelApi>(worker);
  const client = Object.fromEntries(
    Object.keys(facade).map((name) => [name, (...args: unknown[]) => lifeline.guard((remote[name as keyof KernelApi] as (...a: unknown[]) => Promise<unknown>)(...args))]),
  ) as KernelApi;
  try {
    const sizes = await client.init();
    setMetricNames(sizes.metricNames);
    setKernelFacts(sizes.facts);
  } catch (error) {
    shared = null;
    worker.terminate();
    throw error;
  }
  return client;
}
