// Tabs of the page tell each other when the stored work changed, on a BroadcastChannel:
// a gait saved, renamed, deleted or imported ('gaits'), a run started, resumed, discarded or ended
// ('runs'). The message carries no data: each tab reads the store again, so what it shows is what
// IndexedDB holds, never a copy that another tab's write could have overtaken.

export type StoreChange = 'gaits' | 'runs';

const CHANNEL = 'sanwalk-store';

export class TabSync {
  private readonly channel: BroadcastChannel | null;

  /** `onChange` hears the changes other tabs make (a tab's own posts do not come back to it). */
  constructor(onChange: (change: StoreChange) => void) {
    // Every browser the page runs in has BroadcastChannel; without it a tab shows others' changes
    // at its next reload, as before.
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    this.channel?.addEventListener('message', (e: MessageEvent<unknown>) => {
      const change = (e.data as { change?: unknown } | null)?.change;
      if (change === 'gaits' || change === 'runs') onChange(change);
    });
  }

  /** Tells the other tabs that `change` happened (after the transaction committed). */
  post(change: StoreChange): void {
    this.channel?.postMessage({ change });
  }
}
