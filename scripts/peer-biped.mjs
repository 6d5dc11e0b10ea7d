// The planar biped of sanwalk's kernel (wasm/kernel/src/body.rs) as MuJoCo MJCF, for
// `npm run bench:peer`: an upright pelvis that slides in x and z but does not pitch, carrying
// the 47.4 kg upper body; thighs 0.43 m / 7 kg and shins 0.43 m / 4.3 kg (centres of mass and
// radii of gyration as the kernel's, from Winter's table); hips and knees driven by PD position
// actuators (kp, kv, torque limit 200 N m as the kernel's); point-like feet that touch a ground
// plane, and nothing else touches. Sagittal plane: x forward, z up, hinges about y.
const THIGH = { length: 0.43, mass: 7.0, com: 0.433, gyration: 0.323 };
const SHIN = { length: 0.43, mass: 4.3, com: 0.433, gyration: 0.302 };
const PELVIS_MASS = 47.4;
const FOOT_RADIUS = 0.02;
/** The step, as the kernel's (RK4 at 240 Hz). */
export const TIMESTEP = 1 / 240;
/** Per MuJoCo timing: 10 trials of 10 s from the initial pose (24,000 steps). */
const TRIALS = 10;
const TRIAL_STEPS = 2400;
/** PD gains of the position actuators (N m / rad, N m s / rad). */
export const GAINS = { kp: 1500, kv: 60 };

function inertial(s) {
  const i = s.mass * (s.gyration * s.length) ** 2;
  return `<inertial pos="0 0 ${-s.com * s.length}" mass="${s.mass}" diaginertia="${i} ${i} ${i}"/>`;
}

function leg(side, y) {
  return `
      <body name="thigh_${side}" pos="0 ${y} 0">
        <joint name="hip_${side}" type="hinge" axis="0 1 0" range="-2 2"/>
        ${inertial(THIGH)}
        <geom type="capsule" fromto="0 0 0 0 0 ${-THIGH.length}" size="0.04" contype="0" conaffinity="0"/>
        <body name="shin_${side}" pos="0 0 ${-THIGH.length}">
          <joint name="knee_${side}" type="hinge" axis="0 1 0" range="0 2.5"/>
          ${inertial(SHIN)}
          <geom type="capsule" fromto="0 0 0 0 0 ${-SHIN.length}" size="0.03" contype="0" conaffinity="0"/>
          <geom name="foot_${side}" type="sphere" pos="0 0 ${-SHIN.length}" size="${FOOT_RADIUS}" mass="0" contype="2" conaffinity="1" friction="1 0.005 0.0001"/>
        </body>
      </body>`;
}

/** MJCF for one integrator ('RK4', 'implicitfast', 'Euler') at `timestep` seconds. */
export function bipedXml(integrator, timestep) {
  const height = THIGH.length + SHIN.length + FOOT_RADIUS;
  const actuator = (joint) => `<position joint="${joint}" kp="${GAINS.kp}" kv="${GAINS.kv}" forcelimited="true" forcerange="-200 200"/>`;
  return `<mujoco model="sanwalk planar biped">
  <option timestep="${timestep}" integrator="${integrator}" gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="ground" type="plane" size="50 5 0.1" contype="1" conaffinity="2"/>
    <body name="pelvis" pos="0 0 ${height}">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="${PELVIS_MASS}" diaginertia="1 1 1"/>
      ${leg('l', 0.1)}
      ${leg('r', -0.1)}
    </body>
  </worldbody>
  <actuator>
    ${['hip_l', 'knee_l', 'hip_r', 'knee_r'].map(actuator).join('\n    ')}
  </actuator>
</mujoco>
`;
}

/** The kernel's hanging-chain test (wasm/kernel/src/dynamics/tests.rs,
 *  `energy_drift_without_torques_or_contact_is_bounded`) as MJCF: the walker's four segments
 *  hanging from a pin at the stance foot (shin, thigh carrying the pelvis mass at its far end,
 *  thigh, shin), no actuators, no contacts, energy on. `CHAIN_QPOS` is the test's start (its
 *  absolute angles 0.2, -0.1, 0.3, 0.1 rad from the downward vertical, as joint angles). */
export const CHAIN_QPOS = [0.2, -0.3, 0.4, -0.2];
export function chainXml(integrator, timestep) {
  const own = (s) => s.mass * (s.gyration * s.length) ** 2;
  const link = (s, comFromTop) => `<inertial pos="0 0 ${-comFromTop}" mass="${s.mass}" diaginertia="${own(s)} ${own(s)} ${own(s)}"/>`;
  // The stance thigh with the pelvis mass at its far end: one inertial, its centre of mass and
  // its inertia about that centre (parallel axes).
  const c = (1 - THIGH.com) * THIGH.length;
  const m = THIGH.mass + PELVIS_MASS;
  const com = (THIGH.mass * c + PELVIS_MASS * THIGH.length) / m;
  const i = own(THIGH) + THIGH.mass * (c - com) ** 2 + PELVIS_MASS * (THIGH.length - com) ** 2;
  return `<mujoco model="sanwalk hanging chain">
  <option timestep="${timestep}" integrator="${integrator}" gravity="0 0 -9.81"><flag energy="enable" contact="disable"/></option>
  <worldbody>
    <body name="stance_shin">
      <joint name="j0" type="hinge" axis="0 1 0"/>
      ${link(SHIN, (1 - SHIN.com) * SHIN.length)}
      <body name="stance_thigh" pos="0 0 ${-SHIN.length}">
        <joint name="j1" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 ${-com}" mass="${m}" diaginertia="${i} ${i} ${i}"/>
        <body name="swing_thigh" pos="0 0 ${-THIGH.length}">
          <joint name="j2" type="hinge" axis="0 1 0"/>
          ${link(THIGH, THIGH.com * THIGH.length)}
          <body name="swing_shin" pos="0 0 ${-THIGH.length}">
            <joint name="j3" type="hinge" axis="0 1 0"/>
            ${link(SHIN, SHIN.com * SHIN.length)}
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <keyframe><key qpos="${CHAIN_QPOS.join(' ')}"/></keyframe>
</mujoco>
`;
}

