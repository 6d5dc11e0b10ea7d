// The walker as a person for the main view: a pelvis (a bar between the hip joints), the upper
// body the model carries (torso and head, upright: the model's pelvis never tilts), the legs in
// two colours, the trail of the last stride and the step-length labels. The legs' lengths and the
// hips' width are the kernel's (`bodyDimensions()`, through the frame layout); the model has no
// torso or head shape (its upper body is a mass at the hip), so their size is drawn from the legs
// in a person's proportions and the legend says so.
import * as THREE from 'three';
import type { FrameLayout } from '../../lib/kernel-facts';

/** A person's segment lengths over the leg's (hip joint to ankle), from Winter's anthropometric
 *  table (fractions of height: thigh + shank 0.491, hip to shoulder 0.288, shoulder to chin
 *  0.052, head 0.130). Drawing proportions only; nothing simulated depends on them. */
const PROPORTION = { trunk: 0.288 / 0.491, neck: 0.052 / 0.491, head: 0.13 / 0.491 };

/** The upper body's sizes for a body, in metres. */
export function upperBody(l: FrameLayout): { trunk: number; neck: number; head: number; height: number } {
  const leg = l.thigh + l.shin;
  const trunk = leg * PROPORTION.trunk;
  const neck = leg * PROPORTION.neck;
  const head = leg * PROPORTION.head;
  return { trunk, neck, head, height: leg + trunk + neck + head };
}

/** Pelvis, torso and head, placed with the hip joint centre at the group's origin. */
export function buildUpperBody(l: FrameLayout, material: THREE.Material, jointMaterial: THREE.Material): THREE.Group {
  const { trunk, neck, head } = upperBody(l);
  const group = new THREE.Group();
  // The pelvis: a bar from hip joint to hip joint, a little wider than them.
  const width = 2 * l.hipHalfWidth + 0.08;
  const pelvis = new THREE.Mesh(new THREE.BoxGeometry(0.16, 0.11, width), material);
  pelvis.position.y = 0.03;
  const torsoWidth = 0.2;
  const torso = new THREE.Mesh(new THREE.CapsuleGeometry(torsoWidth / 2, Math.max(0.05, trunk - torsoWidth), 4, 12), material);
  torso.scale.z = Math.max(1, width / torsoWidth);
  torso.position.y = 0.06 + trunk / 2;
  const headMesh = new THREE.Mesh(new THREE.SphereGeometry(head / 2, 20, 14), jointMaterial);
  headMesh.position.y = 0.06 + trunk + neck + head / 2;
  group.add(pelvis, torso, headMesh);
  return group;
}

/** How many samples of the last stride each trail line holds. */
const TRAIL_POINTS = 48;
/** Earlier poses drawn faintly over the last stride (the onion skin). */
const GHOSTS = 3;

/** One leg's motion trail (knee and foot paths over the last stride) and its ghost poses. */
export class LegTrail {
  readonly group = new THREE.Group();
  private readonly knee: THREE.Line;
  private readonly foot: THREE.Line;
  private readonly ghosts: THREE.LineSegments;

  constructor(
    color: number,
    private readonly z: number,
  ) {
    const line = (opacity: number): THREE.Line => {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(TRAIL_POINTS * 3), 3));
      return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity, depthWrite: false }));
    };
    this.knee = line(0.45);
    this.foot = line(0.75);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(GHOSTS * 4 * 3), 3));
    this.ghosts = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.35, depthWrite: false }));
    this.group.add(this.knee, this.foot, this.ghosts);
  }

  /** Fills the trail from `sample(s) = [hipX, hipY, kneeX, kneeY, footX, footY]` over
   *  [from, to] (the last stride), `to` being now. */
  update(from: number, to: number, sample: (s: number) => readonly number[]): void {
    const knee = this.knee.geometry.getAttribute('position') as THREE.BufferAttribute;
    const foot = this.foot.geometry.getAttribute('position') as THREE.BufferAttribute;
    for (let i = 0; i < TRAIL_POINTS; i++) {
      const p = sample(from + ((to - from) * i) / (TRAIL_POINTS - 1));
      knee.setXYZ(i, p[2]!, p[3]!, this.z);
      foot.setXYZ(i, p[4]!, Math.max(0.005, p[5]!), this.z);
    }
    knee.needsUpdate = true;
    foot.needsUpdate = true;
    const ghosts = this.ghosts.geometry.getAttribute('position') as THREE.BufferAttribute;
    for (let g = 0; g < GHOSTS; g++) {
      const p = sample(to - ((to - from) * (g + 1)) / (GHOSTS + 1));
      ghosts.setXYZ(g * 4, p[0]!, p[1]!, this.z);
      ghosts.setXYZ(g * 4 + 1, p[2]!, p[3]!, this.z);
      ghosts.setXYZ(g * 4 + 2, p[2]!, p[3]!, this.z);
      ghosts.setXYZ(g * 4 + 3, p[4]!, Math.max(0, p[5]!), this.z);
    }
    ghosts.needsUpdate = true;
    for (const o of [this.knee, this.foot, this.ghosts]) o.geometry.computeBoundingSphere();
  }
}

/** A step-length label's text (its font's size) over the label's height: the scene sizes labels
 *  by it so their text is readable on a small screen. */
export const STEP_LABEL_TEXT_SHARE = 42 / 64;
/** The label's width over its height: the tag fits "0.00 m" with a little room either side. */
const STEP_LABEL_ASPECT = 176 / 64;
/** Room between the ground and a label's upper edge (m): clear of the feet, which dip a little
 *  below the ground line when down, also for a label on the far foot's side, which perspective
 *  lifts on screen against the near foot (camera 7° above, about 5 m away). */
const STEP_LABEL_LIFT = 0.1;

/** A step-length label: dark text on a white tag with a rim in the leg's colour, `height` tall in
 *  the world (sizeStepLabel). */
export function stepLabel(text: string, color: number, height: number, makeCanvas: (w: number, h: number) => HTMLCanvasElement | OffscreenCanvas): THREE.Sprite {
  const canvas = makeCanvas(176, 64);
  const ctx = canvas.getContext('2d') as CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D | null;
  if (ctx) {
    ctx.fillStyle = 'rgba(255,255,255,0.92)';
    ctx.strokeStyle = `#${color.toString(16).padStart(6, '0')}`;
    ctx.lineWidth = 5;
    ctx.beginPath();
    ctx.roundRect(3, 3, 170, 58, 12);
    ctx.fill();
    ctx.stroke();
    ctx.font = '700 42px system-ui, -apple-system, "Segoe UI", sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#1b2330';
    ctx.fillText(text, 88, 34);
  }
  const texture = new THREE.CanvasTexture(canvas as OffscreenCanvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, transparent: true, depthWrite: false, depthTest: false }));
  sizeStepLabel(sprite, height);
  sprite.renderOrder = 2;
  return sprite;
}

/** A label's width for its height (m). */
export function stepLabelWidth(height: number): number {
  return height * STEP_LABEL_ASPECT;
}

/** A label `height` tall (m) on `row` 0, hanging just under the ground line at its footprint, or
 *  on row 1, just under row 0. Under the ground, not over it: side-on, nothing of the walker is
 *  below the ground, so a label never covers it, however tall a small view makes the labels (they
 *  are drawn over the ground: their material does not test depth). */
export function sizeStepLabel(sprite: THREE.Sprite, height: number, row = 0): void {
  sprite.scale.set(stepLabelWidth(height), height, 1);
  sprite.position.y = -(STEP_LABEL_LIFT + height * (0.5 + 1.05 * row));
}
