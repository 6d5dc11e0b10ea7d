// Opening a link: decode it with the kernel and replay its gait for `REPLAY_SECONDS`, exactly as
// `sanwalk replay CODE` does (its default --seconds 20, at the link's step length, else
// `target`). Takes the kernel as an argument so the share worker and the unit tests run the
// same code.
import type * as Kernel from './kernel';
import { SPECS, isSettingError, parseSetting } from './settings';
import { decodeLink, type LinkError, type RunKey } from './link';

type KernelApi = Pick<typeof Kernel, 'decodeCode' | 'replay' | 'metricsLen' | 'excludedReasonName' | 'metricsAt' | 'targetRange' | 'kernelFacts'>;

export type LoadedLink = { ok: true; code: string; genome: Uint8Array; settings: Partial<Record<RunKey, string>>; target: number; metrics: Kernel.GaitMetrics } | { ok: false; error: LinkError };

/** The replay metrics of one genome, by name. */
export function replayMetrics(k: KernelApi, genome: Uint8Array, target: number): Kernel.GaitMetrics {
  return k.metricsAt(k.replay(genome, target, k.kernelFacts().replaySeconds), 0, k.metricsLen(), (c) => k.excludedReasonName(c));
}

/** Decodes a link and replays its gait; never throws for any text. */
export function loadLink(k: KernelApi, text: unknown, target: number): LoadedLink {
  const link = decodeLink(text, k.decodeCode);
  if (!link.ok) return link;
  const [min, max] = k.targetRange();
  const step = link.settings.step === undefined ? null : parseSetting({ ...SPECS.target, min, max }, link.settings.step, 'step');
  const at = step !== null && !isSettingError(step) ? step : target;
  return { ...link, target: at, metrics: replayMetrics(k, link.genome, at) };
}
