// A "Share run" link's `?picks=` text, read as `sanwalk evolve --picks K:CODE,CODE;K2:CODE` reads
// it (the run writes it: evolve/page/picks.ts `picksText`). Reading never throws: a damaged one is an
// error saying what is wrong, and the genome codes in it are checked by the kernel when the run
// starts (link-picks.ts).
import { MAX_FAVOURITES, type RunPick } from '../evolve/page/picks';
import type { MessageKey } from '../lib/i18n';

export interface PicksError {
  key: MessageKey;
  values: Record<string, string | number>;
}

/** Reads `K:CODE,CODE;K2:CODE` (as `sanwalk evolve --picks`); generations must rise. */
export function parsePicks(text: string): RunPick[] | PicksError {
  const picks: RunPick[] = [];
  for (const group of text.split(';')) {
    if (group.trim() === '') continue;
    const colon = group.indexOf(':');
    if (colon < 0) return { key: 'picksBadGroup', values: { group } };
    const k = group.slice(0, colon).trim();
    if (!/^\d{1,9}$/.test(k)) return { key: 'picksBadGeneration', values: { generation: k } };
    const generation = Number(k);
    const codes = group
      .slice(colon + 1)
      .split(',')
      .map((c) => c.trim());
    if (codes.length > MAX_FAVOURITES || codes.some((c) => !/^[A-Za-z0-9_-]+$/.test(c))) return { key: 'picksBadCodes', values: { generation, max: MAX_FAVOURITES } };
    const last = picks.at(-1);
    if (last && last.generation >= generation) return { key: 'picksOrder', values: { generation } };
    picks.push({ generation, codes });
  }
  return picks;
}

export function isPicksError(v: RunPick[] | PicksError): v is PicksError {
  return !Array.isArray(v);
}
