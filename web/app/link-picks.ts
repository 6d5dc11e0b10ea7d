// The picks a "Share run" link carries (`?picks=K:CODE,CODE;…`, as `sanwalk evolve --picks`):
// the run the link starts breeds from the same favourites at the same generations. A damaged
// picks text, a code the kernel cannot read, or a pick past the run's last generation is said in
// a message and left out; the run and the app go on.
import { isPicksError, parsePicks, type RunPick } from '../engine/picks';
import { service } from '../engine/service';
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

  /** The link's picks for a run of `generations`, once, with every code checked by the kernel;
   *  null when there are none (the run starts at once). */
  take(generations: number): Promise<RunPick[]> | null {
    const picks = this.picks;
    this.picks = null;
    if (!picks || picks.length === 0) return null;
    return this.checked(picks, generations);
  }

  private async checked(picks: RunPick[], generations: number): Promise<RunPick[]> {
    // Favourites at generation K breed generation K + 1: the last generation breeds none.
    const last = generations - 1;
    const kept = picks.filter((p) => {
      if (p.generation < last) return true;
      this.message(t('picksPastEnd', { generation: p.generation, last }));
      return false;
    });
    try {
      const kernel = await service();
      for (const p of kept) for (const code of p.codes) await kernel.decodeCode(code);
    } catch (error) {
      this.message(t('picksBadCode', { reason: errorMessage(error) }));
      return [];
    }
    return kept;
  }
}
