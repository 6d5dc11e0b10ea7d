// The page's registry of what the kernel told it: the metric and trace column names with their
// positions, the kernel's facts (paper step lengths, seconds, exclusion reasons, frame layout,
// body lengths) and the plain shapes its answers come in (metrics by name, landings, the gait
// cycle). Filled by `initKernel*` on a thread with a kernel (kernel.ts) and, on the page's main
// thread, which has none, from what its workers report. Imports no wasm, so any thread may use it.

/**
 * The page's name for each of the kernel's metrics (`metricNames()`, the kernel's METRIC_NAMES).
 * Names only: the positions come from the kernel at init (`setMetricNames`), so nothing in web/
 * knows where a metric sits. Units as the kernel gives them: lengths in m, angles in degrees
 * except `kneeRange` (radians), shares 0..1, counts whole numbers.
 */
export const METRIC_KERNEL_NAMES = {
  fitness: 'fitness',
  distance: 'distance',
  steps: 'steps',
  stepLength: 'step_length',
  excluded: 'excluded',
  survived: 'time',
  cadence: 'cadence',
  kneeRange: 'knee_range',
  clearance: 'clearance',
  speed: 'speed',
  swingKneePeak: 'swing_knee_peak',
  kneeAtStrike: 'knee_at_strike',
  stanceKnee: 'stance_knee',
  midSwingClearance: 'mid_swing_clearance',
  clearedShare: 'cleared_share',
  scuffShare: 'scuff_share',
  stumbles: 'stumbles',
  scuffs: 'scuffs',
  stutters: 'stutters',
  replants: 'replants',
  lateFaults: 'late_faults',
  asymmetry: 'asymmetry',
  stepCv: 'step_cv',
  stanceShare: 'stance_share',
  hipRms: 'hip_rms',
  kneeRms: 'knee_rms',
  humanRms: 'human_rms',
  // The torque holding the never-tilting pelvis upright that the hips did not balance (N m).
  pelvisTorque: 'pelvis_torque',
  // Shape only: people's stance stretched over the walk's (humanRms is timed as people are).
  humanShapeRms: 'human_shape_rms',
  ankleRms: 'ankle_rms',
  // People's toe-off at this walk's step (share of the stride), beside stanceShare.
  peopleToeOff: 'people_toe_off',
  doubleSupportShare: 'double_support_share',
  doubleSupportStrideShare: 'double_support_stride_share',
  kneeAtToeOff: 'knee_at_toe_off',
  loadingResponseFlexion: 'loading_response_flexion',
  heelFirstShare: 'heel_first_share',
  toeLastShare: 'toe_last_share',
  heelToeShare: 'heel_toe_share',
  requiredFrictionMax: 'required_friction_max',
  requiredFrictionMedian: 'required_friction_median',
  pushOffPlantarflexion: 'push_off_plantarflexion',
  slips: 'slips',
  // The walk's pattern (the gallery's "different"): hip and knee at every 10% of the stride.
  strides: 'strides',
  hipCycle0: 'hip_cycle_0',
  hipCycle10: 'hip_cycle_10',
  hipCycle20: 'hip_cycle_20',
  hipCycle30: 'hip_cycle_30',
  hipCycle40: 'hip_cycle_40',
  hipCycle50: 'hip_cycle_50',
  hipCycle60: 'hip_cycle_60',
  hipCycle70: 'hip_cycle_70',
  hipCycle80: 'hip_cycle_80',
  hipCycle90: 'hip_cycle_90',
  kneeCycle0: 'knee_cycle_0',
  kneeCycle10: 'knee_cycle_10',
  kneeCycle20: 'knee_cycle_20',
  kneeCycle30: 'knee_cycle_30',
  kneeCycle40: 'knee_cycle_40',
  kneeCycle50: 'knee_cycle_50',
  kneeCycle60: 'knee_cycle_60',
  kneeCycle70: 'knee_cycle_70',
  kneeCycle80: 'knee_cycle_80',
  kneeCycle90: 'knee_cycle_90',
} as const;

