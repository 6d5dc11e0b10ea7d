// A run's archive of distinct walks, as the GA loop and the gallery see it: created when a run
// starts, fed each evaluated generation, asked for its gallery at the end. The archive itself
// is the kernel's (MAP-Elites over cadence and knee flexion range, docs/interface.md), so its
// gallery is the one `sanwalk evolve --out` writes; this class only holds its handle.
import { Metric, REPLAY_SECONDS, metricsAt, setMetricNames, type GaitMetrics } from '../engine/kernel';
import type { HelperKernel } from './helper';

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
}

export class RunArchive {
  private freed = false;
  private size_ = 0;

  private constructor(
    private readonly helper: HelperKernel,
    private readonly id: number,
    private readonly genomeBytes: number,
    private readonly metricsLen: number,
    readonly target: number,
  ) {}

  static async create(helper: HelperKernel, target: number, seconds: number): Promise<RunArchive> {
    const [{ genomeBytes, metricsLen, metricNames }, id] = await Promise.all([helper.sizes(), helper.archiveCreate(target, seconds)]);
    setMetricNames(metricNames);
    return new RunArchive(helper, id, genomeBytes, metricsLen, target);
  }

  /** An archive saved with `parts()` (a saved run carries it so its gallery survives). */
  static async restore(helper: HelperKernel, target: number, seconds: number, parts: { genomes: Uint8Array; metrics: Float64Array }): Promise<RunArchive> {
    const [{ genomeBytes, metricsLen, metricNames }, id] = await Promise.all([helper.sizes(), helper.archiveRestore(target, seconds, parts.genomes, parts.metrics)]);
    setMetricNames(metricNames);
    const archive = new RunArchive(helper, id, genomeBytes, metricsLen, target);
    archive.size_ = parts.genomes.length / genomeBytes;
    return archive;
  }

  /** Distinct walks filed so far (the run's diversity). */
  get size(): number {
    return this.size_;
  }

  /** Files one evaluated generation (its genomes and the metrics `evaluate` gave them). */
  async update(population: Uint8Array, metrics: Float64Array): Promise<number> {
    this.size_ = await this.helper.archiveUpdate(this.id, population, metrics);
    return this.size_;
  }

  /** Up to `max` walks, fittest first, pairwise differing by more than 10% in cadence or knee
   *  flexion range, each at the target step length within 10% (the kernel's rule). */
  async gallery(max = GALLERY_MAX): Promise<GalleryEntry[]> {
    const parts = await this.helper.archiveGallery(this.id, max);
    const genomes = parts.codes.map((_, i) => parts.genomes.slice(i * this.genomeBytes, (i + 1) * this.genomeBytes));
    // Each card shows the walk's 20 s replay, the numbers its link and `sanwalk replay` show.
    const replays = await Promise.all(genomes.map((g) => this.helper.replay(g.slice(), this.target, REPLAY_SECONDS)));
    const reasons = new Map<number, string>();
    for (const r of replays) {
      const code = r[Metric.excluded]!;
      if (code !== 0 && !reasons.has(code)) reasons.set(code, await this.helper.excludedReasonName(code));
    }
    const reason = (code: number): string => reasons.get(code) ?? '';
    return parts.codes.map((code, i) => ({
      rank: i,
      genome: genomes[i]!,
      code,
      // Gallery walks are never excluded in their trial (the archive files only walks).
      metrics: metricsAt(parts.metrics, i, this.metricsLen, () => ''),
      replay: metricsAt(replays[i]!, 0, this.metricsLen, reason),
    }));
  }

  parts(): Promise<{ genomes: Uint8Array; metrics: Float64Array }> {
    return this.helper.archiveParts(this.id);
  }

  free(): void {
    if (this.freed) return;
    this.freed = true;
    void this.helper.archiveFree(this.id).catch(() => undefined);
  }
}
