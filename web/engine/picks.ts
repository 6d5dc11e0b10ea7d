// "Breed from these": the favourites a person picked during a run, as the run records them and
// as `sanwalk evolve --picks K:CODE,CODE;K2:CODE` reads them (favourites at generation K are the
// parents of generation K + 1). The text is what a "Share run" link carries in `?picks=`; reading
// it never throws: a damaged one is an error saying what is wrong, and the genome codes in it are
// checked by the kernel when the run starts.
import type { MessageKey } from '../lib/i18n';

/** Favourites per pick: the kernel's `Evolution.pick` takes 1 to 4 (`maxPicks()`; a link is read
 *  before any kernel is loaded, so the number stands here too, held equal by a unit test). */
export const MAX_FAVOURITES = 4;

/** One pick: at `generation` (0-based, the kernel's), these genome codes breed the next one. */
export interface RunPick {
  generation: number;
  codes: string[];
}

export interface PicksError {
  key: MessageKey;
  values: Record<string, string | number>;
}

/** The picks as `--picks` and `?picks=` write them: `K:CODE,CODE;K2:CODE`, by generation. */
export function picksText(picks: readonly RunPick[]): string {
  return picks.map((p) => `${p.generation}:${p.codes.join(',')}`).join(';');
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
