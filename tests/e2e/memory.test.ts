// Nothing a run does per generation stays behind on the page (held by a test): the
// page's heap is counted, object by object, at two pauses 100 generations apart of one run
// (with the gallery the same size at both), and no kind of object that a generation makes (promises and their reactions, plain objects,
// arrays, closures, boxed numbers) has grown by anything like one per generation. Counts, not
// bytes: V8's compiled code grows as the JIT warms up, which is not a leak, and `npm run heap`
// reports the bytes over 500 generations.
import type { CDPSession } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { heapSnapshot, type HeapSummary } from '../../scripts/heap-snapshot.mjs';
import { openSite, watchProblems, type Site } from '../support/browser';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

/** The page driven and read through CDP's own evaluation: Playwright's helpers would put their
 *  own objects into the heap being counted. */
async function run(cdp: CDPSession, expression: string): Promise<unknown> {
  const r = (await cdp.send('Runtime.evaluate', { expression, returnByValue: true })) as { result: { value: unknown } };
  return r.result.value;
}

async function until(cdp: CDPSession, test: string, timeout: number): Promise<void> {
  const end = Date.now() + timeout;
  for (;;) {
    const state = await run(cdp, 'window.__sanwalk.state');
    if (state === 'error') throw new Error(`page error: ${String(await run(cdp, 'window.__sanwalk.error'))}`);
    if (await run(cdp, test)) return;
    if (Date.now() > end) throw new Error(`timed out waiting for ${test}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

/** Pauses after generation `g` (counted from 1) and counts the heap. */
async function countAt(cdp: CDPSession, g: number): Promise<HeapSummary> {
  await until(cdp, `window.__sanwalk.generation + 1 >= ${g}`, 240_000);
  await run(cdp, "document.getElementById('b-pause').click()");
  await until(cdp, "window.__sanwalk.state === 'paused'", 60_000);
  // The gallery loads when a run pauses: let it finish before counting (its own signal).
  await until(cdp, '!window.__sanwalkGallery.busy', 60_000);
  return heapSnapshot(cdp);
}

/** Kinds of heap node a generation's work creates; a leak of one per generation shows in them. */
const KINDS = ['object:Promise', 'native:system / PromiseReaction', 'object:Object', 'object:Array', 'number:heap number', 'closure:', 'object:system / Context'];

describe('memory over a run', () => {
  it('keeps no objects per generation: two counts 100 generations apart, with the gallery the same size at both', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    const cdp = await site.context.newCDPSession(page);
    await cdp.send('HeapProfiler.enable');
    await page.goto(`${site.server.url}?step=0.5&pop=30&gens=1000&seed=2&workers=2&autostart=1&lang=en`);
    // The gallery (up to 8 walks, loaded at each pause, each with its card, buttons and metrics)
    // is bounded, not per generation, so two counts compare only with as many walks at both.
    // The archive only grows, so the gallery settles: count every 100 generations until two
    // counts in a row have the same gallery.
    const galleryNow = async (): Promise<number> => Number(await run(cdp, 'window.__sanwalkGallery.codes.length'));
    let before = await countAt(cdp, 100);
    let beforeAt = 100;
    let galleryBefore = await galleryNow();
    let after: HeapSummary | null = null;
    const sizes = [galleryBefore];
    for (let g = 200; g <= 900 && !after; g += 100) {
      await run(cdp, "document.getElementById('b-resume').click()");
      const summary = await countAt(cdp, g);
      const gallery = await galleryNow();
      sizes.push(gallery);
      if (gallery === galleryBefore) after = summary;
      else {
        before = summary;
        beforeAt = g;
        galleryBefore = gallery;
      }
    }
    if (!after) throw new Error(`the gallery never held the same number of walks at two counts in a row (${sizes.join(', ')})`);
    const generations = Number(await run(cdp, 'window.__sanwalk.generation')) + 1 - beforeAt;
    expect(generations).toBeGreaterThanOrEqual(100);

    const count = (s: HeapSummary, prefix: string): number => {
      let n = 0;
      for (const [kind, v] of s.byKind) if (kind === prefix || (prefix.endsWith(':') ? kind.startsWith(prefix) : kind.startsWith(`${prefix} `))) n += v.count;
      return n;
    };
    const growth = Object.fromEntries(KINDS.map((k) => [k, count(after, k) - count(before, k)]));
    // A leak of one object per generation would be 100 or more here (the gallery helper's raced
    // calls, fixed, left 2 promises and 4 closures a generation); measured without one: 0 to 4.
    for (const k of KINDS) expect(growth[k], `${k}: ${growth[k]} more after ${generations} generations`).toBeLessThan(generations / 2);
    // And the objects' bytes: within 5% (the compiled code is left out; it is the JIT's).
    expect(after.other / before.other, `everything but code: ${before.other} -> ${after.other} bytes`).toBeLessThan(1.05);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
