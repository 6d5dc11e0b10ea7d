#!/usr/bin/env node
// The honest-walk targets (issue "Walks that are what they claim") over the committed paper
// runs: the small budget (`sanwalk paper --pop 300 --gens 60 --seed S`, S = 1, 2, 3) and the
// full budget (`sanwalk paper --seed 1`), from their JSON in docs/runs. Prints one table of
// the targets, measured, and one row per walk.
//
//   node scripts/paper-targets.mjs          read docs/runs
//   node scripts/paper-targets.mjs --run    re-run the four paper runs first (a few minutes) and
//                                           write their JSON to docs/runs
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const runs = path.join(root, 'docs', 'runs');
const small = [1, 2, 3].map((s) => ({ file: `paper-small-seed${s}.json`, args: ['--pop', '300', '--gens', '60', '--seed', String(s)] }));
const full = { file: 'paper-seed1.json', args: ['--seed', '1'] };

/** Whole degrees, with no "-0" for a knee a hair past straight. */
const deg = (x) => (Math.round(x) === 0 ? '0' : x.toFixed(0));

if (process.argv.includes('--run')) {
  execFileSync('cargo', ['build', '--release', '--quiet', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-cli'], { cwd: root, stdio: 'inherit' });
  const bin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');
  for (const run of [...small, full]) {
    const t0 = Date.now();
    const out = execFileSync(bin, ['paper', ...run.args, '--json'], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 26 });
    fs.writeFileSync(path.join(runs, run.file), out);
    console.log(`sanwalk paper ${run.args.join(' ')}: ${((Date.now() - t0) / 1000).toFixed(0)} s`);
  }
}

const read = (file) => JSON.parse(fs.readFileSync(path.join(runs, file), 'utf8'));
const smallRows = small.flatMap((r, i) => read(r.file).map((row) => ({ ...row, seed: i + 1 })));
const fullRows = read(full.file).map((row) => ({ ...row, seed: 1 }));

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
/** Walks honestly at its target: 20 s replay within 5%, 15+ steps, no fault after 2 s. */
const honest = (r) => r.replay.walked && r.replay.steps >= 15 && Math.abs(r.replay.step_length - r.target) <= 0.05 * r.target && r.replay.late_faults === 0;
const cleared = (r) => r.replay.cleared_share >= 0.9;
/** Share of all strides (swings) over the walks whose foot cleared 1 cm at mid-swing. */
const clearedStrides = (rows) => rows.reduce((a, r) => a + r.replay.cleared_share * r.replay.steps, 0) / rows.reduce((a, r) => a + r.replay.steps, 0);
const natural = (r) => r.replay.cadence >= 90 && r.replay.cadence <= 130;
const humanKnee = (r) => r.replay.swing_knee_peak >= 50 && r.replay.knee_at_strike <= 10;
const stable = (r) => r.stable_120s === true;

const n = smallRows.length;
const count = (f) => smallRows.filter(f).length;
const targets = [
  ['step within 5% of the target, 15+ steps in 20 s, no stumble after 2 s, feet alternate', `${count(honest)} of ${n}`, count(honest) >= 14, 'at least 14 of 15'],
  ['median swing knee peak', `${median(smallRows.map((r) => r.replay.swing_knee_peak)).toFixed(1)}°`, median(smallRows.map((r) => r.replay.swing_knee_peak)) >= 50, '≥ 50°'],
  ['median knee at heel strike', `${median(smallRows.map((r) => r.replay.knee_at_strike)).toFixed(1)}°`, median(smallRows.map((r) => r.replay.knee_at_strike)) <= 10, '≤ 10°'],
  [
    'strides whose swing foot clears 1 cm at mid-swing (all 15 walks)',
    `${(100 * clearedStrides(smallRows)).toFixed(1)}% (walks under 90%: ${n - count(cleared)})`,
    clearedStrides(smallRows) >= 0.9,
    'at least 90%',
  ],
  ['cadence 90-130 steps/min', `${count(natural)} of ${n}`, count(natural) >= 12, 'at least 12 of 15'],
  ['keeps walking for 120 s', `${count(stable)} of ${n}`, count(stable) >= 13, 'at least 13 of 15'],
];
const fullAll = (f) => fullRows.filter(f).length;
const fullDoesAll = fullRows.filter((r) => honest(r) && cleared(r) && natural(r) && humanKnee(r) && stable(r)).length;
targets.push([
  'full budget (pop 1000, 100 generations, seed 1): all 5 do all of this',
  `${fullDoesAll} of 5 (honest ${fullAll(honest)}, cleared ${fullAll(cleared)}, cadence ${fullAll(natural)}, knee ${fullAll(humanKnee)}, 120 s ${fullAll(stable)})`,
  fullDoesAll === 5,
  'all 5',
]);

console.log('Targets over `sanwalk paper --pop 300 --gens 60 --seed S`, S = 1, 2, 3 (15 walks, each its 20 s replay):\n');
console.log('| target | wanted | measured | met |');
console.log('| --- | --- | --- | --- |');
for (const [what, measured, met, wanted] of targets) console.log(`| ${what} | ${wanted} | ${measured} | ${met ? 'yes' : '**no**'} |`);

console.log('\nEach walk (20 s replay; knee angles in degrees):\n');
console.log('| budget | seed | target (m) | step length (m) | steps | faults after 2 s | swing knee peak | knee at strike | cleared | cadence (/min) | human-likeness (° RMS) | 120 s |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
const row = (budget, r) => {
  const m = r.replay;
  console.log(
    `| ${budget} | ${r.seed} | ${r.target.toFixed(2)} | ${m.step_length.toFixed(3)} | ${m.steps} | ${m.late_faults} | ${deg(m.swing_knee_peak)} | ${deg(m.knee_at_strike)} | ${(100 * m.cleared_share).toFixed(0)}% | ${m.cadence.toFixed(0)} | ${m.human_rms.toFixed(1)} | ${stable(r) ? 'yes' : 'no'} |`,
  );
};
for (const r of smallRows) row('300 × 60', r);
for (const r of fullRows) row('1000 × 100', r);
