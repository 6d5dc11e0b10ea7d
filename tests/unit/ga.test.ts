// The page's run (the kernel's Evolution, each generation evaluated in chunks as the worker pool
// splits it) ends with the same genome as the native `sanwalk evolve`.
import { describe, expect, it } from 'vitest';
import type { GenerationResult } from '../../web/engine/ga';
import { kernelFacts, encodeCode, maxPicks } from '../../web/engine/kernel';
import { EvolutionRun } from '../../web/engine/ga';
import { MAX_FAVOURITES, isPicksError, parsePicks, picksText } from '../../web/engine/picks';
import { cliEvolveCode, cliEvolveJson } from '../support/cli';
import { evolveInNode, loadKernel, nodeGaKernel, nodeService } from '../support/kernel-node';

async function runTs(parts: number, step: number, pop: number, gens: number, seed: number): Promise<GenerationResult[]> {
  loadKernel();
  const results: GenerationResult[] = [];
  for await (const r of evolveInNode(parts, { target: step, population: pop, generations: gens, seed, seconds: kernelFacts().evaluationSeconds })) {
    results.push(r);
  }
  return results;
}

describe('GA loop', () => {
  it('reports every generation in order, with best ≥ mean', async () => {
    const results = await runTs(1, 0.5, 20, 3, 5);
    expect(results.map((r) => r.generation)).toEqual([0, 1, 2]);
    for (const r of results) {
      expect(r.best).toBeGreaterThanOrEqual(r.mean);
      expect(r.bestMetrics[0]).toBe(r.best);
    }
  });

  it('gives the same best genome split over 1 or 2 workers', async () => {
    const a = await runTs(1, 0.5, 24, 2, 9);
    const b = await runTs(2, 0.5, 24, 2, 9);
    expect(encodeCode(b.at(-1)!.bestGenome)).toBe(encodeCode(a.at(-1)!.bestGenome));
  });

  it('matches the native CLI: evolve --step 0.5 --pop 40 --gens 3 --seed 3', async () => {
    const results = await runTs(2, 0.5, 40, 3, 3);
    expect(results.length).toBe(3);
    const code = encodeCode(results.at(-1)!.bestGenome);
    expect(code).toBe(cliEvolveCode({ step: 0.5, pop: 40, gens: 3, seed: 3 }));
  });

  it('matches the CLI with style targets: --step 0.6 --cadence 110 --knee-lift 60', async () => {
    loadKernel();
    const settings = { target: 0.6, cadence: 110, kneeLift: 60, population: 30, generations: 3, seed: 2, seconds: kernelFacts().evaluationSeconds };
    const results: GenerationResult[] = [];
    for await (const r of evolveInNode(2, settings)) results.push(r);
    const json = cliEvolveJson({ step: 0.6, pop: 30, gens: 3, seed: 2, cadence: 110, kneeLift: 60 });
    expect(encodeCode(results.at(-1)!.bestGenome)).toBe(json.code);
    expect(results.at(-1)!.best).toBe((json.metrics as { fitness: number }).fitness);
  });

  it('matches the CLI with picks: favourites at generation K breed generation K + 1 (--picks)', async () => {
    loadKernel();
    const favourites = [cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 }), cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 8 })];
    const picks = [{ generation: 1, codes: favourites }];
    const settings = { target: 0.5, population: 30, generations: 4, seed: 3, seconds: kernelFacts().evaluationSeconds };
    const results: GenerationResult[] = [];
    for await (const r of evolveInNode(2, settings, undefined, picks)) results.push(r);
    const json = cliEvolveJson({ step: 0.5, pop: 30, gens: 4, seed: 3, picks: picksText(picks) });
    expect(encodeCode(results.at(-1)!.bestGenome)).toBe(json.code);
    expect(results.at(-1)!.best).toBe((json.metrics as { fitness: number }).fitness);
    // Without the picks the run is another one from generation 2 on.
    const plain: GenerationResult[] = [];
    for await (const r of evolveInNode(2, settings)) plain.push(r);
    expect(plain[1]!.best).toBe(results[1]!.best);
    expect(plain.slice(2).map((r) => r.mean)).not.toEqual(results.slice(2).map((r) => r.mean));
  });

  it('resumes a saved run with its picks to the same genome (a pick made at the checkpoint included)', async () => {
    loadKernel();
    const a = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 });
    const b = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 8 });
    const picks = [
      { generation: 1, codes: [a] },
      { generation: 2, codes: [b, a] },
    ];
    const settings = { target: 0.5, population: 24, generations: 5, seed: 4, seconds: kernelFacts().evaluationSeconds };
    const whole: GenerationResult[] = [];
    for await (const r of evolveInNode(1, settings, undefined, picks)) whole.push(r);
    // Stopped after generation 1 (the saved run resumes at 2, where the second pick applies).
    const first = await EvolutionRun.start(nodeService(), settings, undefined, picks.slice(0, 1));
    let saved: { population: Uint8Array; archive: Awaited<ReturnType<EvolutionRun['archive']>> } | null = null;
    try {
      const loop = first.generations(nodeGaKernel(1));
      await loop.next();
      const g1 = await loop.next();
      // Paused after generation 1: the pick made now is recorded at 2.
      expect(first.pick(picks[1]!.codes)).toEqual(picks[1]);
      expect(first.picks).toEqual(picks);
      saved = { population: (g1.value as GenerationResult).next!, archive: await first.archive() };
      await loop.return();
    } finally {
      first.free();
    }
    const rest: GenerationResult[] = [];
    for await (const r of evolveInNode(2, settings, { generation: 2, population: saved.population, archive: saved.archive }, first.picks)) rest.push(r);
    expect(rest.map((r) => r.generation)).toEqual([2, 3, 4]);
    expect(encodeCode(rest.at(-1)!.bestGenome)).toBe(encodeCode(whole.at(-1)!.bestGenome));
    expect(rest.at(-1)!.best).toBe(whole.at(-1)!.best);
    expect(encodeCode(whole.at(-1)!.bestGenome)).toBe(cliEvolveCode({ step: 0.5, pop: 24, gens: 5, seed: 4, picks: picksText(picks) }));
  });

  it('records a pick at the generation it breeds from, and refuses one at the last', async () => {
    loadKernel();
    const code = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 });
    const run = await EvolutionRun.start(nodeService(), { target: 0.5, population: 20, generations: 3, seed: 1, seconds: kernelFacts().evaluationSeconds });
    try {
      expect(run.pickGeneration).toBe(0);
      expect(() => run.pick([])).toThrow(/1 to 4/);
      expect(run.pick([code])).toEqual({ generation: 0, codes: [code] });
      const loop = run.generations(nodeGaKernel(1));
      await loop.next();
      // Paused after generation 0: the next pick breeds from generation 1, the last takes none.
      expect(run.pickGeneration).toBe(1);
      run.pick([code, code]);
      expect(run.picks).toEqual([
        { generation: 0, codes: [code] },
        { generation: 1, codes: [code, code] },
      ]);
      await loop.next();
      expect(run.pickGeneration).toBeNull();
      expect(() => run.pick([code])).toThrow(/no generation left/);
      await loop.return();
    } finally {
      run.free();
    }
  });
});

describe('picks text', () => {
  it('reads and writes `K:CODE,CODE;K2:CODE` as --picks does, and says what is wrong', () => {
    const picks = [
      { generation: 3, codes: ['AQ', 'Ag'] },
      { generation: 7, codes: ['Aw'] },
    ];
    expect(picksText(picks)).toBe('3:AQ,Ag;7:Aw');
    expect(parsePicks('3:AQ,Ag;7:Aw;')).toEqual(picks);
    expect(parsePicks('')).toEqual([]);
    const key = (text: string): string => {
      const r = parsePicks(text);
      return isPicksError(r) ? r.key : 'ok';
    };
    expect(key('3AQ')).toBe('picksBadGroup');
    expect(key('x:AQ')).toBe('picksBadGeneration');
    expect(key('-1:AQ')).toBe('picksBadGeneration');
    expect(key('3:')).toBe('picksBadCodes');
    expect(key('3:A,B,C,D,E')).toBe('picksBadCodes');
    expect(key('3:A<b>')).toBe('picksBadCodes');
    expect(key('5:AQ;3:AQ')).toBe('picksOrder');
  });

  it('allows as many favourites as the kernel takes', () => {
    loadKernel();
    expect(MAX_FAVOURITES).toBe(maxPicks());
  });
});
