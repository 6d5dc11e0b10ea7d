#!/usr/bin/env node
// What the first screen loads (its size target: under 300 KB gzip): the app opened in
// headless Chromium until it is ready to evolve and its 3D view shows the walk (the page's kernel
// then is the replay kernel; the pool and the whole kernel start when a run is reached for), every file it
// fetched from the build counted at gzip -9 (JavaScript, CSS, WASM, HTML, fonts), and how many
// copies of three.js each thread loads (a thread's files followed from its entry through their
// static imports; three.js is one file that holds its core). `npm run bench` reports the same;
// alone (`node scripts/first-screen.mjs`, after `vite build`) this is the size part of it.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';
import { chromiumPath } from './browsers.mjs';
import { serveStatic } from './static-server.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const gz = (buf) => zlib.gzipSync(buf, { level: 9 }).length;

/** A built file that holds three.js's core (its renderer and scene graph). */
const holdsThree = (text) => text.includes('WebGLRenderer') && text.includes('Object3D');

/** The built files `file` (relative to dist) loads by static import, itself first. */
function closure(dist, file, seen = new Set()) {
  if (seen.has(file) || !file.endsWith('.js')) return seen;
  seen.add(file);
  const text = fs.readFileSync(path.join(dist, file), 'utf8');
  for (const m of text.matchAll(/(?:^|[;\s}])(?:import|export)\s*(?:[\w*{}\s,$]*from\s*)?["'](\.{1,2}\/[^"']+\.js)["']/g)) {
    closure(dist, path.posix.normalize(path.posix.join(path.posix.dirname(file), m[1])), seen);
  }
  return seen;
}

/** Opens the app at `url` (serving `dist`) in `context` and measures what its first screen loaded. */
export async function measureFirstScreen(context, url, dist) {
  const page = await context.newPage();
  const fetched = new Set();
  const prefix = new URL(url).pathname;
  page.on('request', (r) => {
    const p = new URL(r.url()).pathname;
    if (p.startsWith(prefix)) fetched.add(p.slice(prefix.length) || 'index.html');
  });
  const workers = [];
  page.on('worker', (w) => workers.push(w.url()));
  await page.goto(`${url}?lang=en`);
  await page.waitForFunction(
    () => {
      const w = window;
      return w.__sanwalk?.state === 'ready' && w.__sanwalkShown?.view !== 'starting';
    },
    null,
    { timeout: 120_000 },
  );
  // Whatever the first screen starts when idle (the service instance) has a second to ask.
  await page.waitForTimeout(1000);
  await page.close();
  const files = [...fetched]
    .filter((f) => fs.existsSync(path.join(dist, f)) && fs.statSync(path.join(dist, f)).isFile())
    .map((f) => ({ file: f, gzip: gz(fs.readFileSync(path.join(dist, f))), kind: path.extname(f).slice(1) || 'html' }))
    .sort((a, b) => b.gzip - a.gzip);
  const byKind = {};
  for (const f of files) byKind[f.kind] = (byKind[f.kind] ?? 0) + f.gzip;
  const main = [...fetched].find((f) => /^assets\/main-.*\.js$/.test(f));
  const entries = [
    ...(main ? [{ thread: 'page (main thread)', entry: main }] : []),
    ...workers.map((w) => ({ thread: `worker ${new URL(w).pathname.slice(prefix.length)}`, entry: new URL(w).pathname.slice(prefix.length) })),
  ];
  // Workers started from one module (the pool's and the service's kernel workers) count once,
  // with how many threads run it.
  const threads = [];
  for (const { thread, entry } of entries) {
    const same = threads.find((t) => t.entry === entry);
    if (same) {
      same.count++;
      continue;
    }
    const loaded = [...closure(dist, entry)];
    threads.push({ thread, entry, count: 1, three_copies: loaded.filter((f) => holdsThree(fs.readFileSync(path.join(dist, f), 'utf8'))).length });
  }
  return { total_gzip_bytes: files.reduce((a, f) => a + f.gzip, 0), by_kind_gzip_bytes: byKind, files, threads };
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const dist = path.join(root, 'dist');
  if (!fs.existsSync(path.join(dist, 'index.html'))) {
    console.error('no dist/: run `npx vite build` first');
    process.exit(2);
  }
  const server = await serveStatic(dist, { prefix: '/sub/dir/' });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-size-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: await chromiumPath(),
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const r = await measureFirstScreen(context, server.url, dist);
    const kib = (x) => `${(x / 1024).toFixed(1)} KiB`;
    for (const f of r.files) console.log(`${kib(f.gzip).padStart(10)}  ${f.file}`);
    console.log(
      `first screen: ${kib(r.total_gzip_bytes)} gzip (${Object.entries(r.by_kind_gzip_bytes)
        .map(([k, v]) => `${k} ${kib(v)}`)
        .join(', ')}); target under 300 KB`,
    );
    for (const t of r.threads) console.log(`three.js copies: ${t.three_copies} in the ${t.thread}${t.count > 1 ? ` (${t.count} threads)` : ''}`);
    if (process.argv.includes('--json')) console.log(JSON.stringify(r));
  } finally {
    await context.close();
    await server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}
