// Counts walker-coloured pixels in a PNG screenshot (shaded orange: red high, blue low).
import { PNG } from 'pngjs';

export function isWalkerPixel(r: number, g: number, b: number): boolean {
  // The walker is #ff5a1f / #e0450f lit and shaded: an orange hue, well saturated.
  return r > 150 && r - g > 70 && g > 20 && g < 170 && b < 100 && r - b > 110;
}

export function countWalkerPixels(png: Buffer): { walker: number; total: number } {
  const image = PNG.sync.read(png);
  let walker = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    if (isWalkerPixel(image.data[i]!, image.data[i + 1]!, image.data[i + 2]!)) walker++;
  }
  return { walker, total: image.width * image.height };
}

/** Pixels of a PNG within `tolerance` (per channel) of the colour `hex` ('#1f6feb'), in the
 *  whole image or only in `region` (image pixels, edges included). */
export function countColourPixels(png: Buffer, hex: string, tolerance = 40, region?: { left: number; top: number; right: number; bottom: number }): number {
  const image = PNG.sync.read(png);
  const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  const r = region ?? { left: 0, top: 0, right: image.width - 1, bottom: image.height - 1 };
  let n = 0;
  for (let y = Math.max(0, Math.floor(r.top)); y <= Math.min(image.height - 1, Math.ceil(r.bottom)); y++) {
    for (let x = Math.max(0, Math.floor(r.left)); x <= Math.min(image.width - 1, Math.ceil(r.right)); x++) {
      const i = 4 * (y * image.width + x);
      if (want.every((v, c) => Math.abs(image.data[i + c]! - v) <= tolerance)) n++;
    }
  }
  return n;
}

/** The left leg's blue (#1f6feb) lit and shaded: blue high, red low. */
export function isLeftLegPixel(r: number, g: number, b: number): boolean {
  return b > 140 && b - r > 100 && g > 50 && g < 190 && b - g > 40;
}

/** Pixels of each leg's colour in a PNG of the walker view (left blue, right orange). */
export function countLegPixels(png: Buffer): { left: number; right: number; total: number } {
  const image = PNG.sync.read(png);
  let left = 0;
  let right = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    const [r, g, b] = [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
    if (isLeftLegPixel(r, g, b)) left++;
    else if (isWalkerPixel(r, g, b)) right++;
  }
  return { left, right, total: image.width * image.height };
}
