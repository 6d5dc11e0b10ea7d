// A classroom's first look, in Chromium: on a phone (390x844) the walker and Evolve are on the
// first screen; on a wide screen (1440x900) the walker and the network are on screen together
// while the walk plays; from the keyboard, Evolve is within the first 10 Tab stops and the skip
// links lead to the run's controls and to the walker.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { exampleWalk } from '../../scripts/example-walk.mjs';
import { openSite, waitForAsync, waitForState, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';

const EXAMPLE = exampleWalk(ROOT).example!;

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

type Box = { top: number; bottom: number; left: number; right: number };

function box(page: Page, selector: string): Promise<Box> {
  return page.locator(selector).evaluate((e) => {
    const r = e.getBoundingClientRect();
    return { top: r.top + scrollY, bottom: r.bottom + scrollY, left: r.left, right: r.right };
  });
}

async function openAt(width: number, height: number): Promise<Page> {
  const page = await site.context.newPage();
  await page.setViewportSize({ width, height });
  await page.goto(`${site.server.url}?lang=en`);
  await waitForState(page, ['ready'], 60_000);
  await page.waitForFunction(() => (window as unknown as { __sanwalkCourse?: { network: { frames: number } } }).__sanwalkCourse?.network.frames, undefined, { timeout: 60_000 });
  return page;
}

describe('the first screen', () => {
  it('on a phone (390x844): the walker, its numbers and Evolve are inside the first 844 px', async () => {
    const page = await openAt(390, 844);
    const canvas = await box(page, '#view canvas');
    const metrics = await box(page, '#metrics');
    const evolve = await box(page, '#b-evolve');
    const network = await box(page, '.network-wrap');
    console.log(
      `390x844: walker ${Math.round(canvas.top)}-${Math.round(canvas.bottom)} px, numbers to ${Math.round(metrics.bottom)} px, Evolve ${Math.round(evolve.top)}-${Math.round(evolve.bottom)} px, network from ${Math.round(network.top)} px`,
    );
    expect(canvas.bottom).toBeLessThanOrEqual(844);
    expect(metrics.bottom).toBeLessThanOrEqual(844);
    expect(evolve.bottom).toBeLessThanOrEqual(844);
    // The network comes after the walker and the run's controls.
    expect(network.top).toBeGreaterThan(evolve.bottom);
    await page.close();
  });

  it('on a wide screen (1440x900): the walker and the network are on screen together while the walk plays', async () => {
    const page = await openAt(1440, 900);
    await waitForAsync(page, async () => (await (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<{ playing: boolean } | null> } }).__sanwalkTest.viewPlayback())?.playing === true, {
      timeout: 60_000,
      polling: 100,
    });
    const canvas = await box(page, '#view canvas');
    const network = await box(page, '.network-svg');
    console.log(`1440x900: walker ${Math.round(canvas.top)}-${Math.round(canvas.bottom)} px, network ${Math.round(network.top)}-${Math.round(network.bottom)} px`);
    for (const b of [canvas, network]) {
      expect(b.top).toBeGreaterThanOrEqual(0);
      expect(b.bottom).toBeLessThanOrEqual(900);
      expect(b.right).toBeLessThanOrEqual(1440);
    }
    await page.close();
  });
});

