// A worker's calls fail together when the worker dies, and a settled call leaves nothing behind
// (web/evolve/page/lifeline.ts; the page's heap grew by one reaction per call before it).
import { describe, expect, it } from 'vitest';
import { Lifeline } from '../../web/evolve/page/lifeline';

describe('lifeline of a worker', () => {
  it('passes answers and errors through, and lets go of each call once it settles', async () => {
    const line = new Lifeline();
    const answers = await Promise.all(Array.from({ length: 1000 }, (_, i) => line.guard(Promise.resolve(i))));
    expect(answers).toEqual(Array.from({ length: 1000 }, (_, i) => i));
    await expect(line.guard(Promise.reject(new Error('kernel said no')))).rejects.toThrow('kernel said no');
    expect(line.inFlight).toBe(0);
    expect(line.died).toBeNull();
  });

  it('fails the calls in flight, and every later one, with why the worker died', async () => {
    const line = new Lifeline();
    const never = new Promise<number>(() => undefined);
    const calls = [line.guard(never), line.guard(never)];
    expect(line.inFlight).toBe(2);
    line.fail(new Error('kernel worker 1 was terminated'));
    line.fail(new Error('a second reason is not the reason'));
    for (const c of calls) await expect(c).rejects.toThrow('kernel worker 1 was terminated');
    expect(line.inFlight).toBe(0);
    await expect(line.guard(Promise.resolve(1))).rejects.toThrow('kernel worker 1 was terminated');
    expect(line.died?.message).toBe('kernel worker 1 was terminated');
  });

  it('a call that answered before the worker died keeps its answer', async () => {
    const line = new Lifeline();
    const answered = line.guard(Promise.resolve('walks'));
    await expect(answered).resolves.toBe('walks');
    line.fail(new Error('died later'));
    await expect(answered).resolves.toBe('walks');
  });
});
