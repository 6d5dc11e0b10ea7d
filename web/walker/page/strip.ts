// The stick-figure strip card: one stride of the shown walk as a row of poses, as in the paper's
// Figure 4. The kernel draws it (`stripSvg`, kernel::export::strip_svg) in the service worker;
// the page shows that SVG as an image (never as markup, so nothing in it can run) and exports it
// as SVG and, drawn into a canvas, as PNG.
import { service } from '../../evolve/page/service';
import { el } from '../../lib/dom';
import { errorMessage } from '../../lib/errors';
import { onLangChange, t } from '../../lib/i18n';

/** Poses over the stride: the paper's figure shows a stride in about this many. */
const FIGURES = 8;
/** The PNG's pixels per SVG unit, so it stays sharp in a document. */
const PNG_SCALE = 2;

/** What tests read: whether a strip is shown, its poses, or why there is none. */
export interface StripStatus {
  readonly code: string;
  readonly figures: number;
  readonly error: string;
}

export class StripCard {
  private svgText: string | null = null;
  private request = 0;
  private readonly title: HTMLElement;
  private readonly note: HTMLElement;
  private readonly caption: HTMLElement;
  private readonly image: HTMLImageElement;
  /** The blob URL of the strip now (the one `png()` reads). */
  private url = '';
  /** The blob URL the image shows or is loading, and the latest one waiting for that load to end:
   *  an image's load is never cut off (a new `src`, or revoking the URL it is still reading,
   *  aborts the request), and a URL is revoked once no image needs it. */
  private shownUrl = '';
  private nextUrl: string | null = null;
  private current: StripStatus = Object.freeze({ code: '', figures: 0, error: '' });

  /** A card after `after` (the gait-cycle card). */
  constructor(after: HTMLElement) {
    const root = el('article', 'card strip-card');
    root.id = 'strip';
    after.after(root);
    const head = el('div', 'card-head', root);
    this.title = el('h2', '', head);
    this.note = el('p', 'strip-note', root);
    const box = el('div', 'strip-box', root);
    this.image = el('img', 'strip-image', box);
    this.image.hidden = true;
    const loaded = (): void => this.loaded();
    this.image.addEventListener('load', loaded);
    this.image.addEventListener('error', loaded);
    this.caption = el('p', 'strip-caption', root);
    this.relabel();
    onLangChange(() => this.relabel());
  }

  /** Draws the strip of `genome` walking at `target` (null: no walk shown). */
  async show(gait: { genome: Uint8Array; target: number; title: string; code: string } | null): Promise<void> {
    const request = ++this.request;
    if (!gait) {
      this.set(null, Object.freeze({ code: '', figures: 0, error: '' }));
      return;
    }
    try {
      const svg = await (await service()).stripSvg(gait.genome.slice(), gait.target, FIGURES, `${gait.title} · ${t('stripTitleTarget', { target: gait.target.toFixed(2) })}`);
      if (request === this.request) this.set(svg, Object.freeze({ code: gait.code, figures: FIGURES, error: '' }));
    } catch (error) {
      if (request === this.request) this.set(null, Object.freeze({ code: gait.code, figures: 0, error: errorMessage(error) }));
    }
  }

  status(): StripStatus {
    return this.current;
  }

  /** The strip's SVG text, or null when none is shown. */
  svg(): string | null {
    return this.svgText;
  }

  /** The strip drawn into a canvas, as PNG. */
  async png(): Promise<Blob> {
    if (!this.svgText) throw new Error(t('stripNone'));
    const image = new Image();
    image.src = this.url;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(image.naturalWidth * PNG_SCALE);
    canvas.height = Math.round(image.naturalHeight * PNG_SCALE);
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('no 2D canvas for the picture');
    ctx.drawImage(image, 0, 0, canvas.width, canvas.height);
    return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the strip could not be encoded'))), 'image/png'));
  }

  private set(svg: string | null, status: StripStatus): void {
    this.svgText = svg;
    this.current = status;
    this.url = svg ? URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' })) : '';
    this.image.hidden = svg === null;
    this.display(this.url);
    this.relabel();
  }

  /** Puts `url` ('' for none) in the image at once if it is not loading, else after its load. */
  private display(url: string): void {
    const loading = this.shownUrl !== '' && !this.image.complete;
    if (loading) {
      if (this.nextUrl) URL.revokeObjectURL(this.nextUrl);
      this.nextUrl = url;
      return;
    }
    const old = this.shownUrl;
    this.shownUrl = url;
    if (url) this.image.src = url;
    else this.image.removeAttribute('src');
    if (old) URL.revokeObjectURL(old);
  }

  /** The image's load ended: the strip that came meanwhile goes in. */
  private loaded(): void {
    if (this.nextUrl === null) return;
    const next = this.nextUrl;
    this.nextUrl = null;
    this.display(next);
  }

  private relabel(): void {
    this.title.textContent = t('stripTitle');
    this.caption.textContent = t('stripCaption');
    this.image.alt = t('stripAlt', { n: FIGURES });
    const error = this.current.error;
    this.note.textContent = this.svgText ? '' : error ? t('stripFailed', { message: error }) : t('stripNone');
    this.note.hidden = this.note.textContent === '';
  }
}
