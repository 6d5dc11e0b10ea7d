#!/usr/bin/env node
// `npm run bench:peer` (issue 16): the same planar biped in MuJoCo's official WASM build
// (npm `mujoco-js`, an optional dev dependency) in Node, one core, at 1/240 s with RK4 and with
// implicitfast, beside sanwalk's kernel on the walking set (natively on one thread, and as WASM
// in Node), measured in turns in one run so that load on the machine falls on all of them alike.
// Prints sanwalk's steps/s as a ratio of MuJoCo's; with --json ends with one JSON object.
// A benchmark, not a test. Not part of `npm test`; `--rounds N` (default 3) turns, best of each.
//
// The two do not do the same work per step: sanwalk's kernel is a 4-degree-of-freedom
// model with the stance foot pinned and impacts as events; MuJoCo's biped has 6 degrees of
// freedom (pelvis x, z; hips; knees) and soft foot contacts solved each step. That difference is
// the point: it is the engine a researcher would pick instead for the same body.
import os from 'node:os';
import { genomeSets, log, nativeBench, run, timeWasm, wasmKernel } from './bench-sets.mjs';
import { GAINS, bipedXml, walkingTargets } from './peer-biped.mjs';

const asJson = process.argv.includes('--json');
const roundsArg = process.argv.indexOf('--rounds');
const ROUNDS = roundsArg > 0 ? Number(process.argv[roundsArg + 1]) : 3;
const TIMESTEP = 1 / 240;
/** Per MuJoCo timing: 10 trials of 10 s from the initial pose (24,000 steps). */
const TRIALS = 10;
const TRIAL_STEPS = 2400;

let loadMujoco;
try {
  loadMujoco = (await import('mujoco-js')).default;
} catch (error) {
  console.error(
    `bench:peer: mujoco-js cannot be loaded (${error?.message ?? error}).\nIt is an optional dev dependency: \`npm ci\` installs it from package-lock.json, or \`npm install --no-save mujoco-js@0.0.7\`.`,
  );
  process.exit(2);
}

run('cargo', ['build', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'sanwalk']);
const mujoco = await loadMujoco();
const version = mujoco.mj_version();

/** A MuJoCo model and data for one integrator: `time()` runs TRIALS trials from the initial
 *  pose under the PD sinusoid and counts steps/s; `gait()` (untimed) says how it moved. The
 *  timed loop reads nothing back from MuJoCo, so only its step and the four controls count. */
function mujocoRig(integrator) {
  mujoco.FS.writeFile(`/biped-${integrator}.xml`, bipedXml(integrator, TIMESTEP));
  const model = mujoco.MjModel.loadFromXML(`/biped-${integrator}.xml`);
  const data = new mujoco.MjData(model);
  const trial = (each) => {
    mujoco.mj_resetData(model, data);
    const ctrl = data.ctrl;
    for (let i = 0; i < TRIAL_STEPS; i++) {
      walkingTargets(i * TIMESTEP, ctrl);
      mujoco.mj_step(model, data);
      each?.();
    }
  };
  return {
    time() {
      const t0 = performance.now();
      for (let k = 0; k < TRIALS; k++) trial();
      return { steps_per_s: (TRIALS * TRIAL_STEPS) / ((performance.now() - t0) / 1000) };
    },
    gait() {
      let contacts = 0;
      let single = 0;
      trial(() => {
        contacts += data.ncon;
        if (data.ncon === 1) single++;
      });
      return { mean_contacts: contacts / TRIAL_STEPS, single_support_share: single / TRIAL_STEPS, distance_per_10s_trial_m: data.qpos[0] };
    },
    free() {
      data.delete();
      model.delete();
    },
  };
}

