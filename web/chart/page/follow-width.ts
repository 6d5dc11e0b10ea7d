// A chart on the page follows its card's width (its height is the chart's own): the run's
// charts and the population view resize the same way.
import type { ChartSize } from '../shared/drawing';

/** Calls `resized` with the chart's new size whenever `sizeOf()`'s width changes as `element`
 *  resizes; returns what stops it. */
export function followWidth(element: HTMLElement, sizeOf: () => ChartSize, resized: (size: ChartSize) => void): () => void {
  let width = sizeOf().width;
  const observer = new ResizeObserver(() => {
    const size = sizeOf();
    if (size.width === width) return;
    width = size.width;
    resized(size);
  });
  observer.observe(element);
  return () => observer.disconnect();
}
