// The user paths with several tabs of one browser profile, written once and run in
// Chromium (playwright-core) and Firefox (puppeteer-core over WebDriver BiDi) through a small
// `Tab` each browser's test adapts its pages to: two tabs running two runs, both closed, both runs
// resumed to the native genome; a gait saved in one tab listed in the other; saves racing from two
// tabs; the whole collection to a file and back through the page's own buttons.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { expect } from 'vitest';
import { cliEvolveCode } from './cli';
import { loadKernel } from './kernel-node';

export { keepSavedFilesScript } from './saved-files';

/** One tab, whichever browser drives it. Functions run in the page. */
export interface Tab {
  goto(url: string): Promise<void>;
  evaluate<A, R>(fn: (arg: A) => R | Promise<R>, arg: A): Promise<R>;
  waitFor<A>(fn: (arg: A) => unknown, arg: A, timeout: number): Promise<void>;
  click(selector: string): Promise<void>;
  /** Chooses `file` in the file input `selector` (as the person does in the picker). */
  upload(selector: string, file: string): Promise<void>;
  close(): Promise<void>;
}

export interface TabBrowser {
  /** The page's address (dist/ under its sub-path). */
  url: string;
  /** A new tab of the same profile, keeping every file the page saves in `window.__saved`. */
  newTab(): Promise<Tab>;
}

type Win = {
  __sanwalk: { state: string; history: { generation: number }[]; bestCode: string; workerEvaluations: number[]; evaluationsSaved: number; resumedFrom: number };
  __sanwalkStore?: { checkpoint: number; run: string | null; offered: string[] | null };
  __sanwalkTest: { pauseAfter(g: number): void };
  __saved: { name: string; text: string }[];
};

export interface RunSpec {
  step: number;
  pop: number;
  gens: number;
  seed: number;
  /** The generation (from 0) after which the tab pauses, so it is closed with a known checkpoint. */
  pauseAfter: number;
}

const query = (r: RunSpec): string => `?step=${r.step}&pop=${r.pop}&gens=${r.gens}&seed=${r.seed}&workers=1&lang=en`;

/** Waits until the page has offered its runs (the store read, the kernel up), `count` of them if
 *  given (a tab just closed lets go of its run's lock a moment later: the run is offered then),
 *  and returns them. */
async function offered(tab: Tab, count?: number): Promise<string[]> {
  await tab.waitFor(
    (n) => {
      const o = (window as unknown as Win).__sanwalkStore?.offered;
      return Array.isArray(o) && (n === null || o.length === n);
    },
    count ?? null,
    90_000,
  );
  return tab.evaluate(() => [...((window as unknown as Win).__sanwalkStore?.offered ?? [])], undefined);
}

/** The run store's records as IndexedDB holds them: id and when each was last written. */
function storedRuns(tab: Tab): Promise<{ id: string; savedAt: number }[]> {
  return tab.evaluate(
    () =>
      new Promise<{ id: string; savedAt: number }[]>((resolve, reject) => {
        const req = indexedDB.open('sanwalk');
        req.onerror = () => reject(req.error);
        req.onsuccess = () => {
          const db = req.result;
          const store = db.transaction('run', 'readonly').objectStore('run');
          const keys = store.getAllKeys();
          const values = store.getAll();
          values.onsuccess = () => {
            resolve(keys.result.map((k, i) => ({ id: String(k), savedAt: (values.result[i] as { savedAt: number }).savedAt })));
            db.close();
          };
          values.onerror = () => reject(values.error);
        };
      }),
    undefined,
  );
}

/** Starts `spec` in `tab` (opened on its settings) and has it pause after `spec.pauseAfter`. */
async function startRun(tab: Tab, spec: RunSpec): Promise<void> {
  await tab.evaluate((g) => (window as unknown as Win).__sanwalkTest.pauseAfter(g), spec.pauseAfter);
  await tab.waitFor(() => !(document.querySelector('#b-evolve') as HTMLButtonElement).disabled, undefined, 90_000);
  await tab.click('#b-evolve');
}

