// The "Saved gaits" panel and what keeps the user's work across reloads: a "Save gait" button
// for the gait on show, the best of every finished run filed automatically, and this tab's
// unfinished run's checkpoint written after every generation (coalesced) so a reload resumes it.
// Tabs agree: each tab's run is its own (tab-run.ts), the runs no open tab is running are
// offered (resume-offers.ts), the list follows the other tabs' changes (tab-sync.ts), and the
// whole collection goes to a file and back (collection-panel.ts). Without IndexedDB (private
// mode, storage full) the panel says so and the rest of the app runs on.
import { Metric, metricNamesInOrder, metricNamesKnown, whenMetricNames } from '../lib/kernel-facts';
import type { GenerationEvent, RunCheckpoint, RunController, RunState } from '../evolve/page/run-controller';
import type { Settings } from '../evolve/shared/settings';
import { t, onLangChange, type MessageKey } from '../lib/i18n';
import { GaitStore, StoreError, defaultTitle, gaitTitle, type NewGait, type SavedGait, type StoredCheckpoint } from './db';
import { connectTabs, type StoreTabs } from './store-tabs';
import { CollectionRow } from './collection-panel';
import { Persistence } from './persist';
import { service } from '../evolve/page/service';
import { writeClipboard } from '../lib/clipboard';
import { el } from '../lib/dom';
import { CardMessage } from '../lib/card-message';
import './store.css';

/** Dispatched on `window` by the page when the gait on show changes (the Save button follows). */
export const SHOWN_GAIT_EVENT = 'sanwalk:shown-gait';

/** The gait the view shows, as the page knows it. */
export interface ShownGait {
  code: string;
  /** Kernel metrics if known (a run's best); else they are computed when saving. */
  metrics: Float64Array | null;
  target: number;
  seed: number;
  pop: number;
  gens: number;
  generation: number;
}

export interface SavedGaitsHooks {
  controller: RunController;
  /** Shows a message in the page's message area. */
  notify(text: string): void;
  /** The gait on show, or null. */
  shown(): ShownGait | null;
  /** Puts a saved gait in the view. */
  show(code: string, title: string): Promise<void>;
  /** Continues an unfinished run from its checkpoint (the user chose to resume it); false if the
   *  page could not (a run of its own going, settings it cannot take). */
  restore(checkpoint: StoredCheckpoint): boolean;
  /** Where the resume offer goes (the page's message area). */
  messageArea: HTMLElement;
  /** Whether the page was asked to start a new run at once (?autostart=1): no restore then. */
  autostart: boolean;
  /** Kernel metrics and exclusion reason name of one genome (for a gait saved from a link). */
  evaluate(code: string, target: number): Promise<{ metrics: Float64Array; reason: string }>;
  /** The same for its 20 s replay (what `evolve --out` writes as `replay`). */
  replay(code: string, target: number): Promise<{ metrics: Float64Array; reason: string }>;
  reasonName(code: number): Promise<string>;
  /** A saved gait's share link (web/share's, handed in by the app). */
  gaitLink(gait: Pick<SavedGait, 'code' | 'target' | 'seed' | 'pop' | 'gens'>): string;
}

/** Whether a saved gait's metrics are in the kernel's current layout (older saves had fewer). */
export function currentLayout(gait: Pick<SavedGait, 'metrics'>): boolean {
  return gait.metrics.length === metricNamesInOrder().length;
}

/** The JSON `sanwalk evolve --out` writes, with the fields a single gait has: `metrics` are the
 *  GA's evaluation (10 s trial) and `replay` the 20 s replay, when it is given. Each metrics
 *  object is the kernel's own metrics JSON (`metricsJson`), so its keys and values are the CLI's. */
