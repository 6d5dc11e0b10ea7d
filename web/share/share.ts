// Sharing and embedding: the "Share gait" / "Share run" / "Copy embed code" / "Evolve from
// here" buttons, opening `#g=` links (on load, on a hash change, or by message), the compact
// `?embed=1` page, and the message API to the page around an <iframe> (api.ts, README.md).
// Everything from a link or a message is data: it is decoded by the kernel and shown with
// textContent, never run or inserted as HTML.
import type { GaitMetrics } from '../lib/kernel-facts';
import type { GenerationEvent, RunCheckpoint, RunController } from '../evolve/page/run-controller';
import { onLangChange, t, type MessageKey } from '../lib/i18n';
import { defaultSettings, type SettingName, type Settings } from '../evolve/shared/settings';
import { API_VERSION, parseInbound, type Outbound, type ShareMetrics } from './api';
import { DEFAULT_EMBED_SIZE, EMBED_SIZES, MAX_SHARE_URL, appBase, embedSnippet, gaitUrl, isLocalHost, runUrl, type LinkError, type RunKey } from './link';
import { loadLink, type LoadedLink } from './load-link';
import { picksText } from '../evolve/page/picks';
import { service } from '../evolve/page/service';
import './share.css';
import './embed.css';
import { errorMessage } from '../lib/errors';
import { writeClipboard } from '../lib/clipboard';
import { el } from '../lib/dom';

/** What the app gives this module: its controller and a few small hooks. */
export interface ShareHost {
  controller: RunController;
  /** The form's settings if all are valid. */
  settings(): Settings | null;
  /** Puts run settings from a link into the form (checked like typed input). */
  applySettings(text: Partial<Record<SettingName, string>>): void;
  /** Stops any run and shows this gait walking, with its replay metrics at step length `target`. */
  showShared(genome: Uint8Array, code: string, metrics: GaitMetrics, target: number): void;
  /** Starts a run with the form's settings; `from` gives its generation 0. */
  evolve(from?: RunCheckpoint): void;
  message(text: string): void;
  /** A link (the page's or a message's) could not be opened: no walk is on its way from it. */
  linkFailed(): void;
  /** The finished run's distinct walks for `sanwalk:done` (`[{link, metrics}]`, fittest first),
   *  from the gallery card: the app passes it in, so share never reaches into the gallery. It is
   *  called on the 'done' state and waits for the gallery that state starts loading. */
  doneGallery(): Promise<{ link: string; metrics: ShareMetrics }[]>;
  /** The card the share buttons go into. */
  card: HTMLElement;
}

/** What e2e tests read on `window.__sanwalkShare`: the gait on show from a link, or the error. */
export interface ShareStatus {
  readonly code: string;
  readonly link: string;
  readonly metrics: Readonly<ShareMetrics> | null;
  readonly error: string;
  readonly embed: '' | 'player' | 'evolver';
}

declare global {
  interface Window {
    readonly __sanwalkShare: ShareStatus;
  }
}

const KEY_TO_SETTING: Record<RunKey, SettingName> = { step: 'target', cadence: 'cadence', knee: 'kneeLift', pop: 'population', gens: 'generations', seed: 'seed' };

export function shareMetrics(m: GaitMetrics): ShareMetrics {
  return { distance: m.distance, steps: m.steps, stepLength: m.stepLength };
}

function runKeys(s: Settings | null): Partial<Record<RunKey, number>> | null {
  if (!s) return null;
  const keys: Partial<Record<RunKey, number>> = { step: s.target, pop: s.population, gens: s.generations, seed: s.seed };
  // The style targets only when asked: a link without them walks naturally.
  if (s.cadence !== null) keys.cadence = s.cadence;
  if (s.kneeLift !== null) keys.knee = s.kneeLift;
  return keys;
}

/** The relative link of a gait for the page's own genome-code anchor. */
export function gaitHref(code: string, settings: Settings | null): string {
  return gaitUrl('', code, runKeys(settings)).url;
}

function linkMessage(error: LinkError): string {
  return t(error.key, error.values);
}

