// The worker pool's pure parts: how a generation is cut into chunks, and how long a worker may
// take before it counts as stuck. The split itself on real workers: tests/e2e/pool.test.ts.
import { describe, expect, it } from 'vitest';
import { chunkRanges, deadlineMs } from '../../web/evolve/page/pool';

describe('worker deadline', () => {
  it('is at least the floor and grows with the chunk and the measured time per genome', () => {
    expect(deadlineMs(1, 1)).toBeGreaterThanOrEqual(60_000);
    expect(deadlineMs(1000, 10)).toBeGreaterThan(deadlineMs(100, 10));
    expect(deadlineMs(1000, 10)).toBeGreaterThanOrEqual(1000 * 10 * 20);
    // Before anything was measured the guess is generous: 5000 genomes get over half an hour.
    expect(deadlineMs(5000, null)).toBeGreaterThan(30 * 60_000);
  });
});

describe('chunkRanges (the pool split)', () => {
  it('covers every index once, contiguously, with sizes differing by at most one', () => {
    for (const [count, parts] of [
      [1000, 2],
      [60, 2],
      [61, 4],
      [3, 8],
      [1, 1],
    ] as const) {
      const ranges = chunkRanges(count, parts);
      expect(ranges.length).toBe(Math.min(count, parts));
      let next = 0;
      for (const r of ranges) {
        expect(r.start).toBe(next);
        next += r.size;
      }
      expect(next).toBe(count);
      const sizes = ranges.map((r) => r.size);
      expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
    }
  });
});