/** Waits until `tab` has paused after `spec.pauseAfter` with that checkpoint on disk; its run id. */
async function pausedStored(tab: Tab, spec: RunSpec): Promise<string> {
  await tab.waitFor((g) => (window as unknown as Win).__sanwalk.state === 'paused' && (window as unknown as Win).__sanwalkStore?.checkpoint === g, spec.pauseAfter + 1, 240_000);
  return tab.evaluate(() => (window as unknown as Win).__sanwalkStore?.run ?? '', undefined);
}

/** Resumes run `id` from `tab`'s offers and waits until it runs there. */
async function resumeIn(tab: Tab, id: string): Promise<void> {
  await tab.click(`[data-run="${id}"] [data-action=resume]`);
  await tab.waitFor((r) => (window as unknown as Win).__sanwalkStore?.run === r && ['running', 'done'].includes((window as unknown as Win).__sanwalk.state), id, 60_000);
}

/** Waits for the run in `tab` to end and checks it is the run that never stopped. */
async function endsAsNative(tab: Tab, spec: RunSpec, id: string): Promise<void> {
  await tab.waitFor(() => ['done', 'error'].includes((window as unknown as Win).__sanwalk.state), undefined, 280_000);
  const s = await tab.evaluate(() => JSON.parse(JSON.stringify((window as unknown as Win).__sanwalk)) as Win['__sanwalk'], undefined);
  expect(s.state).toBe('done');
  expect(s.resumedFrom).toBe(spec.pauseAfter + 1);
  // The whole history, the part before the close restored, and only the rest evaluated again.
  expect(s.history.map((h) => h.generation)).toEqual(Array.from({ length: spec.gens }, (_, i) => i));
  expect(s.workerEvaluations.reduce((a, b) => a + b, 0) + s.evaluationsSaved).toBe(spec.pop * (spec.gens - spec.pauseAfter - 1));
  expect(s.bestCode).toBe(cliEvolveCode(spec));
  // The finished run's record is deleted (then its lock let go): nothing to offer after a close.
  const stored = async (): Promise<boolean> => (await storedRuns(tab)).some((r) => r.id === id);
  for (let i = 0; i < 100 && (await stored()); i++) await new Promise((r) => setTimeout(r, 100));
  expect(await stored()).toBe(false);
}

/**
 * Three steps: tab A runs; tab B, opened meanwhile, is not offered A's live run and
 * runs its own; both closed, the app opened again offers both, newest first, each with its
 * settings and generation; each resumed (one per tab: a tab resuming A makes a later tab offer only
 * B) ends on the genome of a run that never stopped.
 */