export async function exportJson(gait: SavedGait, metricsJson: (metrics: Float64Array) => string | Promise<string>, replay?: { metrics: ArrayLike<number> }): Promise<string> {
  if (!currentLayout(gait)) throw new Error(`the saved metrics have ${gait.metrics.length} numbers; the kernel has ${metricNamesInOrder().length}`);
  const metrics = JSON.parse(await metricsJson(Float64Array.from(gait.metrics))) as unknown;
  // The fields in `sanwalk evolve --out`'s order, the style targets null where not asked.
  const out: Record<string, unknown> = {
    code: gait.code,
    target: gait.target,
    cadence: gait.cadence ?? null,
    knee_lift: gait.kneeLift ?? null,
    seed: gait.seed,
    pop: gait.pop,
    gens: gait.gens,
    metrics,
  };
  if (replay) out.replay = JSON.parse(await metricsJson(Float64Array.from(replay.metrics))) as unknown;
  return `${JSON.stringify(out, null, 2)}\n`;
}

function storeMessage(error: unknown): string {
  const e = error instanceof StoreError ? error : new StoreError('failed', String(error));
  const key: MessageKey = e.kind === 'full' ? 'storeFull' : e.kind === 'unavailable' ? 'storeUnavailable' : 'storeFailed';
  return t(key, { message: e.message });
}

/** Builds the card into `panel` and the Save button beside the gait on show (`saveAnchor`),
 *  follows the run (its checkpoint, its best at the end), then opens the store. */
export async function mountSavedGaits(panel: HTMLElement, saveAnchor: HTMLElement, hooks: SavedGaitsHooks): Promise<void> {
  const card = new SavedGaitsCard(panel, saveAnchor, hooks);
  new RunKeeper(card, hooks.controller);
  await card.open();
}

/** The card: the list of saved gaits (show, rename, share, export, delete) and the Save button.
 *  What its actions come to (a save, an import, an export, a copied link, a Delete or a rename
 *  with its Undo) is said in the card's own message line. A storage failure is said once, in the
 *  card and in the page's messages; the app goes on. */
class SavedGaitsCard {
  store: GaitStore | null = null;
  /** This tab's run in the store, the runs to offer, the other tabs. */
  tabs: StoreTabs | null = null;
  private gaits: SavedGait[] = [];
  /** A rename being typed: the list is not rebuilt under it (another tab's change waits). */
  private renaming = false;
  storeProblem = '';
  private readonly title = el('h2');
  private readonly note = el('p', 'saved-note');
  private readonly list = el('ul', 'saved-list');
  private readonly empty = el('p', 'saved-empty');
  private readonly saveButton = el('button', 'save-gait');
  private readonly collection = new CollectionRow({
    store: () => this.store,
    gaits: () => this.gaits,
    notify: (text, error) => this.message.show(text, { error }),
    changed: () => {
      // An import is a save too: the first asks the browser to keep the site's data.
      this.persistence.askOnce();
      return this.changed();
    },
  });
  /** The card's message line (its actions' outcomes, one at a time). */
  private readonly message: CardMessage;
  /** The browser's promise to keep the site's data, asked at the first save. */
  private readonly persistence = new Persistence((state) => this.collection.showPersist(state));

  constructor(
    panel: HTMLElement,
    saveAnchor: HTMLElement,
    readonly hooks: SavedGaitsHooks,
  ) {
    const section = el('section', 'saved');
    section.setAttribute('aria-labelledby', 'saved-title');
    this.title.id = 'saved-title';
    this.note.id = 'saved-note';
    this.note.hidden = true;
    this.list.id = 'saved-list';
    this.message = new CardMessage(section, 'saved-message');
    section.append(this.title, this.note, this.message.element, this.collection.persistNote, this.empty, this.list, this.collection.row);
    panel.append(section);
    this.saveButton.type = 'button';
    this.saveButton.id = 'b-save-gait';
    this.saveButton.disabled = true;
    saveAnchor.append(this.saveButton);
    this.saveButton.addEventListener('click', () => this.saveShown());
    onLangChange(() => this.translate());
    window.addEventListener(SHOWN_GAIT_EVENT, () => this.updateSave());
    this.translate();
    // The list's step lengths need the kernel's metric table, which comes with the worker pool.
    void whenMetricNames().then(() => this.render());
  }

