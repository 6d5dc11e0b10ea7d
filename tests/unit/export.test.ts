// Exports for animation tools, checked with parsers we did not write: the kernel's BVH read by
// three.js's BVHLoader against the simulated joint angles; the .glb read back by GLTFLoader and
// checked by Khronos's glTF validator; and the page's BVH and CSV against the command's bytes.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import * as THREE from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
// @ts-expect-error the validator ships no types; its one call is typed where it is used.
import * as validator from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';
import { exportGlb, segmentLengths } from '../../web/export/worker/gltf';
import { historyCsv, TRACE_FPS } from '../../web/export/page/formats';
import { loadKernel, ROOT } from '../support/kernel-node';

const k = loadKernel();
const Trace = k.kernelFacts().layout.at;
const LAYOUT = k.kernelFacts().layout;
const COLS = k.traceColumns();
const DEG = 180 / Math.PI;

// Node has Blob but no FileReader, which GLTFExporter's binary path uses to join its buffers:
// the smallest FileReader that does that (readAsArrayBuffer, onloadend). The browser's real
// one is used by the e2e test's download.
class NodeFileReader {
  result: ArrayBuffer | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((buffer) => {
      this.result = buffer;
      this.onloadend?.();
    });
  }
}
if (typeof (globalThis as { FileReader?: unknown }).FileReader === 'undefined') {
  (globalThis as { FileReader?: unknown }).FileReader = NodeFileReader;
}

type ValidatorReport = { issues: { numErrors: number; numWarnings: number; messages: { code: string; message: string; severity: number; pointer?: string }[] } };
const validateBytes = (validator as { validateBytes: (data: Uint8Array) => Promise<ValidatorReport> }).validateBytes;

/** A gait that walks 20 s: the paper experiment's 0.5 m walk (docs/runs, from `sanwalk paper`). */
function walkingGenome(): Uint8Array {
  const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number; walked: boolean }[];
  const walk = runs.find((r) => r.target === 0.5 && r.walked);
  if (!walk) throw new Error('docs/runs/paper-seed1.json has no 0.5 m walk');
  return k.decodeCode(walk.code);
}

/** A gait that stops early (excluded): the fittest of generation 3 of a tiny run (the kernel's
 *  `Evolution`, plain elitism), so its last frame is off the grid. */
function stoppingGenome(): Uint8Array {
  const gb = k.genomeBytes();
  const run = k.Evolution.start({ seed: 7, population: 60, generations: 4 }, k.trial(0.5, 10));
  try {
    for (let g = 0; g < 3; g++) run.advance(run.trial(), k.evaluate(run.population(), run.trial()));
    const pop = run.population();
    const fitness = k.fitnessOf(k.evaluate(pop, k.trial(0.5, 10)), k.metricsLen());
    const best = fitness.reduce((b, f, i) => (f > fitness[b]! ? i : b), 0);
    return pop.slice(best * gb, (best + 1) * gb);
  } finally {
    run.free();
  }
}

function frameAt(frames: Float64Array, i: number, c: number): number {
  return frames[i * COLS + c]!;
}

/** Angle (rad) of a rotation about +X, and how far the quaternion is from being one. */
function xAngle(q: ArrayLike<number>, at: number): { angle: number; offAxis: number } {
  const [x, y, z, w] = [q[at]!, q[at + 1]!, q[at + 2]!, q[at + 3]!];
  return { angle: 2 * Math.atan2(x, w), offAxis: Math.hypot(y, z) };
}

function cli(args: string[]): void {
  execFileSync('cargo', ['run', '--quiet', '--release', '--manifest-path', path.join(ROOT, 'wasm', 'Cargo.toml'), '--bin', 'sanwalk', '--', ...args], {
    cwd: ROOT,
    stdio: ['ignore', 'ignore', 'inherit'],
    timeout: 900_000,
  });
}

let genome: Uint8Array;
let code: string;
let stopping: Uint8Array;
beforeAll(() => {
  genome = walkingGenome();
  code = k.encodeCode(genome);
  stopping = stoppingGenome();
});

