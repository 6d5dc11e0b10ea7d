// "How it works": the tour runs end to end by keyboard only, in English and Japanese, on the
// full page and in the lesson embed (`?embed=1&show=lesson`): focus goes into each step, the
// walker's sensors are ringed on it, the network's lights and targets are read live, the walk's
// fitness is its own, and selection, crossover and mutation show the run's own first
// generation: the child, its tournaments, its parents and its genes are the kernel's breeding of
// that run, as the same run in Node breeds it. Escape closes it and focus goes back. axe-core
// finds no serious or critical violation with the tour open.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openSite, watchProblems, type Site } from '../support/browser';
import { evolveInNode } from '../support/kernel-node';

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
/** A small run, so its first generation is bred in a moment. */
const RUN = { target: 0.5, population: 40, generations: 3, seed: 2 };
const RUN_QUERY = `step=${RUN.target}&pop=${RUN.population}&gens=${RUN.generations}&seed=${RUN.seed}&workers=2`;

interface Lesson {
  generation: number;
  child: number;
  contestA: { index: number; fitness: number }[];
  contestB: { index: number; fitness: number }[];
  a: { index: number };
  b: { index: number };
  fromA: number;
  fromB: number;
  mutatedReal: number;
  mutatedWeights: number;
  mutatedAnkle: number;
  genes: Record<string, number>;
}
interface Tour {
  open: boolean;
  step: number;
  steps: number;
  key: string;
  lesson: Lesson | null;
}

let site: Site;

beforeAll(async () => {
  site = await openSite({ width: 1440, height: 900 });
});

afterAll(async () => {
  await site?.close();
});

const tour = (page: Page): Promise<Tour> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __sanwalkTour: unknown }).__sanwalkTour)) as Tour);
const focusedId = (page: Page): Promise<string> => page.evaluate(() => document.activeElement?.id ?? '');
const liveText = (page: Page): Promise<string> => page.locator('#tour .tour-live').innerText();

/** Presses Tab until the focused element matches `selector` (at most `max` presses). */
async function tabTo(page: Page, selector: string, max = 80): Promise<void> {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`${selector} is not reached in ${max} Tab stops`);
}

