// The genome's link text form: base64url of the codec bytes, round-tripping exactly, and
// refusing garbage with an Error that says what is wrong.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();

describe('genome codec', () => {
  let population: Uint8Array;
  let gb: number;
  beforeAll(() => {
    gb = k.genomeBytes();
    population = k.initialPopulation(1, 12);
  });

  it('has a small genome, as the paper needs for sharing (< 200 bytes)', () => {
    expect(gb).toBeGreaterThan(0);
    expect(gb).toBeLessThan(200);
    expect(population.length).toBe(12 * gb);
  });

  it('round-trips every genome of generation 0 through encodeCode/decodeCode', () => {
    const codes = new Set<string>();
    for (let i = 0; i < 12; i++) {
      const genome = population.slice(i * gb, (i + 1) * gb);
      const code = k.encodeCode(genome);
      expect(code).toMatch(/^[A-Za-z0-9_-]+$/); // base64url, no padding
      expect(Array.from(k.decodeCode(code))).toEqual(Array.from(genome));
      codes.add(code);
    }
    // Random initial genomes differ, so their codes do too.
    expect(codes.size).toBe(12);
  });

  it('gives the same generation 0 for the same seed and another for another seed', () => {
    expect(Array.from(k.initialPopulation(1, 12))).toEqual(Array.from(population));
    expect(Array.from(k.initialPopulation(2, 12))).not.toEqual(Array.from(population));
  });

  it.each([
    ['empty text', ''],
    ['characters outside base64url', '!!!not a genome!!!'],
    ['padding', 'AAAA=='],
  ])('decodeCode throws an Error on %s', (_what, code) => {
    expect(() => k.decodeCode(code)).toThrow(Error);
    try {
      k.decodeCode(code);
    } catch (e) {
      expect((e as Error).message.length).toBeGreaterThan(3);
    }
  });

  it('decodeCode throws on a truncated code and on a code with an extra byte', () => {
    const code = k.encodeCode(population.slice(0, gb));
    expect(() => k.decodeCode(code.slice(0, code.length - 4))).toThrow(Error);
    const longer = new Uint8Array(gb + 1);
    longer.set(population.slice(0, gb));
    expect(() => k.decodeCode(Buffer.from(longer).toString('base64url'))).toThrow(Error);
  });
});
