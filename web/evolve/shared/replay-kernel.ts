// The replay kernel: the kernel built without its `evolve` feature (wasm/pkg-replay; see
// wasm/bindings/Cargo.toml), a third smaller than the whole one. It answers what seeing a walk
// needs (the facts, the codec, a walk's replay, frames, landings, gait cycle, network and
// strip), so the first screen shows the example walk without loading the GA, the runs and the
// export files: the page's replay service holds it, and the whole kernel (the run's service and
// the pool) starts when a run is first reached for (web/evolve/page/service.ts).
import type { KernelApi } from '../worker/facade';

/** The name of the worker that holds the replay kernel (worker.ts loads its wasm by it). */
export const REPLAY_WORKER = 'sanwalk-replay';

/** The facade's calls the replay kernel answers; every other call needs the whole kernel. */
export const REPLAY_CALLS: ReadonlySet<keyof KernelApi> = new Set<keyof KernelApi>([
  'init',
  'walks',
  'replay',
  'trajectory',
  'walk',
  'network',
  'encodeCode',
  'decodeCode',
  'excludedReasonName',
  'targetRange',
  'replayMetrics',
  'gaitCycle',
  'stripSvg',
]);
