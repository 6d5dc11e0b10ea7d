// Paper mode on the page: one button reruns the paper's experiment (all five step lengths with
// the budget in the settings form) over the GA's worker pool, shows progress, then the table
// (the rows of `sanwalk paper`), the five walkers side by side, and the table as CSV.
import type { RunController } from '../evolve/page/run-controller';
import { service } from '../evolve/page/service';
import { onLangChange, t, type MessageKey } from '../lib/i18n';
import { kernelFactsKnown } from '../lib/kernel-facts';
import { paperCsv, paperSteps, runPaper, type PaperBudget, type PaperFigure, type PaperRow } from './paper';
import { el } from '../lib/dom';
import { errorMessage } from '../lib/errors';
import { PAPER_STATE_EVENT } from './paper-state';
import './paper.css';

export interface PaperHooks {
  controller: RunController;
  /** The budget and worker count from the settings form, or null if the form is invalid. */
  budget(): (PaperBudget & { workers: number }) | null;
  /** Shows a genome (its code, the step length it evolved for) in the main view, titled. */
  showLarge(genome: Uint8Array, title: string, code: string, target: number): Promise<void>;
  message(text: string): void;
  /** Draws a walk's `gaitCycle()` on a canvas (the chart's drawing, handed in by the app). */
  drawCycle?(canvas: HTMLCanvasElement, cycle: Float64Array, label: string): void;
  /** The walkers side by side in `box` (the gallery's lineup, handed in by the app). */
  lineup(box: HTMLElement, message: (text: string) => void): PaperLineup;
}

/** What paper mode shows its walks with: the gallery's lineup (web/gallery/page/lineup-show.ts). */
export interface PaperLineup {
  /** Shows `genomes` with their labels, unless `current()` says a newer request took over. */
  show(genomes: Uint8Array[], labels: string[], current: () => boolean): Promise<void>;
}

type PaperState = 'idle' | 'running' | 'done' | 'stopped' | 'error';

/** What tests read on `window.__sanwalkPaper`. */
export interface PaperStatus {
  readonly state: PaperState;
  readonly budget: PaperBudget | null;
  readonly rows: readonly Readonly<Omit<PaperRow, 'genome'>>[];
  readonly error: string;
  /** The paper's figure 4 per step length: the pair's gallery places and codes, and the SVG's size. */
  readonly figures: readonly { target: number; pair: readonly number[]; codes: readonly string[]; svgBytes: number }[];
}

export class PaperPanel {
  private state: PaperState = 'idle';
  private rows: PaperRow[] = [];
  private budget: PaperBudget | null = null;
  private error = '';
  private token = 0;
  private progressText = '';
  private csvUrl = '';
  private lineup: PaperLineup | null = null;
  private readonly runButton: HTMLButtonElement;
  private readonly stopButton: HTMLButtonElement;
  private readonly statusLine: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly table: HTMLTableElement;
  private readonly lineupBox: HTMLElement;
  private readonly csvLink: HTMLAnchorElement;
  private figures: PaperFigure[] = [];
  /** The figures' SVG blob URLs (revoked when a new experiment starts). */
  private figureUrls: string[] = [];
  private readonly figureBox: HTMLElement;

