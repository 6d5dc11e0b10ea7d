// The kernel where it runs (its workers, Node): instantiating the wasm, and its typed,
// paper-named wrappers, one file per file of the kernel's door (wasm/bindings/src/): `facts`,
// `genome`, `trial`, `population`, `replay`, `export` and `run`, in kernel/. Only those files
// import the wasm-bindgen package (docs/interface.md). Everything that must match the native CLI
// (simulation, fitness, breeding, codec) runs in Rust. What the page knows of the kernel
// without one (metric names, facts) is lib/kernel-facts.ts, re-exported here for the worker
// side and Node, which have both.
import init, * as raw from '../../../wasm/pkg/sanwalk_wasm.js';
import { setKernelFacts, setMetricNames } from '../../lib/kernel-facts';
import { readFacts } from './kernel/facts';
import { isReady, markReady } from './kernel/ready';

export * from '../../lib/kernel-facts';
export * from './kernel/export';
export * from './kernel/facts';
export * from './kernel/genome';
export * from './kernel/population';
export * from './kernel/replay';
export * from './kernel/run';
export * from './kernel/trial';

function started(): void {
  setMetricNames(raw.metricNames());
  setKernelFacts(readFacts());
  markReady();
}

/** Browser: fetch and instantiate the wasm from its URL (or a compiled module). */
export async function initKernel(source: string | URL | WebAssembly.Module): Promise<void> {
  if (isReady()) return;
  await init({ module_or_path: source });
  started();
}

/** Node and tests: instantiate from the .wasm bytes synchronously. */
export function initKernelSync(bytes: BufferSource | WebAssembly.Module): void {
  if (isReady()) return;
  raw.initSync({ module: bytes });
  started();
}

/** The message of the kernel's last panic ('' if none): what a trapped call really failed on. */
export function lastPanic(): string {
  if (!isReady()) return '';
  try {
    return raw.lastPanic();
  } catch {
    return '';
  }
}
