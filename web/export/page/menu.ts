// The Export menu for the gait shown: BVH (from the kernel, the same bytes as `sanwalk replay
// CODE --bvh`), glTF binary, the trajectory and fitness-history CSVs, the chart as PNG and the
// view as WebM video. Simulation and file building run in a worker of their own (started on
// the first export), so the page stays responsive and the GA's workers are not disturbed.
import { onLangChange, t, type MessageKey } from '../../lib/i18n';
import { service } from '../../evolve/page/service';
import { historyCsv, TRACE_FPS, type HistoryRow } from './formats';
import { recordWalk, videoUnavailable, type RecordableView, type Recording } from './video';
import { el, saveBlob } from '../../lib/dom';
import { kernelFacts } from '../../lib/kernel-facts';
import { errorMessage } from '../../lib/errors';
import './menu.css';

export interface ExportHooks {
  /** The gait the view shows (and the step length it is measured at), or null before there is one. */
  gait(): { genome: Uint8Array; target: number } | null;
  /** The run's fitness history, generations from 0. */
  history(): readonly HistoryRow[];
  /** Both chart panels with their titles and legends as one PNG (web/chart). */
  chartPng(): Promise<Blob>;
  /** The gait-cycle chart of the gait shown as one PNG (web/chart/page/cycle-chart.ts). */
  cyclePng(): Promise<Blob>;
  /** Whether the gait-cycle chart has a walk on it. */
  hasCycle(): boolean;
  /** The walker view, or null when WebGL could not start. */
  view(): RecordableView | null;
  /** The stick-figure strip of the gait shown (web/walker/page/strip.ts): its SVG (null: none yet). */
  strip(): { svg(): string | null; png(): Promise<Blob> };
}

export const FRAME_RATES = [30, 60, 120] as const;
const SECONDS = { min: 0.1, max: 600, default: 10 };
const CYCLES = { min: 1, max: 100, default: 2 };

type Kind = 'bvh' | 'glb' | 'trace' | 'cycleCsv' | 'history' | 'chart' | 'cyclePng' | 'stripSvg' | 'stripPng' | 'video';
const KINDS: { kind: Kind; label: MessageKey; hint: MessageKey }[] = [
  { kind: 'bvh', label: 'exportBvh', hint: 'exportBvhHint' },
  { kind: 'glb', label: 'exportGlb', hint: 'exportGlbHint' },
  { kind: 'trace', label: 'exportTrace', hint: 'exportTraceHint' },
  { kind: 'cycleCsv', label: 'exportCycleCsv', hint: 'exportCycleCsvHint' },
  { kind: 'history', label: 'exportHistory', hint: 'exportHistoryHint' },
  { kind: 'chart', label: 'exportChart', hint: 'exportChartHint' },
  { kind: 'cyclePng', label: 'exportCyclePng', hint: 'exportCyclePngHint' },
  { kind: 'stripSvg', label: 'exportStripSvg', hint: 'exportStripSvgHint' },
  { kind: 'stripPng', label: 'exportStripPng', hint: 'exportStripPngHint' },
  { kind: 'video', label: 'exportVideo', hint: 'exportVideoHint' },
];

/** Saves `data` as a file through a temporary blob: link (nothing leaves the page). */
const download = saveBlob;

/** Length as typed: a number of seconds or of walk cycles, checked against the kernel's bounds. */
type Length = { unit: 'seconds' | 'cycles'; value: number };

export function parseLength(unit: 'seconds' | 'cycles', text: string): Length | { error: MessageKey; values: Record<string, number> } {
  const bounds = unit === 'seconds' ? SECONDS : CYCLES;
  const value = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(value)) return { error: 'exportLengthNumber', values: {} };
  if (unit === 'cycles' && !Number.isInteger(value)) return { error: 'exportCyclesWhole', values: {} };
  if (value < bounds.min || value > bounds.max) return { error: 'exportLengthRange', values: { min: bounds.min, max: bounds.max } };
  return { unit, value };
}

/** The Export button's parts (export-button.ts makes them on the first screen). */
export interface ExportButton {
  menu: HTMLDetailsElement;
  summary: HTMLElement;
  /** The panel the menu fills. */
  panel: HTMLElement;
}

