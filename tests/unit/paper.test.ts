// Paper mode's experiment in TypeScript (what the page runs, over the kernel in Node here)
// gives the table of the native `sanwalk paper --json` for the same budget.
import { describe, expect, it } from 'vitest';
import { EvolutionRun } from '../../web/evolve/page/evolution-run';
import { FIGURE_GALLERY, paperCsv, paperSteps, runPaper, type PaperRow } from '../../web/paper/paper';
import { cliGallery, cliPaper } from '../support/gallery-cli';
import { nodeGaKernel, nodeService } from '../support/kernel-node';

function withoutGenome(rows: PaperRow[]): Omit<PaperRow, 'genome'>[] {
  return rows.map(({ genome: _genome, ...row }) => row);
}

describe('paper mode', () => {
  it('matches sanwalk paper --pop 100 --gens 30 --seed 1 row for row (two of them walk)', async () => {
    const progress: string[] = [];
    const rows = await runPaper(nodeGaKernel(2), nodeService(), { population: 100, generations: 30, seed: 1 }, { progress: (p) => progress.push(`${p.run}:${p.generation}`) });
    expect(rows.map((r) => r.target)).toEqual([...paperSteps()]);
    expect(progress.length).toBe(5 * 30);
    const native = cliPaper({ pop: 100, gens: 30, seed: 1 });
    expect(withoutGenome(rows)).toEqual(native);
    // The budget is big enough for some step lengths to walk, so generations_to_walk is tested.
    expect(rows.filter((r) => r.generations_to_walk !== null).length).toBeGreaterThanOrEqual(1);
  });

  it('matches the CLI at a tiny budget too (pop 30, gens 3), and stops when cancelled', async () => {
    const rows = await runPaper(nodeGaKernel(1), nodeService(), { population: 30, generations: 3, seed: 1 });
    expect(withoutGenome(rows)).toEqual(cliPaper({ pop: 30, gens: 3, seed: 1 }));
    let seen = 0;
    const part = await runPaper(nodeGaKernel(1), nodeService(), { population: 30, generations: 3, seed: 1 }, { progress: () => seen++, cancelled: () => seen >= 4 });
    expect(part.length).toBe(1);
  });

  it('writes the table as CSV with a header and one line per step length', async () => {
    const rows = await runPaper(nodeGaKernel(1), nodeService(), { population: 20, generations: 2, seed: 4 });
    const lines = paperCsv(rows).trimEnd().split('\n');
    expect(lines[0]).toBe('target,step_length,distance,steps,walked,generations_to_walk,code');
    expect(lines.length).toBe(6);
    expect(lines[3]!.split(',')).toEqual([
      '0.50',
      String(rows[2]!.step_length),
      String(rows[2]!.distance),
      String(rows[2]!.steps),
      rows[2]!.walked ? 'yes' : 'no',
      rows[2]!.generations_to_walk === null ? '' : String(rows[2]!.generations_to_walk),
      rows[2]!.code,
    ]);
  });
});

describe("the paper's figure 4", () => {
  it('is the two most different gallery walks of a run, drawn by the kernel with their replays', async () => {
    const service = nodeService();
    const settings = { target: 0.5, population: 300, generations: 30, seed: 1 };
    const run = await EvolutionRun.start(service, settings);
    try {
      for await (const _ of run.generations(nodeGaKernel(2))) {
        // Every generation evaluated, as the page does.
      }
      const { pair, svg } = await run.figure(FIGURE_GALLERY);
      const gallery = await run.gallery(FIGURE_GALLERY);
      const native = cliGallery({ step: 0.5, pop: 300, gens: 30, seed: 1 });
      expect(gallery.codes).toEqual(native.map((w) => w.code));
      expect(native.length).toBeGreaterThanOrEqual(2);
      expect(pair.length).toBe(2);
      expect(new Set(pair).size).toBe(2);
      expect(svg.startsWith('<svg')).toBe(true);
      // Titled with each walk's 20 s replay, the numbers `sanwalk evolve --out` gives them.
      for (const [n, i] of pair.entries()) {
        const r = (native[i] as unknown as { replay: { step_length: number; cadence: number } }).replay;
        expect(svg).toContain(`pattern ${n + 1}: step ${r.step_length.toFixed(2)} m, ${r.cadence.toFixed(0)} steps/min`);
      }
    } finally {
      run.free();
    }
  });
});
