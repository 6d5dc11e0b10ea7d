// One child's genome as the kernel bred it, gene by gene: each cell coloured by the parent the
// gene came from (uniform crossover), a mutated gene drawn dark with a ring. The real genes
// first, then the network's weights (then the ankle's genes), each group labelled. SVG, sized
// to its box.
import { t } from '../lib/i18n';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** The first parent blue, the second orange: the population view's rings. */
export const FROM_A = '#0b63c5';
export const FROM_B = '#d55e00';
const MUTATED = '#1d2430';
const COLUMNS = 30;
const CELL = 9;
const GAP = 1;
const LABEL = 14;

export interface StripGenes {
  /** Per gene: bit 0 from the second parent, bit 1 changed by mutation. */
  genes: Uint8Array;
  realCount: number;
  weightCount: number;
  /** Whether mutation is shown (the crossover step shows the parents' share only). */
  mutation: boolean;
}

function node<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>, parent: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent.append(e);
  return e;
}

/** The strip as an SVG element (its words said by `label`). */
export function geneStrip(s: StripGenes, label: string): SVGSVGElement {
  const groups = [
    { key: 'tourGenesReal' as const, from: 0, to: s.realCount },
    { key: 'tourGenesWeights' as const, from: s.realCount, to: s.realCount + s.weightCount },
    { key: 'tourGenesAnkle' as const, from: s.realCount + s.weightCount, to: s.genes.length },
  ].filter((g) => g.to > g.from);
  const rowsOf = (n: number): number => Math.ceil(n / COLUMNS);
  const height = groups.reduce((h, g) => h + LABEL + rowsOf(g.to - g.from) * (CELL + GAP) + 4, 0);
  const width = COLUMNS * (CELL + GAP);
  const root = document.createElementNS(SVG_NS, 'svg');
  root.setAttribute('viewBox', `0 0 ${width} ${height}`);
  root.setAttribute('class', 'tour-genes');
  root.setAttribute('role', 'img');
  root.setAttribute('aria-label', label);
  let y = 0;
  for (const g of groups) {
    const text = node('text', { x: 0, y: y + LABEL - 4, 'font-size': 10, fill: '#3d4757' }, root);
    text.textContent = t(g.key);
    y += LABEL;
    for (let i = g.from; i < g.to; i++) {
      const k = i - g.from;
      const x = (k % COLUMNS) * (CELL + GAP);
      const cy = y + Math.floor(k / COLUMNS) * (CELL + GAP);
      const code = s.genes[i]!;
      const mutated = s.mutation && (code & 2) !== 0;
      node(
        'rect',
        { x, y: cy, width: CELL, height: CELL, fill: mutated ? MUTATED : code & 1 ? FROM_B : FROM_A, 'data-gene': i, 'data-from': code & 1 ? 'b' : 'a', ...(mutated ? { 'data-mutated': '1' } : {}) },
        root,
      );
      if (mutated) node('circle', { cx: x + CELL / 2, cy: cy + CELL / 2, r: CELL / 2 - 1.5, fill: 'none', stroke: '#ffffff', 'stroke-width': 1.2 }, root);
    }
    y += rowsOf(g.to - g.from) * (CELL + GAP) + 4;
  }
  return root;
}
