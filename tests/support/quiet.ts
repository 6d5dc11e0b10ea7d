// Waits for the machine to be quiet before a measurement that reads running times (the time
// left): the test before it may still be closing its browser, and on two cores that slowed the
// measured run's first generations by a quarter to a half in about one full suite in three.
import fs from 'node:fs';

/** Busy and total CPU time over all cores so far (/proc/stat's first line, in ticks), or null
 *  where there is no /proc/stat. */
function cpuTicks(): { busy: number; total: number } | null {
  let line: string | undefined;
  try {
    line = fs.readFileSync('/proc/stat', 'utf8').split('\n')[0];
  } catch {
    return null;
  }
  const ticks = (line ?? '').trim().split(/\s+/).slice(1).map(Number);
  if (ticks.length < 5 || ticks.some((t) => !Number.isFinite(t))) return null;
  const total = ticks.reduce((a, t) => a + t, 0);
  // idle and iowait are the 4th and 5th fields.
  return { busy: total - ticks[3]! - ticks[4]!, total };
}

/** Waits until the machine's cores were less than `busyBelow` busy over `windowMs`, or
 *  `timeoutMs` passed; returns the last window's busy share (null: not measurable here). */
export async function waitForQuietMachine(busyBelow = 0.2, windowMs = 500, timeoutMs = 60_000): Promise<number | null> {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const a = cpuTicks();
    await new Promise((r) => setTimeout(r, windowMs));
    const b = cpuTicks();
    if (!a || !b || b.total === a.total) return null;
    const busy = (b.busy - a.busy) / (b.total - a.total);
    if (busy < busyBelow || Date.now() > deadline) return busy;
  }
}
