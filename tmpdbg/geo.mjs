import { chromium } from 'playwright-core';
import { serveStatic } from '/work/wt-class/scripts/static-server.mjs';
const server = await serveStatic('/work/wt-class/dist', { prefix: '/sub/dir/' });
const b = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
for (const [w, h] of JSON.parse(process.env.SIZES ?? '[[390,844],[1440,900]]')) {
  const page = await b.newPage({ viewport: { width: w, height: h } });
  await page.goto(server.url + '?lang=en' + (process.env.Q ?? ''));
  await page.waitForFunction(() => window.__sanwalk?.state === 'ready' && (window.__sanwalkShown?.code ?? '') !== '', null, { timeout: 60000 });
  await page.waitForTimeout(500);
  const r = await page.evaluate((KIDS) => {
    const box = (s) => { const e = document.querySelector(s); if (!e) return null; const r = e.getBoundingClientRect(); return [Math.round(r.top + scrollY), Math.round(r.bottom + scrollY), Math.round(r.left), Math.round(r.right)]; };
    if (KIDS) return [...document.querySelector(KIDS).children].map((c) => [c.tagName + '.' + c.className + '#' + c.id, Math.round(c.getBoundingClientRect().top + scrollY), Math.round(c.getBoundingClientRect().height)]);
    return Object.fromEntries(['.view-card', '#view canvas', '#metrics', '.measures-box', '.network-wrap', '.panel', '#settings', '#b-evolve', '.progress', '.chart-card', '#cycle', '#messages'].map((s) => [s, box(s)]));
  }, process.env.KIDS ?? '');
  console.log(w, h, JSON.stringify(r));
}
await b.close(); await server.close();