const pkg = await wasmKernel();
const { walking } = genomeSets(pkg);
const rk4 = mujocoRig('RK4');
const implicitfast = mujocoRig('implicitfast');
pkg.evaluate(walking, 0.5, 10); // untimed warm-up of the WASM kernel
rk4.time(); // and of MuJoCo's
const best = {};
const keep = (name, r) => {
  if (!best[name] || r.steps_per_s > best[name].steps_per_s) best[name] = r;
};
for (let round = 1; round <= ROUNDS; round++) {
  log(`round ${round} of ${ROUNDS}: sanwalk native, sanwalk WASM in Node, MuJoCo RK4, MuJoCo implicitfast`);
  const native = nativeBench('walking', 1).runs[0];
  keep('native', native);
  keep('wasm', timeWasm(pkg, walking));
  keep('rk4', rk4.time());
  keep('implicitfast', implicitfast.time());
  log(`  ${[native.steps_per_s, best.wasm.steps_per_s, best.rk4.steps_per_s, best.implicitfast.steps_per_s].map((x) => Math.round(x)).join(', ')} steps/s (best so far)`);
}
const gait = { rk4: rk4.gait(), implicitfast: implicitfast.gait() };
rk4.free();
implicitfast.free();

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
const result = {
  machine: `${cpu.trim()}, ${os.cpus().length} cores, ${os.platform()} ${os.arch()}, Node ${process.versions.node}`,
  date: new Date().toISOString().slice(0, 10),
  mujoco: `mujoco-js (MuJoCo ${Math.floor(version / 100)}.${Math.floor(version / 10) % 10}.${version % 10} WASM)`,
  timestep_s: TIMESTEP,
  rounds: ROUNDS,
  sanwalk_steps_per_s: best.native.steps_per_s,
  sanwalk_wasm_node_steps_per_s: best.wasm.steps_per_s,
  mujoco_rk4_steps_per_s: best.rk4.steps_per_s,
  mujoco_implicitfast_steps_per_s: best.implicitfast.steps_per_s,
  ratio_rk4: best.native.steps_per_s / best.rk4.steps_per_s,
  ratio_implicitfast: best.native.steps_per_s / best.implicitfast.steps_per_s,
  ratio_wasm_rk4: best.wasm.steps_per_s / best.rk4.steps_per_s,
  ratio_wasm_implicitfast: best.wasm.steps_per_s / best.implicitfast.steps_per_s,
  mujoco_pd_gains: GAINS,
  mujoco_gait: gait,
  target_ratio_rk4: 80,
  target_met: best.native.steps_per_s / best.rk4.steps_per_s >= 80,
};

const f0 = (x) => Math.round(x).toLocaleString('en');
const f1 = (x) => `${x.toFixed(1)}x`;
const lines = [
  `Measured ${result.date} on ${result.machine}; ${result.mujoco}; one core each, ${ROUNDS} rounds in turn, best of each. Command: \`npm run bench:peer\`.`,
  '',
  '| engine, 1/240 s steps | steps/s | sanwalk native / it | sanwalk WASM in Node / it |',
  '| --- | --- | --- | --- |',
  `| sanwalk native, walking set, one thread | ${f0(result.sanwalk_steps_per_s)} | | |`,
  `| sanwalk WASM in Node, walking set | ${f0(result.sanwalk_wasm_node_steps_per_s)} | | |`,
  `| MuJoCo WASM in Node, RK4 | ${f0(result.mujoco_rk4_steps_per_s)} | ${f1(result.ratio_rk4)} (target 80x: ${result.target_met ? 'met' : 'not met'}) | ${f1(result.ratio_wasm_rk4)} |`,
  `| MuJoCo WASM in Node, implicitfast | ${f0(result.mujoco_implicitfast_steps_per_s)} | ${f1(result.ratio_implicitfast)} | ${f1(result.ratio_wasm_implicitfast)} |`,
  '',
  ...Object.entries(gait).map(
    ([name, g]) =>
      `MuJoCo's biped under its PD sinusoid, ${name}: ${g.mean_contacts.toFixed(2)} foot contacts a step on average, single support ${(100 * g.single_support_share).toFixed(0)}% of steps, ${g.distance_per_10s_trial_m.toFixed(2)} m forward in a 10 s trial.`,
  ),
];
if (asJson) console.log(JSON.stringify(result, null, 2));
else console.log(`\n${lines.join('\n')}\n`);
