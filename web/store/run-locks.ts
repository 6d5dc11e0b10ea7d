// Which unfinished runs are alive in an open tab. A tab holds a Web Lock named after
// its run from the run's start to its end (or the tab's close or crash, when the browser lets go
// of it), so "is its lock held" is "is some tab running it", asked of the browser, not guessed
// from how old a checkpoint is (a paused run writes none). Without Web Locks (a page served over
// plain http from another host) no tab can tell: every stored run is offered, which loses nothing
// (two tabs resuming one run compute the same generations, bit for bit).

const PREFIX = 'sanwalk-run:';

/** A lock this tab holds on a run, until released. */
export interface RunHold {
  /** Whether this tab got the lock (false: another tab holds it). */
  readonly granted: boolean;
  release(): void;
}

/** The Web Locks API, or null where the browser offers none (not a secure context). */
function locks(): LockManager | null {
  const nav = (globalThis as { navigator?: Navigator }).navigator;
  return nav && 'locks' in nav && nav.locks ? nav.locks : null;
}

/** A fresh run id: random, not seeded (it names a run, it does not take part in one). */
export function newRunId(): string {
  const bytes = new Uint8Array(9);
  crypto.getRandomValues(bytes);
  return `${Date.now().toString(36)}-${Array.from(bytes, (b) => b.toString(16).padStart(2, '0')).join('')}`;
}

/** Whether this browser can tell a live run from an abandoned one. */
export function canTellLiveRuns(): boolean {
  return locks() !== null;
}

/**
 * Holds run `id`'s lock until `release()`. With `ifAvailable` (resuming a run another tab may have
 * taken meanwhile) it is not waited for: `granted` is false if another tab holds it. Without Web
 * Locks it is granted (nothing to hold).
 */
export function holdRun(id: string, ifAvailable: boolean): Promise<RunHold> {
  const manager = locks();
  if (!manager) return Promise.resolve({ granted: true, release: () => undefined });
  return new Promise<RunHold>((resolve, reject) => {
    let release = (): void => undefined;
    const kept = new Promise<void>((r) => {
      release = r;
    });
    manager
      .request(`${PREFIX}${id}`, { mode: 'exclusive', ifAvailable }, (lock) => {
        if (!lock) {
          resolve({ granted: false, release: () => undefined });
          return undefined;
        }
        resolve({ granted: true, release });
        // The lock is kept until this promise settles.
        return kept;
      })
      .catch(reject);
  });
}

/** The ids of the runs some tab (this one too) is running now; null if this browser cannot tell. */
export async function liveRuns(): Promise<Set<string> | null> {
  const manager = locks();
  if (!manager) return null;
  const snapshot = await manager.query();
  const names = (snapshot.held ?? []).map((l) => l.name ?? '');
  return new Set(names.filter((n) => n.startsWith(PREFIX)).map((n) => n.slice(PREFIX.length)));
}

/**
 * Calls `onFree` once the tab running `id` lets go of it (the run ended, or the tab was closed or
 * crashed): a request queued behind that tab's lock, given up as soon as it is granted. Once per
 * id while it waits.
 */
export function whenRunFree(id: string, onFree: () => void): void {
  const manager = locks();
  if (!manager || waiting.has(id)) return;
  waiting.add(id);
  // Granted, it is let go at once (a tab resuming the run asks with ifAvailable); the request
  // settles once it is let go, so the run is told free only when no tab, this one neither, holds it.
  manager
    .request(`${PREFIX}${id}`, { mode: 'exclusive' }, () => undefined)
    .then(
      () => {
        waiting.delete(id);
        onFree();
      },
      () => waiting.delete(id),
    );
}

const waiting = new Set<string>();
