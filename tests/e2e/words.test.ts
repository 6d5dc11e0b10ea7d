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
