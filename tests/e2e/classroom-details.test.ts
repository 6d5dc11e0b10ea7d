// The smaller things a class trips on, in Chromium: playback follows the clock on a slow
// renderer; Progress and the population view tell a generation's fates in the same words (EN
// and JA), each fate with its own marker shape and colour; the paper's Run button is styled as
// the page's; greyed share buttons say why; a shared link's view says it is loading the walk.
import type { Page, Worker } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { exampleWalk } from '../../scripts/example-walk.mjs';
import { openSite, status, waitForAsync, waitForShared, waitForState, type Site } from '../support/browser';
import { ROOT } from '../support/kernel-node';
import { MAX_FRAME_SECONDS } from '../../web/walker/shared/next-frame';

const EXAMPLE = exampleWalk(ROOT).example!;

let site: Site;

beforeAll(async () => {
  site = await openSite();
});

afterAll(async () => {
  await site?.close();
});

type Played = { hasGait: boolean; playing: boolean; time: number; clock: number; duration: number; speed: number };

function playback(page: Page): Promise<Played | null> {
  return page.evaluate(() => (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<Played | null> } }).__sanwalkTest.viewPlayback());
}

describe('playback by the clock', () => {
  it('at a forced 10 frames/s, 10 s of clock play 10 s of walk (within 2%)', async () => {
    const page = await site.context.newPage();
    // A small view, so the software renderer keeps up with ten frames a second on a busy machine.
    await page.setViewportSize({ width: 640, height: 480 });
    // The walker's scene draws in its worker: its frame clock is held to ten frames a second
    // (the next frame a tenth of a second after the last, or later), counting the frames it
    // gives and keeping the clock of the last.
    const render = new Promise<Worker>((resolve) => page.on('worker', (w) => w.url().includes('render-worker') && resolve(w)));
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    const worker = await render;
    await worker.evaluate(() => {
      const scope = self as unknown as { requestAnimationFrame: (cb: (t: number) => void) => number; __clocks: number[]; __lastNow: number };
      scope.__clocks = [];
      scope.__lastNow = performance.now();
      scope.requestAnimationFrame = (cb) =>
        setTimeout(
          () => {
            scope.__lastNow = performance.now();
            scope.__clocks.push(scope.__lastNow);
            cb(scope.__lastNow);
          },
          Math.max(0, scope.__lastNow + 100 - performance.now()),
        ) as unknown as number;
    });
    await waitForAsync(
      page,
      async () => {
        const p = await (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<Played | null> } }).__sanwalkTest.viewPlayback();
        // A window of 10 s, and the time the reports take on a busy machine, that the walk's end (and its loop back) does not cut.
        return p?.hasGait === true && p.playing && p.time > 0.2 && p.time + 14 < p.duration;
      },
      { timeout: 90_000, polling: 200 },
    );
    // The walk's time and the clock of the frame that set it, in one report (Playback.clock), so
    // however slowly a busy machine answers, the two belong together.
    // Only a report from a frame the held clock gave counts (one drawn before the clock was held
    // may still be the latest when the first report is read).
    const atFrame = async (): Promise<{ walk: number; clock: number }> => {
      for (let tries = 0; ; tries++) {
        const p = (await playback(page))!;
        const held = await worker.evaluate((c) => (self as unknown as { __clocks: number[] }).__clocks.includes(c), p.clock);
        if (held || tries >= 50) return { walk: p.time, clock: p.clock };
        await page.waitForTimeout(50);
      }
    };
    const start = await atFrame();
    await page.waitForTimeout(10_000);
    const end = await atFrame();
    // The frames drawn between the two reports, by their clocks (the first report's frame first).
    const clocks = await worker.evaluate(([from, to]) => (self as unknown as { __clocks: number[] }).__clocks.filter((t) => t >= from && t <= to), [start.clock, end.clock] as const);
    const frames = clocks.length - 1;
    const clockSeconds = (end.clock - start.clock) / 1000;
    const walkSeconds = end.walk - start.walk;
    // Each frame steps the walk by its clock, up to MAX_FRAME_SECONDS: where a machine so busy
    // held a frame back longer, the walk is behind by the excess and by no more.
    let stepped = 0;
    for (let i = 1; i < clocks.length; i++) stepped += Math.min(MAX_FRAME_SECONDS, (clocks[i]! - clocks[i - 1]!) / 1000);
    console.log(
      `10 frames/s forced: ${frames} frames in ${clockSeconds.toFixed(2)} s of clock (${(frames / clockSeconds).toFixed(1)} frames/s, ${stepped.toFixed(2)} s of it within ${MAX_FRAME_SECONDS} s a frame); walk advanced ${walkSeconds.toFixed(2)} s (${((walkSeconds / stepped - 1) * 100).toFixed(2)}%)`,
    );
    expect(clocks[0]).toBe(start.clock);
    // No more than ten frames a second (fewer when the machine is busy: the walk keeps time).
    expect(frames / clockSeconds).toBeLessThan(10.5);
    expect(frames).toBeGreaterThan(30);
    expect(Math.abs(walkSeconds / stepped - 1)).toBeLessThan(0.02);
    await page.close();
  });
});