describe('BVH through three.js BVHLoader', () => {
  const check = (fps: number, seconds: number): void => {
    const text = k.bvh(genome, fps, seconds, 0);
    const frames = k.trajectory(genome, seconds, fps);
    const n = frames.length / COLS;
    const { skeleton, clip } = new BVHLoader().parse(text);
    expect(skeleton.bones.map((b) => b.name)).toEqual(expect.arrayContaining(['Hips', 'LeftUpLeg', 'LeftLeg', 'LeftFoot', 'RightUpLeg', 'RightLeg', 'RightFoot']));
    const track = (name: string): THREE.KeyframeTrack => {
      const found = clip.tracks.find((t) => t.name === name);
      if (!found) throw new Error(`no track ${name}`);
      return found;
    };
    const hips = track('Hips.position');
    expect(hips.times.length).toBe(n);
    expect(hips.times[n - 1]).toBeCloseTo((n - 1) / fps, 5);
    // Offsets are the body's real segment lengths, in centimetres.
    const { thigh, shin } = segmentLengths(frames, LAYOUT);
    const bone = (name: string): THREE.Bone => skeleton.bones.find((b) => b.name === name)!;
    expect(bone('LeftLeg').position.y).toBeCloseTo(-thigh * 100, 2);
    expect(bone('LeftFoot').position.y).toBeCloseTo(-shin * 100, 2);
    expect(bone('LeftUpLeg').position.x).toBeGreaterThan(0); // +X is the body's left

    const x0 = frameAt(frames, 0, Trace.hipX);
    let worstAngle = 0;
    let worstPosition = 0;
    const joints: [string, number, number][] = [
      ['LeftUpLeg', Trace.hipL, -1], // hip flexion is a negative X rotation
      ['LeftLeg', Trace.kneeL, 1], // knee flexion a positive one
      ['RightUpLeg', Trace.hipR, -1],
      ['RightLeg', Trace.kneeR, 1],
    ];
    let flexed = 0;
    for (let i = 0; i < n; i += 7) {
      for (const [name, column, sign] of joints) {
        const { angle, offAxis } = xAngle(track(`${name}.quaternion`).values, i * 4);
        expect(offAxis).toBeLessThan(1e-6);
        const want = sign * frameAt(frames, i, column);
        worstAngle = Math.max(worstAngle, Math.abs(angle - want) * DEG);
        if (Math.abs(want) * DEG > 5) flexed++;
      }
      // Root: centimetres, Y up, the walk along +Z from 0; X stays 0 (planar).
      const p = hips.values;
      const dx = p[i * 3]! / 100;
      const dy = p[i * 3 + 1]! / 100 - frameAt(frames, i, Trace.hipY);
      const dz = p[i * 3 + 2]! / 100 - (frameAt(frames, i, Trace.hipX) - x0);
      worstPosition = Math.max(worstPosition, Math.hypot(dx, dy, dz));
    }
    // Not a still body: the sampled frames really bend the joints.
    expect(flexed).toBeGreaterThan(10);
    expect(worstAngle).toBeLessThan(0.1);
    expect(worstPosition).toBeLessThan(0.001);
    // The walk goes forward along +Z.
    expect(hips.values[(n - 1) * 3 + 2]!).toBeGreaterThan(50);
  };

  it('matches the simulated joint angles (0.1°) and hip (1 mm) at 60 fps over 6 s', () => check(60, 6));
  it('matches at 30 and 120 fps too', () => {
    check(30, 4);
    check(120, 3);
  });

  it('exports loopable walk cycles: frames of the walk from one left heel strike to the next', () => {
    const text = k.bvh(genome, 60, 20, 2);
    const { clip } = new BVHLoader().parse(text);
    const hipL = clip.tracks.find((t) => t.name === 'LeftUpLeg.quaternion')!.values;
    const n = hipL.length / 4;
    const frames = k.trajectory(genome, 20, 60);
    const total = frames.length / COLS;
    // Find where the clip sits in the walk: its first frame is a left heel strike after 2 s.
    let start = -1;
    for (let s = 0; s + n <= total && start < 0; s++) {
      let ok = true;
      for (let i = 0; i < n && ok; i += 5) ok = Math.abs(xAngle(hipL, i * 4).angle + frameAt(frames, s + i, Trace.hipL)) * DEG < 0.1;
      if (ok) start = s;
    }
    expect(start).toBeGreaterThan(0);
    expect(frameAt(frames, start, Trace.t)).toBeGreaterThanOrEqual(2);
    expect(frameAt(frames, start, Trace.stance)).toBe(0);
    expect(frameAt(frames, start - 1, Trace.stance)).toBe(1);
    expect(frameAt(frames, start + n - 1, Trace.stance)).toBe(0);
    expect(frameAt(frames, start + n - 2, Trace.stance)).toBe(1);
  });

  it('glTF and CSV in cycles mode take the same frames the BVH exports', () => {
    const text = k.bvh(genome, 60, 20, 2);
    const bvhFrames = Number(/Frames: (\d+)/.exec(text)![1]);
    const clip = k.clipTrajectory(genome, 60, 20, 2);
    expect(clip.length / COLS).toBe(bvhFrames);
    expect(clip[Trace.t]!).toBeGreaterThanOrEqual(2);
    expect(clip[Trace.stance]!).toBe(0);
    // Seconds mode is the plain trajectory from the start.
    expect(Array.from(k.clipTrajectory(genome, 60, 3, 0))).toEqual(Array.from(k.trajectory(genome, 3, 60)));
  });

  it('refuses what it cannot export with a clear Error', () => {
    expect(() => k.bvh(genome, 25, 5, 0)).toThrow(/frame rate 25/);
    expect(() => k.bvh(genome, 60, 5, 1000)).toThrow(/walk cycles/);
    expect(() => k.bvh(new Uint8Array(3), 60, 5, 0)).toThrow(Error);
  });
});

