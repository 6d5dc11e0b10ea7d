// The time a run has left, from what its recent generations cost. Evaluations stop when a walker
// falls, so as walkers live longer a generation takes longer: the estimate extends the recent trend of the generations'
// physics work, fading (`TREND_FADE`), capped at every walker living the whole trial, and
// prices it at the recent running time per unit of that work. The figures behind its choices are
// measured, not written here: BENCHMARKS.md, "The time left" (`node scripts/eta-check.mjs`, and
// `tests/e2e/eta.test.ts`, which prints the running time's lines in Chromium).
import { Metric } from '../../lib/kernel-facts';

/** One evaluated generation: its duration (ms, running time only), its physics work (`work`:
 *  the RK4 integrations its walkers took, `integrations()`), and the simulated seconds its
 *  walkers lived in all (the sum of the kernel's `time` metric). */
export interface GenerationCost {
  ms: number;
  work: number;
  simulated: number;
}

/** Generations the trend is read from: enough to smooth one slow generation (a worker restarted,
 *  a busy machine), recent enough to follow the run. */
export const ETA_WINDOW = 10;

/** The result's pick at the end of a run, in generations' work: a small share of a generation
 *  (its measure is in BENCHMARKS.md, "The time left"). */
export const PICK_GENERATIONS = 0.1;

/** How much of the work's recent growth each further generation keeps: a GA's gains come fast and
 *  then slow, so a straight trend read from the first generations runs ahead of the run. Why this
 *  fade (and what no trend foresees): BENCHMARKS.md, "The time left". */
export const TREND_FADE = 0.85;

/** The RK4 integrations one walker's trial took, from its metrics: one per physics step of the
 *  time it lived (`rateHz` a simulated second), and two more per landing, where the kernel redoes
 *  the step up to the touchdown and runs the rest of it on the new stance foot (`Sim::integrate`).
 *  Landings are the steps and the faults: stumbles, scuffs, stutters and replants.
 *
 *  Why not the simulated seconds: a walker that stumbles and replants costs more per simulated
 *  second than one that walks, so a generation's integrations per simulated second fall as the
 *  walkers learn to walk, and the running time follows the integrations, not the seconds: a line
 *  of it in the integrations has almost no fixed part, a line in the simulated seconds a large one
 *  that a few generations' jitter cannot pin down (the measures: BENCHMARKS.md, "The time left";
 *  `tests/e2e/eta.test.ts` prints both lines). */
export function integrations(time: number, landings: number, rateHz: number): number {
  return time * rateHz + 2 * landings;
}

/** A generation's physics work (`integrations` summed over its walkers) and simulated seconds,
 *  from its metrics (`stride` f64s a walker). */
export function generationWork(metrics: Float64Array, stride: number, rateHz: number): { work: number; simulated: number } {
  let work = 0;
  let simulated = 0;
  for (let i = 0; i < metrics.length; i += stride) {
    const m = (key: number): number => metrics[i + key]!;
    const landings = m(Metric.steps) + m(Metric.stumbles) + m(Metric.scuffs) + m(Metric.stutters) + m(Metric.replants);
    simulated += m(Metric.survived);
    work += integrations(m(Metric.survived), landings, rateHz);
  }
  return { work, simulated };
}

/** Seconds left for `remaining` generations of `population` walkers, each simulated for at most
 *  `seconds`, after `costs` (oldest first). 0 when nothing remains; the last generation's cost
 *  times the count when there is no trend to read yet.
 *
 *  A generation's running time is in proportion to its physics work (`integrations`), so the
 *  price is one number, the median of the recent generations' running time per integration,
 *  which one slow generation does not move. The work is the kernel's, the same on every machine
 *  and smooth from generation to generation, so its trend is read from it (walkers live longer
 *  as the run goes) as a Theil-Sen line (the median of the slopes between every two generations,
 *  the line through the median), never falling, its slope fading by `TREND_FADE` a generation,
 *  and capped at every walker living the whole trial at the recent work per simulated second.
 *  `fade` is that fade (1: a straight trend, for `scripts/eta-check.mjs`'s comparison). */
export function remainingSeconds(costs: readonly GenerationCost[], remaining: number, population: number, seconds: number, fade = TREND_FADE): number {
  if (remaining <= 0 || costs.length === 0) return 0;
  // The first generation also paid for starting up (workers, compiling): not a cost to extend.
  const recent = (costs.length > 2 ? costs.slice(1) : costs).slice(-ETA_WINDOW);
  const worked = recent.filter((c) => c.work > 0);
  // Nothing simulated at all (no work to price by): the recent running time, as it is.
  if (worked.length === 0) return (median(recent.map((c) => c.ms)) * (remaining + PICK_GENERATIONS)) / 1000;
  const works = recent.map((c) => c.work);
  const index = recent.map((_, i) => i);
  const slope = Math.max(0, theilSen(index, works));
  const intercept = median(works.map((y, k) => y - slope * k));
  const lived = worked.filter((c) => c.simulated > 0);
  const cap = lived.length > 0 ? population * seconds * median(lived.map((c) => c.work / c.simulated)) : Infinity;
  const perWork = median(worked.map((c) => c.ms / c.work));
  // The trend's work at the latest generation, then its growth, fading generation by generation.
  let work = intercept + slope * (recent.length - 1);
  let growth = slope;
  let total = 0;
  let last = 0;
  for (let j = 1; j <= remaining; j++) {
    growth *= fade;
    work += growth;
    last = perWork * Math.max(0, Math.min(cap, work));
    total += last;
  }
  // The last generation also picks the run's result (the kernel replays its best candidates).
  total += last * PICK_GENERATIONS;
  return total / 1000;
}

/** Theil-Sen slope of y over x: the median of the slopes between every two points whose x differ
 *  (0 if none do). */
function theilSen(x: readonly number[], y: readonly number[]): number {
  const slopes: number[] = [];
  for (let i = 0; i < x.length; i++) {
    for (let k = i + 1; k < x.length; k++) {
      const dx = x[k]! - x[i]!;
      if (Math.abs(dx) > 1e-9) slopes.push((y[k]! - y[i]!) / dx);
    }
  }
  return slopes.length > 0 ? median(slopes) : 0;
}

function median(values: number[]): number {
  const v = [...values].sort((a, b) => a - b);
  const m = Math.floor(v.length / 2);
  return v.length % 2 ? v[m]! : (v[m - 1]! + v[m]!) / 2;
}
