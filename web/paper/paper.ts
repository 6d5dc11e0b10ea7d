// The paper's experiment [paper 4]: one GA run per step length, 0.30-0.70 m, with one budget
// (population, generations, seed), exactly as `sanwalk paper` runs it: the same GA loop, the
// first generation whose best genome walks, and at the end the kernel's pick of the final
// generation replayed for 20 s. The loop orders kernel calls only, so its table is the CLI's.
import type { KernelApi } from '../evolve/worker/facade';
import { EvolutionRun, type Evaluator, type GenerationResult } from '../evolve/page/evolution-run';
import { Metric, kernelFacts } from '../lib/kernel-facts';

/** The service calls paper mode makes beyond the run itself. */
export type PaperService = Pick<
  KernelApi,
  'runStart' | 'runAdvance' | 'runGallery' | 'runArchive' | 'runFree' | 'runPick' | 'runFigure' | 'decodeCode' | 'walks' | 'replay' | 'encodeCode' | 'gaitCycle'
>;

/** The gallery the figure is chosen from: up to 8 walks, as `sanwalk paper --figures` does. */
export const FIGURE_GALLERY = 8;

/** The paper's figure 4 at one step length: the two gallery walks that move most differently
 *  (one if the gallery holds one, none if empty), as the kernel's SVG strips and their curves. */
export interface PaperFigure {
  target: number;
  /** The kernel's SVG (`figureSvg`, the file `sanwalk paper --figures DIR` writes); '' if none. */
  svg: string;
  /** The walks' places in the run's gallery, their codes and gait cycles (`gaitCycle()`). */
  pair: number[];
  codes: string[];
  cycles: Float64Array[];
}

/** The paper's step lengths (m), as `sanwalk paper` runs them (the kernel's PAPER_STEPS). */
export function paperSteps(): readonly number[] {
  return kernelFacts().paperSteps;
}

export interface PaperBudget {
  population: number;
  generations: number;
  seed: number;
}

/** One row of the table: the names and meaning of `sanwalk paper --json`'s fields. */
export interface PaperRow {
  target: number;
  /** Of the picked gait's 20 s replay. */
  step_length: number;
  distance: number;
  steps: number;
  /** The picked gait walks (not excluded, >= 15 steps, step length within 10%). */
  walked: boolean;
  /** First generation (from 0) whose best genome walks, or null if none did. */
  generations_to_walk: number | null;
  code: string;
  /** The picked genome's bytes (for the view; not in the CLI's row). */
  genome: Uint8Array;
}

export interface PaperProgress {
  /** Which step length (0-4) and the generation just evaluated (from 0). */
  run: number;
  generation: number;
  runs: number;
  generations: number;
}

/** Runs the experiment; `progress` hears each generation, `row` each finished step length. A
 *  `cancelled()` that turns true stops it between generations (it then returns what it has). */
export async function runPaper(
  pool: Evaluator,
  helper: PaperService,
  budget: PaperBudget,
  hooks: { progress?(p: PaperProgress): void; row?(row: PaperRow, index: number): void; figure?(figure: PaperFigure, index: number): void; cancelled?(): boolean } = {},
): Promise<PaperRow[]> {
  const rows: PaperRow[] = [];
  const { replaySeconds } = kernelFacts();
  const steps = paperSteps();
  for (const [index, target] of steps.entries()) {
    let firstWalk: number | null = null;
    let last: GenerationResult | null = null;
    const run = await EvolutionRun.start(helper, { target, population: budget.population, generations: budget.generations, seed: budget.seed });
    const loop = run.generations(pool);
    try {
      for await (const result of loop) {
        // As the CLI: a generation counts once its best went forward and walks in a 20 s replay.
        if (firstWalk === null && result.bestMetrics[Metric.distance]! > 0 && (await helper.walks(result.bestGenome.slice(), target))) firstWalk = result.generation;
        last = result;
        hooks.progress?.({ run: index, generation: result.generation, runs: steps.length, generations: budget.generations });
        if (hooks.cancelled?.()) {
          await loop.return();
          return rows;
        }
      }
      if (hooks.figure) hooks.figure(await figureOf(run, helper, target), index);
    } finally {
      run.free();
    }
    if (!last) throw new Error('the GA ran no generation');
    // The run's last generation reports the kernel's pick as its best.
    const genome = last.bestGenome;
    const [replay, walked, code] = await Promise.all([helper.replay(genome.slice(), target, replaySeconds), helper.walks(genome.slice(), target), helper.encodeCode(genome.slice())]);
    const row: PaperRow = {
      target,
      step_length: replay[Metric.stepLength]!,
      distance: replay[Metric.distance]!,
      steps: replay[Metric.steps]!,
      walked,
      generations_to_walk: firstWalk,
      code,
      genome,
    };
    rows.push(row);
    hooks.row?.(row, index);
    if (hooks.cancelled?.()) return rows;
  }
  return rows;
}

/** The figure of a finished run: the kernel picks the pair and draws it; the page adds the curves. */
async function figureOf(run: EvolutionRun, helper: PaperService, target: number): Promise<PaperFigure> {
  const [{ pair, svg }, gallery] = await Promise.all([run.figure(FIGURE_GALLERY), run.gallery(FIGURE_GALLERY)]);
  const gb = gallery.codes.length > 0 ? gallery.genomes.length / gallery.codes.length : 0;
  const genomes = pair.map((i) => gallery.genomes.slice(i * gb, (i + 1) * gb));
  const cycles = await Promise.all(genomes.map((g) => helper.gaitCycle(g, target, kernelFacts().replaySeconds)));
  return { target, svg, pair, codes: pair.map((i) => gallery.codes[i]!), cycles };
}

/** The table as CSV, the columns of `sanwalk paper`'s table (full precision, so it can be diffed). */
export function paperCsv(rows: readonly PaperRow[]): string {
  const header = 'target,step_length,distance,steps,walked,generations_to_walk,code';
  const lines = rows.map((r) =>
    [r.target.toFixed(2), String(r.step_length), String(r.distance), String(r.steps), r.walked ? 'yes' : 'no', r.generations_to_walk === null ? '' : String(r.generations_to_walk), r.code].join(','),
  );
  return `${[header, ...lines].join('\n')}\n`;
}
