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
