// The time a run has left, from what its recent generations cost. Evaluations stop when a walker
// falls, so as walkers live longer a generation takes longer (twice as long at the end of a run
// as at its start is usual): the estimate extends the recent trend of the time per generation,
// and caps it at what a generation costs when every walker lives the whole trial (the population
// times the evaluation's seconds of simulated time), which a saturating run approaches.

/** One evaluated generation: its duration (ms, running time only) and the simulated seconds its
 *  walkers lived in all (the sum of the kernel's `time` metric). */
export interface GenerationCost {
  ms: number;
  simulated: number;
}

/** Generations the trend is read from: enough to smooth one slow generation (a worker restarted,
 *  a busy machine), recent enough to follow the run. */
export const ETA_WINDOW = 10;

/** The result's pick at the end of a run, in generations' work: measured in Chromium, the last
 *  generation of a population-3000 run takes about half a generation longer than the others. */
export const PICK_GENERATIONS = 0.5;

/** Seconds left for `remaining` generations after `costs` (oldest first), each simulating at most
 *  `maxSimulated` seconds. 0 when nothing remains; the last generation's cost times the count
 *  when there is no trend to read yet. */
export function remainingSeconds(costs: readonly GenerationCost[], remaining: number, maxSimulated: number): number {
  if (remaining <= 0 || costs.length === 0) return 0;
  // The first generation also paid for starting up (workers, compiling): not a cost to extend.
  const recent = (costs.length > 2 ? costs.slice(1) : costs).slice(-ETA_WINDOW);
  const n = recent.length;
  const meanMs = recent.reduce((a, c) => a + c.ms, 0) / n;
  const meanSimulated = recent.reduce((a, c) => a + c.simulated, 0) / n;
  // The level and trend of the durations, robust to one slow generation (a worker restarted, the
  // page replaying a new best on the same service): the median, and the median of the slopes
  // between every two generations (Theil-Sen). Walkers that live longer cost more; a falling
  // trend is noise.
  const level = median(recent.map((c) => c.ms));
  const slopes: number[] = [];
  for (let i = 0; i < n; i++) for (let k = i + 1; k < n; k++) slopes.push((recent[k]!.ms - recent[i]!.ms) / (k - i));
  const slope = slopes.length > 0 ? Math.max(0, median(slopes)) : 0;
  const meanX = (n - 1) / 2;
  // The most a generation can cost: every walker simulated for the whole trial, at the recent
  // cost per simulated second (overhead included, so the cap errs high).
  const cap = meanSimulated > 0 ? (meanMs * Math.max(maxSimulated, meanSimulated)) / meanSimulated : Infinity;
  const at = (j: number): number => Math.min(cap, Math.max(level * 0.5, level + slope * (n - 1 - meanX + j)));
  let total = 0;
  for (let j = 1; j <= remaining; j++) total += at(j);
  // The last generation also picks the run's result (the kernel replays its best candidates for
  // the replay and the stability check).
  total += at(remaining) * PICK_GENERATIONS;
  return total / 1000;
}

function median(values: number[]): number {
  const v = [...values].sort((a, b) => a - b);
  const m = Math.floor(v.length / 2);
  return v.length % 2 ? v[m]! : (v[m - 1]! + v[m]!) / 2;
}