  constructor(
    readonly root: HTMLElement,
    private readonly hooks: PaperHooks,
  ) {
    const head = el('div', 'card-head', root);
    el('h2', '', head).dataset.key = 'paperTitle';
    el('p', 'paper-intro', root).dataset.key = 'paperIntro';
    const buttons = el('div', 'paper-buttons', root);
    this.runButton = el('button', 'primary', buttons);
    this.runButton.type = 'button';
    this.runButton.id = 'b-paper';
    this.runButton.dataset.key = 'paperRun';
    this.stopButton = el('button', '', buttons);
    this.stopButton.type = 'button';
    this.stopButton.id = 'b-paper-stop';
    this.stopButton.dataset.key = 'paperStop';
    this.csvLink = el('a', 'paper-csv', buttons);
    this.csvLink.id = 'paper-csv';
    this.csvLink.dataset.key = 'paperCsv';
    this.csvLink.download = 'sanwalk-paper.csv';
    this.statusLine = el('p', 'status paper-status', root);
    this.statusLine.id = 'paper-status';
    this.bar = el('progress', 'paper-bar', root);
    this.bar.max = 1;
    this.bar.value = 0;
    const scroll = el('div', 'paper-table-wrap', root);
    // A box that scrolls sideways on a phone: reachable and named for the keyboard.
    scroll.tabIndex = 0;
    scroll.setAttribute('role', 'region');
    scroll.dataset.i18nAria = 'paperTableLabel';
    scroll.setAttribute('aria-label', t('paperTableLabel'));
    this.table = el('table', 'paper-table', scroll);
    this.table.id = 'paper-table';
    this.lineupBox = el('div', 'lineup paper-lineup', root);
    this.lineupBox.id = 'paper-lineup';
    this.lineupBox.hidden = true;
    this.figureBox = el('section', 'paper-figures', root);
    this.figureBox.id = 'paper-figures';
    this.figureBox.hidden = true;
    this.runButton.addEventListener('click', () => void this.start());
    this.stopButton.addEventListener('click', () => this.stop('stopped'));
    // An ordinary run takes the workers: the experiment stops for it.
    hooks.controller.listen({ state: (s) => (s === 'running' && this.state === 'running' ? this.stop('stopped') : undefined) });
    onLangChange(() => this.render());
    this.render();
  }

  status(): PaperStatus {
    return Object.freeze({
      state: this.state,
      budget: this.budget,
      rows: Object.freeze(this.rows.map(({ genome: _genome, ...row }) => Object.freeze(row))),
      error: this.error,
      figures: Object.freeze(this.figures.map((f) => Object.freeze({ target: f.target, pair: [...f.pair], codes: [...f.codes], svgBytes: f.svg.length }))),
    });
  }

  private stop(state: PaperState): void {
    if (this.state !== 'running') return;
    this.token++;
    this.state = state;
    this.render();
  }

  async start(): Promise<void> {
    const budget = this.hooks.budget();
    if (!budget) {
      this.hooks.message(t('errorFixInputs'));
      return;
    }
    const token = ++this.token;
    this.hooks.controller.reset();
    this.state = 'running';
    this.budget = { population: budget.population, generations: budget.generations, seed: budget.seed };
    this.rows = [];
    this.error = '';
    this.bar.value = 0;
    this.lineupBox.hidden = true;
    if (this.csvUrl) URL.revokeObjectURL(this.csvUrl);
    this.csvUrl = '';
    this.clearFigures();
    this.progressText = t('paperProgress', { target: (paperSteps()[0] ?? 0).toFixed(2), i: 1, g: 0, n: budget.generations });
    this.render();
    try {
      const [pool, helper] = await Promise.all([this.hooks.controller.ensurePool(budget.workers), service()]);
      const cancelled = (): boolean => token !== this.token;
      let drawQueued = false;
      const rows = await runPaper(pool, helper, this.budget, {
        cancelled,
        progress: (p) => {
          const target = paperSteps()[p.run]!.toFixed(2);
          const last = p.generation + 1 === p.generations;
          this.progressText = last ? t('paperPicking', { target }) : t('paperProgress', { target, i: p.run + 1, g: p.generation + 1, n: p.generations });
          this.bar.value = (p.run + (p.generation + 1) / p.generations) / p.runs;
          // One DOM update per frame however fast generations come.
          if (!drawQueued) {
            drawQueued = true;
            requestAnimationFrame(() => {
              drawQueued = false;
              this.statusLine.textContent = this.progressText;
            });
          }
        },
        row: (row) => {
          if (cancelled()) return;
          this.rows.push(row);
          this.render();
        },
        figure: (figure) => {
          if (cancelled()) return;
          this.figures.push(figure);
          this.renderFigure(figure);
        },
      });
      if (cancelled()) return;
      this.rows = rows;
      this.state = 'done';
      this.bar.value = 1;
      this.csvUrl = URL.createObjectURL(new Blob([paperCsv(rows)], { type: 'text/csv' }));
      this.render();
      await this.showLineup(rows, token);
    } catch (error) {
      if (token !== this.token) return;
      this.state = 'error';
      this.error = errorMessage(error);
      this.render();
    }
  }