describe('one truth on the first screen', () => {
  it('the example’s step length is the form’s, the selected preset’s, the chart’s target and the links’', async () => {
    const page = await openAt(1280, 800);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkCourse: { example: string } }).__sanwalkCourse.example === code, EXAMPLE.code, { timeout: 60_000 });
    await page.waitForFunction(() => document.querySelector('#presets .preset.active') !== null, undefined, { timeout: 30_000 });
    const step = EXAMPLE.target.toFixed(2);
    const seen = await page.evaluate(async () => {
      const chart = await (window as unknown as { __sanwalkTest: { chartDrawn(): Promise<{ target: number } | null> } }).__sanwalkTest.chartDrawn();
      const code = new URL((document.querySelector('#m-code') as HTMLAnchorElement).href);
      return {
        note: document.querySelector('#example-note')?.textContent ?? '',
        form: (document.querySelector('#f-step') as HTMLInputElement).value,
        slider: (document.querySelector('#f-step-range') as HTMLInputElement).value,
        preset: (document.querySelector('#presets .preset.active') as HTMLElement).dataset.step,
        chart: chart?.target,
        link: new URLSearchParams(code.hash.slice(1) || code.search).get('step') ?? new URLSearchParams(code.search).get('step'),
      };
    });
    console.log(`first screen: example ${step} m; note "${seen.note}"; form ${seen.form}, preset ${seen.preset}, chart target ${seen.chart}, link step=${seen.link}`);
    expect(seen.note).toContain(`${step} m`);
    expect(seen.form).toBe(step);
    expect(Number(seen.slider)).toBeCloseTo(EXAMPLE.target, 9);
    expect(Number(seen.preset)).toBeCloseTo(EXAMPLE.target, 9);
    expect(seen.chart).toBeCloseTo(EXAMPLE.target, 9);
    expect(Number(seen.link)).toBeCloseTo(EXAMPLE.target, 9);
    await page.close();
  });

  it('a link’s own step length stays the form’s', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.7`);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkCourse?: { example: string } }).__sanwalkCourse?.example === code, EXAMPLE.code, { timeout: 60_000 });
    expect(Number(await page.locator('#f-step').inputValue())).toBe(0.7);
    await page.close();
  });
});

describe('the keyboard', () => {
  it('reaches Evolve within the first 10 Tab stops; the skip links lead to the run’s controls and to the walker', async () => {
    const page = await openAt(1280, 800);
    await page.waitForFunction(() => !(document.querySelector('#b-evolve') as HTMLButtonElement).disabled, undefined, { timeout: 60_000 });
    const stops: string[] = [];
    for (let i = 0; i < 10; i++) {
      await page.keyboard.press('Tab');
      const id = await page.evaluate(() => document.activeElement?.id || document.activeElement?.textContent?.trim() || '');
      stops.push(id);
      if (id === 'b-evolve') break;
    }
    console.log(`Tab stops to Evolve: ${stops.length} (${stops.join(', ')})`);
    expect(stops).toContain('b-evolve');
    // From the top again: the first stop is the skip link to the run's controls.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.keyboard.press('Tab');
    await expect(page.evaluate(() => document.activeElement?.textContent)).resolves.toBe('Skip to the run controls');
    await expect(page.locator('.skip-links a').first().isVisible()).resolves.toBe(true);
    await page.keyboard.press('Enter');
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe('run-controls');
    await page.keyboard.press('Tab');
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe('b-evolve');
    // The second leads to the walker's card, whose view is the next stop.
    await page.locator('.skip-links a').nth(1).focus();
    await page.keyboard.press('Enter');
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe('view-card');
    await page.close();
  });
});

describe('a slip is undone', () => {
  it('Delete, then Undo on its message in the card, restores the gait as it was', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 60_000 });
    const before = await page.locator('#saved-list .saved-item').count();
    await page.locator('#b-save-gait').click();
    await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, before, { timeout: 10_000 });
    const item = page.locator('#saved-list .saved-item').first();
    const saved = { code: await item.getAttribute('data-code'), name: await item.locator('.saved-name').textContent() };
    await item.locator('button[data-action="delete"]').click();
    await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n, before, { timeout: 10_000 });
    // The message sits in the Saved gaits card and names what went.
    const undo = page.locator('.saved #saved-message .card-message-line');
    await expect(undo.isVisible()).resolves.toBe(true);
    await expect(undo.textContent()).resolves.toContain(`Deleted “${saved.name}”.`);
    await undo.locator('.card-message-undo').click();
    await page.waitForFunction((n) => document.querySelectorAll('#saved-list .saved-item').length === n + 1, before, { timeout: 10_000 });
    const back = page.locator('#saved-list .saved-item').first();
    expect({ code: await back.getAttribute('data-code'), name: await back.locator('.saved-name').textContent() }).toEqual(saved);
    await expect(undo.count()).resolves.toBe(0);
    await page.close();
  });
});
