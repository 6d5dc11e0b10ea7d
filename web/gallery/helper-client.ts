// The page's handle on the helper worker (helper-worker.ts): started on first use, one per page.
import * as Comlink from 'comlink';
import type { HelperKernel } from './helper';
import { Lifeline } from '../engine/lifeline';

let shared: Promise<HelperKernel> | null = null;

/** The helper kernel in its worker; rejects with the reason if the worker or its wasm fails. */
export function helperKernel(): Promise<HelperKernel> {
  shared ??= start();
  return shared;
}

async function start(): Promise<HelperKernel> {
  const worker = new Worker(new URL('./helper-worker.ts', import.meta.url), { type: 'module', name: 'sanwalk-gallery' });
  const lifeline = new Lifeline();
  worker.addEventListener('error', (e) => {
    e.preventDefault();
    shared = null;
    lifeline.fail(new Error(`the gallery worker failed: ${e.message || 'could not load it or its wasm'}`));
  });
  const remote = Comlink.wrap<HelperKernel>(worker);
  // Every call also fails if the worker dies meanwhile, rather than waiting for ever.
  const call = <T>(p: Promise<T>): Promise<T> => lifeline.guard(p);
  const helper: HelperKernel = {
    sizes: () => call(remote.sizes()),
    archiveCreate: (t, s) => call(remote.archiveCreate(t, s)),
    archiveRestore: (t, s, g, m) => call(remote.archiveRestore(t, s, g, m)),
    // Copies are transferred: the caller keeps its own arrays.
    archiveUpdate: (id, g, m) => {
      const gc = g.slice();
      const mc = m.slice();
      return call(remote.archiveUpdate(id, Comlink.transfer(gc, [gc.buffer]), Comlink.transfer(mc, [mc.buffer])));
    },
    archiveGallery: (id, max) => call(remote.archiveGallery(id, max)),
    archiveParts: (id) => call(remote.archiveParts(id)),
    archiveFree: (id) => call(remote.archiveFree(id)),
    walks: (g, t) => call(remote.walks(g, t)),
    pickWalker: (g, f, t, c) => call(remote.pickWalker(g, f, t, c)),
    replay: (g, t, s) => call(remote.replay(g, t, s)),
    trajectory: (g, s, fps) => call(remote.trajectory(g, s, fps)),
    encodeCode: (g) => call(remote.encodeCode(g)),
    excludedReasonName: (c) => call(remote.excludedReasonName(c)),
  };
  await helper.sizes();
  return helper;
}