export interface Share {
  /** Opens the page's own `#g=` (or `?code=`) link, if it has one. */
  openFromPage(): Promise<void>;
  /** Posts `sanwalk:ready` to the page around the iframe (once the app can take messages). */
  ready(): void;
}

export function mountShare(host: ShareHost): Share {
  const card = new ShareCard(host);
  return { openFromPage: () => card.openFromPage(), ready: () => card.ready() };
}

/** The compact `?embed=1` page: 'player' with a gait, else 'evolver'; '' on the full page. */
function embedMode(query: URLSearchParams, hasGait: boolean): ShareStatus['embed'] {
  const embed: ShareStatus['embed'] = query.get('embed') === '1' ? (hasGait ? 'player' : 'evolver') : '';
  if (embed) {
    document.documentElement.dataset.embed = embed;
    // The page's header (and its h1) is hidden in a frame: the frame's page still has a title.
    const heading = el('h1', 'visually-hidden');
    heading.textContent = `sanwalk — ${t('subtitle')}`;
    onLangChange(() => (heading.textContent = `sanwalk — ${t('subtitle')}`));
    document.body.prepend(heading);
  }
  return embed;
}

/** The share bar's parts: the buttons, the embed size, the copied text's box and its note. */
function shareBar(card: HTMLElement) {
  const bar = el('div', 'share-bar');
  const buttons = el('div', 'share-buttons');
  const gait = button('shareGait', 'b-share-gait');
  const run = button('shareRun', 'b-share-run');
  const embed = button('shareEmbed', 'b-share-embed');
  const from = button('evolveFromHere', 'b-evolve-from');
  // The embed's frame size, offered beside its button.
  const sizeLabel = el('label', 'share-size');
  const sizeText = el('span', '', sizeLabel);
  sizeText.dataset.i18n = 'shareEmbedSize';
  sizeText.textContent = t('shareEmbedSize');
  const size = el('select', '', sizeLabel) as HTMLSelectElement;
  size.id = 'share-embed-size';
  for (const s of EMBED_SIZES) {
    const o = el('option', '', size);
    o.value = `${s.width}x${s.height}`;
    o.textContent = `${s.width} × ${s.height}`;
    o.selected = s === DEFAULT_EMBED_SIZE;
  }
  const { kindLabel, kind } = embedKindList();
  buttons.append(gait, run, embed, kindLabel, sizeLabel, from);
  const out = el('input', 'share-out') as HTMLInputElement;
  out.id = 'share-out';
  out.readOnly = true;
  out.hidden = true;
  out.setAttribute('aria-labelledby', 'share-status');
  // Why a share button is greyed (the example walk is no run's gait; a run going): said under
  // the buttons, and to screen readers as the greyed buttons' description.
  const why = el('p', 'share-why');
  why.id = 'share-why';
  why.hidden = true;
  const note = el('p', 'share-status');
  note.id = 'share-status';
  note.setAttribute('aria-live', 'polite');
  // A live preview of the embed as chosen, loaded only once opened (it runs the whole app).
  const preview = el('details', 'share-preview');
  const previewSummary = el('summary', '', preview);
  previewSummary.dataset.i18n = 'embedPreview';
  previewSummary.textContent = t('embedPreview');
  const previewBox = el('div', 'share-preview-box', preview);
  bar.append(buttons, why, out, note, preview);
  card.append(bar);
  // In an embed, a way out to the full app.
  const full = el('a', 'share-full') as HTMLAnchorElement;
  full.id = 'share-full';
  full.target = '_blank';
  full.rel = 'noopener';
  full.dataset.i18n = 'openFullApp';
  full.textContent = t('openFullApp');
  card.querySelector('.card-head')?.append(full);
  return { gait, run, embed, from, size, kind, preview, previewBox, out, note, why, full };
}

type EmbedKind = 'player' | 'playerNetwork' | 'evolver' | 'paper';
const EMBED_KINDS: readonly { value: EmbedKind; label: MessageKey }[] = [
  { value: 'player', label: 'embedPlayer' },
  { value: 'playerNetwork', label: 'embedPlayerNetwork' },
  { value: 'evolver', label: 'embedEvolver' },
  { value: 'paper', label: 'embedPaper' },
];

