// Playwright's `page.waitForFunction` does not await its predicate: an async predicate returns a
// promise, which is truthy, so the wait passes at once and the test goes on before the page is
// ready (Puppeteer, driving Firefox, does await it). The Chromium tests wait on an async check
// with `waitForAsync` (tests/support/browser.ts); this holds them to it.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT } from '../support/kernel-node';

/** Where `text` calls `waitForFunction` with an async function as what it waits on. */
function asyncWaits(text: string): number[] {
  const lines: number[] = [];
  for (const m of text.matchAll(/\bwaitForFunction\(\s*async\b/g)) lines.push(text.slice(0, m.index).split('\n').length);
  return lines;
}

describe('waits in the Chromium tests', () => {
  it('finds an async predicate given to waitForFunction, on its line or the next', () => {
    expect(asyncWaits('await page.waitForFunction(async () => (await f()) === 1);')).toEqual([1]);
    expect(asyncWaits('a;\nawait page.waitForFunction(\n  async () => {\n')).toEqual([2]);
    expect(asyncWaits('await page.waitForFunction(() => done === true);')).toEqual([]);
  });

  it('none gives waitForFunction an async predicate', () => {
    const dirs = ['tests/e2e', 'tests/support'];
    const found: string[] = [];
    for (const dir of dirs) {
      for (const name of fs.readdirSync(path.join(ROOT, dir))) {
        if (!name.endsWith('.ts')) continue;
        const text = fs.readFileSync(path.join(ROOT, dir, name), 'utf8');
        // A file that drives only Firefox (through Puppeteer, whose waitForFunction awaits) is
        // left out; one that drives Chromium through Playwright as well is read whole.
        if (!text.includes("from 'playwright-core'") && !text.includes('openSite(')) continue;
        for (const line of asyncWaits(text)) found.push(`${dir}/${name}:${line}`);
      }
    }
    expect(found, 'use waitForAsync for these').toEqual([]);
  });
});
