#!/usr/bin/env node
// The targets of different walks at one step length, and of a person steering a run, over
// committed runs of the command (docs/runs/variety.json):
// - the gallery of `sanwalk evolve --step T --pop 300 --gens 60 --seed S` (0.5 m with seeds 1
//   and 2, 0.3 m and 0.7 m with seed 1): how many honest, stable walks that move differently
//   (the kernel's gallery keeps only such walks: within 5% in the 20 s replay, 15+ steps, no
//   fault after 2 s, 120 s stable, knee curves 8° RMS or hip curves 6° RMS apart);
// - the style targets: `--cadence 100` and `--cadence 130`, `--knee-lift 40` and `--knee-lift 60`
//   at 0.6 m with seeds 1-3: the 20 s replay's step length, cadence and swing knee peak; the
//   cadence runs also at the command's default budget (population 1000, 100 generations).
//
//   node scripts/variety-targets.mjs          read docs/runs/variety.json
//   node scripts/variety-targets.mjs --run    re-run the 22 runs first (about 5 minutes)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const file = path.join(root, 'docs', 'runs', 'variety.json');
const budget = ['--pop', '300', '--gens', '60'];
const galleries = [
  [0.5, 1],
  [0.5, 2],
  [0.3, 1],
  [0.7, 1],
].map(([step, seed]) => ({ kind: 'gallery', step, seed, args: ['--step', String(step), ...budget, '--seed', String(seed)] }));
const styles = [
  ['cadence', 100],
  ['cadence', 130],
  ['knee-lift', 40],
  ['knee-lift', 60],
].flatMap(([style, asked]) => [1, 2, 3].map((seed) => ({ kind: style, asked, step: 0.6, seed, args: ['--step', '0.6', ...budget, '--seed', String(seed), `--${style}`, String(asked)] })));
// The cadence target names no budget: also at the command's default one (population 1000, 100
// generations), what `sanwalk evolve --step 0.6 --cadence 100 --seed 3` runs.
const defaults = [100, 130].flatMap((asked) => [1, 2, 3].map((seed) => ({ kind: 'cadence', asked, step: 0.6, seed, args: ['--step', '0.6', '--seed', String(seed), '--cadence', String(asked)] })));

/** What a run's JSON is reduced to: its gallery's walks, or the result's replay. */
const summarise = (run, json) => {
  const walk = (m) => ({ step_length: m.step_length, cadence: m.cadence, swing_knee_peak: m.swing_knee_peak, human_rms: m.human_rms });
  return {
    ...run,
    command: `sanwalk evolve ${run.args.join(' ')}`,
    gallery: json.gallery.map((g) => ({ code: g.code, ...walk(g.replay ?? g.metrics) })),
    result: { code: json.code, ...walk(json.replay) },
  };
};

if (process.argv.includes('--run')) {
  execFileSync('cargo', ['build', '--release', '--quiet', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-cli'], { cwd: root, stdio: 'inherit' });
  const bin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-variety-'));
  const rows = [];
  const t0 = Date.now();
  for (const run of [...galleries, ...styles, ...defaults]) {
    const out = path.join(tmp, 'run.json');
    execFileSync(bin, ['evolve', ...run.args, '--out', out], { cwd: root, stdio: 'ignore' });
    rows.push(summarise(run, JSON.parse(fs.readFileSync(out, 'utf8'))));
  }
  fs.rmSync(tmp, { recursive: true, force: true });
  fs.writeFileSync(file, `${JSON.stringify(rows, null, 1)}\n`);
  console.log(`${rows.length} runs in ${((Date.now() - t0) / 1000).toFixed(0)} s, written to docs/runs/variety.json`);
}

const rows = JSON.parse(fs.readFileSync(file, 'utf8'));
const pct = (x) => `${(100 * x).toFixed(1)}%`;
console.log('\n| gallery run | honest, stable, different walks | wanted | met |');
console.log('| --- | --- | --- | --- |');
for (const r of rows.filter((r) => r.kind === 'gallery')) {
  const lengths = r.gallery.map((g) => g.step_length.toFixed(3)).join(', ');
  console.log(`| \`${r.command}\` | ${r.gallery.length} (${lengths}) | ≥ 4 | ${r.gallery.length >= 4 ? 'yes' : 'no'} |`);
}
console.log('\n| style run | step length (off 0.6 m) | asked | got (off) | met (5% step, 10% style) |');
console.log('| --- | --- | --- | --- | --- |');
let met = 0;
const styleRows = rows.filter((r) => r.kind !== 'gallery');
for (const r of styleRows) {
  const got = r.kind === 'cadence' ? r.result.cadence : r.result.swing_knee_peak;
  const stepOff = (r.result.step_length - r.step) / r.step;
  const off = (got - r.asked) / r.asked;
  const ok = Math.abs(stepOff) <= 0.05 && Math.abs(off) <= 0.1;
  met += ok ? 1 : 0;
  const unit = r.kind === 'cadence' ? '/min' : '°';
  console.log(`| \`${r.command}\` | ${r.result.step_length.toFixed(3)} m (${pct(stepOff)}) | ${r.asked}${unit} | ${got.toFixed(1)}${unit} (${pct(off)}) | ${ok ? 'yes' : 'no'} |`);
}
console.log(`\nstyle runs meeting both: ${met} of ${styleRows.length}`);
const cadenceRows = styleRows.filter((r) => r.kind === 'cadence');
for (const [name, small] of [
  ['--pop 300 --gens 60', true],
  ['the default budget', false],
]) {
  const these = cadenceRows.filter((r) => r.args.includes('--pop') === small);
  const ok = these.filter((r) => Math.abs(r.result.step_length - r.step) <= 0.05 * r.step && Math.abs(r.result.cadence - r.asked) <= 0.1 * r.asked);
  console.log(`cadence runs meeting both at ${name}: ${ok.length} of ${these.length}`);
}
