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

  /** The trajectory as `sanwalk replay CODE --seconds S --trace FILE.csv` writes it (60 fps);
   *  with `cycles` > 0, the BVH's loopable walk cycles instead. */
  async traceCsv(genome: Uint8Array, seconds: number, cycles = 0): Promise<string> {
    await whenReady();
    const frames = cycles > 0 ? kernel.clipTrajectory(genome, TRACE_FPS, seconds, cycles) : kernel.trajectory(genome, seconds, TRACE_FPS);
    return traceCsv(frames, kernel.traceColumns());
  },

  /** The walker's meshes and its walk over `seconds` at `fps` (or `cycles` walk cycles), as glTF binary. */
  async glb(genome: Uint8Array, fps: number, seconds: number, cycles = 0): Promise<ArrayBuffer> {
    await whenReady();
    // three.js only loads with the first glTF export.
    const { exportGlb } = await import('./gltf');
    const frames = cycles > 0 ? kernel.clipTrajectory(genome, fps, seconds, cycles) : kernel.trajectory(genome, seconds, fps);
    const bytes = await exportGlb(frames);
    return Comlink.transfer(bytes, [bytes]);
  },

  /** The gait cycle as `sanwalk replay CODE --step TARGET --seconds S --cycle FILE.csv` writes it
   *  (the kernel writes the text, so it is byte-identical). */
  async cycleCsv(genome: Uint8Array, target: number, seconds: number): Promise<string> {
    await whenReady();
    return kernel.gaitCycleCsv(genome, target, seconds);
  },

  async code(genome: Uint8Array): Promise<string> {
    await whenReady();
    return kernel.encodeCode(genome);
  },
};

export type ExportWorkerApi = typeof api;

Comlink.expose(api);