describe('the page and the command write the same bytes', () => {
  let dir: string;
  beforeAll(() => {
    dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-export-'));
    cli(['replay', code, '--seconds', '7.5', '--trace', path.join(dir, 'trace.csv'), '--bvh', path.join(dir, 'walk.bvh'), '--fps', '30']);
    cli(['replay', code, '--seconds', '7.5', '--bvh', path.join(dir, 'cycles.bvh'), '--fps', '120', '--cycles', '3']);
    const stop = k.encodeCode(stopping);
    cli(['replay', stop, '--seconds', '12', '--trace', path.join(dir, 'stop.csv'), '--bvh', path.join(dir, 'stop.bvh'), '--fps', '60']);
  });

  it('a gait that stops early (BVH and CSV end at the exclusion): byte-identical too', () => {
    expect(k.replay(stopping, 0.5, 12)[k.Metric.excluded]).not.toBe(0);
    expect(Buffer.from(k.bvh(stopping, 60, 12, 0), 'utf8').equals(fs.readFileSync(path.join(dir, 'stop.bvh')))).toBe(true);
    expect(k.trajectoryCsv(stopping, TRACE_FPS, 12, 0)).toBe(fs.readFileSync(path.join(dir, 'stop.csv'), 'utf8'));
  });

  it('BVH over seconds (30 fps, 7.5 s): byte-identical to `replay --bvh`', () => {
    const cliText = fs.readFileSync(path.join(dir, 'walk.bvh'));
    const page = Buffer.from(k.bvh(genome, 30, 7.5, 0), 'utf8');
    expect(page.length).toBeGreaterThan(1000);
    expect(page.equals(cliText)).toBe(true);
    // Not equal by accident: another length differs.
    expect(Buffer.from(k.bvh(genome, 30, 7, 0), 'utf8').equals(cliText)).toBe(false);
  });

  it('BVH of 3 walk cycles at 120 fps: byte-identical to `replay --bvh --cycles 3`', () => {
    const cliText = fs.readFileSync(path.join(dir, 'cycles.bvh'));
    expect(Buffer.from(k.bvh(genome, 120, 7.5, 3), 'utf8').equals(cliText)).toBe(true);
  });

  it('trajectory CSV: byte-identical to `replay --trace`', () => {
    const cliText = fs.readFileSync(path.join(dir, 'trace.csv'), 'utf8');
    const page = k.trajectoryCsv(genome, TRACE_FPS, 7.5, 0);
    expect(page.split('\n')[0]).toBe(
      't,stance,hip_x,hip_y,knee_l_x,knee_l_y,foot_l_x,foot_l_y,knee_r_x,knee_r_y,foot_r_x,foot_r_y,hip_l,knee_l,hip_r,knee_r,heel_l_x,heel_l_y,toe_l_x,toe_l_y,heel_r_x,heel_r_y,toe_r_x,toe_r_y,ankle_l,ankle_r',
    );
    expect(page.split('\n')[1]).toMatch(/^0\.000000,[LR],/);
    expect(page).toBe(cliText);
  });
});

