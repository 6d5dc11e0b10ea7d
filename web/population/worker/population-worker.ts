// A module worker that draws the population view into an OffscreenCanvas, so a thousand dots a
// generation never cost the page's main thread. Typed comlink API.
import * as Comlink from 'comlink';
import type { PopulationGeneration, PopulationLabels, PopulationMarks } from '../shared/population-draw';
import type { ChartSize } from '../../chart/shared/drawing';
import { PopulationRenderer, type PopulationStatus } from '../shared/population-renderer';

let view: PopulationRenderer | null = null;

function need(): PopulationRenderer {
  if (!view) throw new Error('population worker used before init()');
  return view;
}

const api = {
  init(canvas: OffscreenCanvas, width: number, height: number, pixelRatio: number, labels: PopulationLabels): void {
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('the population worker has no 2D canvas');
    view = new PopulationRenderer(canvas, ctx, { width, height, pixelRatio }, labels);
  },
  reset(target: number): void {
    need().reset(target);
  },
  push(g: PopulationGeneration): PopulationStatus {
    return need().push(g);
  },
  show(generation: number): PopulationStatus {
    return need().show(generation);
  },
  mark(marks: PopulationMarks | null): PopulationStatus {
    return need().mark(marks);
  },
  resize(size: ChartSize): void {
    need().resize(size);
  },
  setLabels(labels: PopulationLabels): void {
    need().setLabels(labels);
  },
  status(): PopulationStatus {
    return need().status();
  },
};

export type PopulationWorkerApi = typeof api;

Comlink.expose(api);
