// This tab's run among others in Node: two "tabs" (two connections to one in-memory
// IndexedDB, a lock manager standing in for the browser's Web Locks) each keep their own run; a
// run another tab holds is neither taken up nor discarded; one gone meanwhile says so; a run taken
// up and given back keeps its checkpoint; the other tab hears each change (BroadcastChannel).
import 'fake-indexeddb/auto';
import { IDBFactory as FakeIDBFactory } from 'fake-indexeddb';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { GaitStore, type StoreError } from '../../web/store/db';
import { liveRuns } from '../../web/store/run-locks';
import { TabRun } from '../../web/store/tab-run';
import { TabSync, type StoreChange } from '../../web/store/tab-sync';

/** Web Locks as the browser keeps them for one origin: exclusive, queued, `ifAvailable`. */
class Locks {
  private held = new Set<string>();
  private queue = new Map<string, (() => void)[]>();

  async request(name: string, options: { ifAvailable?: boolean }, callback: (lock: { name: string } | null) => unknown): Promise<unknown> {
    if (this.held.has(name)) {
      if (options.ifAvailable) return callback(null);
      await new Promise<void>((resolve) => this.queue.set(name, [...(this.queue.get(name) ?? []), resolve]));
    }
    this.held.add(name);
    try {
      return await callback({ name });
    } finally {
      this.held.delete(name);
      const next = this.queue.get(name)?.shift();
      next?.();
    }
  }

  async query(): Promise<{ held: { name: string }[] }> {
    return { held: [...this.held].map((name) => ({ name })) };
  }
}

const checkpoint = (generation: number) => ({
  settings: { target: 0.5, cadence: null, kneeLift: null, population: 2, generations: 10, seed: 1, workers: 2 },
  start: { generation, population: new Uint8Array(8) },
  history: Array.from({ length: generation }, (_, g) => ({ generation: g, best: 1, mean: 0, stepLength: 0.5, distance: 1, excluded: [2], archived: 0 })),
  bestCode: 'x',
});

const fail = (e: StoreError): never => {
  throw e;
};
const settle = (): Promise<void> => new Promise((r) => setTimeout(r, 20));

const original = Object.getOwnPropertyDescriptor(globalThis, 'navigator');
beforeEach(() => {
  Object.defineProperty(globalThis, 'navigator', { value: { locks: new Locks() }, configurable: true, writable: true });
});
afterEach(() => {
  if (original) Object.defineProperty(globalThis, 'navigator', original);
  else Reflect.deleteProperty(globalThis, 'navigator');
});

describe("a tab's run", () => {
  it('is its own: a run alive in one tab is neither taken up nor discarded by another, and is taken up once that tab lets go', async () => {
    const factory = new FakeIDBFactory();
    const heard: StoreChange[] = [];
    const syncA = new TabSync(() => undefined);
    const syncB = new TabSync((c) => heard.push(c));
    const a = new TabRun(await GaitStore.open(factory), syncA, fail);
    const storeB = await GaitStore.open(factory);
    const b = new TabRun(storeB, syncB, fail);

    await a.startNew();
    a.writer.write(checkpoint(3));
    await a.writer.flush();
    const id = a.writer.runId!;
    expect(await liveRuns()).toEqual(new Set([id]));
    const [stored] = await storeB.unfinishedRuns();
    expect(stored?.id).toBe(id);
    // Tab B may not take it up or discard it while A holds it.
    expect((await b.takeOver(stored!)).outcome).toBe('elsewhere');
    expect(await b.discard(stored!)).toBe('elsewhere');
    expect(await storeB.loadCheckpoint(id)).not.toBeNull();
    await settle();
    expect(heard).toContain('runs');

    // A's tab "closes" mid-run: its lock goes, its checkpoint stays; B takes it up under its lock.
    await a.giveBack();
    expect(await liveRuns()).toEqual(new Set());
    const taken = await b.takeOver(stored!);
    expect(taken.outcome).toBe('taken');
    expect(taken.checkpoint?.start.generation).toBe(3);
    expect(b.writer.runId).toBe(id);
    expect(await liveRuns()).toEqual(new Set([id]));
    b.writer.write(checkpoint(4));
    await b.writer.flush();
    expect((await storeB.loadCheckpoint(id))?.start.generation).toBe(4);
    // It ends in B: the record goes, then the lock.
    await b.end();
    expect(await storeB.unfinishedRuns()).toEqual([]);
    expect(await liveRuns()).toEqual(new Set());
  });

  it('a new run in a tab replaces only that tab’s previous one; a discarded or finished run is gone for a tab that comes late', async () => {
    const factory = new FakeIDBFactory();
    const sync = new TabSync(() => undefined);
    const [storeA, storeB] = [await GaitStore.open(factory), await GaitStore.open(factory)];
    const a = new TabRun(storeA, sync, fail);
    const b = new TabRun(storeB, sync, fail);
    await a.startNew();
    await b.startNew();
    a.writer.write(checkpoint(2));
    b.writer.write(checkpoint(5));
    await Promise.all([a.writer.flush(), b.writer.flush()]);
    const first = a.writer.runId!;
    await a.startNew();
    a.writer.write(checkpoint(2));
    await a.writer.flush();
    const ids = (await storeA.unfinishedRuns()).map((r) => r.id);
    expect(ids).not.toContain(first);
    expect(ids.sort()).toEqual([a.writer.runId!, b.writer.runId!].sort());
    expect(await liveRuns()).toEqual(new Set([a.writer.runId!, b.writer.runId!]));

    // B's tab closes; the run is discarded from A's list; a takeOver of it after says it is gone.
    const orphan = (await storeA.unfinishedRuns()).find((r) => r.id === b.writer.runId)!;
    await b.giveBack();
    expect(await a.discard(orphan)).toBe('discarded');
    expect((await a.takeOver(orphan)).outcome).toBe('gone');
    expect(await liveRuns()).toEqual(new Set([a.writer.runId!]));
    expect((await storeA.unfinishedRuns()).map((r) => r.id)).toEqual([a.writer.runId!]);
  });
});
