// Asking the browser to keep the site's data: asked once, at the first save, never
// waited on; the panel is told each state (asking, then the browser's answer), and a browser that
// already granted it is said so without asking; one without the API says it cannot be asked.
import { afterEach, describe, expect, it } from 'vitest';
import { Persistence, type PersistState } from '../../web/store/persist';

/** Puts a `navigator.storage` on this Node (which has none) answering `persist()` with `answer`. */
function fakeStorage(persisted: boolean, answer: Promise<boolean>): { asked: number } {
  const calls = { asked: 0 };
  const storage = {
    persisted: () => Promise.resolve(persisted),
    persist: () => {
      calls.asked++;
      return answer;
    },
  };
  Object.defineProperty(globalThis, 'navigator', { value: { storage }, configurable: true, writable: true });
  return calls;
}

const original = Object.getOwnPropertyDescriptor(globalThis, 'navigator');
afterEach(() => {
  if (original) Object.defineProperty(globalThis, 'navigator', original);
  else Reflect.deleteProperty(globalThis, 'navigator');
});

describe('persistent storage', () => {
  it.each([
    [true, 'granted'],
    [false, 'denied'],
  ] as const)('asks once at the first save and says the answer (%s: %s)', async (granted, said) => {
    let answer: (v: boolean) => void = () => undefined;
    const calls = fakeStorage(
      false,
      new Promise((r) => {
        answer = r;
      }),
    );
    const states: PersistState[] = [];
    const p = new Persistence((s) => states.push(s));
    await p.check();
    expect(states).toEqual([]);
    p.askOnce();
    p.askOnce();
    // Nothing waits on the answer (Firefox may ask the person): "asking" until it comes.
    expect(states).toEqual(['asking']);
    answer(granted);
    await new Promise((r) => setTimeout(r, 0));
    expect(states).toEqual(['asking', said]);
    expect(p.current).toBe(said);
    p.askOnce();
    expect(calls.asked).toBe(1);
  });

  it('says a grant made before without asking again', async () => {
    const calls = fakeStorage(true, Promise.resolve(true));
    const states: PersistState[] = [];
    const p = new Persistence((s) => states.push(s));
    await p.check();
    p.askOnce();
    expect(states).toEqual(['granted']);
    expect(calls.asked).toBe(0);
  });

  it('a refusal by error is a denial; a browser without the API says it cannot be asked', async () => {
    fakeStorage(false, Promise.reject(new Error('not allowed')));
    const states: PersistState[] = [];
    new Persistence((s) => states.push(s)).askOnce();
    await new Promise((r) => setTimeout(r, 0));
    expect(states).toEqual(['asking', 'denied']);
    Object.defineProperty(globalThis, 'navigator', { value: {}, configurable: true, writable: true });
    const none: PersistState[] = [];
    new Persistence((s) => none.push(s)).askOnce();
    expect(none).toEqual(['unsupported']);
  });
});
