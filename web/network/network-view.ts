// The sensor-actuator network seen working, drawn as in the paper's figure 1: each leg's
// 4 sensors, 4 hidden nodes and 2 actuators, the right leg the left's mirror image about the
// middle, so mirror-symmetric pairs sit face to face; each connection by its weight (green solid
// positive, red dashed negative, ±2 thick and strong, ±1 thin and faint, zero weights left out;
// a node pointed at or focused brings out its own connections, each with its weight written on
// it, and lists them under the figure; every label sits above the lines). A node is lit while the
// kernel says its binary output is 1 (`networkTrace`, the frames of `sanwalk replay --network`),
// at the frame the walker view shows; each actuator shows its current target angle. SVG, one
// <circle> a node, drawn with attributes only (no stylesheet), so the same markup prints,
// exports as an SVG file and draws into a canvas as PNG.
import type { NetworkWalk } from '../evolve/worker/facade';
import { el } from '../lib/dom';
import { onLangChange, t, type MessageKey } from '../lib/i18n';
import { LEFT_LEG_COLOR, RIGHT_LEG_COLOR } from '../walker/shared/colors';
import type { WalkerPart } from '../walker/shared/playback';
import './network.css';

const SVG_NS = 'http://www.w3.org/2000/svg';
const NODES_PER_LEG = 10;
const SENSORS_PER_LEG = 4;
const TARGETS_PER_LEG = 6;
const TARGETS = 12;
/** The view's own coordinates (the SVG's viewBox). */
const WIDTH = 360;
const HEIGHT = 262;
const MID = WIDTH / 2;
const ROW_Y = { actuator: 58, hidden: 132, sensor: 200 } as const;
const R = 12;
const LIT = '#ffc21a';
const UNLIT = '#ffffff';
const POSITIVE = '#1f8a4c';
const NEGATIVE = '#c8362f';
/** A source's connections' opacity while it is off and on (the group's `opacity`), and each
 *  connection's own by its weight's strength, when its node is pointed at, and when another is. */
const GROUP_OPACITY = { off: 0.3, on: 0.85 } as const;
const EDGE_OPACITY = { weak: 0.3, strong: 0.8, focus: 0.95, dim: 0.04 } as const;
/** A white outline behind every label, so a label reads over the lines it sits on. */
const HALO = { stroke: '#ffffff', 'stroke-width': 3, 'stroke-linejoin': 'round', 'paint-order': 'stroke' } as const;
/** The PNG's pixels per SVG unit. */
const PNG_SCALE = 3;

/** A node's place in a leg: 0 touch, 1 hip-front, 2 hip-back, 3 knee-back, 4..8 hidden, 8 hip
 *  actuator, 9 knee actuator (the kernel's numbering, kernel::network). */
type Kind = 'touch' | 'hipFront' | 'hipBack' | 'kneeBack' | 'hidden' | 'hipActuator' | 'kneeActuator';

/** What tests read: the frame on show, the lit nodes as a 20-character 0/1 string in node order,
 *  and the four targets (rad) as drawn. */
export interface NetworkStatus {
  readonly frame: number;
  readonly frames: number;
  readonly time: number;
  readonly lit: string;
  readonly targets: readonly number[];
  readonly circles: number;
  readonly connections: number;
  readonly focused: string;
  /** The weights written on the connections of the node pointed at, in drawing order. */
  readonly weights: readonly string[];
}

function kindOf(k: number): Kind {
  if (k < SENSORS_PER_LEG) return (['touch', 'hipFront', 'hipBack', 'kneeBack'] as const)[k]!;
  if (k < 8) return 'hidden';
  return k === 8 ? 'hipActuator' : 'kneeActuator';
}

