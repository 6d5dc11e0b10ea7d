// A run's gallery: the distinct walks of the run's archive. The archive is the kernel's, inside
// the run's `Evolution` in the service instance (MAP-Elites over cadence and knee flexion range,
// docs/interface.md), so the gallery is the one `sanwalk evolve --out` writes.
import type { KernelApi } from '../../evolve/worker/facade';
import type { EvolutionRun } from '../../evolve/page/evolution-run';
import { Metric, kernelFacts, metricsAt, type GaitMetrics } from '../../lib/kernel-facts';

/** The most walks a gallery shows (the native `evolve --out` gallery has as many). */
export const GALLERY_MAX = 8;

export interface GalleryEntry {
  /** Place in the gallery, fittest first (0-based). */
  rank: number;
  genome: Uint8Array;
  code: string;
  /** The archive's numbers: the GA's evaluation (10 s trial), what the archive ranks by. */
  metrics: GaitMetrics;
  /** The walk's 20 s replay (`sanwalk replay CODE`): what the gallery card shows. */
  replay: GaitMetrics;
  /** The same replay's gait cycle (`gaitCycle()`: hip and knee over a stride, the normal band). */
  cycle: Float64Array;
}

/** The service calls a gallery needs beyond the run (a walk's replay and its reason's name). */
export type GalleryService = Pick<KernelApi, 'replay' | 'excludedReasonName' | 'gaitCycle'>;

/** Up to `max` walks of the run's archive, fittest first, pairwise different patterns (knee
 *  curves at least 8° RMS apart or hip curves 6°), each honest at the target step length and
 *  stable (the kernel's rule), each with its 20 s replay and gait cycle (what the card shows). */
export async function galleryOf(run: EvolutionRun, helper: GalleryService, max = GALLERY_MAX): Promise<GalleryEntry[]> {
  const parts = await run.gallery(max);
  const target = run.settings.target;
  const stride = parts.codes.length > 0 ? parts.metrics.length / parts.codes.length : 0;
  const genomeBytes = parts.codes.length > 0 ? parts.genomes.length / parts.codes.length : 0;
  const genomes = parts.codes.map((_, i) => parts.genomes.slice(i * genomeBytes, (i + 1) * genomeBytes));
  // Each card shows the walk's 20 s replay, the numbers its link and `sanwalk replay` show.
  const replays = await Promise.all(genomes.map((g) => helper.replay(g.slice(), target, kernelFacts().replaySeconds)));
  const cycles = await Promise.all(genomes.map((g) => helper.gaitCycle(g.slice(), target, kernelFacts().replaySeconds)));
  const reasons = new Map<number, string>();
  for (const r of replays) {
    const code = r[Metric.excluded]!;
    if (code !== 0 && !reasons.has(code)) reasons.set(code, await helper.excludedReasonName(code));
  }
  const reason = (code: number): string => reasons.get(code) ?? '';
  return parts.codes.map((code, i) => ({
    rank: i,
    genome: genomes[i]!,
    code,
    // Gallery walks are never excluded in their trial (the archive files only walks).
    metrics: metricsAt(parts.metrics, i, stride, () => ''),
    replay: metricsAt(replays[i]!, 0, stride, reason),
    cycle: cycles[i]!,
  }));
}
