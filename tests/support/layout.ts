// Layout checks for the screenshot and embed tests: nothing scrolls sideways, no text is cut
// or spills out of its box, nothing scrolls inside, and (in a frame) everything shown is inside
// the frame. Reads the page's own geometry (scrollWidth > clientWidth is text that did not fit).
import type { Page } from 'playwright-core';

export interface LayoutOptions {
  /** In a frame: the page itself must not scroll either way, and all text must be inside it. */
  frame: boolean;
}

/** What is wrong with the page's layout now, one line each (empty: nothing). */
export function layoutProblems(page: Page, options: LayoutOptions): Promise<string[]> {
  return page.evaluate(({ frame }) => {
    const out: string[] = [];
    const de = document.documentElement;
    if (de.scrollWidth > de.clientWidth) out.push(`the page scrolls sideways (${de.scrollWidth} > ${de.clientWidth})`);
    if (frame && de.scrollHeight > de.clientHeight) out.push(`the page scrolls in its frame (${de.scrollHeight} > ${de.clientHeight})`);
    const name = (e: Element): string =>
      `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className && typeof e.className === 'string' ? `.${e.className.trim().split(/\s+/).join('.')}` : ''} "${(e.textContent ?? '').trim().slice(0, 40)}"`;
    for (const e of document.querySelectorAll<HTMLElement>('body *')) {
      if (['OPTION', 'SCRIPT', 'STYLE', 'NOSCRIPT', 'CANVAS', 'INPUT', 'SELECT', 'TEXTAREA', 'SVG', 'IMG'].includes(e.tagName.toUpperCase())) continue;
      const style = getComputedStyle(e);
      const rect = e.getBoundingClientRect();
      // Not shown, or shown to screen readers only (a 1 px box).
      if (rect.width <= 1 || rect.height <= 1 || style.visibility === 'hidden' || e.closest('[hidden], details:not([open]) > :not(summary)')) continue;
      const hasText = [...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && (n.textContent ?? '').trim() !== '');
      const scrolls = ['auto', 'scroll'].includes(style.overflowY) || ['auto', 'scroll'].includes(style.overflowX);
      if (scrolls && (e.scrollHeight > e.clientHeight + 1 || e.scrollWidth > e.clientWidth + 1) && frame) out.push(`scrolls inside: ${name(e)}`);
      if (!hasText || style.display === 'inline') continue;
      if (e.scrollWidth > e.clientWidth + 1) out.push(`text too wide for its box (${e.scrollWidth} > ${e.clientWidth}): ${name(e)}`);
      if (style.overflowY !== 'visible' && e.scrollHeight > e.clientHeight + 1) out.push(`text cut at the bottom (${e.scrollHeight} > ${e.clientHeight}): ${name(e)}`);
      if (frame && (rect.right > innerWidth + 1 || rect.bottom > innerHeight + 1 || rect.left < -1 || rect.top < -1)) out.push(`outside the frame: ${name(e)}`);
    }
    return out;
  }, options);
}

/** Text that leaves its card: every shown element with text of its own lies inside the
 *  nearest card around it (`.card`, a gallery walk's `.gallery-walk`), or inside the scrolling or
 *  clipping box it is in, to the pixel. One line per element that does not. */
export function textOutsideCards(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const name = (e: Element): string =>
      `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${typeof e.className === 'string' && e.className ? `.${e.className.trim().split(/\s+/).join('.')}` : ''} "${(e.textContent ?? '').trim().slice(0, 30)}"`;
    for (const e of document.querySelectorAll<HTMLElement>('body *')) {
      if (['OPTION', 'SCRIPT', 'STYLE', 'NOSCRIPT'].includes(e.tagName.toUpperCase())) continue;
      const hasText = [...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && (n.textContent ?? '').trim() !== '');
      if (!hasText) continue;
      const rect = e.getBoundingClientRect();
      const style = getComputedStyle(e);
      if (rect.width <= 1 || rect.height <= 1 || style.visibility === 'hidden' || e.closest('[hidden], details:not([open]) > :not(summary)')) continue;
      // The box the text must stay in: the nearest card, or a box between that clips or scrolls.
      let box: HTMLElement | null = e.parentElement;
      while (box && !box.matches('.card, .gallery-walk') && getComputedStyle(box).overflowX === 'visible' && getComputedStyle(box).overflowY === 'visible') box = box.parentElement;
      if (!box || box === document.body) continue;
      // A box that scrolls holds its text however far it reaches (a wide table on a phone).
      if (['auto', 'scroll'].includes(getComputedStyle(box).overflowX) || ['auto', 'scroll'].includes(getComputedStyle(box).overflowY)) continue;
      const b = box.getBoundingClientRect();
      if (rect.left < b.left - 1 || rect.right > b.right + 1 || rect.top < b.top - 1 || rect.bottom > b.bottom + 1)
        out.push(
          `${name(e)} leaves ${name(box).split(' ')[0]} (${Math.round(rect.left)}–${Math.round(rect.right)} × ${Math.round(rect.top)}–${Math.round(rect.bottom)} vs ${Math.round(b.left)}–${Math.round(b.right)} × ${Math.round(b.top)}–${Math.round(b.bottom)})`,
        );
    }
    return out;
  });
}

/** The widths from a small phone to a large desktop the page is held to. */
export const WIDTHS = [320, 390, 768, 1024, 1280, 1440, 1920];
