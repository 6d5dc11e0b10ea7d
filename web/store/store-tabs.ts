// This tab among the others, wired once the store is open: its own run (tab-run.ts),
// the runs it may resume (resume-offers.ts), the other tabs' changes (tab-sync.ts), and the
// read-only `window.__sanwalkStore` the e2e tests wait on.
import type { RunController } from '../evolve/page/run-controller';
import type { GaitStore, StoredCheckpoint } from './db';
import { ResumeOffers } from './resume-offers';
import { TabRun } from './tab-run';
import { TabSync } from './tab-sync';

export interface StoreTabs {
  run: TabRun;
  offers: ResumeOffers;
  sync: TabSync;
}

export interface StoreTabsHooks {
  controller: RunController;
  /** The page's message area: the offers go just above it. */
  messageArea: HTMLElement;
  restore(checkpoint: StoredCheckpoint): boolean;
  notify(text: string): void;
  onError(error: unknown): void;
  /** Another tab changed the saved gaits: read them again. */
  gaitsChanged(): void;
}

export function connectTabs(store: GaitStore, hooks: StoreTabsHooks): StoreTabs {
  const { controller } = hooks;
  let offers: ResumeOffers | null = null;
  const sync = new TabSync((change) => (change === 'gaits' ? hooks.gaitsChanged() : void offers?.refresh()));
  const run = new TabRun(store, sync, hooks.onError);
  // A run started before the store opened (?autostart=1) is this tab's from its next checkpoint.
  if (controller.state === 'running' || controller.state === 'paused') void run.startNew();
  offers = new ResumeOffers(hooks.messageArea, {
    store,
    run,
    canResume: () => !['loading', 'running', 'paused'].includes(controller.state),
    restore: hooks.restore,
    notify: hooks.notify,
    onError: hooks.onError,
  });
  const shown = offers;
  // For the e2e tests: the generation a reload would resume at (-1: nothing stored), the id of
  // this tab's run (its record and its lock's name) and the runs offered (null: not yet).
  Object.defineProperty(window, '__sanwalkStore', {
    get: () => Object.freeze({ checkpoint: run.writer.stored, run: run.writer.runId, offered: shown.offered }),
    configurable: true,
    enumerable: true,
  });
  return { run, offers, sync };
}
