// Calls into a worker that fail, rather than wait for ever, if the worker dies meanwhile.

/**
 * The calls in flight to one worker, to fail together when it dies. A set of waiters rather
 * than a `Promise.race` of each call against one "died" promise: that promise never settles
 * while the worker lives, so every race would leave a reaction (and the result it resolved
 * with) attached to it for the worker's life. Over a long run that was the page's largest
 * heap growth (scripts/heap-check.mjs).
 */
export class Lifeline {
  private error: Error | null = null;
  private readonly waiters = new Set<(error: Error) => void>();

  /** Why the worker died, or null while it lives. */
  get died(): Error | null {
    return this.error;
  }

  /** Calls in flight: each one's only hold on the lifeline, let go when it settles. */
  get inFlight(): number {
    return this.waiters.size;
  }

  /** Marks the worker dead: every call in flight, and every later one, rejects with `error`. */
  fail(error: Error): void {
    if (this.error) return;
    this.error = error;
    const waiters = [...this.waiters];
    this.waiters.clear();
    for (const w of waiters) w(error);
  }

  /** `call`, or its worker's death if that comes first. */
  guard<T>(call: Promise<T>): Promise<T> {
    if (this.error) {
      call.catch(() => undefined);
      return Promise.reject(this.error);
    }
    return new Promise<T>((resolve, reject) => {
      this.waiters.add(reject);
      call.then(
        (value) => {
          this.waiters.delete(reject);
          resolve(value);
        },
        (error: unknown) => {
          this.waiters.delete(reject);
          reject(error);
        },
      );
    });
  }
}