const PART: Record<Kind, WalkerPart['joint'] | null> = { touch: 'foot', hipFront: 'hip', hipBack: 'hip', kneeBack: 'knee', hidden: null, hipActuator: 'hip', kneeActuator: 'knee' };
const NAME_KEY: Record<Kind, MessageKey> = {
  touch: 'nodeTouch',
  hipFront: 'nodeHipFront',
  hipBack: 'nodeHipBack',
  kneeBack: 'nodeKneeBack',
  hidden: 'nodeHidden',
  hipActuator: 'nodeHipActuator',
  kneeActuator: 'nodeKneeActuator',
};
const SHORT_KEY: Record<Kind, MessageKey> = {
  touch: 'nodeShortTouch',
  hipFront: 'nodeShortHipFront',
  hipBack: 'nodeShortHipBack',
  kneeBack: 'nodeShortKneeBack',
  hidden: 'nodeShortHidden',
  hipActuator: 'nodeShortHip',
  kneeActuator: 'nodeShortKnee',
};

/** Where node s is drawn. The left leg fills the left half, outermost first; the right leg is its
 *  mirror image about x = MID. */
export function nodePosition(s: number): { x: number; y: number } {
  const leg = Math.floor(s / NODES_PER_LEG);
  const k = s % NODES_PER_LEG;
  let x: number;
  let y: number;
  if (k < SENSORS_PER_LEG) {
    x = 28 + 40 * k;
    y = ROW_Y.sensor;
  } else if (k < 8) {
    x = 40 + 38 * (k - SENSORS_PER_LEG);
    y = ROW_Y.hidden;
  } else {
    x = k === 8 ? 68 : 128;
    y = ROW_Y.actuator;
  }
  return { x: leg === 0 ? x : WIDTH - x, y };
}

/** Node index of target t (0..12: the left leg's hidden 1-4, hip and knee actuator, then the right's). */
function targetNode(t: number): number {
  return Math.floor(t / TARGETS_PER_LEG) * NODES_PER_LEG + SENSORS_PER_LEG + (t % TARGETS_PER_LEG);
}

/** The path of a connection from node a to node b: a loop for a self-connection, a curve
 *  otherwise, bent to the left of its direction so a -> b and b -> a stay apart. */
/** A connection's path and the point halfway along it, where its weight is written. */
function edgeGeometry(a: number, b: number): { d: string; mid: { x: number; y: number } } {
  const p = nodePosition(a);
  const q = nodePosition(b);
  if (a === b) {
    // A loop above the node (below it for the sensors' row, which has none).
    return { d: `M${p.x - 5} ${p.y - R + 1} C${p.x - 16} ${p.y - R - 20} ${p.x + 16} ${p.y - R - 20} ${p.x + 5} ${p.y - R + 1}`, mid: { x: p.x, y: p.y - R - 14 } };
  }
  const dx = q.x - p.x;
  const dy = q.y - p.y;
  const bend = p.y === q.y ? 0.35 : 0.12;
  const cx = (p.x + q.x) / 2 + -dy * bend;
  const cy = (p.y + q.y) / 2 + dx * bend;
  // End on the target's rim, where the arrowhead goes.
  const ex = q.x - ((q.x - cx) / Math.hypot(q.x - cx, q.y - cy)) * (R + 1);
  const ey = q.y - ((q.y - cy) / Math.hypot(q.x - cx, q.y - cy)) * (R + 1);
  const d = `M${p.x.toFixed(1)} ${p.y.toFixed(1)} Q${cx.toFixed(1)} ${cy.toFixed(1)} ${ex.toFixed(1)} ${ey.toFixed(1)}`;
  // The quadratic at t = 1/2.
  return { d, mid: { x: 0.25 * p.x + 0.5 * cx + 0.25 * ex, y: 0.25 * p.y + 0.5 * cy + 0.25 * ey } };
}

/** A weight as written on its connection: +2, +1, −1, −2. */
export function weightText(w: number): string {
  return `${w > 0 ? '+' : '\u2212'}${Math.abs(w)}`;
}

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>, parent?: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

const hex = (color: number): string => `#${color.toString(16).padStart(6, '0')}`;

/** A connection's own opacity when no node is pointed at: a weak one (±1) faint. */
const strength = (w: number): number => (Math.abs(w) >= 2 ? EDGE_OPACITY.strong : EDGE_OPACITY.weak);