/** What the embed shows: the player, the player with its network, the evolver, or the
 *  paper's experiment (the evolver at the paper's budget). */
function embedKindList(): { kindLabel: HTMLLabelElement; kind: HTMLSelectElement } {
  const kindLabel = el('label', 'share-size');
  const kindText = el('span', '', kindLabel);
  kindText.dataset.i18n = 'embedKind';
  kindText.textContent = t('embedKind');
  const kind = el('select', '', kindLabel) as HTMLSelectElement;
  kind.id = 'share-embed-kind';
  for (const k of EMBED_KINDS) {
    const o = el('option', '', kind);
    o.value = k.value;
    o.dataset.i18n = k.label;
    o.textContent = t(k.label);
  }
  return { kindLabel, kind };
}

class ShareCard {
  private readonly query = new URLSearchParams(location.search);
  private readonly framed = window.parent !== window;
  private readonly hasGait = new URLSearchParams(location.hash.slice(1)).has('g') || this.query.has('code');
  private status: ShareStatus;
  /** The gait the share buttons act on: the one from a link or the latest best of a run. */
  private current: { genome: Uint8Array; code: string } | null = null;
  private lastEvent: GenerationEvent | null = null;
  /** `sanwalk:start` resumes only a pause that `sanwalk:pause` asked for. */
  private pausedByMessage = false;
  private readonly base = appBase(location.href);
  private readonly b: ReturnType<typeof shareBar>;

  constructor(private readonly host: ShareHost) {
    const embed = embedMode(this.query, this.hasGait);
    this.status = Object.freeze({ code: '', link: '', metrics: null, error: '', embed });
    Object.defineProperty(window, '__sanwalkShare', { get: () => this.status, configurable: false, enumerable: true });
    this.b = shareBar(host.card);
    this.b.full.hidden = !embed;
    this.listenToButtons();
    host.controller.listen({
      state: (state) => {
        this.refresh();
        if (state === 'done' && this.lastEvent) void this.postDone(this.lastEvent);
      },
      generation: (event) => {
        this.lastEvent = event;
        const first = !this.current;
        this.current = { genome: event.bestGenome, code: event.bestCode };
        // Buttons change only when the first gait appears; the rest is read when clicked.
        if (first) this.refresh();
        this.post({ type: 'sanwalk:generation', generation: event.generation, best: event.best, mean: event.mean, evaluationsPerSecond: event.evaluationsPerSecond });
      },
    });
    // A setting changed (typed, or the example's taken): the way out carries the new one.
    document.getElementById('settings')?.addEventListener('change', () => this.refresh());
    window.addEventListener('message', (event: MessageEvent) => this.fromParent(event));
    window.addEventListener('hashchange', () => {
      if (new URLSearchParams(location.hash.slice(1)).has('g')) void this.open(location.hash, true);
    });
    this.refresh();
    // The worker starts when first needed (a link, a share, the end of an embedded run), not at
    // load: a third kernel compiling beside the GA's workers would slow the run's start.
  }

  /** Opens the page's own `#g=` (or `?code=`) link, if it has one. */
  async openFromPage(): Promise<void> {
    if (this.hasGait) await this.open(location.search + location.hash, true);
  }

  ready(): void {
    this.refresh();
    this.post({ type: 'sanwalk:ready', version: API_VERSION });
  }

  private post(message: Outbound): void {
    // The parent may be on any origin (a course page); what is posted is public anyway.
    if (this.framed) window.parent.postMessage(message, '*');
  }

  private fullGaitLink(code: string): string {
    return gaitUrl(this.base, code, runKeys(this.host.settings())).url;
  }

  private refresh(): void {
    const { b, host, current } = this;
    const running = host.controller.state === 'running';
    b.gait.disabled = !current;
    b.from.disabled = !current || running || !host.settings();
    b.run.disabled = !host.settings();
    // The reason, first of those that apply: no gait of a run or a link, a run going, settings to fix.
    const why: MessageKey | null = !current ? 'shareWhyNoGait' : running ? 'shareWhyRunning' : !host.settings() ? 'errorFixInputs' : null;
    b.why.hidden = why === null;
    b.why.textContent = why ? t(why) : '';
    for (const button of [b.gait, b.from, b.run]) {
      if (button.disabled && why) {
        button.setAttribute('aria-describedby', b.why.id);
        button.title = t(why);
      } else {
        button.removeAttribute('aria-describedby');
        button.removeAttribute('title');
      }
    }
    b.full.href = current ? this.fullGaitLink(current.code) : runUrl(this.base, runKeys(host.settings()) ?? {});
  }

