// The footprints of a walk are the kernel's landings (`steps()`, docs/interface.md): each step
// with its kernel step length, and each fault (stumble, scuff, stutter) marked apart, so what
// the view shows is what the metrics count. Nothing here recounts steps from the trajectory.
import { Landing, landingsOf, type KernelLanding } from '../../lib/kernel-facts';

/** One landing to mark on the ground. */
export interface Footprint extends KernelLanding {
  /** A step (labelled with its length) or a fault (a small mark, no label). */
  step: boolean;
}

/** The footprints of a `steps()` array, in time order (the kernel lists replants nowhere). */
export function footprintsOf(steps: Float64Array): Footprint[] {
  return landingsOf(steps)
    .filter((l) => l.kind !== Landing.replant)
    .map((l) => ({ ...l, step: l.kind === Landing.step }));
}

/** How many of each a walk's footprints hold. */
export function footprintCounts(prints: readonly Footprint[]): { steps: number; faults: number } {
  const steps = prints.filter((p) => p.step).length;
  return { steps, faults: prints.length - steps };
}