/** Fills the Export button's panel with the menu. */
export function mountExportMenu(button: ExportButton, hooks: ExportHooks): void {
  new ExportMenu(button, hooks);
}

/** The length fields: frame rate, a number of seconds or of walk cycles, and what is wrong with it. */
function motionFields(panel: HTMLElement) {
  const motion = el('fieldset', 'export-motion', panel);
  const legend = el('legend', '', motion);
  const fpsLabel = el('label', 'export-field', motion);
  const fpsText = el('span', '', fpsLabel);
  const fps = el('select', '', fpsLabel);
  fps.id = 'export-fps';
  for (const r of FRAME_RATES) {
    const o = el('option', '', fps);
    o.value = String(r);
    o.textContent = `${r} fps`;
    o.selected = r === 60;
  }
  const lengthLabel = el('label', 'export-field', motion);
  const lengthText = el('span', '', lengthLabel);
  const length = el('input', '', lengthLabel);
  length.id = 'export-length';
  length.type = 'text';
  length.inputMode = 'decimal';
  length.value = String(SECONDS.default);
  length.size = 5;
  const unit = el('select', '', lengthLabel);
  unit.id = 'export-unit';
  const unitSeconds = el('option', '', unit);
  unitSeconds.value = 'seconds';
  const unitCycles = el('option', '', unit);
  unitCycles.value = 'cycles';
  const lengthError = el('p', 'export-error', motion);
  lengthError.hidden = true;
  const cyclesNote = el('p', 'export-note', motion);
  return { legend, fpsText, fps, lengthText, length, unit, unitSeconds, unitCycles, lengthError, cyclesNote };
}

/** The status line: a progress bar (video), the text, and Stop (video). */
function statusLine(panel: HTMLElement) {
  const status = el('div', 'export-status', panel);
  status.setAttribute('role', 'status');
  status.setAttribute('aria-live', 'polite');
  const bar = el('progress', 'export-progress', status);
  bar.max = 1;
  bar.hidden = true;
  const text = el('span', 'export-status-text', status);
  const stop = el('button', 'export-stop', status);
  stop.type = 'button';
  stop.hidden = true;
  return { status, bar, text, stop };
}

class ExportMenu {
  private readonly menu: HTMLDetailsElement;
  private readonly summary: HTMLElement;
  private readonly forGait: HTMLElement;
  /** Why video is off in this browser (no 3D view, no MediaRecorder or WebM), said up front. */
  private readonly videoNote: HTMLElement;
  private readonly f: ReturnType<typeof motionFields>;
  private readonly s: ReturnType<typeof statusLine>;
  private readonly byKind = new Map<Kind, HTMLButtonElement>();
  private busy = false;
  private recording: Recording | null = null;
  private statusKey: { key: MessageKey; values: Record<string, string | number>; error: boolean } | null = null;

  constructor(
    { menu, summary, panel }: ExportButton,
    private readonly hooks: ExportHooks,
  ) {
    this.menu = menu;
    this.summary = summary;
    this.forGait = el('p', 'export-for', panel);
    this.videoNote = el('p', 'export-video-note', panel);
    this.videoNote.id = 'export-video-note';
    this.videoNote.hidden = true;
    this.f = motionFields(panel);
    const buttons = el('div', 'export-buttons', panel);
    for (const k of KINDS) {
      const b = el('button', 'export-button', buttons);
      b.type = 'button';
      b.dataset.export = k.kind;
      this.byKind.set(k.kind, b);
    }
    this.s = statusLine(panel);
    buttons.addEventListener('click', (e) => {
      const b = (e.target as HTMLElement).closest<HTMLButtonElement>('button[data-export]');
      if (b && !b.disabled && !this.busy) this.start(b.dataset.export as Kind);
    });
    this.listen();
    this.relabel();
    onLangChange(() => this.relabel());
  }

