// Messages next to what caused them, in Firefox (its own IndexedDB and file input): damaged
// imports leave one message in the Saved gaits card, closed by Escape; a rename is undone from
// it; Progress and the population view tell a run's fates in the same words; the greyed share
// buttons say why. (Headless Firefox here has no WebGL: playback by the clock is Chromium's.)
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openFirefox, waitForRunState, watchPageErrors, type FirefoxSite } from '../support/firefox';

let site: FirefoxSite;
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-firefox-import-'));

beforeAll(async () => {
  site = await openFirefox();
});

afterAll(async () => {
  await site?.close();
  fs.rmSync(dir, { recursive: true, force: true });
});

async function openWithStore(): Promise<Page> {
  const page = await site.browser.newPage();
  await page.goto(`${site.server.url}?lang=en`);
  await waitForRunState(page, ['ready'], 60_000);
  await page.waitForFunction(() => !(document.querySelector('#b-import') as HTMLButtonElement | null)?.disabled, { timeout: 60_000 });
  return page;
}

async function importFile(page: Page, name: string, text: string): Promise<void> {
  const file = path.join(dir, name);
  fs.writeFileSync(file, text);
  const input = await page.$('#f-import');
  await (input as unknown as { uploadFile(...files: string[]): Promise<void> }).uploadFile(file);
  await page.waitForFunction((n: string) => document.querySelector('#saved-message')?.textContent?.includes(`“${n}”`), { timeout: 10_000 }, name);
}

const lines = (page: Page): Promise<number> => page.evaluate(() => document.querySelectorAll('.card-message-line').length);

describe('messages in the card that caused them, in Firefox', () => {
  it('three damaged imports leave one message, in the Saved gaits card; Escape closes it', async () => {
    const page = await openWithStore();
    const seen = watchPageErrors(page);
    await importFile(page, 'cut.json', '{"kind": "sanwalk-gaits", "gaits": [');
    await importFile(page, 'empty.json', '');
    await importFile(page, 'list.json', '[1, 2, 3]');
    expect(await lines(page)).toBe(1);
    expect(await page.$eval('.saved #saved-message', (e) => e.textContent)).toMatch(/“list\.json” was not imported/);
    expect(await page.$eval('#messages', (e) => e.textContent)).not.toMatch(/imported/);
    await page.focus('#b-import');
    await page.keyboard.press('Escape');
    expect(await lines(page)).toBe(0);
    expect(seen.pageErrors).toEqual([]);
    await page.close();
  });

  it('rename, then Undo on the card’s message, gives the old name back', async () => {
    const page = await openWithStore();
    await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, { timeout: 60_000 });
    const before = await page.evaluate(() => document.querySelectorAll('#saved-list .saved-item').length);
    await page.click('#b-save-gait');
    await page.waitForFunction((n: number) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, { timeout: 10_000 }, before);
    const { id, old } = await page.$eval('#saved-list .saved-item', (li) => ({ id: (li as HTMLElement).dataset.id!, old: li.querySelector('.saved-name')!.textContent! }));
    await page.click(`#saved-list .saved-item[data-id="${id}"] button[data-action="rename"]`);
    await page.waitForSelector('.saved-rename-input');
    await page.evaluate(() => {
      (document.querySelector('.saved-rename-input') as HTMLInputElement).value = '';
    });
    await page.type('.saved-rename-input', 'Tuesday');
    await page.keyboard.press('Enter');
    const nameIs = (want: string) =>
      page.waitForFunction(([i, w]: string[]) => document.querySelector(`#saved-list .saved-item[data-id="${i}"] .saved-name`)?.textContent === w, { timeout: 10_000 }, [id, want]);
    await nameIs('Tuesday');
    expect(await page.$eval('#saved-message', (e) => e.textContent)).toContain(`Renamed “${old}” to “Tuesday”.`);
    await page.click('#saved-message .card-message-undo');
    await nameIs(old);
    expect(await lines(page)).toBe(0);
    await page.close();
  });
});

describe('one vocabulary for fates, and greyed buttons that say why, in Firefox', () => {
  it('Progress and the population legend count the left-out walkers alike', async () => {
    const page = await site.browser.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5&pop=40&gens=2&seed=3&workers=1&autostart=1`);
    await waitForRunState(page, ['done'], 240_000);
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: { population: { generation: number } } }).__sanwalkCourse.population.generation === 2, { timeout: 30_000 });
    await page.waitForFunction(() => document.querySelector('#p-excluded')?.textContent?.includes('generation 2'), { timeout: 10_000 });
    const { progress, legend } = await page.evaluate(() => ({
      progress: document.querySelector('#p-excluded')?.textContent ?? '',
      legend: [...document.querySelectorAll<HTMLElement>('.population-legend li[data-fate]')].filter((li) => Number(li.dataset.fate) >= 2).map((li) => li.textContent?.trim() ?? ''),
    }));
    console.log(`Firefox: Progress "${progress}"; legend ${legend.join(' | ')}`);
    expect(legend).toHaveLength(4);
    for (const item of legend) expect(progress).toContain(item);
    const shapes = await page.$$eval('.population-legend li[data-fate] svg', (all) => all.map((s) => (s as SVGElement).dataset.shape));
    expect(new Set(shapes).size).toBe(6);
    await page.close();
  });

  it('Share gait and Evolve from here, greyed for the example walk, say why', async () => {
    const page = await site.browser.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForRunState(page, ['ready'], 60_000);
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse?: { example: string } }).__sanwalkCourse?.example, { timeout: 60_000 });
    for (const sel of ['#b-share-gait', '#b-evolve-from']) {
      const b = await page.$eval(sel, (e) => {
        const by = e.getAttribute('aria-describedby');
        return { disabled: (e as HTMLButtonElement).disabled, why: by ? (document.getElementById(by)?.textContent ?? '') : '' };
      });
      expect(b.disabled).toBe(true);
      expect(b.why).toMatch(/the example walk is the page’s own/);
    }
    await page.close();
  });
});
