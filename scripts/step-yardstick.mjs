#!/usr/bin/env node
// The physics step's yardstick: of the walks the committed paper runs picked (docs/runs: the
// small budget, `sanwalk paper --pop 300 --gens 60 --seed 1..3`, 15 walks, and the full budget,
// `sanwalk paper --seed 1`, 5 walks), how many still walk honestly when the same genome is
// simulated at other physics rates (`sanwalk replay CODE --step T --hz N`: the kernel's walk rule
// over the 20 s replay, steps enough, step length within 5% of the one asked for, no stumble
// after the start). A walk that walks at 1920 Hz too is the physics' walk, not the integrator's.
//
//   node scripts/step-yardstick.mjs [--hz 240,1920]
//
// Prints one row per walk and the counts. A study, not a test: it reports what it finds.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const runs = path.join(root, 'docs', 'runs');
const at = process.argv.indexOf('--hz');
const rates = (at > 0 ? process.argv[at + 1] : '240,1920').split(',').map(Number);
if (rates.some((r) => !Number.isInteger(r) || r <= 0)) {
  console.error(`--hz takes whole rates, comma-separated, not ${process.argv[at + 1]}`);
  process.exit(2);
}

execFileSync('cargo', ['build', '--release', '--quiet', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-cli'], { cwd: root, stdio: 'inherit' });
const bin = path.join(root, 'wasm', 'target', 'release', 'sanwalk');

const read = (file) => JSON.parse(fs.readFileSync(path.join(runs, file), 'utf8'));
const budgets = [
  { name: 'small budget (300 x 60, seeds 1-3)', rows: [1, 2, 3].flatMap((s) => read(`paper-small-seed${s}.json`).map((row) => ({ ...row, seed: s }))) },
  { name: 'full budget (1000 x 100, seed 1)', rows: read('paper-seed1.json').map((row) => ({ ...row, seed: 1 })) },
];

const replay = (code, target, hz) => JSON.parse(execFileSync(bin, ['replay', code, '--step', String(target), '--hz', String(hz)], { cwd: root, encoding: 'utf8' }));

console.log(`walks honestly (20 s replay, the kernel's walk rule) at ${rates.map((r) => `${r} Hz`).join(', ')}`);
for (const budget of budgets) {
  console.log(`\n${budget.name}`);
  console.log(`seed  target  ${rates.map((r) => `${String(r).padStart(5)} Hz (step, steps, faults)`).join('  ')}`);
  const counts = rates.map(() => 0);
  for (const row of budget.rows) {
    const cells = rates.map((hz, k) => {
      const m = replay(row.code, row.target, hz);
      if (m.walks) counts[k]++;
      const why = m.excluded_reason ? m.excluded_reason : `${m.step_length.toFixed(3)} m, ${m.steps}, ${m.late_faults}`;
      return `${m.walks ? 'yes' : 'no '} (${why})`.padEnd(33);
    });
    console.log(`${String(row.seed).padStart(4)}  ${row.target.toFixed(2).padStart(6)}  ${cells.join('  ')}`);
  }
  console.log(`walks: ${rates.map((r, k) => `${counts[k]} of ${budget.rows.length} at ${r} Hz`).join(', ')}`);
}
