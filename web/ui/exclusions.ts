// Per generation, how many individuals were excluded and why (metrics[4], docs/interface.md):
// codes 1 and 2 (hip or knee too low) are walkers that fell, 3 (unstable simulation) ones that
// blew up numerically, 4 a foot that sank into the ground. The reasons' names are the kernel's
// (excludedReasonName), shown translated by code (i18n.ts reasonText); the summary words are the
// page's, in both languages.
import type { RunController } from '../engine/run';
import { onLangChange, reasonText, t } from './i18n';

/** Exclusion codes by what happened to the walker. */
const FELL = [1, 2];
const BLEW_UP = [3];
const SANK = [4];

export function mountExclusions(section: HTMLElement, controller: RunController): void {
  const line = document.createElement('p');
  line.id = 'p-excluded';
  line.className = 'excluded-line';
  const detail = document.createElement('ul');
  detail.id = 'p-excluded-detail';
  detail.className = 'excluded-detail';
  section.append(line, detail);
  /** The kernel's names, asked for once per code. */
  const names = new Map<number, string>();
  let counts: number[] | null = null;
  let generation = -1;
  let frame = 0;

  const sum = (codes: number[]): number => codes.reduce((a, c) => a + (counts?.[c] ?? 0), 0);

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
      const name = names.get(code);
      li.textContent = `${name === undefined || name === `#${code}` ? `#${code}` : reasonText(code, name)}: ${n}`;
      items.push(li);
    });
    detail.replaceChildren(...items);
  }

  function schedule(): void {
    if (!frame) frame = requestAnimationFrame(draw);
  }

  async function name(code: number): Promise<void> {
    if (names.has(code)) return;
    names.set(code, `#${code}`);
    try {
      const pool = await controller.ensurePool(controller.runSettings?.workers ?? 1);
      names.set(code, await pool.excludedReasonName(code));
    } catch {
      // Keep "#code": the count is still right.
    }
    schedule();
  }

  controller.listen({
    generation(event) {
      counts = event.excluded;
      generation = event.generation;
      counts.forEach((n, code) => {
        if (code > 0 && n > 0) void name(code);
      });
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
