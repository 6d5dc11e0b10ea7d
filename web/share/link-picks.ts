// The picks a "Share run" link carries (`?picks=K:CODE,CODE;…`, as `sanwalk evolve --picks`):
// the run the link starts breeds from the same favourites at the same generations. A pick at the
// run's last generation goes on past the end for the kernel's `moreGenerations()`, so a later
// pick may be at a generation only it made (gens=60, picks 59:A;79:B: to 80, then to 100); the
// kernel says where they reach (`picksReach`, its rule for `Evolution.pick`). A damaged picks
// text, a code the kernel cannot read, or a pick past the run's end (which `sanwalk evolve
// --picks` refuses) is said in a message and left out; the run and the app go on.
import type { RunPick } from '../evolve/page/picks';
import { isPicksError, parsePicks } from './picks';
import { service } from '../evolve/page/service';
import { errorMessage } from '../lib/errors';
import { t } from '../lib/i18n';

export class LinkPicks {
  /** The link's picks, until the first run takes them. */
  private picks: RunPick[] | null = null;

  constructor(
    query: URLSearchParams,
    private readonly message: (text: string) => void,
  ) {
    const text = query.get('picks');
    if (text === null || text.trim() === '') return;
    const parsed = parsePicks(text);
    if (isPicksError(parsed)) message(t(parsed.key, parsed.values));
    else this.picks = parsed;
  }

  /** The link's picks for a run of `generations` (asked), once, with every code checked by the
   *  kernel; null when there are none (the run starts at once). */
  take(generations: number): Promise<RunPick[]> | null {
    const picks = this.picks;
    this.picks = null;
    if (!picks || picks.length === 0) return null;
    return this.checked(picks, generations);
  }

  private async checked(picks: RunPick[], generations: number): Promise<RunPick[]> {
    let kept: RunPick[];
    try {
      const kernel = await service();
      // Favourites at generation K breed generation K + 1; at the run's last generation (as far
      // as the picks before took it) the run goes on past the end.
      const reach = await kernel.picksReach(
        generations,
        picks.map((p) => p.generation),
      );
      kept = picks.filter((_, i) => reach.kept[i]);
      const past = picks.filter((_, i) => !reach.kept[i]);
      // Shown as the link writes generations (from 0, as --picks).
      if (past.length > 0) this.message(t('picksPastEnd', { generation: past.map((p) => p.generation).join(', '), last: reach.generations - 1 }));
      for (const p of kept) for (const code of p.codes) await kernel.decodeCode(code);
    } catch (error) {
      this.message(t('picksBadCode', { reason: errorMessage(error) }));
      return [];
    }
    return kept;
  }
}