  private async copy(text: string, what: MessageKey): Promise<void> {
    const { out, note } = this.b;
    out.value = text;
    out.hidden = false;
    out.select();
    // Without clipboard permission (or focus) the text is selected in the box to copy.
    const copied = await writeClipboard(text);
    note.textContent = t(copied ? 'shareCopied' : 'shareCopyByHand', { what: t(what) });
  }

  private listenToButtons(): void {
    const { b, host, base } = this;
    b.gait.addEventListener('click', () => {
      this.refresh();
      if (!this.current) return;
      const link = gaitUrl(base, this.current.code, runKeys(host.settings()));
      void this.copy(link.url, 'shareGait').then(() => {
        if (!link.fits) b.note.textContent += ` ${t('shareTooLong', { n: link.url.length, max: MAX_SHARE_URL })}`;
      });
    });
    b.run.addEventListener('click', () => {
      // A run with picks ("Breed from these") is shared as that run: its own settings and its
      // picks at their generations (`?picks=K:CODE,CODE;…`, as `sanwalk evolve --picks`).
      const picks = host.controller.runPicks;
      const ran = host.controller.runSettings;
      if (picks.length > 0 && ran) {
        void this.copy(runUrl(base, runKeys(ran) ?? {}, { picks: picksText(picks) }), 'shareRun');
        return;
      }
      const s = runKeys(host.settings());
      if (s) void this.copy(runUrl(base, s), 'shareRun');
    });
    b.embed.addEventListener('click', () => {
      this.refresh();
      const src = this.embedSrc();
      const chosen = this.embedSize();
      void this.copy(embedSnippet(src, 'sanwalk', chosen), 'shareEmbed').then(() => {
        // A snippet of a local server's page works only on this computer: say so.
        if (isLocalHost(location.hostname)) b.note.textContent += ` ${t('shareEmbedLocal', { host: location.host })}`;
      });
    });
    b.from.addEventListener('click', () => void this.evolveFromHere());
    const preview = (): void => this.showPreview();
    b.preview.addEventListener('toggle', preview);
    b.kind.addEventListener('change', preview);
    b.size.addEventListener('change', preview);
    onLangChange(() => {
      this.refresh();
      const frame = b.previewBox.querySelector('iframe');
      if (frame) frame.title = t('embedPreviewTitle');
    });
  }

  /** The embed's address for the chosen kind: a player needs a gait (without one: the evolver). */
  private embedSrc(): string {
    const s = runKeys(this.host.settings());
    const k = this.b.kind.value as EmbedKind;
    if ((k === 'player' || k === 'playerNetwork') && this.current) return gaitUrl(this.base, this.current.code, s, k === 'player' ? { embed: '1' } : { embed: '1', show: 'network' }).url;
    if (k === 'paper') {
      // The paper's experiment size at the middle step length (the form's defaults).
      const d = defaultSettings(1);
      return runUrl(this.base, { step: d.target, pop: d.population, gens: d.generations, seed: s?.seed ?? d.seed }, { embed: '1' });
    }
    return runUrl(this.base, s ?? {}, { embed: '1' });
  }

  private embedSize(): { width: number; height: number } {
    return EMBED_SIZES.find((e) => `${e.width}x${e.height}` === this.b.size.value) ?? DEFAULT_EMBED_SIZE;
  }

  /** The preview's frame: the chosen embed at the chosen size, scaled to fit the card. */
  private showPreview(): void {
    const { preview, previewBox } = this.b;
    if (!preview.open) {
      previewBox.replaceChildren();
      return;
    }
    const { width, height } = this.embedSize();
    const src = this.embedSrc();
    let frame = previewBox.querySelector('iframe');
    if (!frame) {
      frame = el('iframe', 'share-preview-frame', previewBox);
      frame.title = t('embedPreviewTitle');
    }
    if (frame.getAttribute('src') !== src) frame.src = src;
    frame.width = String(width);
    frame.height = String(height);
    const scale = Math.min(1, Math.max(0.2, previewBox.clientWidth / width));
    frame.style.transform = `scale(${scale})`;
    previewBox.style.height = `${Math.ceil(height * scale)}px`;
  }

