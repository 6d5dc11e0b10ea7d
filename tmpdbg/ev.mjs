import { chromium } from 'playwright-core';
import { serveStatic } from '/work/wt-class/scripts/static-server.mjs';
const server = await serveStatic('/work/wt-class/dist', { prefix: '/sub/dir/' });
const b = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
const page = await b.newPage({ viewport: { width: 640, height: 480 } });
await page.goto(server.url + '?embed=1&lang=en');
await page.waitForFunction(() => window.__sanwalk?.state === 'ready', null, { timeout: 60000 });
console.log(await page.evaluate(() => { const e = document.querySelector('#b-evolve'); const out = []; for (let x = e; x; x = x.parentElement) { const s = getComputedStyle(x); out.push(`${x.tagName}.${x.className} ${s.display} ${JSON.stringify(x.getBoundingClientRect())}`); } return out.join('\n'); }));
await b.close(); await server.close();
