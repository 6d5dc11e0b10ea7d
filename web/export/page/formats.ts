// The page's own text export, a run's fitness history (the trajectory CSV is the kernel's
// `trajectoryCsv`, the same bytes as `sanwalk replay CODE --trace FILE.csv`). Free of the DOM.

/** Frames per second of `replay --trace` (the command has no option for it). */
export const TRACE_FPS = 60;

/** One generation of a run, as `window.__sanwalk.history` holds it. */
export interface HistoryRow {
  generation: number;
  best: number;
  mean: number;
  stepLength: number;
  distance: number;
}

/**
 * A run's fitness history. Generations count from 0, as the kernel and `sanwalk evolve` count
 * them (the page shows them from 1).
 */
export function historyCsv(history: readonly HistoryRow[]): string {
  const lines = ['generation,best_fitness,mean_fitness,best_step_length,best_distance'];
  for (const h of history) lines.push([String(h.generation), ...[h.best, h.mean, h.stepLength, h.distance].map((x) => x.toFixed(6))].join(','));
  return `${lines.join('\n')}\n`;
}
