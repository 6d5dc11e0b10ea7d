// The bar under the walker view: the playback buttons, a scrubber over the left leg's stride (the gait-cycle chart's
// 0-100%, where the chart draws its cursor), the trail switch, and the legend that says which
// leg is which and what is drawn but not simulated. Under the view, not over it, so nothing
// covers the walker in a small frame.
import { el } from '../../lib/dom';
import { onLangChange, t } from '../../lib/i18n';
import { LEFT_LEG_COLOR, RIGHT_LEG_COLOR, BODY_COLOR } from '../shared/colors';
import type { Playback } from '../shared/playback';

export interface ViewBar {
  /** Follows the playback clock (the scrubber moves with the walk while it plays). */
  update(p: Playback): void;
  dispose(): void;
}

const hex = (color: number): string => `#${color.toString(16).padStart(6, '0')}`;

/** The bar after `view`, the playback `controls` first in it. */
export function mountViewBar(view: HTMLElement, controls: HTMLElement, act: { scrub(phase: number): void; trail(on: boolean): void }): ViewBar {
  const bar = el('div', 'view-bar');
  view.after(bar);
  bar.append(controls);
  const scrubLabel = el('label', 'view-scrub', bar);
  const scrubText = el('span', 'view-scrub-text', scrubLabel);
  const range = el('input', '', scrubLabel);
  range.type = 'range';
  range.id = 'view-scrub';
  range.min = '0';
  range.max = '100';
  range.step = '1';
  range.value = '0';
  const phaseOut = el('output', 'view-phase', scrubLabel);
  phaseOut.htmlFor.add('view-scrub');
  const trailLabel = el('label', 'view-trail', bar);
  const trail = el('input', '', trailLabel);
  trail.type = 'checkbox';
  trail.checked = true;
  trail.id = 'view-trail';
  const trailText = el('span', '', trailLabel);
  const legend = el('ul', 'view-legend', bar);

  const relabel = (): void => {
    scrubText.textContent = t('viewScrub');
    range.title = t('viewScrubHint');
    range.setAttribute('aria-valuetext', `${range.value}%`);
    trailText.textContent = t('viewTrail');
    trailLabel.title = t('viewTrailHint');
    legend.replaceChildren(
      ...(
        [
          [t('legendLeft'), LEFT_LEG_COLOR],
          [t('legendRight'), RIGHT_LEG_COLOR],
          [t('legendUpperBody'), BODY_COLOR],
          [t('legendSteps'), null],
        ] as const
      ).map(([text, color]) => {
        const li = el('li', '');
        if (color !== null) {
          const swatch = el('span', 'view-swatch', li);
          swatch.style.background = hex(color);
        }
        li.append(text);
        return li;
      }),
    );
  };
  relabel();
  onLangChange(relabel);

  const show = (percent: number): void => {
    phaseOut.textContent = `${Math.round(percent)}%`;
    range.setAttribute('aria-valuetext', `${Math.round(percent)}%`);
  };
  show(0);
  // A scrub pauses the view; a report already on its way from the view says "playing" at the old
  // place, and would put the label and the thumb back there. Such reports are passed over until
  // the view says it has paused.
  let scrubbing = false;
  range.addEventListener('input', () => {
    scrubbing = true;
    show(Number(range.value));
    act.scrub(Number(range.value) / 100);
  });
  trail.addEventListener('change', () => act.trail(trail.checked));

  return {
    update(p) {
      if (scrubbing && p.playing) return;
      if (!p.playing) scrubbing = false;
      bar.dataset.phase = p.phase === null ? '' : p.phase.toFixed(3);
      // While paused the scrubber stays where the person put it.
      if (!p.playing || p.phase === null) return;
      range.value = String(Math.round(p.phase * 100));
      show(p.phase * 100);
    },
    dispose() {
      bar.remove();
    },
  };
}
