// What a run tells the page (run-controller.ts drives it): its states, each generation's event,
// the checkpoint it can be resumed from, and the status tests read on `window.__sanwalk`.
import type { ArchiveParts } from '../worker/facade';
import type { Breeding } from '../worker/kernel/run';
import type { GaitMetrics, Trial } from '../../lib/kernel-facts';
import type { Settings } from '../shared/settings';
import type { EvolutionRun, GaStart } from './evolution-run';
import type { RunHistory, HistoryPoint } from './history';
import type { WorkerFault } from './pool';
import type { RunPick } from './picks';

export type RunState = 'loading' | 'ready' | 'running' | 'paused' | 'done' | 'error';

/** An unfinished run as saved: resuming evaluates `start` and continues to the same result. */
export interface RunCheckpoint {
  settings: Settings;
  start: GaStart;
  /** Generations 0 .. start.generation-1. */
  readonly history: readonly HistoryPoint[];
  /** Code of the best genome of the last completed generation. */
  bestCode: string;
  /** The run's archive parts (EvolutionRun.archive()) so a resumed run keeps its gallery. */
  archive?: ArchiveParts;
  /** The run's picks ("Breed from these"), made and still to come, read when it is saved. */
  readonly picks?: readonly RunPick[];
  /** The run's generations when it was saved: `settings.generations` (the asked number, which
   *  links keep) plus `moreGenerations()` for each pick at an end it went on past. Absent in a
   *  checkpoint saved before runs went on past their end: the asked number. */
  generations?: number;
}

export interface GenerationEvent {
  generation: number;
  /** The run's generations now (more than asked once a pick at an end went on past it). */
  generations: number;
  best: number;
  mean: number;
  bestMetrics: GaitMetrics;
  /** The best's metrics as the kernel gave them (`metricsLen()` f64s; for export). */
  bestMetricsRaw: Float64Array;
  bestGenome: Uint8Array;
  bestCode: string;
  evaluationsPerSecond: number;
  /** Estimated seconds until the run ends. */
  eta: number;
  /** Distinct walks in the run's gait archive so far. */
  archived: number;
  /** Individuals excluded by exclusion code (index 0: not excluded). */
  excluded: number[];
  /** The whole generation's metrics, `metricsLen()` f64s per individual in population order (the
   *  population view's dots). Read it, do not keep or change it. */
  metrics: Float64Array;
  /** How many of this generation's first individuals are the person's picks (it was bred from
   *  them; 0 otherwise). */
  picked: number;
  /** The run's trial as the kernel made it (its step length is what every view draws against). */
  trial: Trial;
  /** How the next generation was bred from this one (the kernel's record of its selection,
   *  crossover and mutation), or null after the last. */
  breeding: Breeding | null;
  /** Where to resume if the page goes away now (null once the last generation is done). */
  checkpoint: RunCheckpoint | null;
}

export interface RunListener {
  state?(state: RunState, error?: Error): void;
  generation?(event: GenerationEvent): void;
  /** A worker stopped and its work was redone on a fresh one (the result is unchanged). */
  fault?(fault: WorkerFault): void;
  /** Favourites were picked ("Breed from these"): the run's checkpoint now carries them. A pick
   *  at an ended run is told once the run has bred past the end, with the checkpoint of the
   *  generation bred from them. */
  picked?(pick: RunPick, checkpoint: RunCheckpoint | null): void;
}

/** What tests read on `window.__sanwalk`: a frozen snapshot, replaced on every change. */
export interface RunStatus {
  readonly state: RunState;
  readonly generation: number;
  readonly generations: number;
  readonly history: readonly Readonly<HistoryPoint>[];
  readonly bestCode: string;
  readonly workerEvaluations: readonly number[];
  /** Evaluations this run did not make because it knew their outcome (beside
   *  `workerEvaluations`, every individual of every generation evaluated here). */
  readonly evaluationsSaved: number;
  readonly bestMetrics: Readonly<GaitMetrics> | null;
  readonly error: string;
  /** Workers replaced after a fault since the page loaded. */
  readonly workerFaults: number;
  /** The generation a restored run resumes at (-1 if this run was not restored). */
  readonly resumedFrom: number;
  /** The run's picks as `sanwalk evolve --picks` takes them ('' if none). */
  readonly picks: string;
  /** Per generation of this page's run: the time left it predicted and the running time (s) when
   *  it did (tests compare the prediction with what came). */
  readonly timing: readonly Readonly<{ generation: number; eta: number; elapsed: number; work: number; simulated: number }>[];
}

/** A checkpoint whose history is made from the run's when it is read (when it is saved), and is
 *  the history up to its own generation however far the run has gone since. It keeps no points
 *  of its own: the page holds on to the last generation's event, and a history copied into it
 *  would be the run's whole history again, growing with the run. */
export function checkpointOf(
  settings: Settings,
  start: GaStart,
  history: RunHistory,
  bestCode: string,
  run: EvolutionRun | null,
  total = run?.totalGenerations ?? settings.generations,
): RunCheckpoint {
  const done = start.generation;
  return {
    settings: { ...settings },
    start,
    get history() {
      return history.points(done);
    },
    bestCode,
    generations: total,
    // The picks when saved: one made while paused at this checkpoint is in it.
    get picks() {
      return run?.picks ?? [];
    },
  };
}