export type MetricKey = keyof typeof METRIC_KERNEL_NAMES;
export const METRIC_KEYS = Object.keys(METRIC_KERNEL_NAMES) as MetricKey[];

let metricTable: { names: readonly string[]; index: Record<MetricKey, number> } | null = null;
let namesKnown: () => void = () => undefined;
const namesReady = new Promise<void>((resolve) => (namesKnown = resolve));

/** Whether the metric table is set (on the main thread: once the worker pool has started). */
export function metricNamesKnown(): boolean {
  return metricTable !== null;
}

/** Resolves once the metric table is set. */
export function whenMetricNames(): Promise<void> {
  return namesReady;
}

/**
 * Builds the metric index table from the kernel's names (in order). Called by `initKernel*`
 * with the kernel's own `metricNames()`, and on the page's main thread (which has no kernel) by
 * the worker pool with the names its workers report. Throws if the kernel lacks a metric the page
 * knows, or if a different table was already set.
 */
export function setMetricNames(names: readonly string[]): void {
  if (metricTable) {
    const same = metricTable.names.length === names.length && metricTable.names.every((n, i) => n === names[i]);
    if (!same) throw new Error(`the kernel's metric names changed: ${metricTable.names.join(',')} then ${names.join(',')}`);
    return;
  }
  const index = {} as Record<MetricKey, number>;
  for (const key of METRIC_KEYS) {
    const at = names.indexOf(METRIC_KERNEL_NAMES[key]);
    if (at < 0) throw new Error(`the kernel has no metric "${METRIC_KERNEL_NAMES[key]}" (it has ${names.join(', ')})`);
    index[key] = at;
  }
  metricTable = { names: Object.freeze([...names]), index: Object.freeze(index) };
  namesKnown();
}

function table(): { names: readonly string[]; index: Record<MetricKey, number> } {
  if (!metricTable) throw new Error('metric names are not known yet: initKernel()/initKernelSync() or WorkerPool.create() first');
  return metricTable;
}

/** The kernel's metric names in order, as set at init. */
export function metricNamesInOrder(): readonly string[] {
  return table().names;
}

/** Indices into one individual's metrics (`metricsLen()` f64s each), read from the table the
 *  kernel's `metricNames()` gave at init. */
export const Metric: Readonly<Record<MetricKey, number>> = Object.freeze(
  Object.defineProperties({}, Object.fromEntries(METRIC_KEYS.map((key) => [key, { enumerable: true, get: () => table().index[key] }]))) as Record<MetricKey, number>,
);

/** The page's name for each column of a trajectory frame (the kernel's `Frame::COLUMNS`, from
 *  `traceColumnNames()`). Names only: positions come from the kernel (`frameLayout`). */
export const TRACE_KERNEL_NAMES = {
  t: 't',
  stance: 'stance',
  hipX: 'hip_x',
  hipY: 'hip_y',
  kneeLX: 'knee_l_x',
  kneeLY: 'knee_l_y',
  footLX: 'foot_l_x',
  footLY: 'foot_l_y',
  kneeRX: 'knee_r_x',
  kneeRY: 'knee_r_y',
  footRX: 'foot_r_x',
  footRY: 'foot_r_y',
  hipL: 'hip_l',
  kneeL: 'knee_l',
  hipR: 'hip_r',
  kneeR: 'knee_r',
} as const;

export type TraceKey = keyof typeof TRACE_KERNEL_NAMES;

/** What a scene needs to draw the kernel's frames: where each column sits, how many there are,
 *  and the body's segment lengths (m). Plain data, so it crosses to a render worker. */
export interface FrameLayout {
  columns: number;
  at: Record<TraceKey, number>;
  thigh: number;
  shin: number;
  /** Half the hip joints' distance and the visual toe (the BVH's, kernel::export). */
  hipHalfWidth: number;
  toe: number;
}

