// Walks side by side in a lineup, as the gallery and the paper mode both show them: the view
// opens once per box (or gives a message and hides the box if it cannot draw), and each walk's
// frames come from the kernel's service instance. Paper mode gets `walkLineup` from the app (a
// capability does not import another).
import { t } from '../../lib/i18n';
import { kernelFacts } from '../../lib/kernel-facts';
import { service } from '../../evolve/page/service';
import { LineupView } from './lineup-view';
import { errorMessage } from '../../lib/errors';
import './lineup.css';

const LINEUP_FPS = 30;

/** The lineup for `box`, opened once; null (with a message) where it cannot draw. */
export function openLineup(box: HTMLElement, message: (text: string) => void): Promise<LineupView | null> {
  box.hidden = false;
  return LineupView.create(box).catch((error: unknown) => {
    message(t('galleryViewUnavailable', { message: errorMessage(error) }));
    box.hidden = true;
    return null;
  });
}

/** Shows `genomes` with their labels, unless `current()` says a newer request took over. */
export async function showWalks(view: Promise<LineupView | null>, genomes: Uint8Array[], labels: string[], current: () => boolean): Promise<void> {
  const helper = await service();
  const frames = await Promise.all(genomes.map((g) => helper.trajectory(g.slice(), kernelFacts().replaySeconds, LINEUP_FPS)));
  const lineup = await view;
  if (!lineup || !current()) return;
  lineup.show(frames.map((f, i) => ({ frames: f, fps: LINEUP_FPS, label: labels[i]! })));
}

/** A lineup box as paper mode uses it: opened on the first walks shown. */
export interface WalkLineup {
  /** Shows `genomes` with their labels, unless `current()` says a newer request took over. */
  show(genomes: Uint8Array[], labels: string[], current: () => boolean): Promise<void>;
}

/** The lineup in `box`, opened when walks are first shown (a message if it cannot draw). */
export function walkLineup(box: HTMLElement, message: (text: string) => void): WalkLineup {
  let view: Promise<LineupView | null> | null = null;
  return {
    show(genomes, labels, current) {
      box.hidden = false;
      view ??= openLineup(box, message);
      return showWalks(view, genomes, labels, current);
    },
  };
}
