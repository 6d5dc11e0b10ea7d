// This tab's run in the store: its own checkpoint record under its own id, and the
// Web Lock on that id held from the run's start to its end, so no other tab offers to resume it
// while it is alive here. A new run in this tab replaces this tab's previous one (as Evolve always
// did); the runs of other tabs, open or closed, are never touched. Every change is told to the
// other tabs (TabSync), so their offers follow.
import { CheckpointWriter, type GaitStore, type StoreError, type UnfinishedRun } from './db';
import { holdRun, newRunId, type RunHold } from './run-locks';
import type { TabSync } from './tab-sync';

export type TakeOver = 'taken' | 'elsewhere' | 'gone';

export class TabRun {
  readonly writer: CheckpointWriter;
  /** The lock on this tab's run (null: none), once the browser has granted it. */
  private hold: Promise<RunHold | null> = Promise.resolve(null);

  constructor(
    private readonly store: GaitStore,
    private readonly sync: TabSync,
    onError: (error: StoreError) => void,
  ) {
    this.writer = new CheckpointWriter(store, onError);
  }

  /** Whether this tab has a run whose checkpoints it writes. */
  get active(): boolean {
    return this.writer.runId !== null;
  }

  /** A new run starts here: a fresh id and its lock; this tab's previous run is forgotten. */
  startNew(): Promise<void> {
    const id = newRunId();
    const previous = this.hold;
    this.hold = holdRun(id, false);
    return this.writer.begin(id, this.hold).then(async () => {
      // Let go of the old run's lock only once its checkpoint is gone: a tab told it is free
      // must not find it still stored and offer it.
      (await previous)?.release();
      this.sync.post('runs');
    });
  }

  /**
   * Takes up a stored run to resume it here: 'taken' (this tab now holds its lock; the checkpoint
   * to resume from is `checkpoint`), 'elsewhere' (another tab runs it now) or 'gone' (finished or
   * discarded meanwhile).
   */
  async takeOver(run: UnfinishedRun): Promise<{ outcome: TakeOver; checkpoint?: UnfinishedRun['checkpoint'] }> {
    const hold = await holdRun(run.id, true);
    if (!hold.granted) return { outcome: 'elsewhere' };
    // Read again under the lock: what is stored now is what nobody else is writing.
    const checkpoint = await this.store.loadCheckpoint(run.id).catch(() => null);
    if (!checkpoint) {
      hold.release();
      return { outcome: 'gone' };
    }
    const previous = this.hold;
    this.hold = Promise.resolve(hold);
    await this.writer.begin(run.id);
    (await previous)?.release();
    this.sync.post('runs');
    return { outcome: 'taken', checkpoint };
  }

  /** The run taken up could not start after all: its checkpoint stays, its lock goes. */
  async giveBack(): Promise<void> {
    this.writer.leave();
    const hold = this.hold;
    this.hold = Promise.resolve(null);
    (await hold)?.release();
    this.sync.post('runs');
  }

  /** This tab's run ended (finished or reset): its checkpoint is deleted, then its lock let go. */
  async end(): Promise<void> {
    const hold = this.hold;
    this.hold = Promise.resolve(null);
    const had = this.active;
    await this.writer.clear();
    (await hold)?.release();
    if (had) this.sync.post('runs');
  }

  /** Deletes a stored run nobody runs (the person chose Discard): 'elsewhere' if a tab took it up. */
  async discard(run: UnfinishedRun): Promise<'discarded' | 'elsewhere'> {
    const hold = await holdRun(run.id, true);
    if (!hold.granted) return 'elsewhere';
    try {
      await this.store.clearCheckpoint(run.id);
    } finally {
      hold.release();
    }
    this.sync.post('runs');
    return 'discarded';
  }
}