/** The PD targets at time `t`: a walking-like sinusoid written into `ctrl` (hip_l, knee_l,
 *  hip_r, knee_r). The hips swing in antiphase; each knee flexes while its leg swings forward,
 *  leading the hip by 0.8 rad so the foot leaves the ground: measured, the biped is in single
 *  support about half the time and moves forward about 5 cm/s, so contacts make and break. */
export function walkingTargets(t, ctrl) {
  const hip = 2 * Math.PI * 0.9 * t; // 0.9 strides a second
  const s = Math.sin(hip);
  const k = Math.sin(hip + 0.8);
  ctrl[0] = -0.35 * s;
  ctrl[1] = 0.05 + 1.1 * Math.max(0, k);
  ctrl[2] = 0.35 * s;
  ctrl[3] = 0.05 + 1.1 * Math.max(0, -k);
}

/** mujoco-js started: `{ module, name }`, or `{ error }` saying why it cannot load here. */
export async function loadMujoco() {
  let load;
  try {
    load = (await import('mujoco-js')).default;
  } catch (error) {
    return {
      error: `mujoco-js cannot be loaded (${error?.message ?? error}). It is an optional dev dependency: \`npm ci\` installs it from package-lock.json, or \`npm install --no-save mujoco-js@0.0.7\`.`,
    };
  }
  try {
    const module = await load();
    const v = module.mj_version();
    return { module, name: `mujoco-js (MuJoCo ${Math.floor(v / 100)}.${Math.floor(v / 10) % 10}.${v % 10} WASM)` };
  } catch (error) {
    return { error: `mujoco-js is installed but its WASM module did not start: ${error?.message ?? error}` };
  }
}

/** A MuJoCo model and data for one integrator: `time()` runs TRIALS trials from the initial
 *  pose under the PD sinusoid and counts steps/s; `gait()` (untimed) says how it moved. The
 *  timed loop reads nothing back from MuJoCo, so only its step and the four controls count. */
export function mujocoRig(mujoco, integrator, timestep = TIMESTEP) {
  const file = `/biped-${integrator}-${Math.round(1 / timestep)}.xml`;
  mujoco.module.FS.writeFile(file, bipedXml(integrator, timestep));
  const model = mujoco.module.MjModel.loadFromXML(file);
  const data = new mujoco.module.MjData(model);
  const steps = Math.round((TRIAL_STEPS * TIMESTEP) / timestep);
  const trial = (each) => {
    mujoco.module.mj_resetData(model, data);
    const ctrl = data.ctrl;
    for (let i = 0; i < steps; i++) {
      walkingTargets(i * timestep, ctrl);
      mujoco.module.mj_step(model, data);
      each?.();
    }
  };
  return {
    time() {
      const t0 = performance.now();
      for (let k = 0; k < TRIALS; k++) trial();
      const stepsPerS = (TRIALS * steps) / ((performance.now() - t0) / 1000);
      return { steps_per_s: stepsPerS, simulated_s_per_s: stepsPerS * timestep };
    },
    gait() {
      let contacts = 0;
      let single = 0;
      trial(() => {
        contacts += data.ncon;
        if (data.ncon === 1) single++;
      });
      return { mean_contacts: contacts / steps, single_support_share: single / steps, distance_per_10s_trial_m: data.qpos[0] };
    },
    free() {
      data.delete();
      model.delete();
    },
  };
}

/** The hanging chain's worst energy error in 10 s, as a share of the motion's energy, in
 *  mujoco-js (the kernel's test measures the same on the same chain). */
export function mujocoChainError(mujoco, integrator, timestep) {
  const file = `/chain-${integrator}-${Math.round(1 / timestep)}.xml`;
  mujoco.module.FS.writeFile(file, chainXml(integrator, timestep));
  const model = mujoco.module.MjModel.loadFromXML(file);
  const data = new mujoco.module.MjData(model);
  const energy = () => data.energy[0] + data.energy[1];
  mujoco.module.mj_forward(model, data);
  const rest = energy();
  for (const [i, q] of CHAIN_QPOS.entries()) data.qpos[i] = q;
  mujoco.module.mj_forward(model, data);
  const e0 = energy();
  let worst = 0;
  for (let i = 0; i < Math.round(10 / timestep); i++) {
    mujoco.module.mj_step(model, data);
    worst = Math.max(worst, Math.abs(energy() - e0));
  }
  data.delete();
  model.delete();
  return worst / (e0 - rest);
}
