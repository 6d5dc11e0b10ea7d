// Per generation, how many individuals were excluded and why (the `excluded` metric, by code).
// The summary counts them by fate in the population view's words (lib/fates.ts: fell, knee
// buckled, foot in the ground, broke the simulation), so the two never tell a generation
// differently; the list below it gives the kernel's reasons (its names by code,
// kernelFacts().exclusionReasons), shown translated by name (i18n.ts reasonText).
import type { RunController } from '../evolve/page/run-controller';
import { kernelFacts } from '../lib/kernel-facts';
import { onLangChange, reasonText, t } from '../lib/i18n';
import { EXCLUDED_FATES, FATE_KEYS, REASON_FATE } from '../lib/fates';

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

  /** How many of the generation met `fate`. */
  const ofFate = (fate: number): number => kernelFacts().exclusionReasons.reduce((a, name, c) => a + (REASON_FATE[name] === fate ? (counts?.[c] ?? 0) : 0), 0);

  function draw(): void {
    frame = 0;
    if (!counts) {
      line.textContent = '';
      detail.replaceChildren();
      return;
    }
    const excluded = counts.reduce((a, n, c) => a + (c === 0 ? 0 : n), 0);
    const list = EXCLUDED_FATES.map((fate) => t('fateCount', { fate: t(FATE_KEYS[fate]!), n: ofFate(fate) })).join(t('fateListSeparator'));
    line.textContent = excluded === 0 ? t('excludedNone') : t('excludedSummary', { g: generation + 1, list });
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
