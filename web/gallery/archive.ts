// A run's archive of distinct walks, as the GA loop and the gallery see it: created when a run
// starts, fed each evaluated generation, asked for its gallery at the end. The archive itself
// is the kernel's (MAP-Elites over cadence and knee flexion range, docs/interface.md), so its
// gallery is the one `sanwalk evolve --out` writes; this class only holds its handle.
import { metricsAt, type GaitMetrics } from '../engine/kernel';
import type { HelperKernel } from './helper';

/** The most walks a gallery shows (the native `evolve --out` gallery has as many). */
export const GALLERY_MAX = 8;

export interface GalleryEntry {
  /** Place in the gallery, fittest first (0-based). */
  rank: number;
  genome: Uint8Array;
  code: string;
  metrics: GaitMetrics;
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
    const [{ genomeBytes, metricsLen }, id] = await Promise.all([helper.sizes(), helper.archiveCreate(target, seconds)]);
    return new RunArchive(helper, id, genomeBytes, metricsLen, target);
  }

  /** An archive saved with `parts()` (a saved run carries it so its gallery survives). */
  static async restore(helper: HelperKernel, target: number, seconds: number, parts: { genomes: Uint8Array; metrics: Float64Array }): Promise<RunArchive> {
    const [{ genomeBytes, metricsLen }, id] = await Promise.all([helper.sizes(), helper.archiveRestore(target, seconds, parts.genomes, parts.metrics)]);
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
    return parts.codes.map((code, i) => ({
      rank: i,
      genome: parts.genomes.slice(i * this.genomeBytes, (i + 1) * this.genomeBytes),
      code,
      // Gallery walks are never excluded (the archive files only walks), so no reason names.
      metrics: metricsAt(parts.metrics, i, this.metricsLen, () => ''),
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