/** Facts only the kernel knows, read once from its bindings and carried to threads without one
 *  (the page's main thread gets them from its workers). */
export interface KernelFacts {
  /** The paper's step lengths (m), as `sanwalk paper` runs them. */
  paperSteps: number[];
  /** Simulated seconds of an evaluation in the GA, of the replay every shown number comes from
   *  (`sanwalk replay`'s default), and of the stability check. */
  evaluationSeconds: number;
  replaySeconds: number;
  /** The start (s): faults before it do not count; step length and cadence are over the steps
   *  after it. */
  settleSeconds: number;
  stableSeconds: number;
  /** Physics steps per simulated second. */
  rateHz: number;
  /** Above this cadence (steps/min) a walk is a hurried shuffle (kernel::eval::HURRIED_CADENCE). */
  hurriedCadence: number;
  /** The fitness's tempo without an asked cadence (steps/min) and the band around it (relative)
   *  within which a walk is at a human tempo (kernel::eval::NATURAL_CADENCE, TEMPO_BAND). */
  naturalCadence: number;
  tempoBand: number;
  /** The kernel's exclusion reasons by code (0: none). */
  exclusionReasons: string[];
  layout: FrameLayout;
  /** How many generations a run goes on for when the person breeds from favourites at its end
   *  (`moreGenerations()`, kernel::run::MORE_GENERATIONS). */
  moreGenerations: number;
}

export function layoutOf(names: readonly string[], body: ArrayLike<number>): FrameLayout {
  const at = {} as Record<TraceKey, number>;
  for (const key of Object.keys(TRACE_KERNEL_NAMES) as TraceKey[]) {
    const i = names.indexOf(TRACE_KERNEL_NAMES[key]);
    if (i < 0) throw new Error(`the kernel's frames have no column "${TRACE_KERNEL_NAMES[key]}" (they have ${names.join(', ')})`);
    at[key] = i;
  }
  return { columns: names.length, at, thigh: body[0]!, shin: body[1]!, hipHalfWidth: body[2]!, toe: body[3]! };
}

let facts: KernelFacts | null = null;

/** Sets the kernel's facts: read from the kernel at init, or on a thread without a kernel what
 *  its workers reported. */
export function setKernelFacts(f: KernelFacts): void {
  facts ??= f;
}

/** The kernel's facts: on a thread with a kernel once it is initialised, elsewhere once a worker
 *  reported them (the pool or the service started). */
export function kernelFacts(): KernelFacts {
  if (!facts) throw new Error('the kernel facts are not known yet: initKernel()/initKernelSync() or WorkerPool.create() first');
  return facts;
}

/** Whether the kernel's facts are known on this thread. */
export function kernelFactsKnown(): boolean {
  return facts !== null;
}

/** One individual's metrics, by name (every metric of `METRIC_KERNEL_NAMES`), and the
 *  exclusion reason's name ('' when not excluded). */
export type GaitMetrics = Record<MetricKey, number> & { excludedReason: string };

/** Kinds of landing in `steps()`' fifth column (kernel::sim::Landing). */
export const Landing = { step: 0, stumble: 1, scuff: 2, stutter: 3, replant: 4 } as const;

/** f64s per landing in `steps()`: time, side, x, step length, kind. */
export const STEP_COLUMNS = 5;

/** One landing of the swing foot as the kernel classified it. */
export interface KernelLanding {
  t: number;
  side: 0 | 1;
  /** x of the landed foot (m). */
  x: number;
  /** Forward distance from the stance foot's footprint (m); the step length for a step. */
  length: number;
  kind: number;
}

/** The rows of a `steps()` array. */
export function landingsOf(steps: Float64Array): KernelLanding[] {
  const out: KernelLanding[] = [];
  for (let i = 0; i + STEP_COLUMNS <= steps.length; i += STEP_COLUMNS) {
    out.push({ t: steps[i]!, side: steps[i + 1]! >= 0.5 ? 1 : 0, x: steps[i + 2]!, length: steps[i + 3]!, kind: steps[i + 4]! });
  }
  return out;
}

