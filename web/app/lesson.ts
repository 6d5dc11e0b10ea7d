// The tour ("How it works") given the page's parts: the walker view's marks, the network view's
// lights and targets, the walk on show, the run's generations with the kernel's record of how
// each next one was bred, the population view's marks, and Evolve/Pause.
import type { BredGeneration } from '../tour/lesson';
import { mountTourEntry } from '../tour/tour-entry';
import { errorLine } from '../lib/card-message';
import type { NetworkCard } from '../network/network-card';
import type { PopulationChart } from '../population/page/population-chart';
import type { WalkerView } from '../walker/page/walker-view';
import type { PageParts } from './capabilities';

export interface LessonParts {
  viewCard: HTMLElement;
  networkCard: HTMLElement;
  network: NetworkCard;
  population: PopulationChart;
  view(): WalkerView | null;
}

export function mountLesson(parts: PageParts, l: LessonParts): void {
  const { controller, shown } = parts;
  let bred: BredGeneration | null = null;
  const listeners = new Set<(g: BredGeneration) => void>();
  controller.listen({
    generation(event) {
      if (!event.breeding) return;
      // The event's metrics are the run's own buffer for this call only: the tour keeps a copy.
      bred = { generation: event.generation, metrics: event.metrics.slice(), breeding: event.breeding };
      for (const f of listeners) f(bred);
    },
    state(state) {
      if (state === 'ready') bred = null;
    },
  });
  const tour = mountTourEntry(
    {
      viewCard: l.viewCard,
      networkCard: l.networkCard,
      populationCard: l.population.root,
      markWalker: (part) => l.view()?.mark(part),
      network: () => l.network.status(),
      walk: () => {
        const w = shown.walk;
        return w && { stepLength: w.trial.stepLength, target: w.target, fitness: w.trial.fitness, distance: w.trial.distance, steps: w.trial.steps };
      },
      bred: () => bred,
      onBred: (f) => listeners.add(f),
      startRun: () => {
        if (parts.form.invalid || controller.state === 'loading') return false;
        if (controller.state !== 'running') parts.controls.evolve();
        return true;
      },
      pauseRun: () => controller.pause(),
      markPopulation: (marks) => l.population.mark(marks),
    },
    l.viewCard.querySelector<HTMLElement>('.card-head')!,
    errorLine(l.viewCard, 'view-message'),
  );
  if (new URLSearchParams(location.search).get('show') === 'lesson') {
    document.documentElement.dataset.show = 'lesson';
    void shown.viewSettled.then(() => tour.open());
  }
}
