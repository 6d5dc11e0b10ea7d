// The example walk the page opens on when its URL names no genome: of the committed
// paper-budget walks (`sanwalk paper --seed 1`, docs/runs/paper-seed1.json), the one that walks
// and keeps walking for 120 s whose gait is closest to a person's by the kernel's own measure
// (`human_rms`, its replay's RMS distance from the normal hip and knee curves, degrees). Chosen
// at build time (vite.config.ts), so regenerating docs/runs changes the example with no edit.
import fs from 'node:fs';
import path from 'node:path';

export const EXAMPLE_RUNS = 'docs/runs/paper-seed1.json';

/** The most human walk of `runs` (the paper command's JSON), or null if none walks. */
export function pickExample(runs) {
  let best = null;
  for (const r of runs) {
    const human = r?.replay?.human_rms;
    if (!r?.walked || !r?.stable_120s || typeof r.code !== 'string' || typeof human !== 'number') continue;
    if (!best || human < best.humanRms) best = { code: r.code, target: r.target, humanRms: human, stepLength: r.replay.step_length };
  }
  return best;
}

/** The example from the committed file under `root`. */
export function exampleWalk(root) {
  const file = path.join(root, EXAMPLE_RUNS);
  return { file, example: pickExample(JSON.parse(fs.readFileSync(file, 'utf8'))) };
}