async function seriousViolations(page: Page): Promise<string[]> {
  await page.evaluate(fs.readFileSync(AXE, 'utf8'));
  return page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<{ violations: { id: string; impact: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const result = await axe.run(document, { resultTypes: ['violations'] });
    return result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.impact} ${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

/** The same run's first breeding in Node: what the tour must show. */
async function nodeBreeding() {
  for await (const g of evolveInNode(1, RUN)) return { breeding: g.breeding!, metrics: g.metrics };
  throw new Error('the run bred nothing');
}

const WORDS = {
  en: {
    lit: /Lit now: \d+ of 20 nodes/,
    targets: /left hip -?\d+°, left knee -?\d+°/,
    ring: /touch sensor/,
    hip: /hip’s angle sensors/,
    knee: /knee’s angle sensor/,
    fitness: /step length [\d.]+ m against the target [\d.]+ m/,
    escapeTitle: 'The body and its sensors',
  },
  ja: {
    lit: /いま光っているノード: 20 個中 \d+ 個/,
    targets: /左股関節 -?\d+°、左膝 -?\d+°/,
    ring: /接地センサー/,
    hip: /股関節の角度センサー/,
    knee: /膝の角度センサー/,
    fitness: /歩幅 [\d.]+ m \(目標 [\d.]+ m\)/,
    escapeTitle: '体とセンサー',
  },
};

const CASES = [
  { name: 'the full page in English', lang: 'en', query: `lang=en&${RUN_QUERY}`, size: { width: 1440, height: 900 }, embed: false },
  { name: 'the full page in Japanese, on a phone', lang: 'ja', query: `lang=ja&${RUN_QUERY}`, size: { width: 390, height: 844 }, embed: false },
  { name: 'the lesson embed in English', lang: 'en', query: `embed=1&show=lesson&lang=en&${RUN_QUERY}`, size: { width: 640, height: 480 }, embed: true },
  { name: 'the lesson embed in Japanese', lang: 'ja', query: `embed=1&show=lesson&lang=ja&${RUN_QUERY}`, size: { width: 640, height: 480 }, embed: true },
] as const;

describe('How it works', () => {
  let expected: Awaited<ReturnType<typeof nodeBreeding>>;
  beforeAll(async () => {
    expected = await nodeBreeding();
  });

  for (const c of CASES) {
    it(`runs end to end by keyboard: ${c.name}`, async () => {
      const words = WORDS[c.lang];
      const page = await site.context.newPage();
      const problems = watchProblems(page);
      await page.setViewportSize(c.size);
      await page.goto(`${site.server.url}?${c.query}`);
      await page.waitForFunction(
        () => {
          const w = window as unknown as { __sanwalkShown?: { replay: unknown }; __sanwalkCourse?: { network: { frames: number } }; __sanwalk?: { state: string } };
          return w.__sanwalkShown?.replay && (w.__sanwalkCourse?.network.frames ?? 0) > 0 && w.__sanwalk?.state === 'ready';
        },
        undefined,
        { timeout: 90_000, polling: 100 },
      );
      if (c.embed) {
        // The lesson embed opens the tour by itself, its first step focused.
        await page.waitForFunction(() => (window as unknown as { __sanwalkTour: Tour }).__sanwalkTour.open, undefined, { timeout: 30_000 });
      } else {
        expect((await tour(page)).open).toBe(false);
        await expect(page.locator('#b-tour').isVisible()).resolves.toBe(true);
        await tabTo(page, '#b-tour');
        await page.keyboard.press('Enter');
        // The tour's code loads as the button is first reached: it opens once it is in.
        await page.waitForFunction(() => (window as unknown as { __sanwalkTour: Tour }).__sanwalkTour.open, undefined, { timeout: 30_000 });
      }
      const steps = (await tour(page)).steps;
      expect(steps).toBe(7);
      for (let i = 0; i < steps; i++) {
        const s = await tour(page);
        expect(s.step).toBe(i);
        expect(await focusedId(page)).toBe('tour-title');
        expect((await page.locator('#tour-title').innerText()).length).toBeGreaterThan(1);
        if (s.key === 'body') {
          // The ring goes round the touch sensor and the angle sensors in turn, on the walker
          // (the view's mark) as the step's line names it.
          for (const [mark, words_] of [
            ['0:foot', words.ring],
            ['0:hip', words.hip],
            ['0:knee', words.knee],
          ] as const) {
            await expect
              .poll(
                async () => {
                  const shown = await page.evaluate(() => (window as unknown as { __sanwalkView: { mark: string | null } }).__sanwalkView.mark);
                  return shown === mark && words_.test(await liveText(page));
                },
                { timeout: 15_000, interval: 100 },
              )
              .toBe(true);
          }
        }
        if (s.key === 'network') await expect.poll(() => liveText(page), { timeout: 10_000 }).toMatch(words.lit);
        if (s.key === 'actuators') await expect.poll(() => liveText(page), { timeout: 10_000 }).toMatch(words.targets);
        if (s.key === 'fitness') {
          const walk = await page.evaluate(() => (window as unknown as { __sanwalkShown: { trial: { stepLength: number; fitness: number } } }).__sanwalkShown.trial);
          expect(await liveText(page)).toMatch(words.fitness);
          expect(await liveText(page)).toContain(walk.stepLength.toFixed(2));
        }
        if (s.key === 'selection') {
          // No generation yet: the tour runs one with the page's settings, by keyboard, and pauses.
          expect(s.lesson).toBeNull();
          await tabTo(page, '#tour .tour-run', 5);
          await page.keyboard.press('Enter');
          await page.waitForFunction(() => (window as unknown as { __sanwalkTour: Tour }).__sanwalkTour.lesson !== null, undefined, { timeout: 60_000 });
          await page.waitForFunction(() => (window as unknown as { __sanwalk: { state: string } }).__sanwalk.state === 'paused', undefined, { timeout: 60_000 });
          const l = (await tour(page)).lesson!;
          const b = expected.breeding;
          // The child and all it says are the kernel's breeding of this run.
          expect(l.generation).toBe(b.parentsGeneration);
          expect(b.origin[l.child]).toBe(1);
          expect([l.a.index, l.b.index]).toEqual([b.parents[2 * l.child], b.parents[2 * l.child + 1]]);
          expect([...l.contestA, ...l.contestB].map((e) => e.index)).toEqual(Array.from(b.contests.subarray(2 * l.child * b.tournament, (2 * l.child + 2) * b.tournament)));
          expect(Object.values(l.genes)).toEqual(Array.from(b.genes.subarray(l.child * b.geneCount, (l.child + 1) * b.geneCount)));
          // Each winner is the fittest of its tournament.
          for (const [contest, winner] of [
            [l.contestA, l.a],
            [l.contestB, l.b],
          ] as const)
            expect(Math.max(...contest.map((e) => e.fitness))).toBe(contest.find((e) => e.index === winner.index)!.fitness);
          const text = await liveText(page);
          expect(text).toContain(`#${l.a.index + 1}`);
          expect(text).toContain(`#${l.b.index + 1}`);
          // The population view shows the parents' generation (from 1), with the marks on it.
          await expect.poll(() => page.evaluate(() => (window as unknown as { __sanwalkCourse: { population: { generation: number } } }).__sanwalkCourse.population.generation)).toBe(l.generation + 1);
          await tabTo(page, '#tour-title', 5);
        }
        if (s.key === 'crossover') {
          const l = s.lesson!;
          expect(l.fromA + l.fromB).toBe(Object.keys(l.genes).length);
          expect(await page.locator('#tour .tour-genes rect[data-from="b"]').count()).toBe(l.fromB);
          expect(await liveText(page)).toContain(String(l.fromA));
        }
        if (s.key === 'mutation') {
          const l = s.lesson!;
          const mutated = Object.values(l.genes).filter((g) => (g & 2) !== 0).length;
          expect(mutated).toBeGreaterThan(0);
          expect(l.mutatedReal + l.mutatedWeights + l.mutatedAnkle).toBe(mutated);
          expect(await page.locator('#tour .tour-genes rect[data-mutated]').count()).toBe(mutated);
          expect(await seriousViolations(page)).toEqual([]);
          break;
        }
        await tabTo(page, '#tour .tour-next', 6);
        await page.keyboard.press('Enter');
      }
      // Back goes one step back, focus in the step again.
      await tabTo(page, '#tour .tour-back', 6);
      await page.keyboard.press('Enter');
      expect((await tour(page)).key).toBe('crossover');
      expect(await focusedId(page)).toBe('tour-title');
      // Escape closes it, and focus goes back where the tour was opened from.
      await page.keyboard.press('Escape');
      expect((await tour(page)).open).toBe(false);
      await expect(page.locator('#tour').isHidden()).resolves.toBe(true);
      expect(await focusedId(page)).toBe('b-tour');
      // Opened again from there, it starts at its first step.
      await page.keyboard.press('Enter');
      expect(await page.locator('#tour-title').innerText()).toBe(words.escapeTitle);
      expect(problems).toEqual({ console: [], pageErrors: [], failedRequests: [] });
      await page.close();
    });
  }
});
