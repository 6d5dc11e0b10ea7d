// Words for people (issue 17): the outcome says "Walks ✓" for a walk the kernel says walks, each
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
    const box = (await info.boundingBox())!;
    expect(box.width).toBeGreaterThanOrEqual(24);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    const touch = async (x: number, y: number): Promise<void> => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    await touch(box.x + box.width / 2, box.y + box.height / 2);
    await page.waitForFunction(() => !(document.querySelector('#metrics + .info-line') as HTMLElement | null)?.hidden, undefined, { timeout: 10_000 });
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
    await expect(page.locator('#gait-measures button.info-btn').count()).resolves.toBe(10);
    await page.getByRole('button', { name: 'What is Speed?' }).click();
    await expect(page.locator('#gait-measures + .info-line').textContent()).resolves.toBe('Mean forward speed of the hip');
    await page.locator('#lang').selectOption('ja');
    await expect(page.getByRole('button', { name: '「適応度（10秒の試行）」とは?' }).count()).resolves.toBe(1);
    await page.locator('#lang').selectOption('en');
    await page.close();
  });

  it('remembers the language chosen across a reload; a link’s ?lang= still wins', async () => {
    const page = await site.context.newPage();
    await page.goto(site.server.url);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#lang').selectOption('ja');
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
