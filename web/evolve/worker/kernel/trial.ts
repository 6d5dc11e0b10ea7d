// The run's trial (wasm/bindings/src/trial.rs, kernel::trial::Trial): what every genome of a
// run is evaluated at, made and checked by the kernel. Across threads it is its numbers (`Trial`
// in lib/kernel-facts.ts); where a kernel runs it is the kernel's own object, made once
// (`holdTrial`) and used for every chunk.
import * as raw from '../../../../wasm/pkg/sanwalk_wasm.js';
import { NO_STYLE, type Style, type Trial } from '../../../lib/kernel-facts';
import { assertReady, said } from './ready';

/** The kernel's trial, held where a kernel runs: free it when done (`free()`). */
export type KernelTrial = raw.Trial;

/** The kernel's trial from a trial's numbers, checked as the kernel checks a new one. */
export function holdTrial(t: Trial): KernelTrial {
  return said(() => new raw.Trial(t.target, t.seconds, t.cadence, t.kneeLift));
}

/** A kernel trial's numbers, as they cross threads. */
export function trialOf(held: KernelTrial): Trial {
  return { target: held.target, seconds: held.seconds, cadence: held.cadence ?? null, kneeLift: held.kneeLift ?? null };
}

/** A trial made and checked by the kernel: the asked step length (m), the simulated seconds of
 *  each evaluation and the style targets (none by default). A run makes its own
 *  (`Evolution.trial()`); this one is for evaluations outside a run (tests, the bench). */
export function trial(target: number, seconds: number, style: Style = NO_STYLE): Trial {
  const held = holdTrial({ target, seconds, cadence: style.cadence, kneeLift: style.kneeLift });
  try {
    return trialOf(held);
  } finally {
    held.free();
  }
}

/** Metrics of each genome in a trial, `metricsLen()` f64s each, in population order: in the
 *  kernel's held trial, or (tests, the bench) in one made from `at`'s numbers for this call. */
export function evaluate(genomes: Uint8Array, at: KernelTrial | Trial): Float64Array {
  assertReady();
  if (at instanceof raw.Trial) return at.evaluate(genomes);
  const held = holdTrial(at);
  try {
    return held.evaluate(genomes);
  } finally {
    held.free();
  }
}

/** Whether a genome walks at `target`: its 20 s replay is not excluded, takes at least 15 steps,
 *  its step length is within 5% of the target and no landing after 2 s is a fault (the kernel
 *  decides, as natively). */
export function walks(genome: Uint8Array, target: number): boolean {
  assertReady();
  return raw.walks(genome, target);
}
