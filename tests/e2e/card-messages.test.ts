// Messages next to what caused them, in Chromium: the Saved gaits card says what its imports
// came to in its own message line (one at a time, closed by × or Escape, a polite status, none
// of it in the page-top stack), and a slip is undone there: a rename's Undo gives the old name
// back; Reset says so in the run's card, and its Undo takes the run up again as it was, to the
// bit (its history, its best, paused if it was).
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, type Site } from '../support/browser';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

async function openWithStore(): Promise<Page> {
  const page = await site.context.newPage();
  await page.goto(`${site.server.url}?lang=en`);
  await waitForState(page, ['ready'], 60_000);
  await page.waitForFunction(() => !(document.querySelector('#b-import') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 60_000 });
  return page;
}

/** Chooses a file for Import… and waits for the card's message to name it. */
async function importFile(page: Page, name: string, text: string): Promise<string> {
  await page.setInputFiles('#f-import', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction((n) => document.querySelector('#saved-message')?.textContent?.includes(`“${n}”`), name, { timeout: 10_000 });
  return (await page.locator('#saved-message .card-message-text').textContent()) ?? '';
}

describe('messages in the card that caused them', () => {
  it('three damaged imports leave one message, in the Saved gaits card; × closes it, Escape too', async () => {
    const page = await openWithStore();
    const said = [await importFile(page, 'cut.json', '{"kind": "sanwalk-gaits", "gaits": ['), await importFile(page, 'empty.json', ''), await importFile(page, 'list.json', '[1, 2, 3]')];
    console.log(`three imports said: ${said.map((s) => `"${s}"`).join(' / ')}`);
    for (const s of said) expect(s).toMatch(/was not imported.*Nothing was changed\./);
    // One message on the whole page about them, the last one's, inside the Saved gaits card.
    const lines = page.locator('.card-message-line');
    await expect(lines.count()).resolves.toBe(1);
    await expect(page.locator('.saved #saved-message .card-message-line').textContent()).resolves.toContain('“list.json”');
    await expect(page.locator('#saved-message .card-message-line').isVisible()).resolves.toBe(true);
    // Said politely to screen readers, and not in the page-top stack.
    await expect(page.locator('#saved-message').getAttribute('role')).resolves.toBe('status');
    await expect(page.locator('#saved-message').getAttribute('aria-live')).resolves.toBe('polite');
    await expect(page.locator('#messages').textContent()).resolves.not.toMatch(/imported/);
    await expect(page.locator('#messages .message').count()).resolves.toBe(0);
    // The message sits in the card, between its title and its list, not hundreds of px away.
    const card = await page.locator('section.saved').boundingBox();
    const line = await page.locator('#saved-message .card-message-line').boundingBox();
    expect(line!.y).toBeGreaterThanOrEqual(card!.y);
    expect(line!.y + line!.height).toBeLessThanOrEqual(card!.y + card!.height);
    // × closes it.
    await page.locator('#saved-message .dismiss').click();
    await expect(lines.count()).resolves.toBe(0);
    await expect(page.locator('#saved-message').textContent()).resolves.toBe('');
    // A new one, then Escape from a button of the card closes it.
    await importFile(page, 'again.json', '{');
    await expect(lines.count()).resolves.toBe(1);
    await page.locator('#b-import').focus();
    await page.keyboard.press('Escape');
    await expect(lines.count()).resolves.toBe(0);
    await page.close();
  });
});

describe('undo for rename and Reset', () => {
  it('rename, then Undo on its message in the card, gives the old name back', async () => {
    const page = await openWithStore();
    await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 60_000 });
    const before = await page.locator('#saved-list .saved-item').count();
    await page.locator('#b-save-gait').click();
    await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, before, { timeout: 10_000 });
    await expect(page.locator('#saved-message').textContent()).resolves.toContain('Gait saved.');
    const item = page.locator('#saved-list .saved-item').first();
    const id = await item.getAttribute('data-id');
    const old = (await item.locator('.saved-name').textContent()) ?? '';
    expect(old).not.toBe('');
    await item.locator('button[data-action="rename"]').click();
    await page.locator('.saved-rename-input').fill('Monday’s lesson');
    await page.locator('.saved-rename-input').press('Enter');
    const named = page.locator(`#saved-list .saved-item[data-id="${id}"] .saved-name`);
    await page.waitForFunction((i) => document.querySelector(`#saved-list .saved-item[data-id="${i}"] .saved-name`)?.textContent === 'Monday’s lesson', id, { timeout: 10_000 });
    await expect(page.locator('#saved-message').textContent()).resolves.toContain(`Renamed “${old}” to “Monday’s lesson”.`);
    await page.locator('#saved-message .card-message-undo').click();
    await page.waitForFunction(([i, o]) => document.querySelector(`#saved-list .saved-item[data-id="${i}"] .saved-name`)?.textContent === o, [id, old], { timeout: 10_000 });
    await expect(named.textContent()).resolves.toBe(old);
    await expect(page.locator('.saved .card-message-line').count()).resolves.toBe(0);
    // Kept so: a reload lists the old name.
    await page.reload();
    await page.waitForFunction((i) => document.querySelector(`#saved-list .saved-item[data-id="${i}"]`) !== null, id, { timeout: 60_000 });
    await expect(named.textContent()).resolves.toBe(old);
    await page.close();
  });

  /** What Reset clears and its Undo must give back: the run, its chart and the gait on show. */
  async function runSeen(page: Page) {
    const s = await status(page);
    // The chart draws in its worker, a little after the points reach it: it is read once it has
    // drawn the same number of points for a second (or after 15 s, whatever it shows then).
    const chartPoints = async (): Promise<number | null> =>
      page.evaluate(
        async () => ((await (window as unknown as { __sanwalkTest: { chartDrawn(): Promise<{ points: number } | null> } }).__sanwalkTest.chartDrawn()) as { points?: number } | null)?.points ?? null,
      );
    let points = await chartPoints();
    for (let same = 0, tries = 0; same < 5 && tries < 75; tries++) {
      await page.waitForTimeout(200);
      const now = await chartPoints();
      same = now === points ? same + 1 : 0;
      points = now;
    }
    return {
      state: s.state,
      generation: s.generation,
      history: s.history.map((h) => [h.generation, h.best, h.mean, h.stepLength]),
      bestCode: s.bestCode,
      chartPoints: points,
      shown: await page.evaluate(() => (window as unknown as { __sanwalkShown: { code: string } }).__sanwalkShown.code),
      step: Number(await page.locator('#f-step').inputValue()),
    };
  }

  it('Reset of a finished run, then Undo in the run’s card, gives the run back as it was', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5&pop=30&gens=3&seed=5&workers=1&autostart=1`);
    await waitForState(page, ['done'], 240_000);
    await page.waitForFunction(
      () => (window as unknown as { __sanwalkShown: { code: string } }).__sanwalkShown.code === (window as unknown as { __sanwalk: { bestCode: string } }).__sanwalk.bestCode,
      undefined,
      { timeout: 60_000 },
    );
    const before = await runSeen(page);
    expect(before.history).toHaveLength(3);
    await page.locator('#b-reset').click();
    const reset = await runSeen(page);
    expect(reset.history).toEqual([]);
    expect(reset.state).toBe('ready');
    expect(reset.shown).not.toBe(before.shown);
    await expect(page.locator('#run-message').textContent()).resolves.toContain('The run was reset at generation 3 of 3.');
    await page.locator('#run-message .card-message-undo').click();
    await waitForState(page, ['done'], 240_000);
    await page.waitForFunction((c) => (window as unknown as { __sanwalkShown: { code: string } }).__sanwalkShown.code === c, before.shown, { timeout: 60_000 });
    const after = await runSeen(page);
    console.log(`Reset at generation ${before.generation + 1}; after Undo: state ${after.state}, ${after.history.length} generations, best ${after.bestCode.slice(0, 12)}…`);
    expect(after).toEqual(before);
    await expect(page.locator('#run-message .card-message-line').count()).resolves.toBe(0);
    await page.close();
  });

  it('Reset of a paused run, then Undo, gives it back paused at the same generation', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5&pop=30&gens=4&seed=6&workers=1`);
    await waitForState(page, ['ready'], 60_000);
    await page.evaluate(() => (window as unknown as { __sanwalkTest: { pauseAfter(g: number): void } }).__sanwalkTest.pauseAfter(1));
    await page.locator('#b-evolve').click();
    await waitForState(page, ['paused'], 240_000);
    const before = await runSeen(page);
    expect(before.generation).toBe(1);
    await page.locator('#b-reset').click();
    await expect(page.locator('#run-message').textContent()).resolves.toContain('The run was reset at generation 2 of 4.');
    await page.locator('#run-message .card-message-undo').click();
    await waitForState(page, ['paused'], 60_000);
    const after = await runSeen(page);
    expect({ ...after, shown: '' }).toEqual({ ...before, shown: '' });
    await expect(page.locator('#b-resume').isEnabled()).resolves.toBe(true);
    // Resumed, it runs to the end as the run would have.
    await page.locator('#b-resume').click();
    const done = await waitForState(page, ['done'], 240_000);
    expect(done.history).toHaveLength(4);
    expect(done.history.slice(0, 2).map((h) => [h.generation, h.best, h.mean, h.stepLength])).toEqual(before.history);
    await page.close();
  });
});
