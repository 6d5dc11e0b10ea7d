// What the e2e tests read and do, apart from the page's wiring: `window.__sanwalk` (the run's
// status), `window.__sanwalkShown` (the gait on show) and `window.__sanwalkTest` (stopping a
// worker mid-generation as a browser would, an exact pause, how often the chart has drawn, the
// view's playback, and a generation evaluated by the page's pool). Nothing else.
import type { FitnessChart } from '../chart/page/fitness-chart';
import type { RunController, RunStatus } from '../evolve/page/run-controller';
import { service } from '../evolve/page/service';
import type { Playback } from '../walker/shared/playback';
import type { GaitOnShow, ShownStatus } from './shown';

declare global {
  interface Window {
    readonly __sanwalk: RunStatus;
    readonly __sanwalkShown: ShownStatus;
  }
}

export interface TestedParts {
  controller: RunController;
  shown: GaitOnShow;
  chart: FitnessChart;
  /** The worker count of the run on show (or the form's default). */
  workers(): number;
}

export function publishTestHooks({ controller, shown, chart, workers }: TestedParts): void {
  Object.defineProperty(window, '__sanwalk', { get: () => controller.status(), configurable: false, enumerable: true });
  Object.defineProperty(window, '__sanwalkShown', { get: () => shown.status(), configurable: false, enumerable: true });
  Object.defineProperty(window, '__sanwalkTest', {
    value: Object.freeze({
      killWorker: (i: number) => controller.killWorker(i),
      /** Pauses the run right after generation `g` (from 0) is reported: an exact pause for tests. */
      pauseAfter: (g: number): void => {
        const stop = controller.listen({
          generation: (e) => {
            if (e.generation < g) return;
            stop();
            controller.pause();
          },
        });
      },
      chartDrawn: () => chart.drawn(),
      /** The stride strip's SVG on show (the kernel's), or null. */
      stripSvg: (): string | null => shown.strip.svg(),
      /** The view's playback state, with the footprints it was given (the kernel's landings). */
      viewPlayback: (): Promise<Playback | null> => (shown.view ? shown.view.playback() : Promise.resolve(null)),
      /** Generation 0 of `seed` evaluated by the page's worker pool (`WorkerPool.evaluate`, split
       *  across its workers): the metrics, and how many genomes each worker evaluated for it. */
      poolEvaluate: async (seed: number, pop: number, target: number, seconds: number): Promise<{ metrics: number[]; perWorker: number[] }> => {
        const pool = await controller.ensurePool(workers());
        const trial = await (await service()).trial(target, seconds);
        const before = [...pool.evaluationsPerWorker];
        const { metrics } = await pool.evaluate(await pool.initialPopulation(seed, pop), trial);
        return { metrics: Array.from(metrics), perWorker: pool.evaluationsPerWorker.map((n, i) => n - (before[i] ?? 0)) };
      },
    }),
  });
}
