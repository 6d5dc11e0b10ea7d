// Below 700 px the walker, its numbers and the run's controls share the first screen: the view's
// colour legend, the genome code, the gait measures and the share bar leave the walker's card for
// a card of their own under the controls (layout.css orders the cards: walker, controls and
// progress, these, the network, the charts); wider, each goes back where it was.
import { byId, el } from '../lib/dom';

export const PHONE = '(max-width: 699px)';

/** A part that moves, and where it goes back to (appended to its home). */
interface Moving {
  select: string;
  home: () => HTMLElement | null;
}

const MOVING: readonly Moving[] = [
  { select: '.view-legend', home: () => document.querySelector<HTMLElement>('#view-card .view-bar') },
  { select: '.code-row', home: () => document.getElementById('metrics') },
  { select: '.measures-box', home: () => document.getElementById('view-card') },
  { select: '.share-bar', home: () => document.getElementById('view-card') },
];

/** `later` resolves once the walker view has built its bar (its legend moves too). */
export function mountPhoneFirst(later: Promise<unknown>): void {
  // An embed lays its frame out itself (share/embed.css): nothing moves there.
  if (document.documentElement.dataset.embed) return;
  const viewCard = byId('view-card');
  const more = el('article', 'card view-more');
  more.id = 'view-more';
  more.hidden = true;
  // The genome code's row is a <div> of the numbers' <dl>: it stays in one here too.
  const codeList = el('dl', 'metrics view-more-code');
  viewCard.after(more);
  const phone = matchMedia(PHONE);
  const place = (): void => {
    for (const m of MOVING) {
      const part = document.querySelector<HTMLElement>(`#view-card ${m.select}, #view-more ${m.select}`);
      const home = m.home();
      if (!part || !home) continue;
      if (!phone.matches) home.append(part);
      else if (m.select === '.code-row') {
        codeList.append(part);
        more.append(codeList);
      } else more.append(part);
    }
    if (!phone.matches) codeList.remove();
    more.hidden = !phone.matches || more.childElementCount === 0;
  };
  place();
  void later.then(place);
  phone.addEventListener('change', place);
}