  /** Opens the store, lists what it holds, joins the other tabs and offers the unfinished runs
   *  no open tab is running. */
  async open(): Promise<void> {
    const { hooks } = this;
    let opened: GaitStore;
    try {
      opened = await GaitStore.open();
    } catch (error) {
      this.storageFailed(error);
      this.render();
      return;
    }
    this.store = opened;
    const connected = connectTabs(opened, { ...hooks, onError: this.storageFailed, gaitsChanged: () => void this.refresh().catch(this.storageFailed) });
    this.tabs = connected;
    void this.persistence.check();
    try {
      await this.refresh();
      // Resuming needs the kernel's workers: the runs are offered once they have started (or
      // failed to); a page asked to start a run at once (?autostart=1) offers none.
      if (!hooks.autostart) {
        await kernelSettled(hooks.controller);
        await connected.offers.show();
      }
    } catch (error) {
      this.storageFailed(error);
    }
  }

  /** A storage failure: said once in the panel and in the messages; the app goes on. */
  readonly storageFailed = (error: unknown): void => {
    const text = storeMessage(error);
    if (text === this.storeProblem) return;
    this.storeProblem = text;
    this.note.textContent = text;
    this.note.hidden = false;
    this.hooks.notify(text);
  };

  render(): void {
    this.empty.hidden = this.gaits.length > 0 || !this.store;
    if (!this.renaming) this.list.replaceChildren(...this.gaits.map((g) => this.item(g)));
    this.collection.update();
    this.updateSave();
  }

  /** Only the Save button follows the run: rebuilding the list each generation would throw
   *  away a rename being typed. */
  updateSave(): void {
    this.saveButton.disabled = !this.store || !this.hooks.shown();
  }

  async add(gait: NewGait): Promise<void> {
    if (!this.store) return;
    // The first save asks the browser to keep the site's data (and the panel says its answer).
    this.persistence.askOnce();
    await this.store.add(gait);
    await this.changed();
  }

  /** The collection changed in this tab: shown again, and the other tabs told. */
  private async changed(): Promise<void> {
    await this.refresh();
    this.tabs?.sync.post('gaits');
  }

  private translate(): void {
    this.title.textContent = t('savedGaits');
    this.saveButton.textContent = t('saveGait');
    this.empty.textContent = t('savedEmpty');
    if (this.storeProblem) this.note.textContent = this.storeProblem;
    this.render();
  }

  private async refresh(): Promise<void> {
    if (!this.store) return;
    this.gaits = await this.store.list();
    this.render();
  }

  private item(gait: SavedGait): HTMLLIElement {
    const li = el('li', `saved-item saved-${gait.kind}`);
    li.dataset.id = String(gait.id);
    li.dataset.code = gait.code;
    // A default title in the page's language; one the person typed as typed.
    const name = el('span', 'saved-name', gaitTitle(gait));
    name.title = gait.code;
    // Older saves had another metrics layout: their numbers are re-measured on export.
    // Before the kernel has told the page its metric names (the pool is starting) it shows '–'.
    const step = metricNamesKnown() && currentLayout(gait) ? gait.metrics[Metric.stepLength] : undefined;
    const meta = el(
      'span',
      'saved-meta',
      t('savedMeta', {
        target: gait.target.toFixed(2),
        step: step !== undefined && Number.isFinite(step) ? step.toFixed(3) : '–',
        date: new Date(gait.savedAt).toLocaleString(),
      }),
    );
    const actions = el('span', 'saved-actions');
    const button = (key: MessageKey, action: string, run: () => void | Promise<void>): HTMLButtonElement => {
      const b = el('button', `saved-${action}`, t(key));
      b.type = 'button';
      b.dataset.action = action;
      b.addEventListener('click', () => {
        Promise.resolve(run()).catch((e: unknown) => this.storageFailed(e));
      });
      return b;
    };
    actions.append(
      button('savedShow', 'show', () => this.hooks.show(gait.code, gaitTitle(gait))),
      button('savedRename', 'rename', () => this.startRename(li, name, gait)),
      button('savedShare', 'share', () => this.share(gait)),
      button('savedExport', 'export', () => this.download(gait)),
      button('savedDelete', 'delete', async () => {
        await this.store?.remove(gait.id);
        this.offerUndo(t('savedDeleted', { name: gaitTitle(gait) }), gait);
        await this.changed();
      }),
    );
    li.append(name, meta, actions);
    return li;
  }

