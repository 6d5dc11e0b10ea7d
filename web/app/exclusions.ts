// Per generation, how many individuals were excluded and why (the `excluded` metric, by code):
// "hip too low" and "knee too low" are walkers that fell, "unstable simulation" ones that blew
// up numerically, "foot sank into the ground" a foot that sank. The reasons are the kernel's
// (its names by code, kernelFacts().exclusionReasons), shown translated by name (i18n.ts
// reasonText); the summary words are the page's, in both languages.
import type { RunController } from '../evolve/page/run-controller';
import { kernelFacts } from '../lib/kernel-facts';
import { onLangChange, reasonText, t } from '../lib/i18n';

/** The kernel's reasons by what happened to the walker. */
const FELL = ['hip too low', 'knee too low'];
const BLEW_UP = ['unstable simulation'];
const SANK = ['foot sank into the ground'];

export function mountExclusions(section: HTMLElement, controller: RunController): void {
  const line = document.createElement('p');
  line.id = 'p-excluded';
  line.className = 'excluded-line';
  const detail = document.createElement('ul');
  detail.id = 'p-excluded-detail';
  detail.className = 'excluded-detail';
  section.append(line, detail);
  let counts: number[] | null = null;
  let generation = -1;
  let frame = 0;

  const sum = (reasons: string[]): number => kernelFacts().exclusionReasons.reduce((a, name, c) => a + (reasons.includes(name) ? (counts?.[c] ?? 0) : 0), 0);

  function draw(): void {
    frame = 0;
    if (!counts) {
      line.textContent = '';
      detail.replaceChildren();
      return;
    }
    const excluded = counts.reduce((a, n, c) => a + (c === 0 ? 0 : n), 0);
    line.textContent = excluded === 0 ? t('excludedNone') : t('excludedSummary', { g: generation + 1, fell: sum(FELL), blew: sum(BLEW_UP), sank: sum(SANK) });
    const items: HTMLLIElement[] = [];
    counts.forEach((n, code) => {
      if (code === 0 || n === 0) return;
      const li = document.createElement('li');
      li.dataset.code = String(code);
      // The kernel's reason names, known on this thread since its workers started.
      const name = kernelFacts().exclusionReasons[code];
      li.textContent = `${name === undefined ? `#${code}` : reasonText(name)}: ${n}`;
      items.push(li);
    });
    detail.replaceChildren(...items);
  }

  function schedule(): void {
    if (!frame) frame = requestAnimationFrame(draw);
  }

  controller.listen({
    generation(event) {
      counts = event.excluded;
      generation = event.generation;
      schedule();
    },
    state(state) {
      if (state === 'ready') {
        counts = null;
        schedule();
      }
    },
  });
  onLangChange(schedule);
}
