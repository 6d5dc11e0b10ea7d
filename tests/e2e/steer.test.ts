// The person steers, in Chromium: a run with an asked cadence equals `sanwalk evolve --cadence`;
// favourites marked in the gallery and bred from ("Breed from these") equal `sanwalk evolve
// --picks K:CODES`, bit for bit; bred from at the run's end, the run goes on past it (twice)
// and equals `--picks` at the last generations; the "Share run" link carries the picks and replays
// the same run; a damaged picks text, a pick past the run's end or an out-of-range cadence says so
// and the app goes on.
import fs from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, status, waitForState, watchProblems, type Site } from '../support/browser';
import { cliEvolveJson, sanwalk } from '../support/cli';
import { loadKernel } from '../support/kernel-node';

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
  generation: number;
  generations: number;
  bestCode: string;
  picks: string;
  history: { best: number; mean: number }[];
  timing: { generation: number; eta: number }[];
}

type Win = { __sanwalkGallery: GalleryStatus; __sanwalk: Steered };

/** The gallery once it has settled (shown, empty or failed, and not filling). */
async function settledGallery(page: Page): Promise<GalleryStatus> {
  await page.waitForFunction(
    () => {
      const g = (window as unknown as Win).__sanwalkGallery;
      return ['shown', 'none', 'error'].includes(g.state) && !g.busy;
    },
    undefined,
    { timeout: 60_000 },
  );
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as Win).__sanwalkGallery)) as GalleryStatus);
}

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
    const shown = await settledGallery(page);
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
    // Without the picks it is another run from the pick on (the result may still be the same
    // walk: the favourites can be the run's best), and the same run up to it: the generations'
    // mean fitness, as the page's history and the command's generation lines give it.
    const plainMeans = sanwalk(['evolve', '--step', '0.5', '--pop', '300', '--gens', '30', '--seed', '1'])
      .split('\n')
      .filter((l) => l.startsWith('generation'))
      .map((l) => Number(/mean\s+(\S+)/.exec(l)![1]));
    const pageMeans = s.history.map((h) => Number(h.mean.toFixed(5)));
    expect(plainMeans).toHaveLength(30);
    // Picked at generation paused + 1, which is evaluated as before; the next is bred from them.
    expect(pageMeans.slice(0, paused + 2)).toEqual(plainMeans.slice(0, paused + 2));
    expect(pageMeans.slice(paused + 2)).not.toEqual(plainMeans.slice(paused + 2));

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

  it('breeds from favourites after the run has ended: it goes on past the end, twice, equals sanwalk evolve --picks at the last generations, and its link replays it', async () => {
    const more = loadKernel().moreGenerations();
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    // Long enough for the gallery to hold honest, stable walks at the end (at 20 it holds none).
    const asked = 30;
    await page.goto(`${site.server.url}?step=0.5&pop=300&gens=${asked}&seed=1&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    const steered = (): Promise<Steered> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as Win).__sanwalk)) as Steered);
    const gallery = (): Promise<GalleryStatus> => settledGallery(page);
    /** Waits for the run's end at `generations` (it says 'done' at every end). */
    const endAt = async (generations: number): Promise<Steered> => {
      await page.waitForFunction(
        (n) => {
          const s = (window as unknown as Win).__sanwalk;
          return s.state === 'error' || (s.state === 'done' && s.generations === n && s.generation === n - 1);
        },
        generations,
        { timeout: 280_000, polling: 200 },
      );
      const s = await steered();
      expect(s.state, (s as unknown as { error: string }).error).toBe('done');
      return s;
    };
    /** Marks the first `n` walks of the gallery at the end and presses "Breed from these". */
    const breed = async (n: number, total: number): Promise<string[]> => {
      const shown = await gallery();
      expect(shown.state, shown.error).toBe('shown');
      const marked = Math.min(n, shown.codes.length);
      // At the end the button says the run goes on, by the kernel's number.
      await expect(page.locator('#gallery-breed').innerText()).resolves.toBe(`Breed from these: ${more} more generations`);
      await expect(page.locator('#gallery-breed-note').innerText()).resolves.toMatch(new RegExp(`run has ended.*${more} more generations`));
      for (let i = 0; i < marked; i++) await page.getByRole('checkbox', { name: `Mark walk ${i + 1} as a favourite` }).check();
      await page.waitForFunction((k) => (window as unknown as Win).__sanwalkGallery.canBreed && (window as unknown as Win).__sanwalkGallery.favourites.length === k, marked, { timeout: 10_000 });
      await page.locator('#gallery-breed').click();
      await expect(page.locator('#gallery-breed-note').innerText()).resolves.toMatch(new RegExp(`goes on for ${more} more generations, to generation ${total}`));
      return shown.codes.slice(0, marked);
    };

    await page.locator('#b-evolve').click();
    let s = await endAt(asked);
    // The status line draws on the page's next frame after the run's state changed.
    await expect.poll(() => page.locator('#p-status').innerText(), { timeout: 10_000 }).toBe(`Generation ${asked} of ${asked} — Done`);
    const first = await breed(1, asked + more);
    // Going on past the end: running again on the same page, to the new end.
    s = await endAt(asked + more);
    expect(s.history.length).toBe(asked + more);
    await expect.poll(() => page.locator('#p-status').innerText(), { timeout: 10_000 }).toBe(`Generation ${asked + more} of ${asked + more} — Done`);
    // The time left counted the generations past the asked end: none left at the old end, some
    // after it.
    const eta = (g: number): number | undefined => s.timing.find((t) => t.generation === g)?.eta;
    expect(eta(asked - 1)).toBe(0);
    expect(eta(asked)).toBeGreaterThan(0);
    expect(eta(asked + more - 1)).toBe(0);
    // And again at the new end, with two favourites.
    const second = await breed(2, asked + 2 * more);
    s = await endAt(asked + 2 * more);
    // The chart grew with the run.
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { __sanwalkTest: { chartDrawn(): Promise<{ points: number } | null> } }).__sanwalkTest.chartDrawn().then((d) => d?.points)), {
        timeout: 10_000,
      })
      .toBe(asked + 2 * more);

    // Favourites at the end are recorded at the last generation, as --picks takes them.
    const picks = `${asked - 1}:${first.join(',')};${asked + more - 1}:${second.join(',')}`;
    expect(s.picks).toBe(picks);
    const native = cliEvolveJson({ step: 0.5, pop: 300, gens: asked, seed: 1, picks });
    expect([native.gens, native.generations_run]).toEqual([asked, asked + 2 * more]);
    expect(s.bestCode).toBe(native.code);
    expect(s.history.at(-1)!.best).toBe((native.metrics as { fitness: number }).fitness);

    // "Share run": the asked generations and the picks; the link replays the run to its last end.
    await page.locator('#b-share-run').click();
    await page.waitForFunction(() => (document.querySelector('#share-out') as HTMLInputElement | null)?.value, undefined, { timeout: 10_000 });
    const link = new URL(await page.locator('#share-out').inputValue());
    expect(link.searchParams.get('gens')).toBe(String(asked));
    expect(link.searchParams.get('picks')).toBe(picks);
    const again = await site.context.newPage();
    const againProblems = watchProblems(again);
    await again.goto(`${link.href}&workers=2&autostart=1`);
    await again.waitForFunction((n) => ['done', 'error'].includes((window as unknown as Win).__sanwalk.state) && (window as unknown as Win).__sanwalk.generations === n, asked + 2 * more, {
      timeout: 280_000,
      polling: 200,
    });
    const replayed = await again.evaluate(() => JSON.parse(JSON.stringify((window as unknown as Win).__sanwalk)) as Steered);
    expect(replayed.state).toBe('done');
    expect(replayed.generation).toBe(asked + 2 * more - 1);
    expect(replayed.bestCode).toBe(native.code);
    expect(replayed.picks).toBe(picks);
    expect(againProblems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await again.close();
    await page.close();
  });

  it('resumes a run saved after it went on past its end, after a reload, to the genome of sanwalk evolve --picks', async () => {
    const more = loadKernel().moreGenerations();
    // Long enough for the gallery to hold honest, stable walks at the end (at 20 it holds none).
    const asked = 30;
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?step=0.5&pop=300&gens=${asked}&seed=1&workers=2&autostart=1`);
    await waitForState(page, ['done'], 240_000);
    const shown = await settledGallery(page);
    expect(shown.state, shown.error).toBe('shown');
    await page.getByRole('checkbox', { name: 'Mark walk 1 as a favourite' }).check();
    await page.waitForFunction(() => (window as unknown as Win).__sanwalkGallery.canBreed, undefined, { timeout: 10_000 });
    // Bred at the end, then paused 5 generations past it, with the checkpoint on disk.
    const paused = asked + 4;
    await page.evaluate((g) => (window as unknown as { __sanwalkTest: { pauseAfter(g: number): void } }).__sanwalkTest.pauseAfter(g), paused);
    await page.locator('#gallery-breed').click();
    await page.waitForFunction((g) => (window as unknown as Win).__sanwalk.state === 'paused' && (window as unknown as Win).__sanwalk.generation === g, paused, { timeout: 240_000, polling: 100 });
    await page.waitForFunction((g) => (window as unknown as { __sanwalkStore?: { checkpoint: number } }).__sanwalkStore?.checkpoint === g, paused + 1, { timeout: 30_000, polling: 20 });
    const picks = `${asked - 1}:${shown.codes[0]}`;
    expect((await waitForState(page, ['paused'], 1000)) as unknown as Steered).toMatchObject({ picks, generations: asked + more });
    await page.reload();

    await page.waitForSelector('#b-resume-saved', { timeout: 60_000 });
    await expect(page.locator('#resume-offer').innerText()).resolves.toMatch(new RegExp(`after generation ${paused + 1} of ${asked + more}`));
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#b-resume-saved').click();
    const s = (await waitForState(page, ['done'], 240_000)) as unknown as Steered & { resumedFrom: number };
    expect(s.resumedFrom).toBe(paused + 1);
    expect([s.generation, s.generations, s.history.length]).toEqual([asked + more - 1, asked + more, asked + more]);
    expect(s.picks).toBe(picks);
    const native = cliEvolveJson({ step: 0.5, pop: 300, gens: asked, seed: 1, picks });
    expect(native.generations_run).toBe(asked + more);
    expect(s.bestCode).toBe(native.code);
    expect(s.history.at(-1)!.best).toBe((native.metrics as { fitness: number }).fitness);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it("refuses a link's picks past the run's end (says which, keeps the rest), and reaches a pick that only an end-pick made", async () => {
    const more = loadKernel().moreGenerations();
    const a = cliEvolveJson({ step: 0.5, pop: 20, gens: 2, seed: 7 }).code as string;
    const b = cliEvolveJson({ step: 0.5, pop: 20, gens: 2, seed: 8 }).code as string;
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    // gens=2: 1 is the end, 1 + more the end of the run it goes on to, 1 + 2 × more the end of
    // the next; 2 + 2 × more is past it.
    const valid = `1:${a};${1 + more}:${b}`;
    await page.goto(`${site.server.url}?step=0.5&pop=12&gens=2&seed=1&workers=2&picks=${valid};${2 + 2 * more}:${a}&autostart=1`);
    const s = (await waitForState(page, ['done'], 120_000)) as unknown as Steered;
    expect(await page.locator('#messages').innerText()).toMatch(new RegExp(`picks at generation ${2 + 2 * more} come after this run’s last generation \\(${1 + 2 * more},`));
    expect(s.generations).toBe(2 + 2 * more);
    expect(s.picks).toBe(valid);
    const native = cliEvolveJson({ step: 0.5, pop: 12, gens: 2, seed: 1, picks: valid });
    expect(native.generations_run).toBe(2 + 2 * more);
    expect(s.bestCode).toBe(native.code);
    expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
    await page.close();
  });

  it("shows the paper's figure 4 per step length, as the kernel's SVG and curves, exportable as SVG and PNG", async () => {
    const page = await site.context.newPage();
    const problems = watchProblems(page);
    await page.goto(`${site.server.url}?pop=300&gens=30&seed=1&workers=2`);
    await waitForState(page, ['ready'], 60_000);
    // Paper mode's code loads as its card nears the viewport.
    await page.locator('#paper-mode').scrollIntoViewIfNeeded();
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
