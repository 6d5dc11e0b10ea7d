// Heel strikes of a walk, found in the kernel's trajectory frames: a heel strike is a frame
// where the stance foot changes (the model has no double support). Pure, so it is unit-tested.
import { Trace } from '../engine/kernel';

/** f64s per trajectory frame (interface.md; traceColumns()). */
export const TRACE_COLUMNS = 16;

/** A heel strike: the new stance foot lands at x, and the step length is measured to the other foot. */
export interface HeelStrike {
  t: number;
  side: 0 | 1;
  x: number;
  /** Horizontal distance between the feet at the strike (m); null for the first stance foot. */
  stepLength: number | null;
}

/** Heel strikes of a walk: every frame where the stance foot changes, plus the first stance foot. */
export function heelStrikes(frames: Float64Array, columns = TRACE_COLUMNS): HeelStrike[] {
  const n = Math.floor(frames.length / columns);
  const strikes: HeelStrike[] = [];
  if (n === 0) return strikes;
  const footX = (i: number, side: number): number => frames[i * columns + (side === 0 ? Trace.footLX : Trace.footRX)]!;
  let stance = frames[Trace.stance]! >= 0.5 ? 1 : 0;
  strikes.push({ t: frames[Trace.t]!, side: stance as 0 | 1, x: footX(0, stance), stepLength: null });
  for (let i = 1; i < n; i++) {
    const s = frames[i * columns + Trace.stance]! >= 0.5 ? 1 : 0;
    if (s === stance) continue;
    stance = s;
    const x = footX(i, s);
    strikes.push({ t: frames[i * columns + Trace.t]!, side: s as 0 | 1, x, stepLength: Math.abs(x - footX(i, 1 - s)) });
  }
  return strikes;
}
