// The gallery in the shape the `sanwalk:done` message carries. Share URLs are built by web/share
// (settings in the query, the genome in `#g=`): the app hands the gallery `walkLink`.
import type { GaitMetrics } from '../../lib/kernel-facts';
import type { Settings } from '../../evolve/shared/settings';
import type { GalleryEntry } from './archive';

/** The settings of the run a gallery belongs to that its links carry. */
export type RunOfGallery = Pick<Settings, 'target' | 'population' | 'generations' | 'seed'>;

/** A gallery walk's numbers in `sanwalk:done`: the share API's metrics and the gait features,
 *  all of its 20 s replay (as its link shows them), and fitness of the GA's 10 s trial. */
export interface DoneGalleryMetrics {
  /** The share API's three (web/share/api.ts `ShareMetrics`; the app checks they match). */
  distance: number;
  steps: number;
  stepLength: number;
  fitness: number;
  cadence: number;
  kneeRange: number;
  clearance: number;
  speed: number;
}

export interface DoneGalleryItem {
  link: string;
  metrics: DoneGalleryMetrics;
}

function doneMetrics(m: GaitMetrics, trial: GaitMetrics): DoneGalleryMetrics {
  return { distance: m.distance, steps: m.steps, stepLength: m.stepLength, fitness: trial.fitness, cadence: m.cadence, kneeRange: m.kneeRange, clearance: m.clearance, speed: m.speed };
}

/** The `gallery` field of `sanwalk:done`: `[{link, metrics}]`, fittest first; `link` gives a
 *  walk's share URL. */
export function doneGallery(entries: readonly GalleryEntry[], link: (code: string) => string): DoneGalleryItem[] {
  return entries.map((e) => ({ link: link(e.code), metrics: doneMetrics(e.replay, e.metrics) }));
}