  /** After a Delete or a rename: the card's message says what changed, with an Undo that puts
   *  the gait back as it was before (its record whole, under its own id). */
  private offerUndo(text: string, before: SavedGait): void {
    this.message.show(text, {
      undo: async () => {
        await this.store?.restore(before);
        await this.changed();
      },
    });
  }

  private startRename(li: HTMLLIElement, name: HTMLSpanElement, gait: SavedGait): void {
    const field = el('input', 'saved-rename-input');
    field.type = 'text';
    const shownTitle = gaitTitle(gait);
    field.value = shownTitle;
    field.maxLength = 80;
    field.setAttribute('aria-label', t('savedRename'));
    let done = false;
    const finish = async (keep: boolean): Promise<void> => {
      if (done) return;
      done = true;
      this.renaming = false;
      const next = field.value.trim();
      // Left as shown, a default title stays one (and follows the language).
      if (keep && next && next !== shownTitle && this.store) {
        await this.store.rename(gait.id, next);
        this.offerUndo(t('savedRenamed', { from: shownTitle, to: next }), gait);
      }
      await this.changed();
    };
    field.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') void finish(true).catch(this.storageFailed);
      if (e.key === 'Escape') void finish(false).catch(this.storageFailed);
    });
    field.addEventListener('blur', () => void finish(true).catch(this.storageFailed));
    name.replaceWith(field);
    this.renaming = true;
    field.focus();
    field.select();
    li.classList.add('renaming');
  }

  private async share(gait: SavedGait): Promise<void> {
    const link = this.hooks.gaitLink(gait);
    // Without clipboard permission (or in an old browser): the link itself, to copy by hand.
    this.message.show(t((await writeClipboard(link)) ? 'savedLinkCopied' : 'savedLinkManual', { link }));
  }

  private async download(saved: SavedGait): Promise<void> {
    // The kernel first: its metric names say whether the saved layout is current.
    const kernel = await service();
    let gait = saved;
    if (!currentLayout(gait)) {
      const { metrics, reason } = await this.hooks.evaluate(gait.code, gait.target);
      gait = { ...gait, metrics: [...metrics], excludedReason: reason };
    }
    const replay = await this.hooks.replay(gait.code, gait.target);
    const blob = new Blob([await exportJson(gait, (m) => kernel.metricsJson(m), replay)], { type: 'application/json' });
    const url = URL.createObjectURL(blob);
    const a = el('a');
    a.href = url;
    a.download = `sanwalk-${
      gaitTitle(gait)
        .replace(/[^\w.-]+/g, '_')
        .slice(0, 40) || 'gait'
    }.json`;
    document.body.append(a);
    a.click();
    a.remove();
    // The download has taken the blob by the next task.
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  /** "Save gait": the gait on show with its metrics (measured now for a gait from elsewhere). */
  private saveShown(): void {
    const { hooks } = this;
    const shown = hooks.shown();
    if (!shown || !this.store) return;
    this.saveButton.disabled = true;
    void (async () => {
      let metrics = shown.metrics;
      let reason = '';
      if (metrics) {
        const code = metrics[Metric.excluded] ?? 0;
        reason = code === 0 ? '' : await hooks.reasonName(code);
      } else {
        ({ metrics, reason } = await hooks.evaluate(shown.code, shown.target));
      }
      const which = shown.generation >= 0 ? 'generation' : 'link';
      const settings = hooks.controller.runSettings;
      await this.add({
        // Kept in the language of the day (what older pages read), shown in the page's.
        name: defaultTitle(shown, which),
        defaultTitle: which,
        code: shown.code,
        target: shown.target,
        // A run's gait was scored with the run's style targets.
        ...(shown.generation >= 0 ? { cadence: settings?.cadence ?? null, kneeLift: settings?.kneeLift ?? null } : {}),
        seed: shown.seed,
        pop: shown.pop,
        gens: shown.gens,
        generation: shown.generation,
        metrics: [...metrics],
        excludedReason: reason,
        kind: 'saved',
        savedAt: Date.now(),
      });
      this.message.show(t('savedDone'));
    })()
      .catch(this.storageFailed)
      .finally(() => this.render());
  }
}

