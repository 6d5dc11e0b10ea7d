// The person steers, in Chromium: a run with an asked cadence equals `sanwalk evolve --cadence`;
// favourites marked in the gallery and bred from ("Breed from these") equal `sanwalk evolve
// --picks K:CODES`, bit for bit; the "Share run" link carries the picks and replays the same run;
// a damaged picks text or an out-of-range cadence says so and the app goes on.
import fs from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, watchProblems, type Site } from '../support/browser';
import { cliEvolveJson } from '../support/cli';

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

interface GalleryStatus {
  state: string;
  codes: string[];
  favourites: number[];
  canBreed: boolean;
  order: number[];
  busy: boolean;
  error: string;
}

interface Steered {
  state: string;
  bestCode: string;
  picks: string;
  history: { best: number }[];
}

type Win = { __sanwalkGallery: GalleryStatus; __sanwalk: Steered };

describe('style targets and breeding from favourites in Chromium', () => {
  it('runs ?step=0.6&cadence=130 to the genome and fitness of sanwalk evolve --cadence 130', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.6&pop=100&gens=12&seed=1&cadence=130&workers=2&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    await expect(page.locator('#f-cadence').inputValue()).resolves.toBe('130');
    const native = cliEvolveJson({ step: 0.6, pop: 100, gens: 12, seed: 1, cadence: 130 });
    const fitness = (native.metrics as { fitness: number }).fitness;
    expect(s.bestCode).toBe(native.code);
    expect(s.history.at(-1)!.best).toBe(fitness);
    // The asked cadence is in the fitness: the natural run scores this walk otherwise.
    const natural = cliEvolveJson({ step: 0.6, pop: 100, gens: 12, seed: 1 });
    expect((natural.metrics as { fitness: number }).fitness).not.toBe(fitness);
    // The run's link carries it.
    await page.locator('#b-share-run').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement | null)?.value, undefined, { timeout: 10_000 });
    expect(await page.locator('#share-out').inputValue()).toMatch(/[?&]cadence=130(&|$)/);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('says an out-of-range cadence and a damaged picks text at once, and keeps working', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=20&gens=2&seed=1&cadence=300&knee=50&picks=3:AQ;x:AQ&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction(() => !(document.querySelector('#e-cadence') as HTMLElement).hidden, undefined, { timeout: 10_000 });
    expect(await page.locator('#e-cadence').innerText()).toMatch(/Cadence must be between 70 and 160/);
    await expect(page.locator('#b-evolve').isDisabled()).resolves.toBe(true);
    expect(await page.locator('#messages').innerText()).toMatch(/picks are damaged: “x” is not a generation/);
    // Emptied, the cadence is "natural" again and the run can start; the knee lift stays asked.
    await page.locator('#f-cadence').fill('');
    await expect(page.locator('#e-cadence').isHidden()).resolves.toBe(true);
    await page.locator('#b-evolve').click();
    const s = await waitForState(page, ['done'], 60_000);
    expect(s.bestCode).toBe(cliEvolveJson({ step: 0.5, pop: 20, gens: 2, seed: 1, kneeLift: 50 }).code);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it('breeds from favourites marked in the gallery: the run equals sanwalk evolve --picks, and its link replays it', async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    const run = 'step=0.5&pop=300&gens=30&seed=1&workers=2';
    await page.goto(`${site.server.url}?${run}`);
    await waitForState(page, ['ready'], 60_000);
    // Paused right after generation 24 (from 0), late enough that the archive holds honest walks.
    await page.evaluate(() => (window as unknown as { __sanwalkTest: { pauseAfter(g: number): void } }).__sanwalkTest.pauseAfter(24));
    await page.locator('#b-evolve').click();
    await waitForState(page, ['paused'], 240_000);
    await page.waitForFunction(
      () => {
        const g = (window as unknown as Win).__sanwalkGallery;
        return ['shown', 'none', 'error'].includes(g.state) && !g.busy;
      },
      undefined,
      { timeout: 60_000 },
    );
    const shown = await page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as Win).__sanwalkGallery)) as GalleryStatus);
    expect(shown.state, shown.error).toBe('shown');
    // Each walk with its curves, and a labelled favourite box.
    const cards = page.locator('#gallery-list .gallery-walk');
    await expect(cards.count()).resolves.toBe(shown.codes.length);
    await expect(cards.first().locator('canvas.gallery-cycle').getAttribute('aria-label')).resolves.toMatch(/hip and knee over one stride/);
    const marked = Math.min(2, shown.codes.length);
    for (let i = 0; i < marked; i++) await page.getByRole('checkbox', { name: `Mark walk ${i + 1} as a favourite` }).check();
    await page.waitForFunction(
      (n) => {
        const g = (window as unknown as Win).__sanwalkGallery;
        return g.favourites.length === n && g.canBreed;
      },
      marked,
      { timeout: 10_000 },
    );
    const paused = (await status(page)).generation;
    expect(paused).toBe(24);
    await page.locator('#gallery-breed').click();
    const s = await waitForState(page, ['done'], 240_000);
    const picks = await page.evaluate(() => (window as unknown as Win).__sanwalk.picks);
    // Paused after generation `paused`: the favourites breed from the next one.
    expect(picks).toBe(`${paused + 1}:${shown.codes.slice(0, marked).join(',')}`);
    const native = cliEvolveJson({ step: 0.5, pop: 300, gens: 30, seed: 1, picks });
    expect(s.bestCode).toBe(native.code);
    expect(s.history.at(-1)!.best).toBe((native.metrics as { fitness: number }).fitness);
    // Without the picks it is another run.
    expect(cliEvolveJson({ step: 0.5, pop: 300, gens: 30, seed: 1 }).code).not.toBe(native.code);

    // "Share run" carries the picks; the link replays the same run, picks at the same generations.
    await page.locator('#b-share-run').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement | null)?.value, undefined, { timeout: 10_000 });
    const link = new URL(await page.locator('#share-out').inputValue());
    expect(link.searchParams.get('picks')).toBe(picks);
    const again = await site.context.newPage();
    const againProblems = watchProblems(again);
    await again.goto(`${link.href}&workers=2&autostart=1`);
    const replayed = await waitForState(again, ['done'], 240_000);
    expect(replayed.bestCode).toBe(native.code);
    expect(await again.evaluate(() => (window as unknown as Win).__sanwalk.picks)).toBe(picks);
    expect(againProblems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await again.close();
    await page.close();
  });

  it("shows the paper's figure 4 per step length, as the kernel's SVG and curves, exportable as SVG and PNG", async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?pop=300&gens=30&seed=1&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#b-paper').click();
    type Paper = { state: string; error: string; figures: { target: number; pair: number[]; codes: string[]; svgBytes: number }[] };
    await page.waitForFunction(() => ['done', 'error'].includes((window as unknown as { __sanwalkPaper: Paper }).__sanwalkPaper.state), undefined, { timeout: 280_000, polling: 200 });
    const paper = await page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkPaper: Paper }).__sanwalkPaper)) as Paper);
    expect(paper.error).toBe('');
    expect(paper.figures.map((f) => f.target)).toEqual([0.3, 0.4, 0.5, 0.6, 0.7]);
    // At 0.5 m this budget's gallery holds walks of different patterns: the pair is two of them.
    const half = paper.figures[2]!;
    expect(half.pair.length).toBe(2);
    const native = cliEvolveJson({ step: 0.5, pop: 300, gens: 30, seed: 1 }).gallery as { code: string }[];
    expect(half.codes).toEqual(half.pair.map((i) => native[i]!.code));
    const figure = page.locator('#paper-figures figure[data-target="0.50"]');
    await expect(figure.locator('img').count()).resolves.toBe(1);
    await expect(figure.locator('canvas.gallery-cycle').count()).resolves.toBe(2);
    // Step lengths without an honest walk say so instead of a picture.
    for (const f of paper.figures.filter((x) => x.pair.length === 0)) {
      await expect(page.locator(`#paper-figures figure[data-target="${f.target.toFixed(2)}"] .paper-figure-note`).count()).resolves.toBe(1);
    }
    const [svg] = await Promise.all([page.waitForEvent('download'), figure.locator('.paper-figure-svg').click()]);
    expect(svg.suggestedFilename()).toBe('sanwalk-figure-0.50.svg');
    const svgText = fs.readFileSync((await svg.path())!, 'utf8');
    expect(svgText.startsWith('<svg')).toBe(true);
    expect(svgText.length).toBe(half.svgBytes);
    const [png] = await Promise.all([page.waitForEvent('download'), figure.locator('.paper-figure-png').click()]);
    expect(png.suggestedFilename()).toBe('sanwalk-figure-0.50.png');
    const bytes = fs.readFileSync((await png.path())!);
    expect([...bytes.subarray(0, 4)]).toEqual([0x89, 0x50, 0x4e, 0x47]);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });
});
