// Tabs of one profile in Chromium: each tab's run is its own and both resume to the
// native genome after both tabs closed; saved gaits follow across tabs at once; 50 saves racing
// from two tabs leave 50 gaits; 200 saved gaits go to one file and come back the same collection
// through the page's Export all and Import buttons. The paths are tests/support/tabs.ts, shared
// with Firefox (firefox-tabs.test.ts).
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, watchProblems, type PageProblems, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { collectionRoundTrip, keepSavedFilesScript, racingSaves, savedGaitsFollow, twoTabsTwoRuns, type Tab, type TabBrowser } from '../support/tabs';

const runs = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs', 'runs', 'paper-seed1.json'), 'utf8')) as { code: string; target: number }[];
const codeAt = (target: number): string => runs.find((r) => r.target === target)!.code;

let site: Site;
const problems: PageProblems[] = [];

function tab(page: Page): Tab {
  return {
    goto: async (url) => {
      await page.goto(url);
    },
    evaluate: (fn, arg) => page.evaluate(fn as never, arg) as never,
    waitFor: async (fn, arg, timeout) => {
      await page.waitForFunction(fn as never, arg, { timeout, polling: 20 });
    },
    click: (selector) => page.locator(selector).click(),
    upload: (selector, file) => page.locator(selector).setInputFiles(file),
    close: () => page.close(),
  };
}

const browser: TabBrowser = {
  get url() {
    return site.server.url;
  },
  async newTab() {
    const page = await site.context.newPage();
    problems.push(watchProblems(page));
    await page.addInitScript(keepSavedFilesScript);
    return tab(page);
  },
};

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

describe('tabs of one profile (Chromium)', () => {
  it('two tabs run two runs; B is not offered A’s live run; both closed, both resume to the native genome', async () => {
    await twoTabsTwoRuns(browser, { step: 0.4, pop: 40, gens: 14, seed: 11, pauseAfter: 5 }, { step: 0.6, pop: 30, gens: 14, seed: 22, pauseAfter: 3 });
    for (const p of problems) expect(p.pageErrors).toEqual([]);
  });

  it('a gait saved in one tab is listed in the other within 1 s; renames and deletes follow', async () => {
    const ms = await savedGaitsFollow(browser, codeAt(0.5));
    console.log(`chromium: a save listed in the other tab ${ms} ms after it was stored`);
  });

  it('50 saves racing from two tabs leave 50 gaits', async () => {
    await racingSaves(browser, [codeAt(0.4), codeAt(0.6)], 25);
  });

  it('200 saved gaits through Export all and Import give the same collection; a file cut short changes nothing', async () => {
    await collectionRoundTrip(browser, 200);
    for (const p of problems) expect(p.pageErrors).toEqual([]);
  });
});
