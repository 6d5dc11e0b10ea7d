#!/usr/bin/env node
// `npm run bench:peer`: the same planar biped in MuJoCo's official WASM build
// (npm `mujoco-js`, an optional dev dependency) in Node, one core, at 1/240 s with RK4 and with
// implicitfast, beside sanwalk's kernel on the walking set (natively on one thread, and as WASM
// in Node), measured in turns in one run so that load on the machine falls on all of them alike;
// and natively, when the `mujoco` Python package is installed (scripts/peer-native.py, same MJCF).
// Like for like: WASM against WASM and native against native, at the same step and at
// equal accuracy (MuJoCo RK4 at the coarsest step whose error on the kernel's hanging-chain test
// is at most the kernel's at 240 Hz; the chain is the same four segments in both, chainXml).
// Prints the ratios; with --json ends with one JSON object.
// A benchmark, not a test. Not part of `npm test`; `--rounds N` (default 3) turns, best of each;
// `--write` puts the table into BENCHMARKS.md between its peer markers.
//
// The two do not do the same work per step: sanwalk's kernel is a 4-degree-of-freedom
// model with the stance foot pinned and impacts as events; MuJoCo's biped has 6 degrees of
// freedom (pelvis x, z; hips; knees) and soft foot contacts solved each step. That difference is
// the point: it is the engine a researcher would pick instead for the same body.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { RATE_HZ, genomeSets, log, nativeBench, root, run, timeWasm, wasmKernel, writeBenchmarks } from './bench-sets.mjs';
import { GAINS, TIMESTEP, bipedXml, chainXml, loadMujoco, mujocoChainError, mujocoRig } from './peer-biped.mjs';

const asJson = process.argv.includes('--json');
const write = process.argv.includes('--write');
const roundsArg = process.argv.indexOf('--rounds');
const ROUNDS = roundsArg > 0 ? Number(process.argv[roundsArg + 1]) : 3;
/** MuJoCo steps (Hz) tried for equal accuracy: the coarsest whose hanging-chain error is at most
 *  the kernel's at 240 Hz is the one compared "at equal accuracy". */
const EQUAL_ACCURACY_HZ = [240, 270, 300, 330, 360, 400, 480];

const mujoco = await loadMujoco();
if (mujoco.error) {
  console.error(`bench:peer: ${mujoco.error}`);
  process.exit(2);
}
run('cargo', ['build', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'sanwalk']);

// Accuracy: the same hanging chain (no torques, no contact, 10 s) in both engines, RK4.
const sanwalkChain = JSON.parse(
  run('cargo', ['run', '--quiet', '--release', '--manifest-path', 'wasm/Cargo.toml', '-p', 'sanwalk-kernel', '--example', 'step_study', '--', '--chain', '--rates', String(RATE_HZ)]),
).energy_error_share[String(RATE_HZ)];
const mujocoChain = Object.fromEntries(EQUAL_ACCURACY_HZ.map((hz) => [hz, mujocoChainError(mujoco, 'RK4', 1 / hz)]));
const equalHz = EQUAL_ACCURACY_HZ.find((hz) => mujocoChain[hz] <= sanwalkChain) ?? EQUAL_ACCURACY_HZ.at(-1);
log(
  `hanging chain, 10 s RK4: sanwalk at ${RATE_HZ} Hz ${(100 * sanwalkChain).toFixed(4)}%; MuJoCo ${EQUAL_ACCURACY_HZ.map((hz) => `${hz} Hz ${(100 * mujocoChain[hz]).toFixed(4)}%`).join(', ')}; equal accuracy at ${equalHz} Hz`,
);

// Native MuJoCo through its Python package, if installed (optional, like mujoco-js).
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-peer-'));
const xml = (name, text) => {
  const file = path.join(tmp, name);
  fs.writeFileSync(file, text);
  return file;
};
const nativeFiles = [xml('rk4.xml', bipedXml('RK4', TIMESTEP)), xml('implicitfast.xml', bipedXml('implicitfast', TIMESTEP)), xml('rk4-equal.xml', bipedXml('RK4', 1 / equalHz))];
const chainFile = xml('chain.xml', chainXml('RK4', TIMESTEP));
const mujocoNative = () => {
  const r = spawnSync('python3', [path.join(root, 'scripts', 'peer-native.py'), ...nativeFiles, '--chain', chainFile], { encoding: 'utf8' });
  if (r.status !== 0) return { error: `python3 scripts/peer-native.py failed: ${(r.stderr || r.error?.message || '').trim().split('\n').at(-1)}` };
  const out = JSON.parse(r.stdout);
  if (out.error) return { error: `${out.error}: \`pip install mujoco\` for the native comparison` };
  return out;
};