  private listen(): void {
    const { f, menu } = this;
    this.s.stop.addEventListener('click', () => this.recording?.stop());
    for (const control of [f.length, f.unit, f.fps]) control.addEventListener('input', () => this.refresh());
    f.unit.addEventListener('change', () => {
      f.length.value = String(f.unit.value === 'cycles' ? CYCLES.default : SECONDS.default);
      this.refresh();
    });
    // While open, follow the gait shown and the run (a new best, a reset) a few times a second.
    let openTimer = 0;
    const toggled = (): void => {
      window.clearInterval(openTimer);
      if (menu.open) openTimer = window.setInterval(() => this.refresh(), 500);
      this.refresh();
    };
    menu.addEventListener('toggle', toggled);
    // Its code may have come after the menu was opened (a press before it had loaded).
    if (menu.open) toggled();
    // Close on a click outside, like other menus.
    document.addEventListener('click', (e) => {
      // Only a person's click: the download links' synthetic clicks must not close it.
      if (e.isTrusted && menu.open && !menu.contains(e.target as Node) && !this.recording) menu.open = false;
    });
  }

  private start(kind: Kind): void {
    this.busy = true;
    this.refresh();
    this.run(kind)
      .catch((error: unknown) => this.say('exportFailed', { message: errorMessage(error) }, true))
      .finally(() => {
        this.busy = false;
        this.refresh();
      });
  }

  private say(key: MessageKey | null, values: Record<string, string | number> = {}, error = false): void {
    this.statusKey = key ? { key, values, error } : null;
    this.s.text.textContent = key ? t(key, values) : '';
    this.s.status.classList.toggle('export-failed', error);
  }

  /** The length as typed, or null (its field says why). */
  private length(): Length | null {
    const { f } = this;
    const parsed = parseLength(f.unit.value as 'seconds' | 'cycles', f.length.value);
    if ('error' in parsed) {
      f.lengthError.textContent = t(parsed.error, parsed.values);
      f.lengthError.hidden = false;
      f.length.setAttribute('aria-invalid', 'true');
      return null;
    }
    f.lengthError.hidden = true;
    f.length.removeAttribute('aria-invalid');
    return parsed;
  }

  private refresh(): void {
    const { hooks } = this;
    const gait = hooks.gait() !== null;
    const len = this.length();
    this.f.cyclesNote.hidden = this.f.unit.value !== 'cycles';
    const history = hooks.history().length > 0;
    const needs: Record<Kind, boolean> = {
      bvh: gait && len !== null,
      // Walk cycles are cut by the kernel (clipTrajectory), the same for BVH, glTF and CSV.
      glb: gait && len !== null,
      trace: gait && len !== null,
      // The gait cycle is of the 20 s replay the view shows, whatever length is typed.
      cycleCsv: gait,
      history,
      chart: history,
      cyclePng: hooks.hasCycle(),
      stripSvg: hooks.strip().svg() !== null,
      stripPng: hooks.strip().svg() !== null,
      video: gait && hooks.view() !== null,
    };
    for (const [kind, b] of this.byKind) b.disabled = this.busy || !needs[kind];
    this.forGait.textContent = gait ? t('exportForGait') : t('exportNoGait');
    const view = hooks.view();
    const why = gait ? (view === null ? t('exportNoView') : videoUnavailable(view.canvas)) : null;
    this.videoNote.hidden = why === null;
    this.videoNote.textContent = why === null ? '' : t('exportVideoUnavailable', { reason: why });
  }

  private relabel(): void {
    const { f } = this;
    this.summary.textContent = t('export');
    f.legend.textContent = t('exportMotion');
    f.fpsText.textContent = t('exportFrameRate');
    f.lengthText.textContent = t('exportLength');
    f.unitSeconds.textContent = t('exportSeconds');
    f.unitCycles.textContent = t('exportCycles');
    f.cyclesNote.textContent = t('exportCyclesNote');
    this.s.stop.textContent = t('exportStop');
    for (const k of KINDS) {
      const b = this.byKind.get(k.kind)!;
      b.textContent = t(k.label);
      b.title = t(k.hint);
    }
    if (this.statusKey) this.say(this.statusKey.key, this.statusKey.values, this.statusKey.error);
    this.refresh();
  }

  private saved(data: Blob, name: string): void {
    download(data, name);
    this.say('exportSaved', { name });
  }

