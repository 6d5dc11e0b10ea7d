// What became of an individual in its trial (the kernel's fate, kernel::population::Fate), in one
// vocabulary for the whole page: the population view's legend and Progress's "left out" line
// use the same words, the same categories and the same order. Each fate has a colour from the
// Okabe-Ito palette (told apart with the common colour-vision deficiencies) and a marker shape
// of its own, so the dots and the legend never rest on colour alone.
import type { MessageKey } from './i18n';

/** The page's words for the fates, in the kernel's code order (`fateName`: walks, not yet a walk,
 *  fell, knee buckled, foot in the ground, broke the simulation; a unit test holds the order). */
export const FATE_KEYS: readonly MessageKey[] = ['fateWalks', 'fateNotYet', 'fateFell', 'fateKnee', 'fateSank', 'fateBroke'];

/** The fate of each of the kernel's exclusion reasons (by its name), as kernel::population::fate
 *  gives it. */
export const REASON_FATE: Readonly<Record<string, number>> = {
  'hip too low': 2,
  'knee too low': 3,
  'foot sank into the ground': 4,
  'unstable simulation': 5,
};

/** The fates of the individuals left out of breeding (every exclusion's). */
export const EXCLUDED_FATES: readonly number[] = [2, 3, 4, 5];

/** The fates' colours (Okabe-Ito): bluish green, blue, orange, reddish purple, black, vermillion. */
export const FATE_COLORS = ['#009e73', '#0072b2', '#e69f00', '#cc79a7', '#000000', '#d55e00'] as const;
export const FATE_COUNT = FATE_COLORS.length;

/** The fates' marker shapes: a dot, a ring, a triangle pointing down, a square, a plus, a cross. */
export const FATE_SHAPES = ['circle', 'ring', 'triangle', 'square', 'plus', 'cross'] as const;
export type FateShape = (typeof FATE_SHAPES)[number];

/** The outline of a shape of radius 1 about (0, 0) (y down), as polygon corners; null for the
 *  round ones (drawn as arcs). */
export function shapeCorners(shape: FateShape): readonly (readonly [number, number])[] | null {
  const w = 0.34;
  switch (shape) {
    case 'circle':
    case 'ring':
      return null;
    case 'triangle':
      return [
        [-1, -0.75],
        [1, -0.75],
        [0, 1],
      ];
    case 'square':
      return [
        [-0.8, -0.8],
        [0.8, -0.8],
        [0.8, 0.8],
        [-0.8, 0.8],
      ];
    case 'plus':
      return [
        [-w, -1],
        [w, -1],
        [w, -w],
        [1, -w],
        [1, w],
        [w, w],
        [w, 1],
        [-w, 1],
        [-w, w],
        [-1, w],
        [-1, -w],
        [-w, -w],
      ];
    case 'cross': {
      const c = Math.SQRT1_2;
      const plus = shapeCorners('plus')!;
      return plus.map(([x, y]) => [c * (x - y), c * (x + y)] as const);
    }
  }
}

/** The shape as an SVG path of radius `r` about (cx, cy) (the legend's markers). */
export function shapePath(shape: FateShape, cx: number, cy: number, r: number): string {
  const corners = shapeCorners(shape);
  if (!corners) {
    const rr = shape === 'ring' ? r * 0.8 : r;
    return `M${cx - rr} ${cy}a${rr} ${rr} 0 1 0 ${2 * rr} 0a${rr} ${rr} 0 1 0 ${-2 * rr} 0Z`;
  }
  return `${corners.map(([x, y], i) => `${i === 0 ? 'M' : 'L'}${(cx + r * x).toFixed(2)} ${(cy + r * y).toFixed(2)}`).join('')}Z`;
}
