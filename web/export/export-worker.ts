// A module worker for the Export menu: its own kernel instance (so an export never waits behind
// a generation in the GA's workers, and the page's main thread never simulates), the BVH from
// the kernel, the trajectory CSV, and the .glb built with three.js's GLTFExporter. Started on the
// first export only.
import * as Comlink from 'comlink';
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import * as kernel from '../engine/kernel';
import { TRACE_FPS, traceCsv } from './formats';

let ready: Promise<void> | null = null;

function whenReady(): Promise<void> {
  ready ??= kernel.initKernel(new URL(wasmUrl, self.location.href));
  return ready;
}

const api = {
  /** The kernel's BVH: byte-identical to `sanwalk replay CODE --bvh`. */
  async bvh(genome: Uint8Array, fps: number, seconds: number, cycles: number): Promise<string> {
    await whenReady();
    return kernel.bvh(genome, fps, seconds, cycles);
  },

  /** The trajectory as `sanwalk replay CODE --seconds S --trace FILE.csv` writes it (60 fps). */
  async traceCsv(genome: Uint8Array, seconds: number): Promise<string> {
    await whenReady();
    return traceCsv(kernel.trajectory(genome, seconds, TRACE_FPS), kernel.traceColumns());
  },

  /** The walker's meshes and its walk over `seconds` at `fps`, as glTF binary. */
  async glb(genome: Uint8Array, fps: number, seconds: number): Promise<ArrayBuffer> {
    await whenReady();
    // three.js only loads with the first glTF export.
    const { exportGlb } = await import('./gltf');
    const bytes = await exportGlb(kernel.trajectory(genome, seconds, fps));
    return Comlink.transfer(bytes, [bytes]);
  },

  async code(genome: Uint8Array): Promise<string> {
    await whenReady();
    return kernel.encodeCode(genome);
  },
};

export type ExportWorkerApi = typeof api;

Comlink.expose(api);
