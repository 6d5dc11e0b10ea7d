// The time a run has left, from what its recent generations cost. Evaluations stop when a walker
// falls, so as walkers live longer a generation takes longer (twice as long at the end of a run
// as at its start is usual): the estimate extends the recent trend of the generations' simulated
// time, capped at every walker living the whole trial, and prices it by the running time's
// recent line in the simulated time.

/** One evaluated generation: its duration (ms, running time only) and the simulated seconds its
 *  walkers lived in all (the sum of the kernel's `time` metric). */
export interface GenerationCost {
  ms: number;
  simulated: number;
}

/** Generations the trend is read from: enough to smooth one slow generation (a worker restarted,
 *  a busy machine), recent enough to follow the run. */
export const ETA_WINDOW = 10;

/** The result's pick at the end of a run, in generations' work: measured in Node, 38 ms after a
 *  325 ms generation of population 3000, and in Chromium the last generation of such a run takes
 *  no longer than the others within their jitter. */
export const PICK_GENERATIONS = 0.1;

/** Seconds left for `remaining` generations of `population` walkers, each simulated for at most
 *  `seconds`, after `costs` (oldest first). 0 when nothing remains; the last generation's cost
 *  times the count when there is no trend to read yet.
 *
 *  A generation's running time is a fixed part (handing the population out and the metrics
 *  back, breeding, the page's own work) plus a part proportional to the simulated seconds its
 *  walkers lived. The simulated seconds are the kernel's, the same on every machine and smooth
 *  from generation to generation, while the running time jitters: so the trend is read from the
 *  simulated seconds (walkers live longer as the run goes, up to the whole trial), and the
 *  running time as a line in them, fitted to the recent generations. Both fits are Theil-Sen
 *  (the median of the slopes between every two generations, the line through the median), so
 *  one slow generation (a worker restarted) does not move them. */
export function remainingSeconds(costs: readonly GenerationCost[], remaining: number, population: number, seconds: number): number {
  if (remaining <= 0 || costs.length === 0) return 0;
  // The first generation also paid for starting up (workers, compiling): not a cost to extend.
  const recent = (costs.length > 2 ? costs.slice(1) : costs).slice(-ETA_WINDOW);
  const index = recent.map((_, i) => i);
  const simulated = recent.map((c) => c.simulated);
  const ms = recent.map((c) => c.ms);
  // Walkers never live shorter on the whole, nor longer than the whole trial.
  const simSlope = Math.max(0, theilSen(index, simulated));
  const simIntercept = median(simulated.map((y, k) => y - simSlope * k));
  const simAt = (i: number): number => Math.min(population * seconds, simIntercept + simSlope * i);
  // Running time per simulated second, never negative; with the simulated seconds too even to
  // read it (a run at the cap, or one generation known), the recent level.
  const perSecond = Math.max(0, theilSen(simulated, ms));
  const level = median(ms.map((y, k) => y - perSecond * simulated[k]!));
  const n = recent.length;
  const at = (j: number): number => Math.max(0, level + perSecond * simAt(n - 1 + j));
  let total = 0;
  for (let j = 1; j <= remaining; j++) total += at(j);
  // The last generation also picks the run's result (the kernel replays its best candidates).
  total += at(remaining) * PICK_GENERATIONS;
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
