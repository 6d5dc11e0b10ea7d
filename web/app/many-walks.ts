// Mounts the gallery and paper mode cards under the main view and chart (two capabilities side
// by side, neither mounting the other): the one call app.ts makes.
import type { RunController } from '../evolve/page/run-controller';
import type { PaperBudget } from '../paper/paper';
import { mountPaper } from '../paper/paper-panel';
import { mountGallery, type GalleryPanel } from '../gallery/page/gallery-panel';
import type { RunOfGallery } from '../gallery/page/links';
import { drawCycleThumb } from '../chart/page/cycle-chart';
import { walkLineup } from '../gallery/page/lineup-show';
import { CardMessage } from '../lib/card-message';

export interface ManyWalksHooks {
  controller: RunController;
  /** The settings of the run on show (for share links), or null. */
  run(): RunOfGallery | null;
  /** A walk's share URL (web/share). */
  walkLink(code: string, run: RunOfGallery | null): string;
  /** The settings form checked (null if invalid): paper mode's budget and worker count. */
  budget(): (PaperBudget & { workers: number; target: number }) | null;
  /** Shows a genome in the main view (it becomes the gait Save and Export act on). */
  showLarge(genome: Uint8Array, title: string, code: string, target: number): Promise<void>;
}

/** A card's message line, under its title: what went wrong in that card is said there. */
function cardMessage(host: HTMLElement, id: string): (text: string) => void {
  const message = new CardMessage(host, id);
  let placed = false;
  return (text) => {
    if (!placed) {
      // After the card's head (its title's row), or first in the card.
      const title = host.querySelector('h2');
      const head = title && title.parentElement !== host ? title.parentElement : title;
      if (head) head.after(message.element);
      else host.prepend(message.element);
      placed = true;
    }
    message.show(text, { error: true });
  };
}

/** Returns the gallery card (share reads the finished run's walks from it, through the app). */
export function mountManyWalks(stage: HTMLElement, hooks: ManyWalksHooks): GalleryPanel {
  const galleryHost = document.createElement('article');
  const paperHost = document.createElement('article');
  stage.append(galleryHost, paperHost);
  const galleryMessage = cardMessage(galleryHost, 'gallery-message');
  const paperMessage = cardMessage(paperHost, 'paper-message');
  const gallery = mountGallery(galleryHost, {
    controller: hooks.controller,
    run: hooks.run,
    walkLink: hooks.walkLink,
    showLarge: (genome, title, code) => hooks.showLarge(genome, title, code, hooks.run()?.target ?? hooks.budget()?.target ?? 0.5),
    message: galleryMessage,
    // Each walk's gait cycle is drawn by the chart's code (capabilities meet only here).
    drawCycle: (canvas, cycle, label) => drawCycleThumb(canvas, cycle, label),
  });
  mountPaper(paperHost, {
    controller: hooks.controller,
    budget: hooks.budget,
    showLarge: hooks.showLarge,
    message: paperMessage,
    drawCycle: (canvas, cycle, label) => drawCycleThumb(canvas, cycle, label),
    // The gallery's lineup shows the paper's walkers too.
    lineup: walkLineup,
  });
  return gallery;
}