  private async evolveFromHere(): Promise<void> {
    const s = this.host.settings();
    const current = this.current;
    if (!current || !s) return;
    try {
      const population = await (await service()).seededPopulation(s.seed, s.population, current.genome.slice());
      this.host.evolve({ settings: { ...s }, start: { generation: 0, population }, history: [], bestCode: '' });
    } catch (error) {
      this.host.message(t('errorGeneric', { message: errorMessage(error) }));
    }
  }

  /** Opens a link (from the page's address or a message); a bad one leaves everything as it was. */
  private async open(text: string, fromPage: boolean): Promise<void> {
    const { host } = this;
    let loaded: LoadedLink;
    try {
      loaded = await loadLink(await service(), text, host.settings()?.target ?? 0.5);
    } catch (error) {
      loaded = { ok: false, error: { key: 'errorGeneric', values: { message: errorMessage(error) } } };
    }
    if (!loaded.ok) {
      const message = linkMessage(loaded.error);
      // What the form holds now: the link's own settings, if it had any, else the defaults.
      const linkSettings = [...new URLSearchParams(location.search).keys()].some((k) => k in KEY_TO_SETTING);
      host.message(fromPage ? `${message} ${t(linkSettings ? 'linkKeptSettings' : 'linkDefaults')}` : message);
      host.linkFailed();
      this.status = Object.freeze({ ...this.status, error: message });
      this.post({ type: 'sanwalk:error', message });
      return;
    }
    const settings: Partial<Record<SettingName, string>> = {};
    for (const [k, v] of Object.entries(loaded.settings) as [RunKey, string][]) settings[KEY_TO_SETTING[k]] = v;
    if (!fromPage && Object.keys(settings).length > 0) host.applySettings(settings);
    this.current = { genome: loaded.genome, code: loaded.code };
    this.lastEvent = null;
    host.showShared(loaded.genome, loaded.code, loaded.metrics, loaded.target);
    const link = this.fullGaitLink(loaded.code);
    const metrics = shareMetrics(loaded.metrics);
    this.status = Object.freeze({ ...this.status, code: loaded.code, link, metrics: Object.freeze({ ...metrics }), error: '' });
    this.refresh();
    this.post({ type: 'sanwalk:gait', link, metrics });
  }

  private async postDone(event: GenerationEvent): Promise<void> {
    if (!this.framed) return;
    const { host } = this;
    const target = host.controller.runSettings?.target ?? host.settings()?.target ?? 0.5;
    try {
      const metrics = shareMetrics(await (await service()).replayMetrics(event.bestGenome.slice(), target));
      // The run's distinct walks, as links with their metrics.
      const gallery = await host.doneGallery();
      this.post({ type: 'sanwalk:done', generation: event.generation, best: event.best, link: this.fullGaitLink(event.bestCode), metrics, gallery });
    } catch (error) {
      this.post({ type: 'sanwalk:error', message: errorMessage(error) });
    }
  }

  /** The message API: only the page around the iframe may drive it, with a documented message. */
  private fromParent(event: MessageEvent): void {
    if (!this.framed || event.source !== window.parent) return;
    const message = parseInbound(event.data);
    if (!message) return;
    const { controller } = this.host;
    const state = controller.state;
    if (message.type === 'sanwalk:load') void this.open(message.link, false);
    else if (message.type === 'sanwalk:pause') {
      if (state === 'running') {
        this.pausedByMessage = true;
        controller.pause();
      }
    } else if (state === 'paused' && this.pausedByMessage) {
      this.pausedByMessage = false;
      controller.resume();
    } else if (state !== 'running' && state !== 'paused') this.host.evolve();
  }
}

function button(key: MessageKey, id: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.id = id;
  b.dataset.i18n = key;
  b.textContent = t(key);
  return b;
}