describe('the fitness history CSV', () => {
  it('writes the history with generations from 0', () => {
    const csv = historyCsv([
      { generation: 0, best: 1.5, mean: 0.25, stepLength: 0.42, distance: 3 },
      { generation: 1, best: 2, mean: 0.5, stepLength: -0.1, distance: 4.5 },
    ]);
    expect(csv).toBe('generation,best_fitness,mean_fitness,best_step_length,best_distance\n0,1.500000,0.250000,0.420000,3.000000\n1,2.000000,0.500000,-0.100000,4.500000\n');
  });
});

describe('glTF binary (.glb)', () => {
  let glb: ArrayBuffer;
  let frames: Float64Array;
  beforeAll(async () => {
    frames = k.trajectory(genome, 5, 30);
    glb = await exportGlb(frames, LAYOUT);
  });

  it('has no errors in the Khronos glTF validator', async () => {
    const report = await validateBytes(new Uint8Array(glb));
    const errors = report.issues.messages.filter((m) => m.severity === 0);
    expect(errors).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
    // The validator does find errors: a truncated file is reported.
    const broken = await validateBytes(new Uint8Array(glb.slice(0, glb.byteLength - 64)));
    expect(broken.issues.numErrors).toBeGreaterThan(0);
  });

  it('loads back with GLTFLoader: the meshes and a walk clip that bends the joints as simulated', async () => {
    const gltf = await new GLTFLoader().parseAsync(glb, '');
    const names: string[] = [];
    let meshes = 0;
    gltf.scene.traverse((o) => {
      names.push(o.name);
      if ((o as THREE.Mesh).isMesh) meshes++;
    });
    expect(names).toEqual(expect.arrayContaining(['Hips', 'LeftUpLeg', 'LeftLeg', 'LeftFoot', 'RightUpLeg', 'RightLeg', 'RightFoot']));
    expect(meshes).toBe(9);
    expect(gltf.animations.length).toBe(1);
    const clip = gltf.animations[0]!;
    const n = frames.length / COLS;
    expect(clip.duration).toBeCloseTo(frameAt(frames, n - 1, Trace.t), 4);
    const q = clip.tracks.find((t) => t.name === 'LeftUpLeg.quaternion')!;
    const knee = clip.tracks.find((t) => t.name === 'RightLeg.quaternion')!;
    const hips = clip.tracks.find((t) => t.name === 'Hips.position')!;
    expect(q.times.length).toBe(n);
    for (let i = 0; i < n; i += 9) {
      expect(Math.abs(xAngle(q.values, i * 4).angle + frameAt(frames, i, Trace.hipL)) * DEG).toBeLessThan(0.01);
      expect(Math.abs(xAngle(knee.values, i * 4).angle - frameAt(frames, i, Trace.kneeR)) * DEG).toBeLessThan(0.01);
      expect(Math.abs(hips.values[i * 3 + 1]! - frameAt(frames, i, Trace.hipY))).toBeLessThan(1e-5);
    }
    // Playing the clip puts the left foot where the simulation has it (metres, +Z forward).
    const mixer = new THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(clip).play();
    const i = Math.floor(n / 2);
    mixer.setTime(frameAt(frames, i, Trace.t));
    gltf.scene.updateMatrixWorld(true);
    const foot = gltf.scene.getObjectByName('LeftFoot')!.getWorldPosition(new THREE.Vector3());
    expect(foot.y).toBeCloseTo(frameAt(frames, i, Trace.footLY), 3);
    expect(foot.z).toBeCloseTo(frameAt(frames, i, Trace.footLX) - frameAt(frames, 0, Trace.hipX), 3);
  });
});
