#!/usr/bin/env node
// Makes web/bench/walking-set.txt, the bench's second genome set: genomes from the
// late generations of fixed seeded runs, the work a run spends its time on (most of them walk
// the whole 10 s trial), where the generation-0 set is random genomes that fall within a second.
// The same runs as `sanwalk evolve --step 0.5 --pop 300 --gens 60 --seed S` (plain elitism),
// driven here through the WASM kernel's Evolution, so the set is the same bits on any machine.
//
//   node scripts/walking-set.mjs [--seeds 5] [--per-generation 10] [--out web/bench/walking-set.txt]
//
// From each seed's generations 40-59, 10 genomes of the population evaluated that ran the whole
// trial (spread evenly over those, no genome twice): with 5 seeds, 1000 genomes, so the set
// measures the cost of walking, not of falling. Such a population is not all walkers (at
// population 300 a third to a half run the full trial by generation 40); the header says how many
// were. Takes about a minute on one core.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const SEEDS = Number(arg('seeds', 5));
const PER_GENERATION = Number(arg('per-generation', 10));
const OUT = path.resolve(root, arg('out', 'web/bench/walking-set.txt'));
const RUN = { target: 0.5, population: 300, generations: 60, seconds: 10, from: 40 };

const pkg = await import(path.join(root, 'wasm', 'pkg', 'sanwalk_wasm.js'));
pkg.initSync({ module: fs.readFileSync(path.join(root, 'wasm', 'pkg', 'sanwalk_wasm_bg.wasm')) });
const bytes = pkg.genomeBytes();
const stride = pkg.metricsLen();
// The runs' trial, made once by the kernel: every generation is evaluated at it and handed back with it.
const trial = new pkg.Trial(RUN.target, RUN.seconds);
const TIME = pkg.metricNames().indexOf('time');
if (TIME < 0) throw new Error('the kernel names no "time" metric');

const codes = [];
const taken = new Set();
// Of the whole populations at the generations the set is drawn from.
let evaluated = 0;
let simulated = 0;
let full = 0;
for (let seed = 1; seed <= SEEDS; seed++) {
  const t0 = performance.now();
  const run = new pkg.Evolution(new pkg.RunConfig(seed, RUN.population, RUN.generations, RUN.target, RUN.seconds), new Uint8Array());
  while (!run.isDone()) {
    const population = run.population();
    const metrics = trial.evaluate(population);
    if (run.generation() >= RUN.from) {
      const walkers = [];
      for (let k = 0; k < RUN.population; k++) {
        const time = metrics[k * stride + TIME];
        evaluated++;
        simulated += time;
        if (time >= RUN.seconds - 1e-9) walkers.push(k);
      }
      for (let i = 0; i < PER_GENERATION && i < walkers.length; i++) {
        const k = walkers[Math.floor((i * walkers.length) / PER_GENERATION)];
        const code = pkg.encodeCode(population.subarray(k * bytes, (k + 1) * bytes));
        if (!taken.has(code)) codes.push(code);
        taken.add(code);
      }
      full += walkers.length;
    }
    run.advance(trial, metrics);
  }
  run.free();
  process.stderr.write(`seed ${seed}: ${((performance.now() - t0) / 1000).toFixed(1)} s\n`);
}

const check = trial.evaluate(Uint8Array.from(codes.flatMap((c) => [...pkg.decodeCode(c)])));
let setSimulated = 0;
for (let k = 0; k < codes.length; k++) setSimulated += check[k * stride + TIME];
const mean = setSimulated / codes.length;
const header = [
  '# sanwalk bench: the walking set. One genome code a line; lines starting with # are comments.',
  `# Made by \`node scripts/walking-set.mjs --seeds ${SEEDS} --per-generation ${PER_GENERATION}\`: the runs of`,
  `# \`sanwalk evolve --step ${RUN.target} --pop ${RUN.population} --gens ${RUN.generations} --seed S\` for S = 1..${SEEDS},`,
  `# at each of generations ${RUN.from}-${RUN.generations - 1}, ${PER_GENERATION} genomes of the population evaluated that ran the whole trial`,
  `# (spread evenly over those, none twice): ${codes.length} genomes. At ${RUN.target} m for ${RUN.seconds} s this set's mean simulated time is ${mean.toFixed(2)} s.`,
  `# The whole populations they come from: ${full} of ${evaluated} (${((100 * full) / evaluated).toFixed(0)}%) ran the full trial, mean simulated time ${(simulated / evaluated).toFixed(2)} s.`,
];
fs.writeFileSync(OUT, `${[...header, ...codes].join('\n')}\n`);
console.log(`${path.relative(root, OUT)}: ${codes.length} genomes, mean simulated ${mean.toFixed(2)} s`);
