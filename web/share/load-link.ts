// Opening a link: read it, have the kernel decode its genome and replay its gait for the
// kernel's replay seconds, exactly as `sanwalk replay CODE` does (its default --seconds 20, at
// the link's step length, else `target`). The kernel is an argument (the page's service
// instance, or the facade in the unit tests), so both run the same code. Never throws: every
// bad link is a LinkError saying what is wrong.
import type { GaitMetrics } from '../lib/kernel-facts';
import { SPECS, isSettingError, parseSetting } from '../evolve/shared/settings';
import { errorMessage } from '../lib/errors';
import { isLinkError, readLink, type LinkError, type RunKey } from './link';

/** The kernel calls opening a link needs (the service's, which answer later, or in place). */
export interface LinkKernel {
  decodeCode(code: string): Promise<Uint8Array>;
  replayMetrics(genome: Uint8Array, target: number): Promise<GaitMetrics>;
  targetRange(): Promise<[number, number]>;
}

export type LoadedLink = { ok: true; code: string; genome: Uint8Array; settings: Partial<Record<RunKey, string>>; target: number; metrics: GaitMetrics } | { ok: false; error: LinkError };

/** Decodes a link and replays its gait; never rejects for any text. */
export async function loadLink(k: LinkKernel, text: unknown, target: number): Promise<LoadedLink> {
  const read = readLink(text);
  if (isLinkError(read)) return { ok: false, error: read };
  if (read.code === '') return { ok: false, error: { key: 'linkNoGait', values: {} } };
  let genome: Uint8Array;
  try {
    genome = await k.decodeCode(read.code);
  } catch (error) {
    // The kernel's message says what is wrong (length, character, checksum, version).
    return { ok: false, error: { key: 'linkBadCode', values: { reason: errorMessage(error) } } };
  }
  try {
    const [min, max] = await k.targetRange();
    const step = read.settings.step === undefined ? null : parseSetting({ ...SPECS.target, min, max }, read.settings.step, 'step');
    const at = step !== null && !isSettingError(step) ? step : target;
    return { ok: true, code: read.code, genome, settings: read.settings, target: at, metrics: await k.replayMetrics(genome.slice(), at) };
  } catch (error) {
    return { ok: false, error: { key: 'errorGeneric', values: { message: errorMessage(error) } } };
  }
}
