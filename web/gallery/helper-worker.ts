// A module worker holding its own kernel instance for the gallery and paper mode (helper.ts):
// the run's archive, walks/pick/replay checks and trajectories, apart from the GA's pool.
import * as Comlink from 'comlink';
import wasmUrl from '../../wasm/pkg/sanwalk_wasm_bg.wasm?url';
import { initKernel } from '../engine/kernel';
import { localHelper, type HelperKernel } from './helper';

let helper: Promise<HelperKernel> | null = null;

function ready(): Promise<HelperKernel> {
  helper ??= initKernel(new URL(wasmUrl, self.location.href)).then(() => localHelper());
  return helper;
}

type Remote<T> = { [K in keyof T]: T[K] };

// Every call waits for the kernel; results go back by structured clone (small: a gallery, a
// trajectory of a few hundred kB at most).
const api: Remote<HelperKernel> = {
  sizes: async () => (await ready()).sizes(),
  archiveCreate: async (t, s) => (await ready()).archiveCreate(t, s),
  archiveRestore: async (t, s, g, m) => (await ready()).archiveRestore(t, s, g, m),
  archiveUpdate: async (id, g, m) => (await ready()).archiveUpdate(id, g, m),
  archiveGallery: async (id, max) => (await ready()).archiveGallery(id, max),
  archiveParts: async (id) => (await ready()).archiveParts(id),
  archiveFree: async (id) => (await ready()).archiveFree(id),
  walks: async (g, t) => (await ready()).walks(g, t),
  pickWalker: async (g, f, t, c) => (await ready()).pickWalker(g, f, t, c),
  replay: async (g, t, s) => (await ready()).replay(g, t, s),
  trajectory: async (g, s, fps) => {
    const frames = await (await ready()).trajectory(g, s, fps);
    return Comlink.transfer(frames, [frames.buffer as ArrayBuffer]);
  },
  encodeCode: async (g) => (await ready()).encodeCode(g),
  excludedReasonName: async (c) => (await ready()).excludedReasonName(c),
};

Comlink.expose(api);