/** The network card: the SVG, a line naming the node pointed at, the SVG and PNG buttons. */
export class NetworkView {
  readonly root: HTMLElement;
  private readonly svgRoot: SVGSVGElement;
  private readonly nodes: { g: SVGGElement; circle: SVGCircleElement; label: SVGTextElement }[] = [];
  private readonly edgeGroups: SVGGElement[] = [];
  private readonly targetTexts: SVGTextElement[] = [];
  /** Labels drawn last, over the connections: the headings, the rows' names, the targets, and
   *  the weights of the node pointed at. */
  private weightLayer!: SVGGElement;
  private readonly weightList: HTMLElement;
  /** Every connection drawn: its ends and weight. */
  private connectionList: { source: number; target: number; weight: number; path: SVGPathElement }[] = [];
  private readonly texts: { el: SVGTextElement | HTMLElement; key: MessageKey; values?: () => Record<string, string | number> }[] = [];
  private readonly caption: HTMLElement;
  private readonly note: HTMLElement;
  private readonly title: HTMLElement;
  private readonly buttons: HTMLButtonElement[] = [];
  private walk: NetworkWalk | null = null;
  private frame = -1;
  private litWord = 0;
  private focused = -1;
  private edges = 0;
  /** The clock it follows: the walker view's playback, or its own when there is no view. */
  private clock = { time: 0, speed: 1, playing: false, duration: 0, at: 0, own: false };
  private raf = 0;

  /** `mark` is told the walker part of the node pointed at (null: none). */
  constructor(
    parent: HTMLElement,
    private readonly mark: (part: WalkerPart | null) => void = () => {},
  ) {
    this.root = el('section', 'network-card', parent);
    this.root.id = 'network';
    const head = el('div', 'network-head', this.root);
    this.title = el('h2', 'network-title', head);
    const actions = el('div', 'network-actions', head);
    for (const kind of ['svg', 'png'] as const) {
      const b = el('button', 'network-export', actions);
      b.type = 'button';
      b.dataset.kind = kind;
      b.addEventListener('click', () => void this.export(kind));
      this.buttons.push(b);
    }
    this.svgRoot = svg('svg', { viewBox: `0 0 ${WIDTH} ${HEIGHT}`, xmlns: SVG_NS, role: 'group', class: 'network-svg', 'font-family': 'system-ui, sans-serif' });
    this.root.append(this.svgRoot);
    this.caption = el('p', 'network-caption', this.root);
    this.caption.setAttribute('aria-live', 'polite');
    this.weightList = el('p', 'network-weights', this.root);
    this.weightList.id = 'network-weights';
    this.weightList.hidden = true;
    this.note = el('p', 'network-note', this.root);
    this.build();
    this.relabel();
    onLangChange(() => this.relabel());
    this.loop();
  }

  private build(): void {
    const s = this.svgRoot;
    svg('rect', { x: 0, y: 0, width: WIDTH, height: HEIGHT, fill: '#ffffff' }, s);
    const defs = svg('defs', {}, s);
    for (const [id, color] of [
      ['arrow-pos', POSITIVE],
      ['arrow-neg', NEGATIVE],
    ] as const) {
      const m = svg('marker', { id: `network-${id}`, viewBox: '0 0 6 6', refX: 5, refY: 3, markerWidth: 5, markerHeight: 5, orient: 'auto' }, defs);
      svg('path', { d: 'M0 0 L6 3 L0 6 z', fill: color }, m);
    }
    // The mirror axis.
    svg('line', { x1: MID, y1: 22, x2: MID, y2: 226, stroke: '#9aa3b2', 'stroke-dasharray': '4 4', 'stroke-width': 1 }, s);
    // Connections under the nodes, one group per source so a lit source lights its own.
    const edgeLayer = svg('g', { 'aria-hidden': 'true', fill: 'none' }, s);
    for (let source = 0; source < 2 * NODES_PER_LEG; source++) {
      this.edgeGroups.push(svg('g', { 'data-source': source, opacity: GROUP_OPACITY.off }, edgeLayer));
    }
    // Nodes.
    for (let node = 0; node < 2 * NODES_PER_LEG; node++) {
      const leg = Math.floor(node / NODES_PER_LEG);
      const kind = kindOf(node % NODES_PER_LEG);
      const { x, y } = nodePosition(node);
      const g = svg('g', { tabindex: 0, role: 'img', 'data-node': node, class: 'network-node' }, s);
      const circle = svg('circle', { cx: x, cy: y, r: R, fill: UNLIT, stroke: leg === 0 ? hex(LEFT_LEG_COLOR) : hex(RIGHT_LEG_COLOR), 'stroke-width': kind === 'hidden' ? 1.5 : 2.5 }, g);
      const below = y === ROW_Y.sensor;
      const label = svg('text', { x, y: below ? y + R + 11 : y + 4, 'text-anchor': 'middle', 'font-size': 9, fill: '#1d2430', 'pointer-events': 'none', ...(below ? HALO : {}) }, g);
      this.nodes.push({ g, circle, label });
      const focus = (): void => this.focus(node);
      g.addEventListener('pointerenter', focus);
      g.addEventListener('focus', focus);
      g.addEventListener('pointerleave', () => this.focus(-1));
      g.addEventListener('blur', () => this.focus(-1));
    }
    this.buildLabels();
  }

