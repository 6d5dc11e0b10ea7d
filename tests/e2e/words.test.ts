// Words for people: the outcome says "Walks ✓" for a walk the kernel says walks, each
// number says what it means on hover, and the language chosen is remembered across a reload.
import fs from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, waitForShown, waitForState, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const CODE = runs.find((r) => r.target === 0.5)!.code;

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

describe('words for people', () => {
  it('says Walks ✓ for a walk, and what each number means', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${CODE}`);
    await waitForShown(page, CODE);
    await expect.poll(() => page.locator('#m-outcome').textContent(), { timeout: 10_000 }).toBe('Walks ✓');
    for (const id of ['m-step', 'm-distance', 'm-steps', 'm-cadence', 'm-fitness', 'm-outcome']) {
      const title = await page.locator(`#${id}`).evaluate((dd) => (dd.parentElement as HTMLElement).title);
      expect(title.length, id).toBeGreaterThan(20);
    }
    await expect(page.locator('#m-fitness').evaluate((dd) => (dd.parentElement as HTMLElement).title)).resolves.toMatch(/score/);
    await page.close();
  });

  it('on a phone, a tap on the ⓘ of Fitness shows what it means; Escape and a tap elsewhere close it', async () => {
    const page = await site.context.newPage();
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(`${site.server.url}?lang=en#g=${CODE}`);
    await waitForShown(page, CODE);
    const info = page.getByRole('button', { name: 'What is Fitness (10 s trial)?' });
    await expect(info.count()).resolves.toBe(1);
    const line = page.locator('#metrics + .info-line');
    await expect(line.isVisible()).resolves.toBe(false);
    // A real touch (the browser's touch input, not a click) at the button's middle.
    await info.scrollIntoViewIfNeeded();
    // Where the button is once the page has stopped moving (the walk's measures and views
    // settle after it is shown): a touch aimed at a box from before a reflow misses.
    const settled = async (): Promise<{ x: number; y: number; width: number; height: number }> => {
      let box = (await info.boundingBox())!;
      for (let i = 0; i < 20; i++) {
        await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
        const again = (await info.boundingBox())!;
        if (again.x === box.x && again.y === box.y) return again;
        box = again;
      }
      return box;
    };
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    const touch = async (x: number, y: number): Promise<void> => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    // And the button is what is at that point now (nothing laid over it, nothing moved since).
    const hit = (x: number, y: number): Promise<boolean> =>
      page.evaluate(([px, py]) => document.elementFromPoint(px!, py!)?.closest('button')?.getAttribute('aria-label') === 'What is Fitness (10 s trial)?', [x, y]);
    // A tap aimed at the button while the page still moved (a part of the page loading as it
    // scrolled near) lands beside it and shows nothing: aim again. A tap that found the button
    // where it was aimed must open the line.
    let box = await settled();
    for (let tries = 0; ; tries++) {
      for (let i = 0; i < 20 && !(await hit(box.x + box.width / 2, box.y + box.height / 2)); i++) box = await settled();
      await expect(hit(box.x + box.width / 2, box.y + box.height / 2), 'the ⓘ button is under the touch point').resolves.toBe(true);
      expect(box.width).toBeGreaterThanOrEqual(24);
      await touch(box.x + box.width / 2, box.y + box.height / 2);
      const open = await page
        .waitForFunction(() => !(document.querySelector('#metrics + .info-line') as HTMLElement | null)?.hidden, undefined, { timeout: 10_000 })
        .then(
          () => true,
          () => false,
        );
      if (open) break;
      // The button did not move: the tap reached it and showed nothing.
      const now = await info.boundingBox();
      const where = `tapped at ${JSON.stringify(box)}, the button now at ${JSON.stringify(now)}`;
      await expect(hit(box.x + box.width / 2, box.y + box.height / 2), `a tap on the ⓘ button, still where it was tapped, opens its line (${where})`).resolves.toBe(false);
      expect(tries, `taps that missed a button the page kept moving (${where})`).toBeLessThan(2);
      box = await settled();
    }
    await expect(line.textContent()).resolves.toMatch(/score/);
    await expect(line.isVisible()).resolves.toBe(true);
    await expect(info.getAttribute('aria-expanded')).resolves.toBe('true');
    // A tap elsewhere closes it.
    const heading = (await page.locator('#measures-title').boundingBox())!;
    await touch(heading.x + 4, heading.y + heading.height / 2);
    await page.waitForFunction(() => (document.querySelector('#metrics + .info-line') as HTMLElement | null)?.hidden === true, undefined, { timeout: 10_000 });
    await expect(info.getAttribute('aria-expanded')).resolves.toBe('false');
    // The keyboard: Enter on the focused button opens, Escape closes and keeps the focus there.
    await info.focus();
    await page.keyboard.press('Enter');
    await expect(line.isVisible()).resolves.toBe(true);
    await page.keyboard.press('Escape');
    await expect(line.isVisible()).resolves.toBe(false);
    await expect(info.evaluate((b) => b === document.activeElement)).resolves.toBe(true);
    // Each gait measure has one too, and the explanation follows the language.
    await expect(page.locator('#gait-measures button.info-btn').count()).resolves.toBe(11);
    await page.getByRole('button', { name: 'What is Speed?' }).click();
    await expect(page.locator('#gait-measures + .info-line').textContent()).resolves.toBe('Mean forward speed of the hip');
    await page.locator('#lang').selectOption('ja');
    // The Japanese words are fetched when first chosen: the page switches once they are in.
    await page.waitForFunction(() => document.documentElement.lang === 'ja', undefined, { timeout: 10_000 });
    await expect(page.getByRole('button', { name: '「適応度（10秒の試行）」とは?' }).count()).resolves.toBe(1);
    await page.locator('#lang').selectOption('en');
    await page.close();
  });

  it("a saved gait's default title follows the language; a renamed one stays as typed", async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${CODE}`);
    await waitForShown(page, CODE);
    const before = await page.locator('#saved-list .saved-item').count();
    for (let i = 1; i <= 2; i++) {
      await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 10_000 });
      await page.locator('#b-save-gait').click();
      await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n, before + i, { timeout: 10_000 });
    }
    // Newest first: rename the first of the two.
    const names = page.locator('#saved-list .saved-name');
    await expect(names.nth(0).textContent()).resolves.toBe('Gait from a link');
    await page.locator('#saved-list .saved-item').nth(0).locator('[data-action=rename]').click();
    await page.locator('.saved-rename-input').fill('My favourite walk');
    await page.locator('.saved-rename-input').press('Enter');
    await page.waitForFunction(() => document.querySelector('#saved-list .saved-name')?.textContent === 'My favourite walk', undefined, { timeout: 10_000 });
    await page.locator('#lang').selectOption('ja');
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-name')[1]?.textContent === 'リンクの歩行', undefined, { timeout: 10_000 });
    await expect(names.nth(0).textContent()).resolves.toBe('My favourite walk');
    // And after a reload (the link's ?lang=en wins), read back from IndexedDB in English.
    await page.reload();
    await waitForShown(page, CODE);
    await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n, before + 2, { timeout: 10_000 });
    await expect(names.nth(1).textContent()).resolves.toBe('Gait from a link');
    await expect(names.nth(0).textContent()).resolves.toBe('My favourite walk');
    for (let i = 0; i < 2; i++) {
      await page.locator('#saved-list .saved-item').first().locator('[data-action=delete]').click();
      await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n, before + 1 - i, { timeout: 10_000 });
    }
    await page.close();
  });

  it('remembers the language chosen across a reload; a link’s ?lang= still wins', async () => {
    const page = await site.context.newPage();
    await page.goto(site.server.url);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#lang').selectOption('ja');
    await page.waitForFunction(() => document.documentElement.lang === 'ja', undefined, { timeout: 10_000 });
    await expect(page.locator('#b-evolve').textContent()).resolves.toBe('進化開始');
    await page.reload();
    await waitForState(page, ['ready'], 60_000);
    await expect(page.locator('#b-evolve').textContent()).resolves.toBe('進化開始');
    await expect(page.locator('#lang').inputValue()).resolves.toBe('ja');
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await expect(page.locator('#b-evolve').textContent()).resolves.toBe('Evolve');
    // Back to English for the other tests of this browser profile.
    await page.locator('#lang').selectOption('en');
    await page.close();
  });
});
