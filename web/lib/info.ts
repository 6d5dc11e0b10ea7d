// The one-line explanation of a number, on hover, tap or keyboard: every measure's row (and the
// fitness) keeps its hint as a `title` for the mouse, and gets a small "ⓘ" button in its label,
// named "What is <label>?", that shows the hint in a line under its list. One line per list,
// so a grid of narrow cells stays as it is; it closes on Escape, a tap elsewhere or the button.
import { t } from './i18n';
import './info.css';

const OPEN = 'info-open';
let listening = false;
let lines = 0;

/** Closes the explanation under `list`, if one is shown. */
export function closeInfo(list: HTMLElement): void {
  const line = lineOf(list, false);
  if (!line || line.hidden) return;
  line.hidden = true;
  line.textContent = '';
  for (const b of list.querySelectorAll<HTMLButtonElement>(`button.info-btn.${OPEN}`)) {
    b.classList.remove(OPEN);
    b.setAttribute('aria-expanded', 'false');
  }
}

/** Gives `row` (a `<div><dt>…</dt><dd>…</dd></div>` of a `<dl>`) its hint: as its title, and
 *  behind an ⓘ button at the end of its `<dt>`. Called again (a new language), it relabels. */
export function setInfo(row: HTMLElement, label: string, hint: string): void {
  row.title = hint;
  row.dataset.hint = hint;
  const dt = row.querySelector('dt');
  const list = row.parentElement;
  if (!dt || !list) return;
  let button = dt.querySelector<HTMLButtonElement>('button.info-btn');
  if (!button) {
    button = document.createElement('button');
    button.type = 'button';
    button.className = 'info-btn';
    button.textContent = 'ⓘ';
    button.setAttribute('aria-expanded', 'false');
    button.addEventListener('click', (e) => {
      e.stopPropagation();
      toggle(row, e.currentTarget as HTMLButtonElement);
    });
    dt.append(' ', button);
  }
  button.setAttribute('aria-label', t('infoWhat', { label }));
  button.setAttribute('aria-controls', lineOf(list, true)!.id);
  // A shown explanation follows the language too.
  if (button.classList.contains(OPEN)) lineOf(list, true)!.textContent = hint;
  listen();
}

/** The explanation line after `list` (made if `make` and there is none). */
function lineOf(list: HTMLElement, make: boolean): HTMLElement | null {
  const next = list.nextElementSibling;
  if (next instanceof HTMLElement && next.classList.contains('info-line')) return next;
  if (!make) return null;
  const line = document.createElement('p');
  line.className = 'info-line';
  line.id = `info-line-${++lines}`;
  line.hidden = true;
  line.setAttribute('aria-live', 'polite');
  list.after(line);
  return line;
}

function toggle(row: HTMLElement, button: HTMLButtonElement): void {
  const list = row.parentElement!;
  const wasOpen = button.classList.contains(OPEN);
  closeInfo(list);
  if (wasOpen) return;
  const line = lineOf(list, true)!;
  line.textContent = row.dataset.hint ?? '';
  line.hidden = false;
  button.classList.add(OPEN);
  button.setAttribute('aria-expanded', 'true');
}

/** Escape closes every shown explanation (focus back on its button); so does a tap elsewhere. */
function listen(): void {
  if (listening) return;
  listening = true;
  const closeAll = (): void => {
    for (const b of document.querySelectorAll<HTMLButtonElement>(`button.info-btn.${OPEN}`)) {
      const list = b.closest('dl');
      if (list instanceof HTMLElement) closeInfo(list);
    }
  };
  document.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    const focused = document.activeElement;
    const back = focused instanceof HTMLButtonElement && focused.classList.contains(OPEN) ? focused : null;
    closeAll();
    back?.focus();
  });
  document.addEventListener('pointerdown', (e) => {
    const target = e.target;
    if (target instanceof Element && (target.closest('button.info-btn') || target.closest('.info-line'))) return;
    closeAll();
  });
}
