// The kernel's constants and names (wasm/bindings/src/facts.rs): read once where a kernel starts
// and kept in the page's registry (lib/kernel-facts.ts), which threads without a kernel read.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { layoutOf, type KernelFacts } from '../../../lib/kernel-facts';
import { assertReady } from './ready';

/** The kernel's facts, as the registry keeps them. */
export function readFacts(): KernelFacts {
  const reasons: string[] = [];
  for (let c = 0; c < raw.exclusionCount(); c++) reasons.push(raw.excludedReasonName(c));
  const [naturalCadence, tempoBand] = raw.humanTempo();
  return {
    paperSteps: Array.from(raw.paperSteps()),
    evaluationSeconds: raw.evaluationSeconds(),
    replaySeconds: raw.replaySeconds(),
    settleSeconds: raw.settleSeconds(),
    stableSeconds: raw.stableSeconds(),
    rateHz: raw.rateHz(),
    hurriedCadence: raw.hurriedCadence(),
    naturalCadence: naturalCadence!,
    tempoBand: tempoBand!,
    exclusionReasons: reasons,
    layout: layoutOf(raw.traceColumnNames(), raw.bodyDimensions()),
    moreGenerations: raw.moreGenerations(),
  };
}

export function genomeBytes(): number {
  assertReady();
  return raw.genomeBytes();
}

export function metricsLen(): number {
  assertReady();
  return raw.metricsLen();
}

/** The kernel's metric names, in the order of an evaluation's metrics (METRIC_NAMES). */
export function metricNames(): string[] {
  assertReady();
  return raw.metricNames();
}

export function traceColumns(): number {
  assertReady();
  return raw.traceColumns();
}

/** The target step lengths (m) the kernel accepts, `[min, max]` (its `targetRange()`): the one
 *  bound the kernel, the CLI and the page's form share. */
export function targetRange(): [number, number] {
  assertReady();
  const [min, max] = raw.targetRange();
  return [min!, max!];
}

/** The style targets the kernel accepts: [cadence min, max] steps/min, [knee lift min, max]
 *  degrees (its `styleRanges()`, the `--cadence` and `--knee-lift` bounds). */
export function styleRanges(): [number, number, number, number] {
  assertReady();
  const [c0, c1, k0, k1] = raw.styleRanges();
  return [c0!, c1!, k0!, k1!];
}

export function excludedReasonName(code: number): string {
  assertReady();
  return raw.excludedReasonName(code);
}

/** "step", "stumble", "scuff", "stutter" or "replant". */
export function landingName(kind: number): string {
  assertReady();
  return raw.landingName(kind);
}

/** How many favourites one pick may hold (kernel::run::MAX_PICKS; `picks.ts` keeps it for link
 *  checks made before a kernel is loaded, and a unit test holds the two equal). */
export function maxPicks(): number {
  assertReady();
  return raw.maxPicks();
}

/** How many generations a run goes on for when the person breeds from favourites at its end
 *  (kernel::run::MORE_GENERATIONS; a thread without a kernel reads it in `kernelFacts()`). */
export function moreGenerations(): number {
  assertReady();
  return raw.moreGenerations();
}

export function networkFrameLen(): number {
  assertReady();
  return raw.networkFrameLen();
}

/** The 20 nodes' kernel names in node order (touch_l, hip_front_l, ..., knee_actuator_r). */
export function networkNodeNames(): string[] {
  assertReady();
  return raw.networkNodeNames();
}
