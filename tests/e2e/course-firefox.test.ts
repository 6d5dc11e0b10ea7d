// The first screen in Firefox: with no genome in the URL the page opens on the example
// walk with its numbers filled. Headless Firefox here has no WebGL, so a note stands in the 3D
// view's place; the network view plays the example on its own clock.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { exampleWalk } from '../../scripts/example-walk.mjs';
import { openFirefox, watchPageErrors, type FirefoxSite } from '../support/firefox';
import { ROOT } from '../support/kernel-node';

const EXAMPLE = exampleWalk(ROOT).example!;
let site: FirefoxSite;

beforeAll(async () => {
  site = await openFirefox();
});

afterAll(async () => {
  await site?.close();
});

describe('the first screen in Firefox', () => {
  for (const device of [
    { name: 'desktop', size: { width: 1280, height: 800 } },
    { name: 'phone', size: { width: 390, height: 844 } },
  ]) {
    it(`opens on the example walk with its numbers filled (${device.name})`, async () => {
      const page = await site.browser.newPage();
      const seen = watchPageErrors(page);
      await page.setViewport(device.size);
      await page.goto(`${site.server.url}?lang=en`);
      await page.waitForFunction(
        (code: string) => {
          const s = (window as unknown as { __sanwalkShown?: { code: string; replay: unknown; view: string } }).__sanwalkShown;
          return s?.code === code && s.replay !== null && s.view !== 'starting' && (document.querySelector('#m-step')?.textContent ?? '–') !== '–';
        },
        { timeout: 60_000, polling: 20 },
        EXAMPLE.code,
      );
      const ms = await page.evaluate(() => performance.now());
      console.log(`Firefox ${device.name}: the example's numbers filled ${Math.round(ms)} ms after navigation started (target: 2000 ms)`);
      for (const id of ['m-step', 'm-distance', 'm-steps', 'm-cadence', 'm-fitness', 'm-outcome']) expect(await page.$eval(`#${id}`, (e) => e.textContent), id).not.toBe('–');
      const view = await page.evaluate(() => (window as unknown as { __sanwalkShown: { view: string } }).__sanwalkShown.view);
      if (view === 'unavailable') expect(await page.$eval('#view-note', (e) => (e as HTMLElement).offsetHeight > 0)).toBe(true);
      expect(await page.$eval('#example-note', (e) => (e as HTMLElement).offsetHeight > 0)).toBe(true);
      // The network plays the walk: its frame moves on.
      await page.waitForFunction(() => ((window as unknown as { __sanwalkCourse?: { network: { frames: number } } }).__sanwalkCourse?.network.frames ?? 0) > 0, { timeout: 30_000 });
      const first = await page.evaluate(() => (window as unknown as { __sanwalkCourse: { network: { frame: number } } }).__sanwalkCourse.network.frame);
      await page.waitForFunction((f: number) => (window as unknown as { __sanwalkCourse: { network: { frame: number } } }).__sanwalkCourse.network.frame !== f, { timeout: 10_000 }, first);
      expect(seen.pageErrors).toEqual([]);
      await page.close();
    });
  }
});
