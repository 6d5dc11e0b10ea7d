// The kernel calls the gallery and paper mode need beyond the GA loop: the run's archive of
// distinct walks, whether a genome walks, the paper's pick, replays, trajectories and codes.
// `localHelper()` runs them on this thread's kernel (inside the helper worker, and in Node for
// the unit tests); the page talks to the same object in its own worker (helper-client.ts), so
// the archive lives apart from the GA's worker pool and survives a pool worker being replaced.
import {
  encodeCode,
  excludedReasonName,
  gaitArchiveFromParts,
  genomeBytes,
  metricsLen,
  metricNamesInOrder,
  newGaitArchive,
  pickWalker,
  replay,
  trajectory,
  walks,
  type GaitArchive,
} from '../engine/kernel';

/** A gallery as it crosses a worker boundary: genomes, their metrics and their codes, fittest first. */
export interface GalleryParts {
  genomes: Uint8Array;
  metrics: Float64Array;
  codes: string[];
}

/** Everything the gallery and paper mode ask the kernel; async so a worker can stand behind it. */
export interface HelperKernel {
  sizes(): Promise<{ genomeBytes: number; metricsLen: number; metricNames: string[] }>;
  /** A new archive for a run at `target` (evaluated for `seconds`); returns its handle. */
  archiveCreate(target: number, seconds: number): Promise<number>;
  /** An archive rebuilt from saved parts (`archiveParts`); returns its handle. */
  archiveRestore(target: number, seconds: number, genomes: Uint8Array, metrics: Float64Array): Promise<number>;
  /** Files one evaluated generation; returns the archive's size (distinct walks so far). */
  archiveUpdate(id: number, genomes: Uint8Array, metrics: Float64Array): Promise<number>;
  archiveGallery(id: number, max: number): Promise<GalleryParts>;
  archiveParts(id: number): Promise<{ genomes: Uint8Array; metrics: Float64Array }>;
  archiveFree(id: number): Promise<void>;
  walks(genome: Uint8Array, target: number): Promise<boolean>;
  pickWalker(genomes: Uint8Array, fitness: Float64Array, target: number, candidates: number): Promise<number>;
  replay(genome: Uint8Array, target: number, seconds: number): Promise<Float64Array>;
  trajectory(genome: Uint8Array, seconds: number, fps: number): Promise<Float64Array>;
  encodeCode(genome: Uint8Array): Promise<string>;
  excludedReasonName(code: number): Promise<string>;
}

/** The helper over the kernel on this thread (it must be initialised first). */
export function localHelper(): HelperKernel {
  const archives = new Map<number, GaitArchive>();
  let nextId = 1;
  const archive = (id: number): GaitArchive => {
    const a = archives.get(id);
    if (!a) throw new Error(`no gait archive ${id} (it was freed, or its worker restarted)`);
    return a;
  };
  const keep = (a: GaitArchive): number => {
    const id = nextId++;
    archives.set(id, a);
    return id;
  };
  return {
    sizes: async () => ({ genomeBytes: genomeBytes(), metricsLen: metricsLen(), metricNames: [...metricNamesInOrder()] }),
    archiveCreate: async (target, seconds) => keep(newGaitArchive(target, seconds)),
    archiveRestore: async (target, seconds, genomes, metrics) => keep(gaitArchiveFromParts(target, seconds, genomes, metrics)),
    archiveUpdate: async (id, genomes, metrics) => {
      const a = archive(id);
      a.update(genomes, metrics);
      return a.size();
    },
    archiveGallery: async (id, max) => {
      const a = archive(id);
      const genomes = a.galleryGenomes(max);
      const gb = genomeBytes();
      const codes: string[] = [];
      for (let i = 0; i < genomes.length / gb; i++) codes.push(encodeCode(genomes.slice(i * gb, (i + 1) * gb)));
      return { genomes, metrics: a.galleryMetrics(max), codes };
    },
    archiveParts: async (id) => ({ genomes: archive(id).genomes(), metrics: archive(id).metrics() }),
    archiveFree: async (id) => {
      archives.get(id)?.free();
      archives.delete(id);
    },
    walks: async (genome, target) => walks(genome, target),
    pickWalker: async (genomes, fitness, target, candidates) => pickWalker(genomes, fitness, target, candidates),
    replay: async (genome, target, seconds) => replay(genome, target, seconds),
    trajectory: async (genome, seconds, fps) => trajectory(genome, seconds, fps),
    encodeCode: async (genome) => encodeCode(genome),
    excludedReasonName: async (code) => excludedReasonName(code),
  };
}
