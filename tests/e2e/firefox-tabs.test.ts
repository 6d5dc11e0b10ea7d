// Several tabs of one profile in Firefox (puppeteer-core over WebDriver BiDi, as firefox.test.ts): the same tab paths
// as tabs.test.ts (tests/support/tabs.ts), in Firefox's own IndexedDB, Web Locks and
// BroadcastChannel. Headless Firefox has no WebGL: the 3D view says so, runs and storage work.
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openFirefox, watchPageErrors, type FirefoxSite } from '../support/firefox';
import { ROOT } from '../support/kernel-node';
import { collectionRoundTrip, keepSavedFilesScript, racingSaves, savedGaitsFollow, twoTabsTwoRuns, type Tab, type TabBrowser } from '../support/tabs';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const codeAt = (target: number): string => runs.find((r) => r.target === target)!.code;

let site: FirefoxSite;
const seen: { pageErrors: string[] }[] = [];

function tab(page: Page): Tab {
  return {
    goto: async (url) => {
      await page.goto(url);
    },
    evaluate: (fn, arg) => page.evaluate(fn as never, arg) as never,
    // A tab in the background has its timers held to one a second (the page's own polling too),
    // so the tab waited on or clicked in is brought to the front, as a person would look at it.
    waitFor: async (fn, arg, timeout) => {
      await page.bringToFront();
      await page.waitForFunction(fn as never, { timeout, polling: 20 }, arg);
    },
    click: async (selector) => {
      await page.bringToFront();
      await page.click(selector);
    },
    upload: async (selector, file) => {
      const input = await page.$(selector);
      if (!input) throw new Error(`no ${selector}`);
      await (input as unknown as { uploadFile(...files: string[]): Promise<void> }).uploadFile(file);
    },
    close: () => page.close(),
  };
}

const browser: TabBrowser = {
  get url() {
    return site.server.url;
  },
  async newTab() {
    const page = await site.browser.newPage();
    seen.push(watchPageErrors(page));
    await page.evaluateOnNewDocument(keepSavedFilesScript);
    return tab(page);
  },
};

beforeAll(async () => {
  site = await openFirefox();
});

afterAll(async () => {
  await site?.close();
});

describe('tabs of one profile (Firefox)', () => {
  it('two tabs run two runs; B is not offered A’s live run; both closed, both resume to the native genome', async () => {
    await twoTabsTwoRuns(browser, { step: 0.4, pop: 40, gens: 14, seed: 11, pauseAfter: 5 }, { step: 0.6, pop: 30, gens: 14, seed: 22, pauseAfter: 3 });
    for (const s of seen) expect(s.pageErrors).toEqual([]);
  });

  it('a gait saved in one tab is listed in the other within 1 s; renames and deletes follow', async () => {
    const ms = await savedGaitsFollow(browser, codeAt(0.5));
    console.log(`firefox: a save listed in the other tab ${ms} ms after it was stored`);
  });

  it('50 saves racing from two tabs leave 50 gaits', async () => {
    await racingSaves(browser, [codeAt(0.4), codeAt(0.6)], 25);
  });

  it('200 saved gaits through Export all and Import give the same collection; a file cut short changes nothing', async () => {
    await collectionRoundTrip(browser, 200);
    for (const s of seen) expect(s.pageErrors).toEqual([]);
  });
});