/** The style targets beside the step length (`sanwalk evolve --cadence --knee-lift`): null
 *  where not asked. */
export interface Style {
  /** Steps per minute. */
  cadence: number | null;
  /** Swing knee peak, degrees. */
  kneeLift: number | null;
}

/** No style asked: the fitness's own natural cadence and knee lift. */
export const NO_STYLE: Style = { cadence: null, kneeLift: null };

/** A run's trial (kernel::trial::Trial) as its numbers cross threads: the asked step length (m),
 *  each evaluation's simulated seconds, the asked cadence and knee lift (null where not asked).
 *  Made and checked by the kernel once per run (`Evolution.trial()`); each worker that evaluates
 *  the run's generations makes its own kernel `Trial` from it once, and it comes back with their
 *  metrics: the kernel refuses a generation evaluated at another. */
export interface Trial {
  target: number;
  seconds: number;
  cadence: number | null;
  kneeLift: number | null;
}

/** One generation's metrics (`metricsLen()` f64s per genome, in order) and the trial the workers
 *  evaluated them at. */
export interface Evaluated {
  trial: Trial;
  metrics: Float64Array;
}

/** The fitness column (metric 0) of a metrics array. */
export function fitnessOf(metrics: Float64Array, stride: number): Float64Array {
  const count = Math.floor(metrics.length / stride);
  const fitness = new Float64Array(count);
  for (let i = 0; i < count; i++) fitness[i] = metrics[i * stride + Metric.fitness]!;
  return fitness;
}

/** Named metrics of individual `index` in a metrics array. */
export function metricsAt(metrics: Float64Array, index: number, stride: number, reasonName: (code: number) => string): GaitMetrics {
  const { index: at } = table();
  const m = {} as GaitMetrics;
  for (const key of METRIC_KEYS) m[key] = metrics[index * stride + at[key]]!;
  m.excludedReason = m.excluded === 0 ? '' : reasonName(m.excluded);
  return m;
}

/** Where a run's picks reach (`picksReach`). */
export interface PicksReach {
  /** The run's generations with the kept picks: the asked number, plus `moreGenerations()` for
   *  each kept pick at an end. */
  generations: number;
  /** Per pick, in order: whether the run gets to its generation (false: past the end). */
  kept: boolean[];
}

/** One stride of a walk, in degrees, at `points` places 0, 100/points, … % from heel strike. */
export interface GaitCycle {
  points: number;
  /** Share of the stride in stance (the reference is aligned to this toe-off). */
  stanceShare: number;
  /** Half-width of the normal band (degrees). */
  bandHalfWidth: number;
  /** Per leg, NaN where the leg has no stride. */
  hipL: Float64Array;
  kneeL: Float64Array;
  hipR: Float64Array;
  kneeR: Float64Array;
  normalHip: Float64Array;
  normalKnee: Float64Array;
}

/** Reads `gaitCycle()`' array: [points, stanceShare, bandHalfWidth, hipL…, kneeL…, hipR…,
 *  kneeR…, normalHip…, normalKnee…]. */
export function parseGaitCycle(a: Float64Array): GaitCycle {
  const points = Math.max(0, Math.floor(a[0] ?? 0));
  const part = (i: number): Float64Array => a.slice(3 + i * points, 3 + (i + 1) * points);
  if (a.length < 3 + 6 * points) throw new Error(`a gait cycle of ${points} points needs ${3 + 6 * points} numbers, got ${a.length}`);
  return { points, stanceShare: a[1]!, bandHalfWidth: a[2]!, hipL: part(0), kneeL: part(1), hipR: part(2), kneeR: part(3), normalHip: part(4), normalKnee: part(5) };
}
