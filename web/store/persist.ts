// Asking the browser to keep the site's data: IndexedDB is "best effort" storage that a
// browser may clear under storage pressure; `navigator.storage.persist()` asks it not to. Asked at
// the first save of a page (a person who saves wants it kept), never at load; Firefox may ask the
// person, so nothing waits on the answer: the panel says "asking" until it comes.

export type PersistState = 'unknown' | 'asking' | 'granted' | 'denied' | 'unsupported';

function storage(): StorageManager | null {
  const nav = (globalThis as { navigator?: Navigator }).navigator;
  return nav?.storage && typeof nav.storage.persist === 'function' ? nav.storage : null;
}

export class Persistence {
  private state: PersistState = 'unknown';
  private asked = false;

  /** `onState` hears each state the page should say. */
  constructor(private readonly onState: (state: PersistState) => void) {}

  get current(): PersistState {
    return this.state;
  }

  /** What the browser has already granted (said only when it has; nothing is asked). */
  async check(): Promise<void> {
    const s = storage();
    if (!s) return;
    try {
      if (await s.persisted()) this.set('granted');
    } catch {
      // A browser that cannot say: the first save asks.
    }
  }

  /** The first save of this page: asks, unless already granted. */
  askOnce(): void {
    if (this.asked || this.state === 'granted') return;
    this.asked = true;
    const s = storage();
    if (!s) {
      this.set('unsupported');
      return;
    }
    this.set('asking');
    s.persist().then(
      (granted) => this.set(granted ? 'granted' : 'denied'),
      () => this.set('denied'),
    );
  }

  private set(state: PersistState): void {
    this.state = state;
    this.onState(state);
  }
}
