// "Breed from these": the favourites a person picked during a run, as the run records them and
// writes them in the text `sanwalk evolve --picks K:CODE,CODE;K2:CODE` reads (favourites at
// generation K are the parents of generation K + 1). Reading that text from a "Share run" link
// is web/share's (share/picks.ts).

/** Favourites per pick: the kernel's `Evolution.pick` takes 1 to 4 (`maxPicks()`; a link is read
 *  before any kernel is loaded, so the number stands here too, held equal by a unit test). */
export const MAX_FAVOURITES = 4;

/** One pick: at `generation` (0-based, the kernel's), these genome codes breed the next one. */
export interface RunPick {
  generation: number;
  codes: string[];
}

/** The picks as `--picks` and `?picks=` write them: `K:CODE,CODE;K2:CODE`, by generation. */
export function picksText(picks: readonly RunPick[]): string {
  return picks.map((p) => `${p.generation}:${p.codes.join(',')}`).join(';');
}
