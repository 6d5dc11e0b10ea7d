// Links to gallery walks, and the gallery in the shape the `sanwalk:done` message carries.
// Share URLs are built by web/share (settings in the query, the genome in `#g=`).
import type { GaitMetrics } from '../engine/kernel';
import type { Settings } from '../engine/settings';
import { appBase, gaitUrl } from '../engine/link';
import type { GalleryEntry } from './archive';

/** The settings of the run a gallery belongs to that its links carry. */
export type RunOfGallery = Pick<Settings, 'target' | 'population' | 'generations' | 'seed'>;

/** The share URL of one walk of a run (this page's address as the base). */
export function walkLink(code: string, run: RunOfGallery | null, href = location.href): string {
  const settings = run ? { step: run.target.toFixed(2), pop: run.population, gens: run.generations, seed: run.seed } : null;
  return gaitUrl(appBase(href), code, settings).url;
}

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

/** The `gallery` field of `sanwalk:done`: `[{link, metrics}]`, fittest first. */
export function doneGallery(entries: readonly GalleryEntry[], run: RunOfGallery | null, href?: string): DoneGalleryItem[] {
  return entries.map((e) => ({ link: walkLink(e.code, run, href), metrics: doneMetrics(e.replay, e.metrics) }));
}
