// The page's run (the kernel's Evolution, each generation evaluated in chunks as the worker pool
// splits it) ends with the same genome as the native `sanwalk evolve`.
import { describe, expect, it } from 'vitest';
import type { GenerationResult } from '../../web/evolve/page/evolution-run';
import { Evolution, encodeCode, evaluate, genomeBytes, maxPicks, moreGenerations, picksReach, trial } from '../../web/evolve/worker/kernel';
import { kernelFacts } from '../../web/lib/kernel-facts';
import { EvolutionRun, type RunSettings } from '../../web/evolve/page/evolution-run';
import { MAX_FAVOURITES, picksText } from '../../web/evolve/page/picks';
import { isPicksError, parsePicks } from '../../web/share/picks';
import { cliEvolveCode, cliEvolveJson } from '../support/cli';
import { evolveInNode, loadKernel, nodeGaKernel, nodeService } from '../support/kernel-node';

async function runTs(parts: number, step: number, pop: number, gens: number, seed: number): Promise<GenerationResult[]> {
  loadKernel();
  const results: GenerationResult[] = [];
  for await (const r of evolveInNode(parts, { target: step, population: pop, generations: gens, seed })) {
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
    const settings = { target: 0.6, cadence: 110, kneeLift: 60, population: 30, generations: 3, seed: 2 };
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
    const settings = { target: 0.5, population: 30, generations: 4, seed: 3 };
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
    const settings = { target: 0.5, population: 24, generations: 5, seed: 4 };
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

  it('records a pick at the generation it breeds from, and one at the last goes on past the end', async () => {
    loadKernel();
    const code = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 });
    const run = await EvolutionRun.start(nodeService(), { target: 0.5, population: 20, generations: 3, seed: 1 });
    try {
      expect(run.pickGeneration).toBe(0);
      expect(() => run.pick([])).toThrow(/1 to 4/);
      expect(run.pick([code])).toEqual({ generation: 0, codes: [code] });
      const loop = run.generations(nodeGaKernel(1));
      await loop.next();
      // Paused after generation 0: the next pick breeds from generation 1.
      expect(run.pickGeneration).toBe(1);
      run.pick([code, code]);
      expect(run.picks).toEqual([
        { generation: 0, codes: [code] },
        { generation: 1, codes: [code, code] },
      ]);
      await loop.next();
      // Paused before generation 2, the last: a pick now would be at it (and go on past the end).
      expect(run.pickGeneration).toBe(2);
      expect(((await loop.next()).value as GenerationResult).next).toBeNull();
      // Generation 2 evaluated: the run has ended, and a pick at it goes on past it.
      expect(await loop.next()).toEqual({ done: true, value: undefined });
      expect(run.ended).toBe(true);
      expect(run.totalGenerations).toBe(3);
      expect(run.pickGeneration).toBe(2);
      expect(run.endPick).toBeNull();
      expect(run.pick([code])).toEqual({ generation: 2, codes: [code] });
      expect(run.endPick).toEqual({ generation: 2, codes: [code] });
      const past = await run.generations(nodeGaKernel(1)).next();
      expect((past.value as GenerationResult).generation).toBe(3);
      expect(run.totalGenerations).toBe(3 + moreGenerations());
      expect(run.ended).toBe(false);
    } finally {
      run.free();
    }
    expect(run.pickGeneration).toBeNull();
    expect(() => run.pick([code])).toThrow(/freed/);
  });

  it('the run owns its trial: a generation evaluated at another step length (or style) is refused, and the run goes on', async () => {
    const service = nodeService();
    const seconds = kernelFacts().evaluationSeconds;
    const first = await service.runStart({ seed: 4, population: 12, generations: 3, target: 0.5 });
    try {
      // The run hands out its trial (the kernel's numbers: step length, seconds, no style asked).
      expect(first.trial).toEqual({ target: 0.5, seconds, cadence: null, kneeLift: null });
      const pool = nodeGaKernel(2);
      for (const other of [await service.trial(0.6, seconds), await service.trial(0.5, seconds, { cadence: 100, kneeLift: null })]) {
        const elsewhere = await pool.evaluate(first.population, other);
        await expect(service.runAdvance(first.id, elsewhere)).rejects.toThrow(/generation 0 was evaluated at step length 0\.(6 m, 10 s|5 m, 10 s, cadence 100)/);
      }
      const g = await service.runAdvance(first.id, await pool.evaluate(first.population, first.trial));
      expect(g.generation).toBe(0);
      expect(g.next?.generation).toBe(1);
    } finally {
      await service.runFree(first.id);
    }
  });

  it('the kernel: a pick at an ended run breeds at once, isDone() false, generations() up by moreGenerations()', () => {
    loadKernel();
    const config = { seed: 5, population: 12, generations: 2 };
    const at = trial(0.5, kernelFacts().evaluationSeconds);
    const run = Evolution.start(config, at);
    try {
      expect(run.generations()).toBe(2);
      while (!run.isDone()) run.advance(run.trial(), evaluate(run.population(), run.trial()));
      expect(run.generation()).toBe(1);
      const favourite = run.evaluatedGenome(0);
      run.pick(favourite);
      expect(run.isDone()).toBe(false);
      expect(run.generation()).toBe(2);
      expect(run.generations()).toBe(2 + moreGenerations());
      expect(kernelFacts().moreGenerations).toBe(moreGenerations());
      // The favourite leads the generation bred from it.
      expect(encodeCode(run.population().slice(0, genomeBytes()))).toBe(encodeCode(favourite));
      // A run saved past its asked end resumes only with its generations now.
      const population = run.population();
      const none = [new Uint8Array(0), new Float64Array(0)] as const;
      expect(() => Evolution.resume(config, at, 2, 2, population, ...none)).toThrow(/past the run/);
      // Its asked generations are its generations now less whole extensions past an end.
      expect(() => Evolution.resume({ ...config, generations: run.generations() }, at, 3, 2, population, ...none)).toThrow(/asked for 3/);
      const resumed = Evolution.resume({ ...config, generations: run.generations() }, at, 2, 2, population, ...none);
      expect([resumed.generation(), resumed.generations(), resumed.isDone()]).toEqual([2, 2 + moreGenerations(), false]);
      resumed.free();
    } finally {
      run.free();
    }
  });

  /** The page's run in Node to its end, and each time it ends with favourites left in `ends`,
   *  "Breed from these" there (the codes given the results so far) and on to the new end. */
  async function breedAtEnds(settings: RunSettings, ends: ((results: GenerationResult[]) => string[])[]): Promise<{ results: GenerationResult[]; run: EvolutionRun }> {
    const run = await EvolutionRun.start(nodeService(), settings);
    const results: GenerationResult[] = [];
    for (let end = 0; ; end++) {
      for await (const g of run.generations(nodeGaKernel(2))) results.push(g);
      expect(run.ended).toBe(true);
      expect(run.pickGeneration).toBe(run.totalGenerations - 1);
      const codes = ends[end];
      if (!codes) return { results, run };
      run.pick(codes(results));
    }
  }

  it('bred from favourites after its end, goes on to equal sanwalk evolve --picks "K:CODE", K its last generation', async () => {
    loadKernel();
    const settings = { target: 0.5, population: 20, generations: 3, seed: 3 };
    const a = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 });
    const more = moreGenerations();
    const { results, run } = await breedAtEnds(settings, [() => [a]]);
    try {
      expect(results.map((r) => r.generation)).toEqual(Array.from({ length: 3 + more }, (_, g) => g));
      expect(run.picks).toEqual([{ generation: 2, codes: [a] }]);
      expect(run.totalGenerations).toBe(3 + more);
      const json = cliEvolveJson({ step: 0.5, pop: 20, gens: 3, seed: 3, picks: picksText(run.picks) });
      expect([json.gens, json.generations_run]).toEqual([3, 3 + more]);
      expect(encodeCode(results.at(-1)!.bestGenome)).toBe(json.code);
      expect(results.at(-1)!.best).toBe((json.metrics as { fitness: number }).fitness);
      // The same picks given at the start (a link's: taken before the last generation is
      // evaluated) give the same generations past the end, and the same result.
      const replayed: GenerationResult[] = [];
      for await (const r of evolveInNode(1, settings, undefined, run.picks)) replayed.push(r);
      expect(replayed.length).toBe(3 + more);
      expect(replayed.slice(3).map((r) => [r.best, r.mean])).toEqual(results.slice(3).map((r) => [r.best, r.mean]));
      expect(encodeCode(replayed.at(-1)!.bestGenome)).toBe(json.code);
    } finally {
      run.free();
    }
  });

  it('breeds at two ends in a row (gens 2, picks 1:A;21:B): on to 22, then to 42, as the CLI', async () => {
    loadKernel();
    const settings = { target: 0.5, population: 16, generations: 2, seed: 2 };
    const a = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 7 });
    const more = moreGenerations();
    // At the second end, the first end's result and the run's best of now.
    const { results, run } = await breedAtEnds(settings, [() => [a], (r) => [encodeCode(r[1]!.bestGenome), encodeCode(r.at(-1)!.bestGenome)]]);
    try {
      expect(run.totalGenerations).toBe(2 + 2 * more);
      expect(results.length).toBe(2 + 2 * more);
      const picks = run.picks;
      expect(picks.map((p) => p.generation)).toEqual([1, 1 + more]);
      // A link with these picks reaches the second: it exists thanks to the first.
      expect(
        picksReach(
          2,
          picks.map((p) => p.generation),
        ),
      ).toEqual({ generations: 2 + 2 * more, kept: [true, true] });
      const json = cliEvolveJson({ step: 0.5, pop: 16, gens: 2, seed: 2, picks: picksText(picks) });
      expect(json.generations_run).toBe(2 + 2 * more);
      expect(encodeCode(results.at(-1)!.bestGenome)).toBe(json.code);
      expect(results.at(-1)!.best).toBe((json.metrics as { fitness: number }).fitness);
    } finally {
      run.free();
    }
  });

  it('resumes a run saved after it went on past its end, with its generations then, to the same genome', async () => {
    loadKernel();
    const settings = { target: 0.5, population: 16, generations: 2, seed: 6 };
    const a = cliEvolveCode({ step: 0.5, pop: 20, gens: 2, seed: 8 });
    const { results: whole, run } = await breedAtEnds(settings, [() => [a]]);
    run.free();
    // The same run stopped after generation 4 (past the asked end): saved as the page saves it.
    const first = await EvolutionRun.start(nodeService(), settings);
    let saved: { generation: number; population: Uint8Array; archive: Awaited<ReturnType<EvolutionRun['archive']>>; generations: number } | null = null;
    try {
      for await (const _ of first.generations(nodeGaKernel(1))) {
        // to the end
      }
      first.pick([a]);
      const loop = first.generations(nodeGaKernel(1));
      for (let g = 2; g <= 4; g++) {
        const r = (await loop.next()).value as GenerationResult;
        expect(r.generation).toBe(g);
        if (g === 4) saved = { generation: 5, population: r.next!, archive: await first.archive(), generations: first.totalGenerations };
      }
      await loop.return();
    } finally {
      first.free();
    }
    expect(saved!.generations).toBe(2 + moreGenerations());
    // With the asked generations the kernel refuses it; with the run's then it ends as the whole.
    await expect(EvolutionRun.start(nodeService(), settings, saved!)).rejects.toThrow(/past the run/);
    const rest: GenerationResult[] = [];
    for await (const r of evolveInNode(2, { ...settings, generations: saved!.generations }, saved!, first.picks)) rest.push(r);
    expect(rest[0]!.generation).toBe(5);
    expect(rest.at(-1)!.generation).toBe(1 + moreGenerations());
    expect(encodeCode(rest.at(-1)!.bestGenome)).toBe(encodeCode(whole.at(-1)!.bestGenome));
    expect(rest.at(-1)!.best).toBe(whole.at(-1)!.best);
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

  it("reach past the end by the kernel's rule: gens=60 with 59:A;79:B runs to 100, a pick after the end is not kept", async () => {
    loadKernel();
    const more = moreGenerations();
    expect(picksReach(60, [59, 59 + more])).toEqual({ generations: 60 + 2 * more, kept: [true, true] });
    // Before the end: no extension.
    expect(picksReach(60, [30])).toEqual({ generations: 60, kept: [true] });
    // 60 + more is past the end of 59's run (0..59 + more); 60 is past the asked run's.
    expect(picksReach(60, [59, 60 + more])).toEqual({ generations: 60 + more, kept: [true, false] });
    expect(picksReach(60, [60, 59 + more])).toEqual({ generations: 60, kept: [false, false] });
    expect(picksReach(60, [])).toEqual({ generations: 60, kept: [] });
    // Through the facade (the page's main thread asks the service), the same answer.
    expect(await nodeService().picksReach(60, [59, 60 + more])).toEqual({ generations: 60 + more, kept: [true, false] });
    // A number the kernel cannot count in is an error, not a wrapped generation.
    expect(() => picksReach(60, [2 ** 32])).toThrow(/not a generation/);
    expect(() => picksReach(-1, [])).toThrow(/not a generation/);
  });

  it('allows as many favourites as the kernel takes', () => {
    loadKernel();
    expect(MAX_FAVOURITES).toBe(maxPicks());
  });
});