  /** The labels, after the connections and nodes in the SVG's order, so they are drawn over them. */
  private buildLabels(): void {
    const layer = svg('g', { 'pointer-events': 'none', 'data-layer': 'labels' }, this.svgRoot);
    const heading = (x: number, key: MessageKey, color: string): void => {
      const text = svg('text', { x, y: 16, 'text-anchor': 'middle', 'font-size': 12, 'font-weight': 600, fill: color, ...HALO }, layer);
      this.texts.push({ el: text, key });
    };
    heading(MID / 2, 'networkLeftLeg', hex(LEFT_LEG_COLOR));
    heading(MID + MID / 2, 'networkRightLeg', '#c2410c');
    const mirror = svg('text', { x: MID, y: 238, 'text-anchor': 'middle', 'font-size': 10, fill: '#5b6472', ...HALO }, layer);
    this.texts.push({ el: mirror, key: 'networkMirror' });
    // Row names, in the middle where the mirror leaves room.
    for (const [row, key] of [
      ['actuator', 'networkActuators'],
      ['hidden', 'networkHidden'],
      ['sensor', 'networkSensors'],
    ] as const) {
      const text = svg('text', { x: MID, y: ROW_Y[row] - 18, 'text-anchor': 'middle', 'font-size': 9, fill: '#5b6472', ...HALO }, layer);
      this.texts.push({ el: text, key });
    }
    // The actuators' target angles, above each actuator.
    for (let a = 0; a < 4; a++) {
      const node = Math.floor(a / 2) * NODES_PER_LEG + 8 + (a % 2);
      const { x, y } = nodePosition(node);
      this.targetTexts.push(svg('text', { x, y: y - R - 6, 'text-anchor': 'middle', 'font-size': 10, fill: '#1d2430', 'font-variant-numeric': 'tabular-nums', ...HALO }, layer));
    }
    // (Said in words by the list under the figure.)
    this.weightLayer = svg('g', { 'data-layer': 'weights', 'aria-hidden': 'true', 'font-size': 9, 'font-weight': 700, 'text-anchor': 'middle', 'font-variant-numeric': 'tabular-nums' }, layer);
  }

  /** Shows the network of a walk (null: none), from its first frame. */
  setWalk(walk: NetworkWalk | null): void {
    this.walk = walk;
    this.frame = -1;
    for (const g of this.edgeGroups) g.replaceChildren();
    this.edges = 0;
    this.connectionList = [];
    if (walk) {
      for (let source = 0; source < 2 * NODES_PER_LEG; source++) {
        for (let target = 0; target < TARGETS; target++) {
          const w = walk.weights[source * TARGETS + target]!;
          if (w === 0) continue;
          const to = targetNode(target);
          const path = svg(
            'path',
            {
              d: edgeGeometry(source, to).d,
              stroke: w > 0 ? POSITIVE : NEGATIVE,
              'stroke-width': Math.abs(w) === 2 ? 2.2 : 1,
              'stroke-opacity': strength(w),
              'stroke-dasharray': w > 0 ? 'none' : '3 2',
              'marker-end': `url(#network-arrow-${w > 0 ? 'pos' : 'neg'})`,
              'data-target': to,
              'data-weight': w,
            },
            this.edgeGroups[source],
          );
          this.connectionList.push({ source, target: to, weight: w, path });
          this.edges++;
        }
      }
      const frames = this.frameCount();
      const fps = frames > 1 ? 1 / (walk.frames[walk.frameLen]! - walk.frames[0]!) : 60;
      this.clock = { ...this.clock, time: 0, duration: (frames - 1) / fps, at: performance.now() };
    }
    this.root.dataset.ready = walk ? 'yes' : 'no';
    const focused = this.focused;
    this.focused = -1;
    this.paint(0);
    this.focus(focused);
    this.relabel();
  }

