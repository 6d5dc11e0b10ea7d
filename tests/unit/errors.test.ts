// Errors said once: the pool retries only a worker's faults (death, timeout, trap); the kernel
// saying no to its input (a bad target) reaches the user as the kernel's own message.
import { describe, expect, it } from 'vitest';
import { WorkerError } from '../../web/evolve/page/kernel-worker';
import { EvolutionRun } from '../../web/evolve/page/evolution-run';
import { asError, errorMessage, isWorkerFault, KERNEL_TRAP } from '../../web/lib/errors';
import { loadKernel, nodeGaKernel, nodeService } from '../support/kernel-node';

describe('errors', () => {
  it('words anything thrown the same way', () => {
    expect(errorMessage(new Error('bad'))).toBe('bad');
    expect(errorMessage('plain')).toBe('plain');
    expect(errorMessage({ message: 'from a worker' })).toBe('from a worker');
    expect(asError('x')).toBeInstanceOf(Error);
    expect(asError('x').message).toBe('x');
  });

  it('retries deaths, timeouts and traps only', () => {
    expect(isWorkerFault(new WorkerError('kernel worker 1 was terminated'))).toBe(true);
    const trap = Object.assign(new Error('the kernel stopped: index out of bounds'), { name: KERNEL_TRAP });
    expect(isWorkerFault(trap)).toBe(true);
    // As comlink rebuilds an error thrown in a worker: a plain Error with the name kept.
    expect(isWorkerFault(Object.assign(new Error('no answer'), { name: 'WorkerError' }))).toBe(true);
    expect(isWorkerFault(new Error('target 5 m is outside 0.2-0.9 m'))).toBe(false);
  });

  it('a bad target is the kernel’s message, from the run and from an evaluation', async () => {
    const settings = { target: 5, population: 10, generations: 2, seed: 1 };
    const run = EvolutionRun.start(nodeService(), settings);
    await expect(run).rejects.toThrow(/is outside 0.2-0.9 m/);
    const error = await run.catch((e: unknown) => e);
    expect(isWorkerFault(error)).toBe(false);
    // A trial is checked when the kernel makes it, and again where its numbers arrive.
    expect(() => loadKernel().trial(5, 10)).toThrow(/is outside 0.2-0.9 m/);
    const evaluation = nodeGaKernel(1).evaluate(new Uint8Array(0), { target: 5, seconds: 10, cadence: null, kneeLift: null });
    await expect(evaluation).rejects.toThrow(/is outside 0.2-0.9 m/);
  });
});