const pkg = await wasmKernel();
const { walking } = genomeSets(pkg);
const rk4 = mujocoRig(mujoco, 'RK4');
const implicitfast = mujocoRig(mujoco, 'implicitfast');
const rk4Equal = mujocoRig(mujoco, 'RK4', 1 / equalHz);
new pkg.Trial(0.5, 10).evaluate(walking); // untimed warm-up of the WASM kernel
rk4.time(); // and of MuJoCo's
const best = {};
const keep = (name, r) => {
  if (r && (!best[name] || r.steps_per_s > best[name].steps_per_s)) best[name] = r;
};
let nativeError = null;
let nativeName = null;
for (let round = 1; round <= ROUNDS; round++) {
  log(`round ${round} of ${ROUNDS}: sanwalk native, sanwalk WASM in Node, MuJoCo WASM (RK4, implicitfast, RK4 at ${equalHz} Hz), MuJoCo native`);
  const native = nativeBench('walking', 1).runs[0];
  keep('native', native);
  keep('wasm', timeWasm(pkg, walking));
  keep('rk4', rk4.time());
  keep('implicitfast', implicitfast.time());
  keep('rk4_equal', rk4Equal.time());
  const n = mujocoNative();
  if (n.error) nativeError = n.error;
  else {
    nativeName = n.mujoco;
    const [r, i, e] = n.bipeds;
    keep('native_rk4', { steps_per_s: r.steps_per_s, simulated_s_per_s: r.steps_per_s * r.timestep_s });
    keep('native_implicitfast', { steps_per_s: i.steps_per_s, simulated_s_per_s: i.steps_per_s * i.timestep_s });
    keep('native_rk4_equal', { steps_per_s: e.steps_per_s, simulated_s_per_s: e.steps_per_s * e.timestep_s });
  }
  log(
    `  ${Object.entries(best)
      .map(([k, v]) => `${k} ${Math.round(v.steps_per_s)}`)
      .join(', ')} steps/s (best so far)`,
  );
}
const gait = { rk4: rk4.gait(), implicitfast: implicitfast.gait() };
for (const rig of [rk4, implicitfast, rk4Equal]) rig.free();
fs.rmSync(tmp, { recursive: true, force: true });

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
const sim = (r) => r.steps_per_s / RATE_HZ; // sanwalk: simulated s/s at its 240 Hz
const ratio = (a, b) => (a && b ? a / b : null);
const result = {
  machine: `${cpu.trim()}, ${os.cpus().length} cores, ${os.platform()} ${os.arch()}, Node ${process.versions.node}`,
  date: new Date().toISOString().slice(0, 10),
  mujoco: mujoco.name,
  mujoco_native: nativeName,
  mujoco_native_error: nativeName ? null : nativeError,
  timestep_s: TIMESTEP,
  rounds: ROUNDS,
  sanwalk_steps_per_s: best.native.steps_per_s,
  sanwalk_wasm_node_steps_per_s: best.wasm.steps_per_s,
  mujoco_rk4_steps_per_s: best.rk4.steps_per_s,
  mujoco_implicitfast_steps_per_s: best.implicitfast.steps_per_s,
  mujoco_native_rk4_steps_per_s: best.native_rk4?.steps_per_s ?? null,
  mujoco_native_implicitfast_steps_per_s: best.native_implicitfast?.steps_per_s ?? null,
  // Like for like at the same step (1/240 s): WASM against WASM, native against native.
  ratio_wasm_rk4: best.wasm.steps_per_s / best.rk4.steps_per_s,
  ratio_wasm_implicitfast: best.wasm.steps_per_s / best.implicitfast.steps_per_s,
  ratio_native_rk4: ratio(best.native.steps_per_s, best.native_rk4?.steps_per_s),
  ratio_native_implicitfast: ratio(best.native.steps_per_s, best.native_implicitfast?.steps_per_s),
  // Mixed (sanwalk native over MuJoCo WASM), as the first bench reported it.
  ratio_rk4: best.native.steps_per_s / best.rk4.steps_per_s,
  ratio_implicitfast: best.native.steps_per_s / best.implicitfast.steps_per_s,
  // At equal accuracy: MuJoCo RK4 at the coarsest step whose hanging-chain energy error is at most
  // sanwalk's at 240 Hz, in simulated seconds per second.
  chain_energy_error: { sanwalk_240hz: sanwalkChain, mujoco_rk4: mujocoChain },
  equal_accuracy_mujoco_hz: equalHz,
  ratio_wasm_equal_accuracy: sim(best.wasm) / best.rk4_equal.simulated_s_per_s,
  ratio_native_equal_accuracy: ratio(sim(best.native), best.native_rk4_equal?.simulated_s_per_s),
  mujoco_pd_gains: GAINS,
  mujoco_gait: gait,
  target_ratio_wasm_rk4: 120,
  target_met: best.wasm.steps_per_s / best.rk4.steps_per_s >= 120,
};

