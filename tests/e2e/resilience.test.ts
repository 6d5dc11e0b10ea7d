// Faults and bad input in real Chromium: a worker killed mid-generation is replaced and the run still ends on
// the native genome; a reload mid-run resumes to the same genome; saved gaits survive reloads;
// without IndexedDB the app says so and runs; values in the URL are clamped with a notice; and
// over a run, a shared link and the embed page there is no CSP violation and no request to
// another origin.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openSite, waitForShared, waitForShown, waitForState, waitForStrip, watchProblems, type Site } from '../support/browser';
import { cliEvolveCode } from '../support/cli';
import { loadKernel } from '../support/kernel-node';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

type W = { __sanwalk: { history: unknown[]; state: string }; __sanwalkTest: { killWorker(i: number): string } };

function historyAtLeast(page: Page, n: number, timeout = 120_000): Promise<unknown> {
  return page.waitForFunction((k) => (window as unknown as W).__sanwalk.history.length >= k, n, { timeout, polling: 20 });
}

describe('nothing lost, nothing crashes', () => {
  it('replaces a worker killed in the middle of a generation; the run ends on the native genome', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    // 16 generations leave room after the second kill: an armed kill fires on that worker's next
    // call, which a run already ending might never make.
    await page.goto(`${site.server.url}?step=0.5&pop=100&gens=16&seed=5&workers=2&autostart=1`);
    // Kill worker 1 (evaluates only) in generation 2 or 3 and worker 0 (which also breeds) in
    // generation 4 or 5: at once if it is working, else as soon as its next call is under way.
    await historyAtLeast(page, 2);
    const first = await page.evaluate(() => (window as unknown as W).__sanwalkTest.killWorker(1));
    await historyAtLeast(page, 4);
    const second = await page.evaluate(() => (window as unknown as W).__sanwalkTest.killWorker(0));
    const s = await waitForState(page, ['done'], 240_000);
    expect(['now', 'armed']).toContain(first);
    expect(['now', 'armed']).toContain(second);
    // Each kill was noticed and its work redone on a fresh worker.
    expect((s as unknown as { workerFaults: number }).workerFaults).toBe(2);
    expect(s.history.map((h) => h.generation)).toEqual(Array.from({ length: 16 }, (_, g) => g));
    // Every individual was evaluated exactly once in the end (redone chunks count once), but
    // those whose outcome the run knew (at least each generation's elite after the first).
    expect(s.evaluationsSaved).toBeGreaterThanOrEqual(15);
    expect(s.workerEvaluations.reduce((a, b) => a + b, 0) + s.evaluationsSaved).toBe(100 * 16);
    expect(s.bestCode).toBe(cliEvolveCode({ step: 0.5, pop: 100, gens: 16, seed: 5 }));
    await expect(page.locator('#messages .message.notice').first().textContent()).resolves.toMatch(/worker stopped; its work was redone/);
    // The worker's death is handled, not reported as a page error.
    expect(problems.pageErrors).toEqual([]);
    await page.close();
  });

  it('counts each exclusion reason per generation and shows them', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?step=0.5&pop=40&gens=2&seed=3&workers=2&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    const history = s.history as unknown as { excluded: number[] }[];
    for (const h of history) expect(h.excluded.reduce((a, b) => a + b, 0)).toBe(40);
    const last = history[history.length - 1]!.excluded;
    await page.waitForFunction(() => document.querySelector('#p-excluded')?.textContent?.includes('generation 2'), undefined, { timeout: 10_000 });
    const line = await page.locator('#p-excluded').textContent();
    // By fate, in the population view's words: hip too low fell, knee too low knee buckled.
    expect(line).toContain(`${last[1] ?? 0} fell, ${last[2] ?? 0} knee buckled, ${last[4] ?? 0} foot in the ground, ${last[3] ?? 0} broke the simulation`);
    // The kernel's reasons in plain words (fetched from a worker, so they may follow the counts
    // by a frame), with their counts.
    await page.waitForFunction(() => [...document.querySelectorAll('#p-excluded-detail li')].every((li) => !li.textContent?.startsWith('#')), undefined, { timeout: 10_000 });
    const details = await page.locator('#p-excluded-detail li').allTextContents();
    const named = last.map((n, code) => ({ n, code })).filter(({ n, code }) => code > 0 && n > 0);
    expect(details.length).toBe(named.length);
    expect(named.length).toBeGreaterThan(0);
    for (const d of details) expect(d).toMatch(/^(fell \(hips too low\)|knee buckled|the simulation failed|foot went into the ground): \d+$/);
    await page.close();
  });

  it('resumes a run after a reload to the same genome; saved gaits survive reloads', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.4&pop=100&gens=60&seed=4&workers=2&autostart=1`);
    // Reload once the page's own store says a checkpoint is on disk (not after some generations:
    // the write of a checkpoint may still be under way then).
    await page.waitForFunction(() => ((window as unknown as { __sanwalkStore?: { checkpoint: number } }).__sanwalkStore?.checkpoint ?? -1) >= 3, undefined, { timeout: 120_000, polling: 20 });
    await page.reload();

    // After the reload: the unfinished run is offered (nothing runs until asked). The offer comes
    // from IndexedDB and the kernel loads in the workers, in either order: wait for both.
    await page.waitForSelector('#b-resume-saved', { timeout: 60_000 });
    const offered = await waitForState(page, ['ready'], 60_000);
    expect(offered.history).toEqual([]);
    expect(offered.generation).toBe(-1);
    await page.locator('#b-resume-saved').click();
    const s = await waitForState(page, ['done'], 240_000);
    const resumedFrom = (s as unknown as { resumedFrom: number }).resumedFrom;
    expect(resumedFrom).toBeGreaterThanOrEqual(1);
    expect(resumedFrom).toBeLessThan(60);
    // The whole history, the part before the reload restored, and only the rest evaluated again.
    expect(s.history.map((h) => h.generation)).toEqual(Array.from({ length: 60 }, (_, i) => i));
    expect(s.workerEvaluations.reduce((a, b) => a + b, 0) + s.evaluationsSaved).toBe(100 * (60 - resumedFrom));
    expect(s.bestCode).toBe(cliEvolveCode({ step: 0.4, pop: 100, gens: 60, seed: 4 }));
    await page.waitForFunction(() => document.querySelector('#p-status')?.textContent?.includes('60 of 60'), undefined, { timeout: 10_000 });

    // Save the gait on show by hand; the finished run's best was filed by itself.
    await page.waitForFunction(() => !(document.querySelector('#b-save-gait') as HTMLButtonElement | null)?.disabled, undefined, { timeout: 10_000 });
    await page.locator('#b-save-gait').click();
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-saved').length === 1, undefined, { timeout: 10_000 });
    const savedCode = await page.locator('#saved-list .saved-saved').getAttribute('data-code');
    expect(savedCode).toMatch(/^[A-Za-z0-9_-]{20,}$/);
    await page.waitForFunction((code) => [...document.querySelectorAll<HTMLElement>('#saved-list .saved-run')].some((e) => e.dataset.code === code), s.bestCode, { timeout: 10_000 });
    // Both survive a reload, and no run is offered any more.
    await page.reload();
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-item').length >= 2, undefined, { timeout: 60_000 });
    const codes = await page.locator('#saved-list .saved-item').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.code));
    expect(codes).toContain(savedCode);
    expect(codes).toContain(s.bestCode);
    await page.waitForTimeout(500);
    await expect(page.locator('#resume-offer').count()).resolves.toBe(0);

    // Rename and delete are kept too.
    const run = page.locator('#saved-list .saved-run').first();
    await run.locator('[data-action=rename]').click();
    await page.locator('.saved-rename-input').fill('My walker');
    await page.locator('.saved-rename-input').press('Enter');
    await page.waitForFunction(() => [...document.querySelectorAll('#saved-list .saved-name')].some((e) => e.textContent === 'My walker'), undefined, { timeout: 10_000 });
    await page.locator('#saved-list .saved-saved [data-action=delete]').first().click();
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-saved').length === 0, undefined, { timeout: 10_000 });
    await page.reload();
    await page.waitForFunction(() => document.querySelectorAll('#saved-list .saved-item').length >= 1, undefined, { timeout: 60_000 });
    await expect(page.locator('#saved-list .saved-name').allTextContents()).resolves.toContain('My walker');
    await expect(page.locator('#saved-list .saved-saved').count()).resolves.toBe(0);

    // Export writes `sanwalk evolve --out`'s fields.
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#saved-list .saved-run [data-action=export]').first().click()]);
    const text = await new Promise<string>((resolve, reject) => {
      void download.createReadStream().then((stream) => {
        const chunks: Buffer[] = [];
        stream.on('data', (c: Buffer) => chunks.push(c));
        stream.on('end', () => resolve(Buffer.concat(chunks).toString('utf8')));
        stream.on('error', reject);
      }, reject);
    });
    const json = JSON.parse(text) as Record<string, unknown>;
    expect(json).toMatchObject({ code: s.bestCode, target: 0.4, seed: 4, pop: 100, gens: 60 });
    // The CLI's metrics_json keys: every kernel metric in its order, `excluded` as walked + excluded_reason.
    expect(Object.keys(json.metrics as object)).toEqual(
      loadKernel()
        .metricNames()
        .flatMap((n) => (n === 'excluded' ? ['walked', 'excluded_reason'] : [n])),
    );
    expect(Object.keys(json.replay as object)).toEqual(Object.keys(json.metrics as object));
    expect(problems.pageErrors).toEqual([]);
    await page.close();
  });

  it('without IndexedDB (private mode) says so and still runs to the end', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.addInitScript(() => {
      IDBFactory.prototype.open = function open(): IDBOpenDBRequest {
        throw new DOMException('The user denied permission to access the database.', 'SecurityError');
      };
    });
    await page.goto(`${site.server.url}?step=0.5&pop=30&gens=2&seed=2&workers=1&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    expect(s.history.length).toBe(2);
    await expect(page.locator('#saved-note').textContent()).resolves.toMatch(/does not let the page store anything/);
    await expect(page.locator('#messages').textContent()).resolves.toMatch(/private mode/);
    await expect(page.locator('#b-save-gait').isDisabled()).resolves.toBe(true);
    expect(problems.pageErrors).toEqual([]);
    await page.close();
  });

  it('clamps out-of-range values in the URL with a notice', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?step=1.5&pop=5&gens=2&seed=1&workers=0`);
    await waitForState(page, ['ready'], 60_000);
    await expect(page.locator('#f-step').inputValue()).resolves.toBe('0.90');
    await expect(page.locator('#f-pop').inputValue()).resolves.toBe('10');
    await expect(page.locator('#f-workers').inputValue()).resolves.toBe('1');
    await expect(page.locator('#b-evolve').isEnabled()).resolves.toBe(true);
    await expect(page.locator('#e-target').isVisible()).resolves.toBe(false);
    const notices = await page.locator('#messages .message').allTextContents();
    expect(notices.some((n) => /1\.5.*0\.2.*0\.9.*0\.90/.test(n))).toBe(true);
    expect(notices.some((n) => /Population 5 .*10.*10000/.test(n))).toBe(true);
    // A typed bad value is not clamped: the field says why.
    await page.locator('#f-gens').fill('0');
    await expect(page.locator('#e-generations').textContent()).resolves.toMatch(/between 1 and 10000/);
    await expect(page.locator('#b-evolve').isDisabled()).resolves.toBe(true);
    await page.close();
  });
});

describe('strict Content-Security-Policy, nothing from elsewhere', () => {
  async function watch(page: Page, origin: string): Promise<{ foreign: string[]; problems: ReturnType<typeof watchProblems> }> {
    const foreign: string[] = [];
    const problems = watchProblems(page);
    page.on('request', (r) => {
      const url = r.url();
      // blob: and data: URLs are made by the page itself.
      if (!url.startsWith(origin) && !url.startsWith('blob:') && !url.startsWith('data:')) foreign.push(url);
    });
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => {
        console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`);
      });
    });
    return { foreign, problems };
  }

  it('the page carries the policy, and a full run, a shared link and the embed page break none of it', async () => {
    const origin = new URL(site.server.url).origin;
    const page = await site.context.newPage();
    const { foreign, problems } = await watch(page, origin);
    await page.goto(`${site.server.url}?step=0.5&pop=30&gens=3&seed=7&workers=2&autostart=1`);
    const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    for (const d of ["default-src 'self'", "script-src 'self' 'wasm-unsafe-eval'", "object-src 'none'", "base-uri 'none'"]) expect(policy).toContain(d);
    expect(policy).not.toMatch(/unsafe-inline|'unsafe-eval'/);
    // No inline script in the built page (the policy would block it anyway).
    const inline = await page.evaluate(() => [...document.scripts].filter((s) => !s.src).length);
    expect(inline).toBe(0);
    const s = await waitForState(page, ['done'], 240_000);
    // Everything a finished run does: its best shown (replay, footprints, gait cycle), its gallery.
    await waitForShown(page, s.bestCode);
    await page.waitForFunction(() => !(window as unknown as { __sanwalkGallery: { busy: boolean } }).__sanwalkGallery.busy, undefined, { timeout: 60_000 });
    await waitForStrip(page, s.bestCode);

    // A shared link of the result, then the embed page: each until the page shows the gait and
    // its strip has loaded (leaving sooner would abort that load).
    await page.goto(`${site.server.url}#g=${s.bestCode}`);
    await waitForShared(page, s.bestCode);
    await waitForShown(page, s.bestCode);
    await waitForStrip(page, s.bestCode);
    await page.goto(`${site.server.url}?code=${s.bestCode}`);
    await waitForShared(page, s.bestCode);
    await waitForShown(page, s.bestCode);
    await waitForStrip(page, s.bestCode);
    await page.goto(`${site.server.url}?embed=1#g=${s.bestCode}`);
    await waitForShared(page, s.bestCode);
    await expect(page.evaluate(() => (window as unknown as { __sanwalkShare: { embed: string } }).__sanwalkShare.embed)).resolves.toBe('player');

    expect(foreign).toEqual([]);
    expect(problems.console.filter((c) => /CSP|Content Security Policy|Refused to/.test(c))).toEqual([]);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
