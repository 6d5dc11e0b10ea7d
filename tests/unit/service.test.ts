// The service instance after a kernel trap: the call that trapped fails with the panic's message,
// that worker is terminated, and the next request gets a fresh worker and works. A kernel error
// (the input's fault) leaves the worker alone. The "workers" here are MessageChannels with the
// real facade over the kernel in Node at the far end (what worker.ts exposes in the browser); the
// first one's replay traps as a panicking kernel would, as worker.ts reports it.
import * as Comlink from 'comlink';
import { describe, expect, it } from 'vitest';
import { facade, type KernelApi } from '../../web/evolve/worker/facade';
import { KernelService, type KernelWorker } from '../../web/evolve/page/service';
import { KERNEL_TRAP } from '../../web/lib/errors';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();

describe('the service instance', () => {
  it('is restarted after a kernel trap, so the next request works', async () => {
    const terminated: number[] = [];
    let made = 0;
    const ports: MessagePort[] = [];
    const service = new KernelService(() => {
      const n = ++made;
      const api: KernelApi = {
        ...facade,
        async replay(genome, target, seconds) {
          if (n === 1) throw Object.assign(new Error('the kernel stopped: the sanwalk kernel failed: index out of bounds'), { name: KERNEL_TRAP });
          return facade.replay(genome, target, seconds);
        },
      };
      const { port1, port2 } = new MessageChannel();
      ports.push(port1, port2);
      Comlink.expose(api, port2 as unknown as Comlink.Endpoint);
      return Object.assign(port1 as unknown as KernelWorker, {
        terminate() {
          terminated.push(n);
          port1.close();
        },
      });
    });
    const genome = k.initialPopulation(1, 1);

    const first = await service.get();
    await expect(first.replay(genome.slice(), 0.5, 10)).rejects.toMatchObject({ name: KERNEL_TRAP, message: expect.stringMatching(/index out of bounds/) });
    expect(terminated).toEqual([1]);
    // Anything still holding the trapped instance is told, not left waiting.
    await expect(first.encodeCode(genome.slice())).rejects.toThrow(/restarted after: the kernel stopped/);

    const second = await service.get();
    expect(second).not.toBe(first);
    expect(service.started).toBe(2);
    const metrics = await second.replay(genome.slice(), 0.5, 10);
    expect(Array.from(metrics)).toEqual(Array.from(k.replay(genome, 0.5, 10)));

    // The kernel saying no to its input is its message, and the worker stays.
    await expect(second.replay(genome.slice(), 5, 10)).rejects.toThrow(/is outside 0.2-0.9 m/);
    expect(await service.get()).toBe(second);
    expect(service.started).toBe(2);
    expect(terminated).toEqual([1]);
    for (const port of ports) port.close();
  });
});
