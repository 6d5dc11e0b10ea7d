#!/usr/bin/env node
// The human-walk targets (docs/model.md) over the committed paper runs: the small budget
// (`sanwalk paper --pop 300 --gens 60 --seed S`, S = 1, 2, 3) and the full budget (`sanwalk paper --seed 1`), from their JSON in docs/runs. Prints one table of
// the targets, measured, and one row per walk.
//
//   node scripts/paper-targets.mjs          read docs/runs
//   node scripts/paper-targets.mjs --run    re-run the four paper runs first (a few minutes) and
//                                           write their JSON to docs/runs (and docs/figures)
//   node scripts/paper-targets.mjs --replays    replay every committed walk of docs/runs again
//                                           (`sanwalk replay CODE --step T`) and write its
//                                           measures back: for when the measures changed and
//                                           the walks did not (the runs' genomes stay)
//   node scripts/paper-targets.mjs --run-feet   re-run the body with feet's three small-budget
//                                           runs (`--body feet`; about ten minutes each here)
//
// Then the targets of standing on two feet, for both bodies side by side: the paper's (point
// feet, one foot down at a time; docs/runs/paper-small-seed*.json) and the one with feet
// (docs/runs/feet-small-seed*.json, when they have been run).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const runs = path.join(root, 'docs', 'runs');
// Seed 1's run also draws the paper's figure 4 into docs/figures (the README shows its 0.5 m one).
const small = [1, 2, 3].map((s) => ({ file: `paper-small-seed${s}.json`, args: ['--pop', '300', '--gens', '60', '--seed', String(s), ...(s === 1 ? ['--figures', 'docs/figures'] : [])] }));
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

