// The walker as a glTF binary (.glb) with one animation clip, for game engines and Blender.
// The rig is the BVH's (Hips > UpLeg > Leg > Foot per side) so both exports animate the same
// joints; every mesh hangs off a joint node and moves rigidly with it (node animation, no
// skinning: the model's segments are rigid). glTF's own conventions: metres, Y up, the walk
// goes along +Z, X is the body's left. The tracks are the kernel's trajectory frames, unchanged
// but for float32 storage: no maths of the walk is redone here.
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import type { FrameLayout } from '../../lib/kernel-facts';
/** The view's walker colours (web/walker/shared/scene.ts), so the export looks like the page. */
const NEAR_COLOR = 0xff5a1f;
const FAR_COLOR = 0xe0450f;
const JOINT_COLOR = 0x2b3442;

export const JOINT_NAMES = ['Hips', 'LeftUpLeg', 'LeftLeg', 'LeftFoot', 'RightUpLeg', 'RightLeg', 'RightFoot'] as const;

/** Segment lengths (m) measured on the first frame: the body's segments are rigid. */
export function segmentLengths(frames: Float64Array, layout: FrameLayout): { thigh: number; shin: number } {
  const C = layout.at;
  if (frames.length < layout.columns) throw new Error('the walk has no frames');
  const hx = frames[C.hipX]!;
  const hy = frames[C.hipY]!;
  const kx = frames[C.kneeLX]!;
  const ky = frames[C.kneeLY]!;
  return { thigh: Math.hypot(kx - hx, ky - hy), shin: Math.hypot(frames[C.footLX]! - kx, frames[C.footLY]! - ky) };
}

/**
 * Rotation about the lateral +X axis by `angle` rad, as a quaternion (x, y, z, w). With the
 * thigh hanging down, a negative angle swings it forward: hip flexion is -X, knee flexion +X,
 * the BVH's convention.
 */
function aboutX(angle: number, out: number[]): void {
  out.push(Math.sin(angle / 2), 0, 0, Math.cos(angle / 2));
}

/** The walker's node tree with its meshes, and the clip that walks it. */
export function walkerScene(frames: Float64Array, layout: FrameLayout): { scene: THREE.Scene; clip: THREE.AnimationClip } {
  const { thigh, shin } = segmentLengths(frames, layout);
  const { columns: COLUMNS, at: C, hipHalfWidth: HIP_HALF_WIDTH } = layout;
  const n = Math.floor(frames.length / COLUMNS);
  const near = new THREE.MeshStandardMaterial({ name: 'walker-left', color: NEAR_COLOR, roughness: 0.8, metalness: 0 });
  const far = new THREE.MeshStandardMaterial({ name: 'walker-right', color: FAR_COLOR, roughness: 0.8, metalness: 0 });
  const joint = new THREE.MeshStandardMaterial({ name: 'joint', color: JOINT_COLOR, roughness: 0.8, metalness: 0 });

  const scene = new THREE.Scene();
  scene.name = 'sanwalk';
  const hips = new THREE.Object3D();
  hips.name = 'Hips';
  scene.add(hips);
  const pelvis = new THREE.Mesh(new THREE.CapsuleGeometry(0.075, HIP_HALF_WIDTH * 2, 4, 12), near);
  pelvis.name = 'pelvis';
  pelvis.rotation.z = Math.PI / 2; // the capsule's axis is Y; the pelvis lies along X
  hips.add(pelvis);

  for (const [side, x, material] of [
    ['Left', HIP_HALF_WIDTH, near],
    ['Right', -HIP_HALF_WIDTH, far],
  ] as const) {
    const up = new THREE.Object3D();
    up.name = `${side}UpLeg`;
    up.position.set(x, 0, 0);
    hips.add(up);
    const thighMesh = new THREE.Mesh(new THREE.CapsuleGeometry(0.058, Math.max(0.01, thigh - 0.1), 4, 12), material);
    thighMesh.name = `${side}-thigh`;
    thighMesh.position.y = -thigh / 2;
    up.add(thighMesh);

    const leg = new THREE.Object3D();
    leg.name = `${side}Leg`;
    leg.position.set(0, -thigh, 0);
    up.add(leg);
    const knee = new THREE.Mesh(new THREE.SphereGeometry(0.052, 16, 10), joint);
    knee.name = `${side}-knee`;
    leg.add(knee);
    const shinMesh = new THREE.Mesh(new THREE.CapsuleGeometry(0.046, Math.max(0.01, shin - 0.08), 4, 12), material);
    shinMesh.name = `${side}-shin`;
    shinMesh.position.y = -shin / 2;
    leg.add(shinMesh);

    const foot = new THREE.Object3D();
    foot.name = `${side}Foot`;
    foot.position.set(0, -shin, 0);
    leg.add(foot);
    const footMesh = new THREE.Mesh(new THREE.SphereGeometry(0.048, 16, 10), joint);
    footMesh.name = `${side}-foot`;
    foot.add(footMesh);
  }

  const t0 = frames[C.t]!;
  const x0 = frames[C.hipX]!;
  const times: number[] = [];
  const hipPosition: number[] = [];
  const rotations: Record<'LeftUpLeg' | 'LeftLeg' | 'RightUpLeg' | 'RightLeg', number[]> = { LeftUpLeg: [], LeftLeg: [], RightUpLeg: [], RightLeg: [] };
  for (let i = 0; i < n; i++) {
    const f = (c: number): number => frames[i * COLUMNS + c]!;
    times.push(f(C.t) - t0);
    // The clip starts at the origin, like the BVH: the walk goes from z = 0 along +Z.
    hipPosition.push(0, f(C.hipY), f(C.hipX) - x0);
    aboutX(-f(C.hipL), rotations.LeftUpLeg);
    aboutX(f(C.kneeL), rotations.LeftLeg);
    aboutX(-f(C.hipR), rotations.RightUpLeg);
    aboutX(f(C.kneeR), rotations.RightLeg);
  }
  hips.position.set(0, hipPosition[1]!, 0);
  const tracks: THREE.KeyframeTrack[] = [new THREE.VectorKeyframeTrack('Hips.position', times, hipPosition)];
  for (const [name, values] of Object.entries(rotations)) tracks.push(new THREE.QuaternionKeyframeTrack(`${name}.quaternion`, times, values));
  const clip = new THREE.AnimationClip('walk', -1, tracks);
  return { scene, clip };
}

/** The .glb bytes of the walker walking `frames` (the kernel's trajectory frames, in `layout`;
 *  the hip joints' half distance is the kernel BVH's, the planar model has none). */
export async function exportGlb(frames: Float64Array, layout: FrameLayout): Promise<ArrayBuffer> {
  const { scene, clip } = walkerScene(frames, layout);
  const result = await new GLTFExporter().parseAsync(scene, { binary: true, animations: [clip] });
  if (!(result instanceof ArrayBuffer)) throw new Error('the glTF exporter returned JSON instead of binary');
  return result;
}