export async function twoTabsTwoRuns(browser: TabBrowser, a: RunSpec, b: RunSpec): Promise<void> {
  const tabA = await browser.newTab();
  await tabA.goto(`${browser.url}${query(a)}`);
  await offered(tabA);
  await startRun(tabA, a);
  await tabA.waitFor(() => ((window as unknown as Win).__sanwalkStore?.checkpoint ?? -1) >= 2, undefined, 240_000);
  const runA = await tabA.evaluate(() => (window as unknown as Win).__sanwalkStore?.run ?? '', undefined);
  expect(runA).not.toBe('');

  const tabB = await browser.newTab();
  await tabB.goto(`${browser.url}${query(b)}`);
  // A's run is alive in tab A (running, or paused there): B offers nothing of it.
  expect(await offered(tabB)).not.toContain(runA);
  expect(await tabB.evaluate((id) => document.querySelector(`[data-run="${id}"]`) === null, runA)).toBe(true);
  await startRun(tabB, b);
  expect(await pausedStored(tabA, a)).toBe(runA);
  const runB = await pausedStored(tabB, b);
  expect(runB).not.toBe(runA);
  await tabA.close();
  // Tab A closed: tab B, still open, offers A's run at once (the lock let go), to resume once B's
  // own run is done (B has one going: its Resume buttons wait, and it says why).
  await tabB.waitFor((id) => (window as unknown as Win).__sanwalkStore?.offered?.includes(id), runA, 10_000);
  expect(await tabB.evaluate((id) => (document.querySelector(`[data-run="${id}"] [data-action=resume]`) as HTMLButtonElement | null)?.disabled, runA)).toBe(true);
  expect(await tabB.evaluate(() => document.querySelector('#resume-offer')?.textContent ?? '', undefined)).toContain('This tab has a run going');
  await tabB.close();

  // Opened again: both runs, newest checkpoint first, each said with its settings and generation.
  const tabC = await browser.newTab();
  await tabC.goto(`${browser.url}?lang=en`);
  const both = await offered(tabC, 2);
  expect([...both].sort()).toEqual([runA, runB].sort());
  const savedAt = new Map((await storedRuns(tabC)).map((r) => [r.id, r.savedAt]));
  expect(both.map((id) => savedAt.get(id)!)).toEqual([...both.map((id) => savedAt.get(id)!)].sort((x, y) => y - x));
  for (const [id, spec] of [
    [runA, a],
    [runB, b],
  ] as const) {
    const text = await tabC.evaluate((r) => document.querySelector(`[data-run="${r}"]`)?.textContent ?? '', id);
    expect(text).toContain(`Target ${spec.step.toFixed(2)} m, population ${spec.pop}, seed ${spec.seed}: stopped after generation ${spec.pauseAfter + 1} of ${spec.gens}`);
  }
  await resumeIn(tabC, runA);
  // A fourth tab: A is alive in tab C now, so only B is offered, and tab C drops B once D has it.
  const tabD = await browser.newTab();
  await tabD.goto(`${browser.url}?lang=en`);
  expect(await offered(tabD, 1)).toEqual([runB]);
  await resumeIn(tabD, runB);
  await tabC.waitFor(() => (window as unknown as Win).__sanwalkStore?.offered?.length === 0, undefined, 10_000);
  await endsAsNative(tabC, a, runA);
  await endsAsNative(tabD, b, runB);
  await tabC.close();
  await tabD.close();

  // Both finished: nothing is offered any more, nothing is left stored.
  const tabE = await browser.newTab();
  await tabE.goto(`${browser.url}?lang=en`);
  expect(await offered(tabE)).toEqual([]);
  expect(await storedRuns(tabE)).toEqual([]);
  expect(await tabE.evaluate(() => document.querySelector('#resume-offer') === null, undefined)).toBe(true);
  await tabE.close();
}

/** The codes of `tab`'s saved-gaits list, in its order. */
function listed(tab: Tab): Promise<string[]> {
  return tab.evaluate(() => [...document.querySelectorAll<HTMLElement>('#saved-list .saved-item')].map((e) => e.dataset.code ?? ''), undefined);
}

/** Opens the gait `code` from a link in a new tab, with its Save button ready. */
async function tabShowing(browser: TabBrowser, code: string): Promise<Tab> {
  const tab = await browser.newTab();
  await tab.goto(`${browser.url}?lang=en#g=${code}`);
  // The list is read (before the runs are offered) and the gait is on show.
  await offered(tab);
  await tab.waitFor(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement).disabled, undefined, 90_000);
  return tab;
}

/** How many gaits IndexedDB holds. */
function storedCount(tab: Tab): Promise<number> {
  return tab.evaluate(
    () =>
      new Promise<number>((resolve, reject) => {
        const req = indexedDB.open('sanwalk');
        req.onerror = () => reject(req.error);
        req.onsuccess = () => {
          const count = req.result.transaction('gaits', 'readonly').objectStore('gaits').count();
          count.onsuccess = () => {
            resolve(count.result);
            req.result.close();
          };
        };
      }),
    undefined,
  );
}

/**
 * A gait saved in one tab is listed in the other within 1 s (no reload); renamed there, the name
 * follows back; deleted, it goes from both; a rename being typed is not thrown away by another
 * tab's save. Returns the milliseconds from the save's commit to the other tab's list.
 */
