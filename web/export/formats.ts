// Text exports that need no kernel maths, only the kernel's numbers written out: the
// trajectory CSV (the same bytes as `sanwalk replay CODE --trace FILE.csv`) and a run's
// fitness history. Free of the DOM so the export worker and the unit tests share it.

/** The trace columns as `replay --trace` names them (the kernel's `Frame::COLUMNS`). */
export const TRACE_HEADER = [
  't',
  'stance',
  'hip_x',
  'hip_y',
  'knee_l_x',
  'knee_l_y',
  'foot_l_x',
  'foot_l_y',
  'knee_r_x',
  'knee_r_y',
  'foot_r_x',
  'foot_r_y',
  'hip_l',
  'knee_l',
  'hip_r',
  'knee_r',
] as const;

/** Frames per second of `replay --trace` (the command has no option for it). */
export const TRACE_FPS = 60;

/**
 * `x` with 6 decimals exactly as Rust's `format!("{:.6}", x)` writes it, so the page's CSV is
 * byte-identical to the command's. `toFixed` agrees except in two cases: Rust keeps the sign
 * of negative zero, and on an exact tie (possible only when x·128 is an odd integer, since
 * 10⁶ = 2⁶·5⁶) Rust rounds half to even where `toFixed` rounds away from zero.
 */
export function fixed6(x: number): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'NaN' : x > 0 ? 'inf' : '-inf';
  const negative = x < 0 || Object.is(x, -0);
  const m = Math.abs(x);
  let digits: string;
  const scaled = m * 128; // exact: a power of two
  if (Number.isInteger(scaled) && scaled % 2 === 1 && m < 1e15) {
    // A tie: the value has exactly 7 decimals ending in 5; drop it and round to even.
    const seven = m.toFixed(7);
    let units = BigInt(seven.replace('.', '').slice(0, -1));
    if (units % 2n === 1n) units += 1n;
    const s = units.toString().padStart(7, '0');
    digits = `${s.slice(0, -6)}.${s.slice(-6)}`;
  } else {
    digits = m.toFixed(6);
  }
  return negative ? `-${digits}` : digits;
}

/** The trajectory frames (`columns` f64s each) as `replay --trace` writes them. */
export function traceCsv(frames: Float64Array, columns: number): string {
  if (columns !== TRACE_HEADER.length) throw new Error(`a trace frame has ${TRACE_HEADER.length} columns, not ${columns}`);
  const lines: string[] = [TRACE_HEADER.join(',')];
  for (let i = 0; i + columns <= frames.length; i += columns) {
    const row = [fixed6(frames[i]!), frames[i + 1]! >= 0.5 ? 'R' : 'L'];
    for (let c = 2; c < columns; c++) row.push(fixed6(frames[i + c]!));
    lines.push(row.join(','));
  }
  return `${lines.join('\n')}\n`;
}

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
  for (const h of history) lines.push([String(h.generation), fixed6(h.best), fixed6(h.mean), fixed6(h.stepLength), fixed6(h.distance)].join(','));
  return `${lines.join('\n')}\n`;
}
