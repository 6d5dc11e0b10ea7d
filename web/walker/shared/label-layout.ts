// The walker view's text labels on screen: the metre marks' and the step lengths'. Each label's
// text box is projected to the view (CSS px from its top left); a step length is shown only where
// its box fits inside the view clear of the metre marks and of every newer step's label (the
// newest steps, by the walker, keep theirs), so no two labels ever overlap, at any size: a small
// view shows fewer of them, not a pile.
import * as THREE from 'three';

/** A label's box on screen (CSS px from the view's top left) and its text. */
export interface LabelBox {
  text: string;
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The share of a label sprite its text (or its rimmed box) takes, and its text. */
export interface LabelInfo {
  text: string;
  widthShare: number;
  heightShare: number;
}

export function labelInfo(sprite: THREE.Sprite): LabelInfo | null {
  return (sprite.userData.label as LabelInfo | undefined) ?? null;
}

const v = new THREE.Vector3();
const top = new THREE.Vector3();

/** The label's box on screen, or null behind the camera or for a sprite with no label. */
export function labelBox(sprite: THREE.Sprite, camera: THREE.PerspectiveCamera, width: number, height: number): LabelBox | null {
  const info = labelInfo(sprite);
  if (!info) return null;
  const depth = -v.copy(sprite.position).applyMatrix4(camera.matrixWorldInverse).z;
  if (depth <= camera.near) return null;
  v.copy(sprite.position).project(camera);
  // A sprite faces the camera: its half height is the projection of its top's offset.
  top.set(sprite.position.x, sprite.position.y + sprite.scale.y / 2, sprite.position.z).project(camera);
  const halfH = (Math.abs(top.y - v.y) * height) / 2;
  const halfW = halfH * (sprite.scale.x / sprite.scale.y);
  const cx = ((v.x + 1) / 2) * width;
  const cy = ((1 - v.y) / 2) * height;
  const w = 2 * halfW * info.widthShare;
  const h = 2 * halfH * info.heightShare;
  return { text: info.text, x: cx - w / 2, y: cy - h / 2, width: w, height: h };
}

const meets = (a: LabelBox, b: LabelBox): boolean => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
const inView = (b: LabelBox, width: number, height: number): boolean => b.x + b.width > 0 && b.x < width && b.y + b.height > 0 && b.y < height;
const inside = (b: LabelBox, width: number, height: number): boolean => b.x >= 0 && b.y >= 0 && b.x + b.width <= width && b.y + b.height <= height;

/** Shows the step labels that fit (newest first) and returns every label box in view. */
export function thinLabels(marks: readonly THREE.Sprite[], steps: readonly THREE.Sprite[], camera: THREE.PerspectiveCamera, width: number, height: number): LabelBox[] {
  camera.updateMatrixWorld();
  const kept: LabelBox[] = [];
  for (const m of marks) {
    const b = labelBox(m, camera, width, height);
    if (b && inView(b, width, height)) kept.push(b);
  }
  for (let i = steps.length - 1; i >= 0; i--) {
    const s = steps[i]!;
    const b = labelBox(s, camera, width, height);
    s.visible = b !== null && inside(b, width, height) && !kept.some((k) => meets(k, b));
    if (s.visible && b) kept.push(b);
  }
  return kept;
}