  private async showLineup(rows: PaperRow[], token: number): Promise<void> {
    this.lineup ??= this.hooks.lineup(this.lineupBox, (m) => this.hooks.message(m));
    const labels = rows.map((r) => `${r.target.toFixed(2)} m`);
    await this.lineup.show(
      rows.map((r) => r.genome),
      labels,
      () => token === this.token,
    );
  }

  private shownState: PaperState | null = null;

  private clearFigures(): void {
    for (const u of this.figureUrls) URL.revokeObjectURL(u);
    this.figureUrls = [];
    this.figures = [];
    this.figureBox.replaceChildren();
    this.figureBox.hidden = true;
  }

  /** One step length's figure: the kernel's SVG strips of the two walks side by side, their
   *  gait-cycle curves, and the figure as SVG and PNG (the SVG drawn into a canvas). */
  private renderFigure(f: PaperFigure): void {
    if (this.figureBox.childElementCount === 0) {
      el('h3', '', this.figureBox).textContent = t('paperFigureTitle');
      el('p', 'paper-figure-intro', this.figureBox).textContent = t('paperFigureIntro');
    }
    this.figureBox.hidden = false;
    const at = f.target.toFixed(2);
    const box = el('figure', 'paper-figure', this.figureBox);
    box.dataset.target = at;
    const caption = el('figcaption', '', box);
    caption.textContent = t('paperFigureAt', { target: at });
    if (!f.svg) {
      el('p', 'paper-figure-note', box).textContent = t('paperFigureNone');
      return;
    }
    if (f.pair.length < 2) el('p', 'paper-figure-note', box).textContent = t('paperFigureOne');
    const url = URL.createObjectURL(new Blob([f.svg], { type: 'image/svg+xml' }));
    this.figureUrls.push(url);
    const img = el('img', '', box) as HTMLImageElement;
    img.src = url;
    img.alt = `${t('paperFigureAt', { target: at })}: ${f.codes.join(', ')}`;
    if (this.hooks.drawCycle) {
      const curves = el('div', 'paper-figure-curves', box);
      f.cycles.forEach((cycle, i) => {
        const canvas = el('canvas', 'gallery-cycle', curves) as HTMLCanvasElement;
        this.hooks.drawCycle!(canvas, cycle, t('galleryCycleLabel', { n: (f.pair[i] ?? i) + 1 }));
      });
    }
    const links = el('div', 'paper-buttons', box);
    const svg = el('a', 'paper-figure-svg', links) as HTMLAnchorElement;
    svg.href = url;
    svg.download = `sanwalk-figure-${at}.svg`;
    svg.textContent = t('paperFigureSvg');
    const png = el('button', 'paper-figure-png', links);
    png.type = 'button';
    png.textContent = t('paperFigurePng');
    png.addEventListener(
      'click',
      () =>
        void svgPng(url, img).then(
          (blob) => download(blob, `sanwalk-figure-${at}.png`),
          (e: unknown) => this.hooks.message(errorMessage(e)),
        ),
    );
  }

