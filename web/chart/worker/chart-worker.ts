// A module worker that draws the run's charts into two OffscreenCanvases, so the drawing (tens
// of milliseconds a time under software rendering) never blocks the page. Typed comlink API.
import * as Comlink from 'comlink';
import type { ChartLabels, ChartPoint, PanelName, Readout } from '../shared/draw';
import { ChartRenderer, type ChartSize, type ChartStatus, type CursorMove } from '../shared/renderer';

let chart: ChartRenderer | null = null;

function need(): ChartRenderer {
  if (!chart) throw new Error('chart worker used before init()');
  return chart;
}

const api = {
  /** `canvases`: the fitness panel's, then the step-length panel's. */
  init(canvases: OffscreenCanvas[], width: number, height: number, pixelRatio: number, labels: ChartLabels): void {
    const [fitness, step] = canvases;
    const fctx = fitness?.getContext('2d');
    const sctx = step?.getContext('2d');
    if (!fitness || !step || !fctx || !sctx) throw new Error('the chart worker has no 2D canvas');
    chart = new ChartRenderer({ fitness: { canvas: fitness, ctx: fctx }, step: { canvas: step, ctx: sctx } }, { width, height, pixelRatio }, labels);
  },
  reset(target: number, capacity: number): void {
    need().reset(target, capacity);
  },
  push(points: ChartPoint[]): void {
    need().push(points);
  },
  resize(size: ChartSize): void {
    need().resize(size);
  },
  setLabels(labels: ChartLabels): void {
    need().setLabels(labels);
  },
  cursor(panel: PanelName, move: CursorMove | null): Readout | null {
    return need().cursor(panel, move);
  },
  status(): ChartStatus {
    return need().status();
  },
  png(): Promise<Blob> {
    const canvas = need().picture((w, h) => new OffscreenCanvas(w, h)) as OffscreenCanvas;
    return canvas.convertToBlob({ type: 'image/png' });
  },
};

export type ChartWorkerApi = typeof api;

Comlink.expose(api);