  /** The files of the page (the history, the charts, the strip); false for a kind of the gait's. */
  private async pageFile(kind: Kind, gait: { genome: Uint8Array } | null): Promise<boolean> {
    const { hooks } = this;
    if (kind === 'history') this.saved(new Blob([historyCsv(hooks.history())], { type: 'text/csv' }), 'sanwalk-fitness-history.csv');
    else if (kind === 'chart') this.saved(await hooks.chartPng(), 'sanwalk-chart.png');
    else if (kind === 'cyclePng') this.saved(await hooks.cyclePng(), gait ? `${await fileStem(gait.genome)}-cycle.png` : 'sanwalk-cycle.png');
    else if (kind === 'stripSvg' || kind === 'stripPng') {
      const svg = hooks.strip().svg();
      if (!svg) throw new Error(t('stripNone'));
      const stem = gait ? await fileStem(gait.genome) : 'sanwalk';
      this.saved(kind === 'stripSvg' ? new Blob([svg], { type: 'image/svg+xml' }) : await hooks.strip().png(), `${stem}-strip.${kind === 'stripSvg' ? 'svg' : 'png'}`);
    } else return false;
    return true;
  }

  private async run(kind: Kind): Promise<void> {
    const gait = this.hooks.gait();
    if (await this.pageFile(kind, gait)) return;
    if (!gait) throw new Error(t('exportNoGait'));
    const genome = gait.genome.slice();
    if (kind === 'cycleCsv') {
      this.say('exportWorking');
      // The gait cycle is measured over the replay the view shows (`sanwalk replay`'s default).
      const text = await (await service()).gaitCycleCsv(genome, gait.target, kernelFacts().replaySeconds);
      this.saved(new Blob([text], { type: 'text/csv' }), `${await fileStem(genome)}-cycle.csv`);
      return;
    }
    if (kind === 'video') {
      await this.video(genome);
      return;
    }
    const len = this.length();
    if (!len) throw new Error(this.f.lengthError.textContent ?? '');
    this.say('exportWorking');
    const rate = Number(this.f.fps.value);
    const stem = await fileStem(genome);
    const tag = len.unit === 'cycles' ? `${len.value}cycles` : `${len.value}s`;
    const seconds = len.unit === 'seconds' ? len.value : SECONDS.default;
    const cycles = len.unit === 'cycles' ? len.value : 0;
    const kernel = await service();
    if (kind === 'bvh') this.saved(new Blob([await kernel.bvh(genome, rate, seconds, cycles)], { type: 'application/octet-stream' }), `${stem}-${rate}fps-${tag}.bvh`);
    else if (kind === 'glb') this.saved(new Blob([await kernel.glb(genome, rate, seconds, cycles)], { type: 'model/gltf-binary' }), `${stem}-${rate}fps-${tag}.glb`);
    else if (kind === 'trace') this.saved(new Blob([await kernel.trajectoryCsv(genome, TRACE_FPS, seconds, cycles)], { type: 'text/csv' }), `${stem}-trace-${tag}.csv`);
  }

  private async video(genome: Uint8Array): Promise<void> {
    const view = this.hooks.view();
    const why = videoUnavailable(view?.canvas ?? null);
    if (!view || why) throw new Error(t('exportVideoUnavailable', { reason: why ?? t('exportNoView') }));
    const stem = await fileStem(genome);
    const { bar, stop } = this.s;
    bar.hidden = false;
    bar.value = 0;
    stop.hidden = false;
    this.say('exportRecording', { percent: 0 });
    this.recording = recordWalk(view, (fraction) => {
      bar.value = fraction;
      this.say('exportRecording', { percent: Math.round(fraction * 100) });
    });
    try {
      this.saved(await this.recording.done, `${stem}.webm`);
    } finally {
      this.recording = null;
      bar.hidden = true;
      stop.hidden = true;
    }
  }
}

async function fileStem(genome: Uint8Array): Promise<string> {
  // The genome code is base64url: safe in file names. Its start is enough to tell gaits apart.
  return `sanwalk-${(await (await service()).encodeCode(genome.slice())).slice(0, 10)}`;
}