  private render(): void {
    // The page's side panel says paper mode runs (it does not run through the page's run).
    if (this.state !== this.shownState) {
      this.shownState = this.state;
      document.dispatchEvent(new CustomEvent(PAPER_STATE_EVENT, { detail: this.state }));
    }
    for (const h of this.root.querySelectorAll<HTMLElement>('[data-key]')) h.textContent = t(h.dataset.key as MessageKey);
    const running = this.state === 'running';
    this.runButton.disabled = running;
    this.stopButton.disabled = !running;
    this.csvLink.hidden = !this.csvUrl;
    if (this.csvUrl) this.csvLink.href = this.csvUrl;
    else this.csvLink.removeAttribute('href');
    this.bar.hidden = this.state === 'idle';
    const walked = this.rows.filter((r) => r.walked).length;
    const line: Record<PaperState, string> = {
      idle: '',
      running: this.progressText,
      done: t('paperDone', { walked }),
      stopped: t('paperStopped'),
      error: t('paperFailed', { message: this.error }),
    };
    this.statusLine.textContent = line[this.state];
    this.statusLine.classList.toggle('field-error', this.state === 'error');
    this.renderTable();
  }

  private renderTable(): void {
    const head = el('thead', '');
    const hr = el('tr', '', head);
    const cols: MessageKey[] = ['paperTarget', 'paperAchieved', 'distance', 'steps', 'paperWalked', 'paperFirstWalk'];
    for (const c of cols) el('th', '', hr).textContent = t(c);
    el('span', 'visually-hidden', el('th', '', hr)).textContent = t('paperShowColumn');
    const body = el('tbody', '');
    // The kernel's step lengths; before a worker has reported them, the rows run so far.
    (kernelFactsKnown() ? paperSteps() : this.rows.map((r) => r.target)).forEach((target, i) => {
      const row = this.rows[i];
      const tr = el('tr', row ? 'filled' : 'pending', body);
      // The numbers of `sanwalk paper`'s table (generations counted from 0, as the kernel does).
      const cells = row
        ? [
            `${target.toFixed(2)} m`,
            `${row.step_length.toFixed(3)} m`,
            `${row.distance.toFixed(2)} m`,
            String(row.steps),
            row.walked ? t('yes') : t('no'),
            // A walk found only by the end's pick (no generation's best walked): said so, not "–".
            row.generations_to_walk === null ? (row.walked ? t('paperWalkedAtPick') : '–') : String(row.generations_to_walk),
          ]
        : [`${target.toFixed(2)} m`, '–', '–', '–', '–', '–'];
      for (const c of cells) el('td', '', tr).textContent = c;
      const action = el('td', '', tr);
      if (row) {
        const b = el('button', 'paper-view', action);
        b.type = 'button';
        b.textContent = t('viewLarge');
        b.addEventListener('click', () => {
          void this.hooks
            .showLarge(row.genome, `${t('paperTitle')}: ${target.toFixed(2)} m`, row.code, row.target)
            .then(() => document.getElementById('view')?.scrollIntoView({ behavior: 'smooth', block: 'center' }));
        });
      }
    });
    this.table.replaceChildren(head, body);
  }
}

/** The kernel's SVG drawn into a canvas at twice its size, as PNG. */
async function svgPng(url: string, shown: HTMLImageElement): Promise<Blob> {
  const img = new Image();
  img.src = url;
  await img.decode();
  const width = img.naturalWidth || shown.naturalWidth || 800;
  const height = img.naturalHeight || shown.naturalHeight || 300;
  const canvas = document.createElement('canvas');
  canvas.width = width * 2;
  canvas.height = height * 2;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D canvas for the picture');
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the figure could not be encoded'))), 'image/png'));
}

function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Builds the paper card into `host` and publishes `window.__sanwalkPaper`. */
export function mountPaper(host: HTMLElement, hooks: PaperHooks): PaperPanel {
  host.classList.add('card', 'paper-card');
  host.id ||= 'paper-mode';
  const panel = new PaperPanel(host, hooks);
  Object.defineProperty(window, '__sanwalkPaper', { get: () => panel.status(), configurable: true, enumerable: true });
  return panel;
}
