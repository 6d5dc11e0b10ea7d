// The gallery of one run: distinct walks at the target step length, the same as the native
// `sanwalk evolve --out` gallery, and the archive only watches (the run's result is unchanged).
// The archive lives in the run's kernel Evolution; the gallery reads it there.
import { describe, expect, it } from 'vitest';
import type { ArchiveParts } from '../../web/evolve/worker/facade';
import { EvolutionRun } from '../../web/evolve/page/evolution-run';
import { encodeCode, initialPopulation } from '../../web/evolve/worker/kernel';
import { kernelFacts, type GaitMetrics, type MetricKey } from '../../web/lib/kernel-facts';
import { galleryOf, type GalleryEntry } from '../../web/gallery/page/archive';
import { cliEvolveCode } from '../support/cli';
import { cliGallery } from '../support/gallery-cli';
import { nodeGaKernel, nodeService } from '../support/kernel-node';

// The small budget of the README's table, which finds several distinct honest walks at 0.5 m
// (the gallery keeps only walks that step within 5% in their 20 s replay and walk 120 s).
const RUN = { step: 0.5, pop: 300, gens: 60, seed: 1 } as const;
const settings = () => ({ target: RUN.step, population: RUN.pop, generations: RUN.gens, seed: RUN.seed });

interface ArchivedRun {
  gallery: GalleryEntry[];
  sizes: number[];
  best: string;
  parts: ArchiveParts;
}

let shared: Promise<ArchivedRun> | null = null;
/** One run over two workers' worth of parts, shared by the tests (about 20 s in Node). */
function theRun(): Promise<ArchivedRun> {
  shared ??= runWithArchive(2);
  return shared;
}

async function runWithArchive(parts: number): Promise<ArchivedRun> {
  const ga = nodeGaKernel(parts);
  const run = await EvolutionRun.start(nodeService(), settings());
  const sizes: number[] = [];
  let best = '';
  for await (const r of run.generations(ga)) {
    sizes.push(r.archived);
    best = encodeCode(r.bestGenome);
  }
  const gallery = await galleryOf(run, nodeService(), 8);
  const saved = await run.archive();
  run.free();
  return { gallery, sizes, best, parts: saved };
}

/** RMS distance (degrees) of two walks' curves at every 10% of the stride. */
function apart(a: GaitMetrics, b: GaitMetrics, joint: 'hipCycle' | 'kneeCycle'): number {
  let sum = 0;
  for (let p = 0; p < 100; p += 10) {
    const key = `${joint}${p}` as MetricKey;
    sum += (a[key] - b[key]) ** 2;
  }
  return Math.sqrt(sum / 10);
}

describe('gallery', () => {
  it('holds at least 4 walks whose patterns differ (knee curves 8° RMS apart or hip curves 6°), each near the target', async () => {
    const { gallery, sizes } = await theRun();
    expect(gallery.length).toBeGreaterThanOrEqual(4);
    for (const walk of gallery) {
      expect(Math.abs(walk.metrics.stepLength - RUN.step)).toBeLessThanOrEqual(0.1 * RUN.step);
      expect(walk.metrics.excluded).toBe(0);
    }
    // Every pair differs: a gallery of copies of one walk fails here.
    for (let i = 0; i < gallery.length; i++) {
      for (let j = i + 1; j < gallery.length; j++) {
        const a = gallery[i]!.metrics;
        const b = gallery[j]!.metrics;
        expect(apart(a, b, 'kneeCycle') >= 8 || apart(a, b, 'hipCycle') >= 6, `walks ${i} and ${j}`).toBe(true);
      }
    }
    // Human walks first (at a human tempo: near the fitness's natural cadence, not hurried), most
    // human first; then the rest, fittest first. The diversity curve never falls below zero nor
    // past the archive's 64 cells.
    const { naturalCadence, tempoBand, hurriedCadence } = kernelFacts();
    const human = (m: GaitMetrics) => Math.abs(m.cadence - naturalCadence) <= tempoBand * naturalCadence && m.cadence <= hurriedCadence;
    for (let i = 1; i < gallery.length; i++) {
      const [a, b] = [gallery[i - 1]!.metrics, gallery[i]!.metrics];
      expect(human(a) || !human(b), `walk ${i} is human, the one before is not`).toBe(true);
      if (human(a) && human(b)) expect(b.humanRms).toBeGreaterThanOrEqual(a.humanRms);
      if (!human(a) && !human(b)) expect(b.fitness).toBeLessThanOrEqual(a.fitness);
    }
    expect(sizes.length).toBe(RUN.gens);
    expect(Math.max(...sizes)).toBeGreaterThanOrEqual(gallery.length);
    expect(Math.max(...sizes)).toBeLessThanOrEqual(64);
  });

  it('equals the native gallery of sanwalk evolve --out, and leaves the run unchanged', async () => {
    const { gallery, best } = await theRun();
    const native = cliGallery(RUN);
    expect(native.length).toBeGreaterThanOrEqual(3);
    expect(gallery.map((g) => g.code)).toEqual(native.map((g) => g.code));
    for (const [i, g] of gallery.entries()) expect(g.metrics.cadence).toBeCloseTo(native[i]!.metrics.cadence, 9);
    expect(best).toBe(cliEvolveCode(RUN));
  });

  it('comes back whole from its saved parts', async () => {
    const { gallery, parts } = await theRun();
    // A saved run carries its archive: a run resumed from it has the same gallery.
    const restored = await EvolutionRun.start(nodeService(), settings(), { generation: 0, population: initialPopulation(RUN.seed, RUN.pop), archive: parts });
    expect(restored.archived).toBeGreaterThanOrEqual(gallery.length);
    expect((await galleryOf(restored, nodeService(), 8)).map((g) => g.code)).toEqual(gallery.map((g) => g.code));
    restored.free();
  });
});
