// A card's own message line: what an action in the card (an import, a save, a Reset) came to,
// said next to it rather than at the top of the page. One at a time (a new one replaces the
// old), dismissed by its × or Escape within the card, read out politely by screen readers (the
// line is a status region that stays in the page, so a new text is announced). A message may
// carry an Undo, offered for a while (UNDO_MS), after which the message goes by itself.
import { t } from './i18n';
import { el } from './dom';
import './card-message.css';

/** How long an Undo is offered. */
export const UNDO_MS = 30_000;

export interface CardMessageOptions {
  /** Puts back what the action changed; offered as an "Undo" button for UNDO_MS. */
  undo?: () => void | Promise<void>;
  /** Something went wrong (the line in the error colours), not news. */
  error?: boolean;
}

export class CardMessage {
  /** The status region, put in the card by the caller. */
  readonly element = el('div', 'card-message');
  private timer = 0;

  /** `card`: where Escape dismisses the message (from anywhere in it but a text field). */
  constructor(
    private readonly card: HTMLElement,
    id: string,
  ) {
    this.element.id = id;
    this.element.setAttribute('role', 'status');
    this.element.setAttribute('aria-live', 'polite');
    this.element.setAttribute('aria-atomic', 'true');
    card.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape' || !this.shown) return;
      // Escape in a field is the field's own (a rename's Escape cancels the rename).
      const target = e.target as HTMLElement;
      if (target.closest('input, textarea, select') && !this.element.contains(target)) return;
      e.preventDefault();
      this.dismiss();
    });
  }

  get shown(): boolean {
    return this.element.childElementCount > 0;
  }

  /** The message's words (empty when none is shown). */
  get text(): string {
    return this.element.querySelector('.card-message-text')?.textContent ?? '';
  }

  show(text: string, options: CardMessageOptions = {}): void {
    window.clearTimeout(this.timer);
    const line = el('p', options.error ? 'card-message-line error' : 'card-message-line');
    line.append(el('span', 'card-message-text', text));
    const { undo } = options;
    if (undo) {
      const b = el('button', 'card-message-undo', t('savedUndo'));
      b.type = 'button';
      b.addEventListener('click', () => {
        this.dismiss();
        void Promise.resolve(undo()).catch((e: unknown) => this.show(t('errorGeneric', { message: e instanceof Error ? e.message : String(e) }), { error: true }));
      });
      line.append(b);
      this.timer = window.setTimeout(() => this.dismiss(), UNDO_MS);
    }
    const close = el('button', 'dismiss', '\u00d7');
    close.type = 'button';
    close.setAttribute('aria-label', t('dismiss'));
    close.addEventListener('click', () => this.dismiss());
    line.append(close);
    this.element.replaceChildren(line);
  }

  dismiss(): void {
    window.clearTimeout(this.timer);
    const hadFocus = this.element.contains(document.activeElement);
    this.element.replaceChildren();
    // Focus on the message's own buttons would fall to the page's top: it stays in the card.
    if (hadFocus) {
      if (!this.card.hasAttribute('tabindex')) this.card.tabIndex = -1;
      this.card.focus();
    }
  }
}

/** A card's error line under its title, made in the card the first time something goes wrong
 *  there: after the card's head (its title's row), or first in the card. */
export function errorLine(host: HTMLElement, id: string): (text: string) => void {
  const message = new CardMessage(host, id);
  return (text) => {
    if (!message.element.isConnected) {
      const title = host.querySelector('h2');
      const head = title && title.parentElement !== host ? title.parentElement : title;
      if (head) head.after(message.element);
      else host.prepend(message.element);
    }
    message.show(text, { error: true });
  };
}