const f0 = (x) => Math.round(x).toLocaleString('en');
const fx = (x) => (x === null ? 'n/a' : `${x.toFixed(1)}x`);
const pct = (x) => `${(100 * x).toFixed(4)}%`;
const lines = [
  `Measured ${result.date} on ${result.machine}; ${result.mujoco}${result.mujoco_native ? ` and ${result.mujoco_native}` : ''}; one core each, ${ROUNDS} rounds in turn, best of each. Command: \`npm run bench:peer\`.`,
  '',
  '| like for like | sanwalk (walking set) | MuJoCo (same biped) | sanwalk / MuJoCo |',
  '| --- | --- | --- | --- |',
  `| WASM in Node, 1/240 s RK4 | ${f0(result.sanwalk_wasm_node_steps_per_s)} steps/s | ${f0(result.mujoco_rk4_steps_per_s)} | ${fx(result.ratio_wasm_rk4)} (target 120x: ${result.target_met ? 'met' : 'not met'}) |`,
  `| WASM in Node, MuJoCo implicitfast at 1/240 s | | ${f0(result.mujoco_implicitfast_steps_per_s)} | ${fx(result.ratio_wasm_implicitfast)} |`,
  `| WASM in Node, equal accuracy (MuJoCo RK4 at 1/${equalHz} s) | ${f0(sim(best.wasm))} simulated s/s | ${f0(best.rk4_equal.simulated_s_per_s)} | ${fx(result.ratio_wasm_equal_accuracy)} |`,
  `| native, one thread, 1/240 s RK4 | ${f0(result.sanwalk_steps_per_s)} steps/s | ${result.mujoco_native_rk4_steps_per_s === null ? 'n/a' : f0(result.mujoco_native_rk4_steps_per_s)} | ${fx(result.ratio_native_rk4)} |`,
  `| native, MuJoCo implicitfast at 1/240 s | | ${result.mujoco_native_implicitfast_steps_per_s === null ? 'n/a' : f0(result.mujoco_native_implicitfast_steps_per_s)} | ${fx(result.ratio_native_implicitfast)} |`,
  `| native, equal accuracy (MuJoCo RK4 at 1/${equalHz} s) | ${f0(sim(best.native))} simulated s/s | ${best.native_rk4_equal ? f0(best.native_rk4_equal.simulated_s_per_s) : 'n/a'} | ${fx(result.ratio_native_equal_accuracy)} |`,
  '',
  `Accuracy, the same hanging chain in both (the kernel's test: the walker's four segments from a pin, torques and contacts off, 10 s, worst energy error over the motion's energy): sanwalk RK4 at 240 Hz ${pct(sanwalkChain)}; MuJoCo RK4 ${EQUAL_ACCURACY_HZ.map((hz) => `at ${hz} Hz ${pct(mujocoChain[hz])}`).join(', ')}.${result.mujoco_native_error ? ` Native MuJoCo: ${result.mujoco_native_error}.` : ''}`,
  '',
  ...Object.entries(gait).map(
    ([name, g]) =>
      `MuJoCo's biped under its PD sinusoid, ${name}: ${g.mean_contacts.toFixed(2)} foot contacts a step on average, single support ${(100 * g.single_support_share).toFixed(0)}% of steps, ${g.distance_per_10s_trial_m.toFixed(2)} m forward in a 10 s trial.`,
  ),
];
if (write) writeBenchmarks('peer', 'Beside MuJoCo (`npm run bench:peer`)', lines.join('\n'));
if (asJson) console.log(JSON.stringify(result, null, 2));
else console.log(`\n${lines.join('\n')}\n`);