/** Keeps this tab's run: its checkpoint after every generation (coalesced) and again with a pick,
 *  a new record for a new run, cleared by Reset or the run's end, and its best filed when it ends. */
class RunKeeper {
  private last: { event: GenerationEvent; settings: Settings } | null = null;
  private problemRepeated = false;

  constructor(
    private readonly card: SavedGaitsCard,
    private readonly controller: RunController,
  ) {
    controller.listen({
      state: (state) => this.state(state),
      generation: (event) => {
        const settings = controller.runSettings;
        if (settings) this.last = { event, settings };
        if (event.checkpoint) this.keep(event.checkpoint);
        card.updateSave();
      },
      // A pick made while paused belongs to the checkpoint already stored: save it again with it.
      picked: (_pick, checkpoint) => {
        if (checkpoint) this.keep(checkpoint);
      },
    });
    // Reset forgets the run, so a reload must not bring it back.
    document.getElementById('b-reset')?.addEventListener('click', () => {
      this.last = null;
      void card.tabs?.run.end();
    });
  }

  private keep(checkpoint: RunCheckpoint): void {
    const tabs = this.card.tabs;
    if (!tabs) return;
    const w = tabs.run.writer;
    const ticket = w.ticket();
    void withArchive(this.controller, checkpoint).then((c) => w.write(c, ticket));
  }

  private state(state: RunState): void {
    const { card, controller } = this;
    if (state === 'running' && controller.currentGeneration < 0) {
      // Starting a run clears the messages: say once more that nothing will be kept.
      if (card.storeProblem && !this.problemRepeated) {
        this.problemRepeated = true;
        card.hooks.notify(card.storeProblem);
      }
    }
    const { tabs } = card;
    // A new run (not a restored one), or one going on past its end after its end was filed:
    // this tab's run from now, its own checkpoint record, replacing this tab's previous run.
    if (state === 'running' && tabs && (controller.currentGeneration < 0 || !tabs.run.active)) void tabs.run.startNew();
    // A finished run is no longer unfinished: its record and its lock go.
    if (state === 'done') void tabs?.run.end();
    if (state === 'done' && this.last && card.store) {
      const { event, settings } = this.last;
      this.last = null;
      const excluded = event.bestMetricsRaw[Metric.excluded] ?? 0;
      void card
        .add({
          name: defaultTitle({ target: settings.target, seed: settings.seed, pop: settings.population, gens: settings.generations, generation: event.generation }, 'run'),
          defaultTitle: 'run',
          code: event.bestCode,
          target: settings.target,
          cadence: settings.cadence,
          kneeLift: settings.kneeLift,
          seed: settings.seed,
          pop: settings.population,
          gens: settings.generations,
          generation: event.generation,
          metrics: [...event.bestMetricsRaw],
          excludedReason: excluded === 0 ? '' : event.bestMetrics.excludedReason,
          kind: 'run',
          savedAt: Date.now(),
        })
        .catch(card.storageFailed);
    }
    card.render();
    tabs?.offers.render();
  }
}

/** Resolves once the controller's kernel workers are no longer starting. */
function kernelSettled(controller: RunController): Promise<void> {
  if (controller.state !== 'loading') return Promise.resolve();
  return new Promise((resolve) => {
    const stop = controller.listen({
      state(state) {
        if (state === 'loading') return;
        stop();
        resolve();
      },
    });
  });
}

/** The checkpoint with the gallery's archive, when there is one, so the gallery resumes too. */
async function withArchive(controller: RunController, checkpoint: RunCheckpoint): Promise<RunCheckpoint> {
  const run = controller.evolution;
  if (!run) return checkpoint;
  try {
    return { ...checkpoint, archive: await run.archive() };
  } catch {
    return checkpoint;
  }
}