export async function savedGaitsFollow(browser: TabBrowser, code: string): Promise<number> {
  const one = await tabShowing(browser, code);
  const two = await tabShowing(browser, code);
  const before = (await listed(two)).length;
  await one.click('#b-save-gait');
  await one.waitFor((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, before, 10_000);
  const committed = Date.now();
  await two.waitFor((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, before, 1000);
  const latency = Date.now() - committed;
  // The first save asked the browser to keep the site's data, and the page says what it answered.
  await one.waitFor(() => document.querySelector('#saved-persist')?.textContent !== '', undefined, 10_000);
  expect(await one.evaluate(() => document.querySelector('#saved-persist')?.textContent ?? '', undefined)).toMatch(/^(Asking the browser|The browser keeps|The browser did not promise)/);

  // Renamed in tab two: tab one shows the name.
  const id = await two.evaluate(() => document.querySelector<HTMLElement>('#saved-list .saved-item')?.dataset.id ?? '', undefined);
  await two.click(`#saved-list [data-id="${id}"] [data-action=rename]`);
  await two.evaluate(() => {
    const field = document.querySelector<HTMLInputElement>('.saved-rename-input')!;
    field.value = 'Walk from tab two';
    field.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
  }, undefined);
  await one.waitFor((i) => document.querySelector(`#saved-list [data-id="${i}"] .saved-name`)?.textContent === 'Walk from tab two', id, 1000);

  // A rename being typed in tab one while tab two saves: the list is not rebuilt under it, so
  // what was typed is kept (a tab losing focus ends the rename as typed, as a blur does).
  await one.click(`#saved-list [data-id="${id}"] [data-action=rename]`);
  await one.evaluate(() => {
    document.querySelector<HTMLInputElement>('.saved-rename-input')!.value = 'Walk renamed in tab one';
  }, undefined);
  await two.click('#b-save-gait');
  await two.waitFor((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 2, before, 10_000);
  await new Promise((r) => setTimeout(r, 300));
  await one.evaluate(() => document.querySelector('.saved-rename-input')?.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true })), undefined);
  await one.waitFor((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 2, before, 1000);
  await two.waitFor((i) => document.querySelector(`#saved-list [data-id="${i}"] .saved-name`)?.textContent === 'Walk renamed in tab one', id, 1000);

  // Deleted in tab one: gone from tab two.
  await one.click(`#saved-list [data-id="${id}"] [data-action=delete]`);
  await two.waitFor((i) => document.querySelector(`#saved-list [data-id="${i}"]`) === null, id, 1000);
  expect((await listed(two)).length).toBe(before + 1);
  await one.close();
  await two.close();
  return latency;
}

/** `n` saves from each of two tabs at once leave 2n more gaits, listed in both tabs. */
export async function racingSaves(browser: TabBrowser, codes: [string, string], n: number): Promise<void> {
  const tabs = [await tabShowing(browser, codes[0]), await tabShowing(browser, codes[1])];
  const before = await storedCount(tabs[0]!);
  const count = (list: string[], code: string): number => list.filter((c) => c === code).length;
  const was = await listed(tabs[0]!);
  const saveMany = async (count: number): Promise<void> => {
    const button = document.querySelector('#b-save-gait') as HTMLButtonElement;
    const ready = async (): Promise<void> => {
      while (button.disabled) await new Promise((r) => setTimeout(r, 2));
    };
    for (let i = 0; i < count; i++) {
      await ready();
      button.click();
    }
    await ready();
  };
  await Promise.all(tabs.map((tab) => tab.evaluate(saveMany, n)));
  expect(await storedCount(tabs[0]!)).toBe(before + 2 * n);
  for (const tab of tabs) {
    await tab.waitFor((k) => document.querySelectorAll('#saved-list .saved-item').length === k, before + 2 * n, 10_000);
    // Each tab's n saves of its own gait are all there, in both tabs.
    const now = await listed(tab);
    expect(codes.map((c) => count(now, c) - count(was, c))).toEqual([n, n]);
  }
  for (const tab of tabs) await tab.close();
}

/** A saved gait as a person sees it (no id: each browser numbers its own). */
type Gait = Record<string, unknown>;

/** `n` saved gaits with real genome codes and every kind of title and style target. */
export function someGaits(n: number, seed: number): Gait[] {
  const k = loadKernel();
  const gb = k.genomeBytes();
  const pop = k.initialPopulation(seed, n);
  const names = k.metricNames();
  return Array.from({ length: n }, (_, i) => ({
    name: i % 4 === 0 ? `歩行 ${i}` : `Generation ${i + 1}, seed ${seed}`,
    defaultTitle: i % 4 === 0 ? null : 'generation',
    code: k.encodeCode(pop.slice(i * gb, (i + 1) * gb)),
    target: 0.3 + (i % 5) * 0.1,
    cadence: i % 3 === 0 ? 110 : null,
    kneeLift: null,
    seed,
    pop: 100,
    gens: 40,
    generation: i,
    metrics: names.map((_, m) => i + m / 8),
    excludedReason: '',
    kind: i % 2 === 0 ? 'saved' : 'run',
    savedAt: 1_700_000_000_000 + i * 1000,
  }));
}

/** Every saved gait in IndexedDB, without ids, oldest first; with `replace`, the store is emptied
 *  and filled with those first (as another page's saves would have). */
function gaitsInStore(tab: Tab, replace: Gait[] | null): Promise<Gait[]> {
  return tab.evaluate(
    (put) =>
      new Promise<Record<string, unknown>[]>((resolve, reject) => {
        const req = indexedDB.open('sanwalk');
        req.onerror = () => reject(req.error);
        req.onsuccess = () => {
          const db = req.result;
          const tx = db.transaction('gaits', 'readwrite');
          const store = tx.objectStore('gaits');
          if (put) {
            store.clear();
            for (const g of put) store.add(g);
          }
          const all = store.getAll();
          tx.oncomplete = () => {
            db.close();
            resolve((all.result as Record<string, unknown>[]).map(({ id: _id, ...g }) => g).sort((x, y) => (x.savedAt as number) - (y.savedAt as number)));
          };
          tx.onerror = () => reject(tx.error);
        };
      }),
    replace,
  );
}

/**
 * `n` saved gaits go to one file through "Export all"; the site's data is then lost (the store
 * emptied), and "Import…" of the file gives the same collection back; a damaged file chosen
 * after it is refused with its message and changes nothing.
 */
export async function collectionRoundTrip(browser: TabBrowser, n: number): Promise<void> {
  const gaits = someGaits(n, 31);
  const tab = await browser.newTab();
  await tab.goto(`${browser.url}?lang=en`);
  await offered(tab);
  const original = await gaitsInStore(tab, gaits);
  expect(original).toHaveLength(n);
  await tab.goto(`${browser.url}?lang=en`);
  await tab.waitFor((k) => document.querySelectorAll('#saved-list .saved-item').length === k && !(document.querySelector('#b-export-all') as HTMLButtonElement).disabled, n, 60_000);
  await tab.click('#b-export-all');
  await tab.waitFor(() => (window as unknown as Win).__saved.length === 1, undefined, 10_000);
  const saved = await tab.evaluate(() => (window as unknown as Win).__saved[0]!, undefined);
  expect(saved.name).toMatch(/^sanwalk-gaits-\d{4}-\d{2}-\d{2}\.json$/);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-collection-'));
  const file = path.join(dir, saved.name);
  fs.writeFileSync(file, saved.text);

  // The browser's storage is gone (cleared with the site's data); the file brings it back.
  expect(await gaitsInStore(tab, [])).toEqual([]);
  await tab.goto(`${browser.url}?lang=en`);
  await offered(tab);
  await tab.upload('#f-import', file);
  await tab.waitFor((k) => document.querySelectorAll('#saved-list .saved-item').length === k, n, 60_000);
  expect(await tab.evaluate(() => document.querySelector('#saved-message')?.textContent ?? '', undefined)).toContain(`From “${saved.name}”: ${n} gaits added to the saved gaits.`);
  expect(await gaitsInStore(tab, null)).toEqual(original);

  // A file cut short: refused with its message, the collection as it was.
  const cut = path.join(dir, 'cut.json');
  fs.writeFileSync(cut, saved.text.slice(0, saved.text.length / 3));
  await tab.upload('#f-import', cut);
  await tab.waitFor(() => /“cut\.json” was not imported: it is not a whole collection file/.test(document.querySelector('#saved-message')?.textContent ?? ''), undefined, 10_000);
  expect(await gaitsInStore(tab, null)).toEqual(original);
  expect(await listed(tab)).toHaveLength(n);
  await tab.close();
}
