// The message API between an embedded sanwalk (an <iframe>) and the page around it
// (README.md, "Embedding and the message API"). Inbound messages are checked field by field:
// anything not exactly one of the documented shapes is ignored, and nothing in a message is
// ever run or put into the page as HTML.

/** Version of this message API (not of the app): `sanwalk:ready` carries it. */
export const API_VERSION = 1;

/** The shared gait's numbers, as `sanwalk replay CODE` prints them (step_length → stepLength). */
export interface ShareMetrics {
  distance: number;
  steps: number;
  stepLength: number;
}

export type Outbound =
  | { type: 'sanwalk:ready'; version: number }
  | { type: 'sanwalk:generation'; generation: number; best: number; mean: number; evaluationsPerSecond: number }
  | { type: 'sanwalk:done'; generation: number; best: number; link: string; metrics: ShareMetrics; gallery: { link: string; metrics: ShareMetrics }[] }
  | { type: 'sanwalk:gait'; link: string; metrics: ShareMetrics }
  | { type: 'sanwalk:error'; message: string };

export type Inbound = { type: 'sanwalk:load'; link: string } | { type: 'sanwalk:start' } | { type: 'sanwalk:pause' };

/** The documented inbound shapes: each type's exact set of keys. */
const SHAPES: Record<Inbound['type'], readonly string[]> = {
  'sanwalk:load': ['link', 'type'],
  'sanwalk:start': ['type'],
  'sanwalk:pause': ['type'],
};

/** The message if it has exactly a documented shape (plain object, exact keys, string link); else null. */
export function parseInbound(data: unknown): Inbound | null {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return null;
  const proto: unknown = Object.getPrototypeOf(data);
  if (proto !== Object.prototype && proto !== null) return null;
  const record = data as Record<string, unknown>;
  const type = record.type;
  if (typeof type !== 'string' || !Object.hasOwn(SHAPES, type)) return null;
  const keys = Object.keys(record).sort();
  const want = SHAPES[type as Inbound['type']];
  if (keys.length !== want.length || keys.some((k, i) => k !== want[i])) return null;
  if (type === 'sanwalk:load') return typeof record.link === 'string' ? { type, link: record.link } : null;
  return { type: type as 'sanwalk:start' | 'sanwalk:pause' };
}
