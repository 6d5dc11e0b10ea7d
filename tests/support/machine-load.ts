// How much of the machine other processes took while a test watched the page: the CPU time the
// whole machine spent busy, less what the test's own browser spent (its processes, found from
// the one started on the test's profile). Read from Linux's /proc; elsewhere nothing is known
// and the caller holds the page to a quiet machine's figures.
import fs from 'node:fs';
import os from 'node:os';

/** Busy CPU seconds, summed over the cores: the machine's and the browser's, at a wall time. */
export interface CpuSample {
  machine: number;
  browser: number;
  wall: number;
}

const TICK = 100; // USER_HZ: /proc counts CPU time in hundredths of a second on Linux.

function read(file: string): string | null {
  try {
    return fs.readFileSync(file, 'utf8');
  } catch {
    return null;
  }
}

/** A process's parent and its CPU time (user + system, in ticks), from /proc/<pid>/stat. */
function processStat(pid: string): { ppid: string; ticks: number } | null {
  const text = read(`/proc/${pid}/stat`);
  if (!text) return null;
  // The command name, in parentheses, may hold spaces: the fields follow its closing one.
  const fields = text.slice(text.lastIndexOf(')') + 2).split(' ');
  return { ppid: fields[1]!, ticks: Number(fields[11]) + Number(fields[12]) };
}

/** The machine's busy time and that of the browser started with `--user-data-dir=<profile>` and
 *  all its descendants (renderers, GPU process, utilities); null without /proc. */
export function cpuSample(profile: string): CpuSample | null {
  const stat = read('/proc/stat');
  if (!stat) return null;
  const [user, nice, system, , , irq, softirq, steal] = stat.split('\n')[0]!.trim().split(/\s+/).slice(1).map(Number);
  const machine = (user! + nice! + system! + irq! + softirq! + (steal ?? 0)) / TICK;
  const stats = new Map<string, { ppid: string; ticks: number }>();
  const roots = new Set<string>();
  for (const pid of fs.readdirSync('/proc').filter((name) => /^\d+$/.test(name))) {
    const s = processStat(pid);
    if (!s) continue;
    stats.set(pid, s);
    if ((read(`/proc/${pid}/cmdline`) ?? '').split('\0').includes(`--user-data-dir=${profile}`)) roots.add(pid);
  }
  if (roots.size === 0) return null;
  const inBrowser = (pid: string): boolean => {
    for (let p: string | undefined = pid, hops = 0; p && p !== '0' && hops < 64; p = stats.get(p)?.ppid, hops++) if (roots.has(p)) return true;
    return false;
  };
  let browser = 0;
  for (const [pid, s] of stats) if (inBrowser(pid)) browser += s.ticks / TICK;
  return { machine, browser, wall: performance.now() / 1000 };
}

/** The share of the machine's cores left to the browser between two samples: 1 when nothing
 *  else ran, 0.5 when other processes kept one of two cores busy, never under 0.05 (so a floor
 *  scaled by it stays a floor). 1 when unknown. */
export function shareLeft(from: CpuSample | null, to: CpuSample | null, cores = os.availableParallelism()): { share: number; others: number } {
  if (!from || !to || to.wall <= from.wall) return { share: 1, others: 0 };
  // Cores' worth of CPU that other processes kept busy over the window.
  const others = Math.max(0, to.machine - from.machine - (to.browser - from.browser)) / (to.wall - from.wall);
  return { share: Math.min(1, Math.max(0.05, (cores - others) / cores)), others };
}