describe('one vocabulary for fates', () => {
  async function seen(page: Page): Promise<{ progress: string; legend: Record<string, string> }> {
    return page.evaluate(() => ({
      progress: document.querySelector('#p-excluded')?.textContent ?? '',
      legend: Object.fromEntries([...document.querySelectorAll<HTMLElement>('.population-legend li[data-fate]')].map((li) => [li.dataset.fate!, li.textContent ?? ''])),
    }));
  }

  it('Progress and the population view count a run’s left-out walkers alike, in the same words, in EN and JA', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en&step=0.5&pop=40&gens=2&seed=3&workers=1&autostart=1`);
    const s = await waitForState(page, ['done'], 240_000);
    await page.waitForFunction(() => (window as unknown as { __sanwalkCourse: { population: { generation: number } } }).__sanwalkCourse.population.generation === 2, undefined, { timeout: 30_000 });
    await page.waitForFunction(() => document.querySelector('#p-excluded')?.textContent?.includes('generation 2'), undefined, { timeout: 10_000 });
    const excluded = (s.history[s.history.length - 1] as unknown as { excluded: number[] }).excluded.slice(1).reduce((a, b) => a + b, 0);
    expect(excluded).toBeGreaterThan(0);
    for (const lang of ['en', 'ja']) {
      await page.selectOption('#lang', lang);
      await page.waitForFunction((l) => document.documentElement.lang === l, lang, { timeout: 10_000 });
      await page.waitForTimeout(200);
      const { progress, legend } = await seen(page);
      console.log(`${lang}: Progress "${progress}"; population legend ${JSON.stringify(legend)}`);
      // Each left-out fate (fell, knee buckled, foot in the ground, broke the simulation) is in
      // Progress exactly as the legend gives it, with the same count.
      let counted = 0;
      for (const fate of ['2', '3', '4', '5']) {
        const item = legend[fate]!.trim();
        expect(item).toMatch(/\d/);
        expect(progress).toContain(item);
        counted += Number(/\d+/.exec(item)![0]);
      }
      expect(counted).toBe(excluded);
    }
    await page.close();
  });

  it('the legend’s fate markers differ in shape and in colour', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction(() => document.querySelectorAll('.population-legend li[data-fate] svg').length === 6, undefined, { timeout: 30_000 });
    const markers = await page.evaluate(() =>
      [...document.querySelectorAll('.population-legend li[data-fate] svg')].map((svg) => {
        const path = svg.querySelector('path')!;
        const box = svg.getBoundingClientRect();
        return {
          shape: (svg as SVGElement).dataset.shape ?? '',
          d: path.getAttribute('d') ?? '',
          color: path.getAttribute('fill') === 'none' ? path.getAttribute('stroke') : path.getAttribute('fill'),
          width: box.width,
        };
      }),
    );
    console.log(`legend markers: ${markers.map((m) => `${m.shape} ${m.color}`).join(', ')}`);
    expect(new Set(markers.map((m) => m.shape)).size).toBe(6);
    expect(new Set(markers.map((m) => m.d)).size).toBe(6);
    expect(new Set(markers.map((m) => m.color)).size).toBe(6);
    for (const m of markers) expect(m.width).toBeGreaterThan(6);
    await page.close();
  });
});

describe('buttons', () => {
  it('“Run all five step lengths” is styled as the page’s buttons (the Evolve button’s look), not the browser’s', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    // Paper mode's code loads as its card nears the viewport.
    await page.locator('#paper-mode').scrollIntoViewIfNeeded();
    await page.waitForSelector('#b-paper', { state: 'attached', timeout: 30_000 });
    const style = await page.evaluate(() => {
      // The look, not the width: Evolve's side padding is its row's (four buttons in a grid).
      const props = ['background-color', 'color', 'border-top-color', 'border-top-width', 'border-top-left-radius', 'font-weight', 'font-family', 'font-size', 'padding-top', 'cursor'];
      const read = (e: Element) => Object.fromEntries(props.map((p) => [p, getComputedStyle(e).getPropertyValue(p)]));
      // A button as the browser draws it, with none of the page's rules.
      const frame = document.createElement('iframe');
      document.body.append(frame);
      const plain = frame.contentDocument!.createElement('button');
      frame.contentDocument!.body.append(plain);
      const out = { paper: read(document.querySelector('#b-paper')!), evolve: read(document.querySelector('#b-evolve')!), plain: read(plain), text: document.querySelector('#b-paper')!.textContent };
      frame.remove();
      return out;
    });
    console.log(`paper Run: ${JSON.stringify(style.paper)}; Evolve: ${JSON.stringify(style.evolve)}`);
    expect(style.text).toBe('Run all five step lengths');
    expect(style.paper).toEqual(style.evolve);
    expect(style.paper['background-color']).not.toBe(style.plain['background-color']);
    expect(style.paper['border-top-left-radius']).not.toBe(style.plain['border-top-left-radius']);
    await page.close();
  });

  it('“Run all five step lengths” with a setting to fix says so in its own card, not at the page’s top', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.locator('#f-pop').fill('5');
    // Paper mode's code loads as its card nears the viewport.
    await page.locator('#paper-mode').scrollIntoViewIfNeeded();
    await page.locator('#b-paper').click();
    const message = page.locator('.paper-card #paper-message .card-message-line');
    await expect(message.textContent()).resolves.toContain('Fix the highlighted settings to evolve.');
    await expect(message.isVisible()).resolves.toBe(true);
    await expect(page.locator('#messages').textContent()).resolves.not.toContain('Fix the highlighted');
    // The Run button keeps the focus: Escape there closes the card's message; × does too.
    await page.keyboard.press('Escape');
    await expect(message.count()).resolves.toBe(0);
    await page.locator('#b-paper').click();
    await expect(message.count()).resolves.toBe(1);
    await page.locator('#paper-message .dismiss').click();
    await expect(message.count()).resolves.toBe(0);
    await page.close();
  });

  it('greyed Share gait and Evolve from here say why, as text and as their description', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en`);
    await waitForState(page, ['ready'], 60_000);
    await page.waitForFunction((code) => (window as unknown as { __sanwalkCourse?: { example: string } }).__sanwalkCourse?.example === code, EXAMPLE.code, { timeout: 60_000 });
    const greyed = async () =>
      page.evaluate(() =>
        ['#b-share-gait', '#b-evolve-from'].map((sel) => {
          const b = document.querySelector<HTMLButtonElement>(sel)!;
          const by = b.getAttribute('aria-describedby');
          const why = by ? document.getElementById(by) : null;
          return { disabled: b.disabled, title: b.title, why: why?.textContent ?? '', visible: why !== null && why.offsetParent !== null };
        }),
      );
    for (const b of await greyed()) {
      expect(b.disabled).toBe(true);
      expect(b.why).toMatch(/need a gait from a run or a shared link; the example walk is the page’s own/);
      expect(b.visible).toBe(true);
      expect(b.title).toBe(b.why);
    }
    await page.selectOption('#lang', 'ja');
    await page.waitForFunction(() => document.documentElement.lang === 'ja', undefined, { timeout: 10_000 });
    for (const b of await greyed()) expect(b.why).toMatch(/例の歩行/);
    await page.selectOption('#lang', 'en');
    // With a run's gait, Share gait is no longer greyed, and says no reason.
    await page.locator('#f-pop').fill('20');
    await page.locator('#f-gens').fill('1');
    await page.locator('#b-evolve').click();
    await waitForState(page, ['done'], 240_000);
    await page.waitForFunction(() => !(document.querySelector('#b-share-gait') as HTMLButtonElement).disabled, undefined, { timeout: 10_000 });
    const [gait, from] = await greyed();
    expect(gait!.why).toBe('');
    expect(gait!.title).toBe('');
    expect(from!.disabled).toBe(false);
    await expect(page.locator('#share-why').isHidden()).resolves.toBe(true);
    await page.close();
  });
});