  /** Follows the walker view's playback clock (reported a few times a second; in between it runs
   *  on at the same speed, so the lights keep pace with the walker). */
  follow(p: { time: number; speed: number; playing: boolean; duration: number }): void {
    this.clock = { time: p.time, speed: p.speed, playing: p.playing, duration: p.duration, at: performance.now(), own: false };
    this.paint(p.time);
  }

  /** No walker view (no WebGL): the network keeps its own clock, looping the walk at real time. */
  ownClock(): void {
    this.clock = { ...this.clock, playing: true, speed: 1, at: performance.now(), own: true };
  }

  status(): NetworkStatus {
    const lit = Array.from({ length: 2 * NODES_PER_LEG }, (_, s) => ((this.litWord >>> s) & 1 ? '1' : '0')).join('');
    return Object.freeze({
      frame: this.frame,
      frames: this.frameCount(),
      time: this.frame >= 0 && this.walk ? this.walk.frames[this.frame * this.walk.frameLen]! : 0,
      lit,
      targets: Object.freeze(this.targetsAt(this.frame)),
      circles: this.svgRoot.querySelectorAll('circle').length,
      connections: this.edges,
      focused: this.focused >= 0 ? this.nodeName(this.focused) : '',
      weights: Array.from(this.weightLayer.children, (e) => e.textContent ?? ''),
    });
  }

  /** Shows the frame at playback time `time` now (what the clock does each frame) and returns
   *  what the SVG then draws, read back from it: the lit nodes (circles filled as lit) as a 0/1
   *  string in node order, and the actuators' target texts. Tests drive it frame by frame. */
  paintAt(time: number): { frame: number; lit: string; targets: string[] } {
    this.paint(time);
    return {
      frame: this.frame,
      lit: this.nodes.map((n) => (n.circle.getAttribute('fill') === LIT ? '1' : '0')).join(''),
      targets: this.targetTexts.map((e) => e.textContent ?? ''),
    };
  }

  /** Every frame's time (s), as the kernel gave them. */
  frameTimes(): number[] {
    const w = this.walk;
    return w ? Array.from({ length: this.frameCount() }, (_, i) => w.frames[i * w.frameLen]!) : [];
  }

