// Mounts the gallery and paper mode cards under the main view and chart (two capabilities side
// by side, neither mounting the other): the one call app.ts makes. Both cards are far below the
// first screen, so their code loads when first needed (lib/lazy-part.ts): as a card nears the
// viewport or a pointer or the focus comes to it; the gallery's also as a run starts (it fills
// when the run pauses or ends), paper mode's lineup with the first walks it shows.
import type { RunController } from '../evolve/page/run-controller';
import type { PaperBudget } from '../paper/paper';
import type { PaperLineup } from '../paper/paper-panel';
import type { DoneGalleryItem, RunOfGallery } from '../gallery/page/links';
import { drawCycleThumb } from '../chart/page/cycle-chart';
import { errorLine } from '../lib/card-message';
import { lazyCard } from '../lib/lazy-part';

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

/** What the page reads from the gallery (share, for `sanwalk:done`). */
export interface ManyWalks {
  /** The finished run's gallery, its code loaded first if it is not yet. */
  doneGallery(): Promise<DoneGalleryItem[]>;
}

export function mountManyWalks(stage: HTMLElement, hooks: ManyWalksHooks): ManyWalks {
  const galleryHost = document.createElement('article');
  const paperHost = document.createElement('article');
  galleryHost.className = 'card gallery-card';
  galleryHost.id = 'gallery';
  paperHost.className = 'card paper-card';
  paperHost.id = 'paper-mode';
  stage.append(galleryHost, paperHost);
  const galleryMessage = errorLine(galleryHost, 'gallery-message');
  const paperMessage = errorLine(paperHost, 'paper-message');
  const gallery = lazyCard(
    galleryHost,
    'galleryTitle',
    () => import('../gallery/page/gallery-panel'),
    (m) =>
      m.mountGallery(galleryHost, {
        controller: hooks.controller,
        run: hooks.run,
        walkLink: hooks.walkLink,
        showLarge: (genome, title, code) => hooks.showLarge(genome, title, code, hooks.run()?.target ?? hooks.budget()?.target ?? 0.5),
        message: galleryMessage,
        // Each walk's gait cycle is drawn by the chart's code (capabilities meet only here).
        drawCycle: (canvas, cycle, label) => drawCycleThumb(canvas, cycle, label),
      }),
    galleryMessage,
  );
  hooks.controller.listen({
    state: (state) => {
      if (state !== 'ready' && state !== 'loading') void gallery.get().catch(() => undefined);
    },
  });
  lazyCard(
    paperHost,
    'paperTitle',
    () => import('../paper/paper-panel'),
    (m) =>
      m.mountPaper(paperHost, {
        controller: hooks.controller,
        budget: hooks.budget,
        showLarge: hooks.showLarge,
        message: paperMessage,
        drawCycle: (canvas, cycle, label) => drawCycleThumb(canvas, cycle, label),
        // The gallery's lineup shows the paper's walkers too, its code loaded with the first walks.
        lineup: (box, message) => {
          let lineup: Promise<PaperLineup> | null = null;
          return {
            show(genomes, labels, current) {
              lineup ??= import('../gallery/page/lineup-show').then((l) => l.walkLineup(box, message));
              return lineup.then((l) => l.show(genomes, labels, current));
            },
          };
        },
      }),
    paperMessage,
  );
  return {
    doneGallery: () =>
      gallery.get().then(
        (g) => g.doneGallery(),
        () => [],
      ),
  };
}