if (process.argv.includes('--replays')) {
  execFileSync('cargo', ['build', '--release', '--quiet', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-cli'], { cwd: root, stdio: 'inherit' });
  const bin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');
  const replay = (code, target) => {
    const m = JSON.parse(execFileSync(bin, ['replay', code, '--step', String(target)], { cwd: root, encoding: 'utf8' }));
    delete m.code;
    delete m.seconds;
    return m;
  };
  for (const file of fs.readdirSync(runs).filter((f) => /^(paper|feet)-.*\.json$/.test(f))) {
    const rows = JSON.parse(fs.readFileSync(path.join(runs, file), 'utf8'));
    for (const r of rows) {
      r.replay = replay(r.code, r.target);
      for (const g of r.gallery ?? []) g.replay = replay(g.code, r.target);
    }
    fs.writeFileSync(path.join(runs, file), `${JSON.stringify(rows, null, 2)}\n`);
    console.log(`${file}: ${rows.length} walks replayed`);
  }
}

if (process.argv.includes('--run-feet')) {
  execFileSync('cargo', ['build', '--release', '--quiet', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-cli'], { cwd: root, stdio: 'inherit' });
  const bin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');
  for (const s of [1, 2, 3]) {
    const t0 = Date.now();
    const out = execFileSync(bin, ['paper', '--body', 'feet', '--pop', '300', '--gens', '60', '--seed', String(s), '--json'], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 26 });
    fs.writeFileSync(path.join(runs, `feet-small-seed${s}.json`), out);
    console.log(`sanwalk paper --body feet --pop 300 --gens 60 --seed ${s}: ${((Date.now() - t0) / 1000).toFixed(0)} s`);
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
/** No mid-swing scuffing: at least 90% of swings clear 1 cm as the foot passes the stance foot. */
const cleared = (r) => r.replay.cleared_share >= 0.9;
const paced = (m) => m.cadence >= 85 && m.cadence <= 135;
const hurried = (m) => m.cadence > 150;
const stable = (r) => r.stable_120s === true;
const humanRms = (r) => r.replay.human_rms;
/** At a human tempo (the kernel's `human_tempo` without an asked cadence): within 15% of the
 *  fitness's natural cadence (kernel::eval::NATURAL_CADENCE, 110/min) and not hurried. */
const NATURAL_CADENCE = 110;
const humanTempo = (m) => Math.abs(m.cadence - NATURAL_CADENCE) <= 0.15 * NATURAL_CADENCE && !hurried(m);
/** Within 15% of people's cadence at this step (`natural_cadence` in the run's JSON: the reference's speed groups). */
const peoplesTempo = (r, m) => Math.abs(m.cadence - r.natural_cadence) <= 0.15 * r.natural_cadence;
const n = smallRows.length;
const count = (f) => smallRows.filter(f).length;
const med = (f) => median(smallRows.map(f));
const max = (f) => Math.max(...smallRows.map(f));
const targets = [
  ['step within 5% of the target, 15+ steps in 20 s, no stumble after 2 s', `${count(honest)} of ${n}`, count(honest) >= 14, 'at least 14 of 15'],
  ['keeps walking for 120 s', `${count(stable)} of ${n}`, count(stable) >= 13, 'at least 13 of 15'],
  ["timed human-likeness (hip and knee RMS from people at the step, on the walk's own clock), median", `${med(humanRms).toFixed(1)}°`, med(humanRms) <= 8, '≤ 8°'],
  ['human-likeness, worst walk', `${max(humanRms).toFixed(1)}°`, max(humanRms) <= 12, '≤ 12°'],
  ['median knee at heel strike', `${med((r) => r.replay.knee_at_strike).toFixed(1)}°`, med((r) => r.replay.knee_at_strike) <= 10, '≤ 10°'],
  ['median swing knee peak', `${med((r) => r.replay.swing_knee_peak).toFixed(1)}°`, med((r) => r.replay.swing_knee_peak) >= 50, '≥ 50°'],
  ['85-135 steps/min without mid-swing scuffing', `${count((r) => paced(r.replay) && cleared(r))} of ${n}`, count((r) => paced(r.replay) && cleared(r)) >= 13, 'at least 13 of 15'],
  ['above 150 steps/min', `${count((r) => hurried(r.replay))}`, count((r) => hurried(r.replay)) === 0, 'none'],
  [
    "within 15% of people's cadence at the step (Schwartz et al.'s speed groups: 70-126/min)",
    `${count((r) => peoplesTempo(r, r.replay))} of ${n}`,
    count((r) => peoplesTempo(r, r.replay)) >= 13,
    'at least 13 of 15',
  ],
];
const fullAll = (f) => fullRows.filter(f).length;
const fullMaxHuman = Math.max(...fullRows.map(humanRms));
targets.push([
  'full budget (pop 1000, 100 generations, seed 1): honest; human-likeness; 85-135/min',
  `honest ${fullAll(honest)} of 5, worst ${fullMaxHuman.toFixed(1)}°, paced ${fullAll((r) => paced(r.replay))} of 5`,
  fullAll(honest) === 5 && fullMaxHuman <= 10 && fullAll((r) => paced(r.replay)) === 5,
  'all 5 honest, each ≤ 10°, all 85-135',
]);
/** The gallery's human walks: at a human tempo (the gallery holds only honest, stable walks that move differently). */
const galleryHuman = fullRows.map((r) => (r.gallery ?? []).filter((g) => humanTempo(g.replay)).length);
targets.push(['full budget gallery: walks at a human tempo that move differently, per step length (0.3-0.7 m)', galleryHuman.join(', '), galleryHuman.every((k) => k >= 4), 'at least 4 at each']);

console.log('Targets over `sanwalk paper --pop 300 --gens 60 --seed S`, S = 1, 2, 3 (15 walks, each its 20 s replay):\n');
console.log('| target | wanted | measured | met |');
console.log('| --- | --- | --- | --- |');
for (const [what, measured, met, wanted] of targets) console.log(`| ${what} | ${wanted} | ${measured} | ${met ? 'yes' : '**no**'} |`);

console.log('\nEach walk (20 s replay; knee angles in degrees):\n');
console.log(
  '| budget | seed | target (m) | step length (m) | steps | faults after 2 s | swing knee peak | knee at strike | cleared | cadence (/min) | natural (/min) | human-likeness (° RMS) | pelvis held (N m) | 120 s |',
);
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
const row = (budget, r) => {
  const m = r.replay;
  console.log(
    `| ${budget} | ${r.seed} | ${r.target.toFixed(2)} | ${m.step_length.toFixed(3)} | ${m.steps} | ${m.late_faults} | ${deg(m.swing_knee_peak)} | ${deg(m.knee_at_strike)} | ${(100 * m.cleared_share).toFixed(0)}% | ${m.cadence.toFixed(0)} | ${r.natural_cadence.toFixed(0)} | ${m.human_rms.toFixed(1)} | ${m.pelvis_torque.toFixed(0)} | ${stable(r) ? 'yes' : 'no'} |`,
  );
};
for (const r of smallRows) row('300 × 60', r);
for (const r of fullRows) row('1000 × 100', r);

// Standing on two feet: the targets for both bodies, each over its own 15 small-budget walks.
const feetFiles = [1, 2, 3].map((s) => `feet-small-seed${s}.json`);
if (feetFiles.every((f) => fs.existsSync(path.join(runs, f)))) {
  const feetRows = feetFiles.flatMap((f, i) => read(f).map((row) => ({ ...row, seed: i + 1 })));
  /** Stance within 4 points of people's toe-off at the walk's step. */
  const timed = (r) => Math.abs(r.replay.stance_share - r.replay.people_toe_off) <= 0.04;
  const measures = (rows) => {
    const k = (f) => rows.filter(f).length;
    const md = (f) => median(rows.map(f));
    const mx = (f) => Math.max(...rows.map(f));
    const m = (r) => r.replay;
    return [
      ['honest (step within 5%, 15+ steps, no fault after 2 s)', 'at least 14 of 15', `${k(honest)} of ${rows.length}`, k(honest) >= 14],
      ['keeps walking for 120 s', 'at least 14 of 15', `${k(stable)} of ${rows.length}`, k(stable) >= 14],
      ["stance share within 4 points of people's toe-off at the step", 'at least 13 of 15', `${k(timed)} of ${rows.length}`, k(timed) >= 13],
      ['both feet down in 90% of the strides, every walk', 'all', `${k((r) => m(r).double_support_stride_share >= 0.9)} of ${rows.length}`, rows.every((r) => m(r).double_support_stride_share >= 0.9)],
      ['heel lands first and toe leaves last in 90% of the steps, every walk', 'all', `${k((r) => m(r).heel_toe_share >= 0.9)} of ${rows.length}`, rows.every((r) => m(r).heel_toe_share >= 0.9)],
      ['timed human-likeness (no warping), median', '≤ 6°', `${md((r) => m(r).human_rms).toFixed(1)}°`, md((r) => m(r).human_rms) <= 6],
      ['timed human-likeness, worst walk', '≤ 9°', `${mx((r) => m(r).human_rms).toFixed(1)}°`, mx((r) => m(r).human_rms) <= 9],
      ['median knee at toe-off', '≥ 30°', `${md((r) => m(r).knee_at_toe_off).toFixed(1)}°`, md((r) => m(r).knee_at_toe_off) >= 30],
      ['median knee at heel strike', '≤ 8°', `${md((r) => m(r).knee_at_strike).toFixed(1)}°`, md((r) => m(r).knee_at_strike) <= 8],
      ['median swing knee peak', '≥ 55°', `${md((r) => m(r).swing_knee_peak).toFixed(1)}°`, md((r) => m(r).swing_knee_peak) >= 55],
      [
        'loading-response bend of 8-25°',
        'at least 12 of 15',
        `${k((r) => m(r).loading_response_flexion >= 8 && m(r).loading_response_flexion <= 25)} of ${rows.length}`,
        k((r) => m(r).loading_response_flexion >= 8 && m(r).loading_response_flexion <= 25) >= 12,
      ],
      ["cadence within 15% of people's at the step", 'at least 12 of 15', `${k((r) => peoplesTempo(r, m(r)))} of ${rows.length}`, k((r) => peoplesTempo(r, m(r))) >= 12],
      ['above 150 steps/min', 'none', `${k((r) => hurried(m(r)))}`, k((r) => hurried(m(r))) === 0],
      ["ankle against people's ankle, median", '(its own figure)', `${md((r) => m(r).ankle_rms).toFixed(1)}°`, true],
      ["shape-only human-likeness (stance stretched over people's), median", '(as before)', `${md((r) => m(r).human_shape_rms).toFixed(1)}°`, true],
      ['friction needed, largest over the walks', `≤ the sole's 0.8`, `${mx((r) => m(r).required_friction_max).toFixed(2)}`, mx((r) => m(r).required_friction_max) <= 0.8],
    ];
  };
  const paper = measures(smallRows);
  const feet = measures(feetRows);
  console.log("\nStanding on two feet: the targets over each body's `sanwalk paper --pop 300 --gens 60 --seed S`, S = 1, 2, 3 (15 walks each, their 20 s replays):\n");
  console.log('| target | wanted | as in the paper (point feet) | with feet |');
  console.log('| --- | --- | --- | --- |');
  paper.forEach(([what, wanted, p, pm], i) => {
    const [, , f, fm] = feet[i];
    console.log(`| ${what} | ${wanted} | ${p}${pm ? '' : ' (not met)'} | ${f}${fm ? '' : ' (not met)'} |`);
  });
  console.log('\nEach walk with feet (20 s replay; angles in degrees):\n');
  console.log(
    "| seed | target (m) | step length (m) | steps | faults after 2 s | stance | people's toe-off | double support | knee at toe-off | knee at strike | loading bend | swing knee peak | cadence (/min) | people's (/min) | timed human (° RMS) | ankle (° RMS) | friction | 120 s |",
  );
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const r of feetRows) {
    const m = r.replay;
    console.log(
      `| ${r.seed} | ${r.target.toFixed(2)} | ${m.step_length.toFixed(3)} | ${m.steps} | ${m.late_faults} | ${m.stance_share.toFixed(2)} | ${m.people_toe_off.toFixed(2)} | ${m.double_support_share.toFixed(2)} | ${deg(m.knee_at_toe_off)} | ${deg(m.knee_at_strike)} | ${deg(m.loading_response_flexion)} | ${deg(m.swing_knee_peak)} | ${m.cadence.toFixed(0)} | ${r.natural_cadence.toFixed(0)} | ${m.human_rms.toFixed(1)} | ${m.ankle_rms.toFixed(1)} | ${m.required_friction_max.toFixed(2)} | ${stable(r) ? 'yes' : 'no'} |`,
    );
  }
}