  /** The SVG as a standalone file's text. */
  svgText(): string {
    const copy = this.svgRoot.cloneNode(true) as SVGSVGElement;
    copy.setAttribute('width', String(WIDTH * 2));
    copy.setAttribute('height', String(HEIGHT * 2));
    for (const g of copy.querySelectorAll('[tabindex]')) g.removeAttribute('tabindex');
    return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(copy)}\n`;
  }

  async png(): Promise<Blob> {
    const url = URL.createObjectURL(new Blob([this.svgText()], { type: 'image/svg+xml' }));
    try {
      const image = new Image();
      image.src = url;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = WIDTH * PNG_SCALE;
      canvas.height = HEIGHT * PNG_SCALE;
      const ctx = canvas.getContext('2d');
      if (!ctx) throw new Error('no 2D canvas for the picture');
      ctx.drawImage(image, 0, 0, canvas.width, canvas.height);
      return await new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the network could not be encoded'))), 'image/png'));
    } finally {
      URL.revokeObjectURL(url);
    }
  }

  private async export(kind: 'svg' | 'png'): Promise<void> {
    const blob = kind === 'svg' ? new Blob([this.svgText()], { type: 'image/svg+xml' }) : await this.png();
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = `sanwalk-network.${kind}`;
    a.hidden = true;
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 60_000);
  }

  private frameCount(): number {
    return this.walk ? Math.floor(this.walk.frames.length / this.walk.frameLen) : 0;
  }

  /** The frame on show at playback time `time`: the last frame at or before it, as the kernel
   *  took it (frame i is the state after the physics step at its time). */
  private frameAt(time: number): number {
    const n = this.frameCount();
    if (!this.walk || n === 0) return -1;
    const w = this.walk;
    const t0 = w.frames[0]!;
    const dt = n > 1 ? w.frames[w.frameLen]! - t0 : 1;
    return Math.min(n - 1, Math.max(0, Math.floor((time - t0) / dt + 1e-6)));
  }

  private targetsAt(frame: number): number[] {
    if (!this.walk || frame < 0) return [];
    const at = frame * this.walk.frameLen;
    return [3, 4, 5, 6].map((c) => this.walk!.frames[at + c]!);
  }

  /** Lights the nodes of the frame at `time`; nothing is touched unless the frame changed. */
  private paint(time: number): void {
    const frame = this.frameAt(time);
    if (frame === this.frame) return;
    const all = this.frame === -1;
    this.frame = frame;
    const word = this.walk && frame >= 0 ? this.walk.frames[frame * this.walk.frameLen + 2]! : 0;
    const changed = word ^ this.litWord;
    this.litWord = word;
    for (let s = 0; s < 2 * NODES_PER_LEG; s++) {
      if (!((changed >>> s) & 1) && !all) continue;
      const on = ((word >>> s) & 1) === 1;
      this.nodes[s]!.circle.setAttribute('fill', on ? LIT : UNLIT);
      this.nodes[s]!.g.dataset.lit = on ? '1' : '0';
      this.edgeGroups[s]!.setAttribute('opacity', String(this.edgeOpacity(s, on)));
      this.nodes[s]!.g.setAttribute('aria-label', this.nodeLabel(s));
    }
    const targets = this.targetsAt(frame);
    this.targetTexts.forEach((text, a) => {
      const x = targets[a];
      text.textContent = x === undefined ? '' : `${Math.round((x * 180) / Math.PI)}°`;
    });
    if (this.focused >= 0) this.caption.textContent = this.nodeLabel(this.focused);
  }

  /** A source's group opacity: by its light, or whole while a node is pointed at (each
   *  connection then has its own). */
  private edgeOpacity(_source: number, on: boolean): number {
    if (this.focused >= 0) return 1;
    return on ? GROUP_OPACITY.on : GROUP_OPACITY.off;
  }

  /** Points at node s (-1: none): names it, brings out its connections in and out, and marks its
   *  joint or foot on the walker. */
  private focus(s: number): void {
    if (s === this.focused) return;
    this.focused = s;
    for (let source = 0; source < this.edgeGroups.length; source++) {
      this.edgeGroups[source]!.setAttribute('opacity', String(this.edgeOpacity(source, ((this.litWord >>> source) & 1) === 1)));
    }
    // The node's connections out and in stand out, their weights written on them; the others fade.
    this.weightLayer.replaceChildren();
    for (const c of this.connectionList) {
      const own = c.source === s || c.target === s;
      c.path.setAttribute('stroke-opacity', String(s < 0 ? strength(c.weight) : own ? EDGE_OPACITY.focus : EDGE_OPACITY.dim));
      if (!own) continue;
      const { x, y } = edgeGeometry(c.source, c.target).mid;
      const label = svg('text', { x: x.toFixed(1), y: (y + 3).toFixed(1), fill: c.weight > 0 ? POSITIVE : NEGATIVE, ...HALO }, this.weightLayer);
      label.textContent = weightText(c.weight);
    }
    for (const [i, n] of this.nodes.entries()) n.circle.setAttribute('stroke-opacity', s < 0 || i === s ? '1' : '0.55');
    this.caption.textContent = s >= 0 ? this.nodeLabel(s) : t('networkPoint');
    this.listWeights(s);
    const joint = s >= 0 ? PART[kindOf(s % NODES_PER_LEG)] : null;
    this.mark(s >= 0 && joint ? { leg: Math.floor(s / NODES_PER_LEG) as 0 | 1, joint } : null);
  }

  /** The node's connections in words under the figure, strongest first: what it drives and what
   *  drives it, each with its weight. */
  private listWeights(s: number): void {
    const own = s >= 0 ? this.connectionList.filter((c) => c.source === s || c.target === s) : [];
    this.weightList.hidden = own.length === 0 && s < 0;
    if (s < 0) {
      this.weightList.textContent = '';
      return;
    }
    const list = (cs: typeof own, end: (c: (typeof own)[number]) => number): string =>
      cs
        .slice()
        .sort((a, b) => Math.abs(b.weight) - Math.abs(a.weight))
        .map((c) => `${this.nodeName(end(c))} ${weightText(c.weight)}`)
        .join(', ') || t('networkWeightsNone');
    const out = own.filter((c) => c.source === s);
    const into = own.filter((c) => c.target === s);
    this.weightList.textContent = `${t('networkWeightsOut', { list: list(out, (c) => c.target) })} ${t('networkWeightsIn', { list: list(into, (c) => c.source) })}`;
  }

  private nodeName(s: number): string {
    const k = s % NODES_PER_LEG;
    const side = t(s < NODES_PER_LEG ? 'sideLeft' : 'sideRight');
    return t(NAME_KEY[kindOf(k)], { side, k: k - SENSORS_PER_LEG + 1 });
  }

  /** A node's name and state, and an actuator's target: what a screen reader and the caption say. */
  private nodeLabel(s: number): string {
    const on = ((this.litWord >>> s) & 1) === 1;
    let text = `${this.nodeName(s)}: ${t(on ? 'nodeOn' : 'nodeOff')}`;
    const k = s % NODES_PER_LEG;
    if (k >= 8) {
      const x = this.targetsAt(this.frame)[Math.floor(s / NODES_PER_LEG) * 2 + (k - 8)];
      if (x !== undefined) text += `; ${t('nodeTarget', { deg: Math.round((x * 180) / Math.PI) })}`;
    }
    return text;
  }

  private relabel(): void {
    this.title.textContent = t('networkTitle');
    this.svgRoot.setAttribute('aria-label', t('networkLabel'));
    for (const { el: e, key } of this.texts) e.textContent = t(key);
    this.nodes.forEach((n, s) => {
      const k = s % NODES_PER_LEG;
      n.label.textContent = kindOf(k) === 'hidden' ? String(k - SENSORS_PER_LEG + 1) : t(SHORT_KEY[kindOf(k)]);
      n.g.setAttribute('aria-label', this.nodeLabel(s));
    });
    const [svgButton, pngButton] = this.buttons;
    svgButton!.textContent = 'SVG';
    svgButton!.title = t('networkSvgHint');
    svgButton!.setAttribute('aria-label', t('networkSvgHint'));
    pngButton!.textContent = 'PNG';
    pngButton!.title = t('networkPngHint');
    pngButton!.setAttribute('aria-label', t('networkPngHint'));
    for (const b of this.buttons) b.disabled = !this.walk;
    this.caption.textContent = this.focused >= 0 ? this.nodeLabel(this.focused) : t('networkPoint');
    this.listWeights(this.focused);
    this.note.textContent = this.walk ? t('networkKey') : t('networkNone');
  }

  /** Keeps the lights on the walker's frame between the view's reports. */
  private loop(): void {
    const tick = (): void => {
      this.raf = requestAnimationFrame(tick);
      const c = this.clock;
      if (!this.walk || !c.playing) return;
      let time = c.time + ((performance.now() - c.at) / 1000) * c.speed;
      if (c.own && time > c.duration + 1.5) {
        this.clock = { ...c, time: 0, at: performance.now() };
        time = 0;
      }
      this.paint(Math.min(time, c.duration));
    };
    this.raf = requestAnimationFrame(tick);
  }

  dispose(): void {
    cancelAnimationFrame(this.raf);
    this.root.remove();
  }
}