describe('a shared link', () => {
  it('says it is loading the shared walk until the walk is there, never that a run’s best will walk', async () => {
    const page = await site.context.newPage();
    // Every text the view's line shows, from the page's first moment.
    await page.addInitScript(() => {
      const seen: string[] = [];
      (window as unknown as { __hudSeen: string[] }).__hudSeen = seen;
      new MutationObserver(() => {
        const text = document.querySelector('.view-hud')?.textContent ?? '';
        if (text && seen[seen.length - 1] !== text) seen.push(text);
      }).observe(document, { subtree: true, childList: true, characterData: true });
    });
    await page.goto(`${site.server.url}?lang=en#g=${EXAMPLE.code}`);
    await waitForShared(page, EXAMPLE.code);
    await waitForAsync(page, async () => (await (window as unknown as { __sanwalkTest: { viewPlayback(): Promise<Played | null> } }).__sanwalkTest.viewPlayback())?.hasGait === true, {
      timeout: 60_000,
    });
    await page.waitForFunction(() => /t = /.test(document.querySelector('.view-hud')?.textContent ?? ''), undefined, { timeout: 10_000 });
    const texts = await page.evaluate(() => (window as unknown as { __hudSeen: string[] }).__hudSeen);
    console.log(`the view's line said: ${texts.slice(0, 3).join(' | ')} …`);
    expect(texts[0]).toBe('Loading the shared walk…');
    expect(texts.some((x) => /first generation is evaluated/.test(x))).toBe(false);
    expect((await status(page)).state).toBe('ready');
    await page.close();
  });

  it('a damaged link’s view stops saying it is loading once the link is refused', async () => {
    const page = await site.context.newPage();
    await page.goto(`${site.server.url}?lang=en#g=${EXAMPLE.code.slice(0, 30)}`);
    await page.waitForFunction(() => (window as unknown as { __sanwalkShare?: { error: string } }).__sanwalkShare?.error, undefined, { timeout: 60_000 });
    await page.waitForFunction(() => document.querySelector('.view-hud')?.textContent === 'The best gait walks here once the first generation is evaluated.', undefined, { timeout: 10_000 });
    await expect(page.locator('#messages .message').first().textContent()).resolves.toMatch(/wrong length/);
    await page.close();
  });
});
