// The gallery of one run: distinct walks at the target step length, the same as the native
// `sanwalk evolve --out` gallery, and the archive only watches (the run's result is unchanged).
import { describe, expect, it } from 'vitest';
import { evolve } from '../../web/engine/ga';
import { EVALUATION_SECONDS, encodeCode } from '../../web/engine/kernel';
import { RunArchive, type GalleryEntry } from '../../web/gallery/archive';
import { localHelper } from '../../web/gallery/helper';
import { cliEvolveCode } from '../support/cli';
import { cliGallery } from '../support/gallery-cli';
import { nodeGaKernel } from '../support/kernel-node';

// A small run that already finds several distinct walks at 0.5 m (about 2 s in Node).
const RUN = { step: 0.5, pop: 100, gens: 30, seed: 1 } as const;

async function runWithArchive(parts: number): Promise<{ gallery: GalleryEntry[]; sizes: number[]; best: string }> {
  const ga = nodeGaKernel(parts);
  const archive = await RunArchive.create(localHelper(), RUN.step, EVALUATION_SECONDS);
  const sizes: number[] = [];
  let best = '';
  for await (const r of evolve(ga, { stepLength: RUN.step, population: RUN.pop, generations: RUN.gens, seed: RUN.seed, seconds: EVALUATION_SECONDS })) {
    sizes.push(await archive.update(r.population, r.metrics));
    best = encodeCode(r.bestGenome);
  }
  const gallery = await archive.gallery(8);
  archive.free();
  return { gallery, sizes, best };
}

/** Relative difference as the kernel's archive measures it (against the smaller value). */
function differs(a: number, b: number): boolean {
  return Math.abs(a - b) > 0.1 * Math.min(a, b);
}

describe('gallery', () => {
  it('holds at least 3 walks that differ by > 10% in cadence or knee range, each within 10% of the target', async () => {
    const { gallery, sizes } = await runWithArchive(2);
    expect(gallery.length).toBeGreaterThanOrEqual(3);
    for (const walk of gallery) {
      expect(Math.abs(walk.metrics.stepLength - RUN.step)).toBeLessThanOrEqual(0.1 * RUN.step);
      expect(walk.metrics.excluded).toBe(0);
    }
    // Every pair differs: a gallery of copies of one walk fails here.
    for (let i = 0; i < gallery.length; i++) {
      for (let j = i + 1; j < gallery.length; j++) {
        const a = gallery[i]!.metrics;
        const b = gallery[j]!.metrics;
        expect(differs(a.cadence, b.cadence) || differs(a.kneeRange, b.kneeRange), `walks ${i} and ${j}`).toBe(true);
      }
    }
    // Fittest first, and the diversity curve never falls below zero nor past the archive's 64 cells.
    for (let i = 1; i < gallery.length; i++) expect(gallery[i]!.metrics.fitness).toBeLessThanOrEqual(gallery[i - 1]!.metrics.fitness);
    expect(sizes.length).toBe(RUN.gens);
    expect(Math.max(...sizes)).toBeGreaterThanOrEqual(gallery.length);
    expect(Math.max(...sizes)).toBeLessThanOrEqual(64);
  });

  it('equals the native gallery of sanwalk evolve --out, and leaves the run unchanged', async () => {
    const { gallery, best } = await runWithArchive(1);
    const native = cliGallery(RUN);
    expect(native.length).toBeGreaterThanOrEqual(3);
    expect(gallery.map((g) => g.code)).toEqual(native.map((g) => g.code));
    for (const [i, g] of gallery.entries()) expect(g.metrics.cadence).toBeCloseTo(native[i]!.metrics.cadence, 9);
    expect(best).toBe(cliEvolveCode(RUN));
  });

  it('comes back whole from its saved parts', async () => {
    const helper = localHelper();
    const ga = nodeGaKernel(1);
    const archive = await RunArchive.create(helper, 0.5, EVALUATION_SECONDS);
    for await (const r of evolve(ga, { stepLength: 0.5, population: 100, generations: 30, seed: 1, seconds: EVALUATION_SECONDS })) await archive.update(r.population, r.metrics);
    const restored = await RunArchive.restore(helper, 0.5, EVALUATION_SECONDS, await archive.parts());
    expect(restored.size).toBe(archive.size);
    expect((await restored.gallery(8)).map((g) => g.code)).toEqual((await archive.gallery(8)).map((g) => g.code));
  });
});
