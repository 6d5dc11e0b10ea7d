#!/usr/bin/env node
// The web app manifest's PNG icons (public/icon-192.png, icon-512.png, and a maskable 512 with the
// mark inside the safe circle), drawn from public/favicon.svg by headless Chromium. The PNGs are
// committed, so a build needs neither this script nor a network; run it again after the SVG
// changes: `node scripts/icons.mjs`.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumPath } from './browsers.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const svg = fs.readFileSync(path.join(root, 'public', 'favicon.svg'), 'utf8');
const dataUrl = `data:image/svg+xml;base64,${Buffer.from(svg).toString('base64')}`;

const browser = await chromium.launch({ executablePath: await chromiumPath(), headless: true, args: ['--no-sandbox', '--disable-gpu'] });
try {
  const page = await browser.newPage();
  for (const { file, size, maskable } of [
    { file: 'icon-192.png', size: 192, maskable: false },
    { file: 'icon-512.png', size: 512, maskable: false },
    { file: 'icon-maskable-512.png', size: 512, maskable: true },
  ]) {
    // A maskable icon is cropped to a circle of 80% of its width: the mark shrinks onto the
    // favicon's own background colour.
    const inner = maskable ? Math.round(size * 0.7) : size;
    const pad = (size - inner) / 2;
    const png = await page.evaluate(
      async ({ url, size, inner, pad, maskable }) => {
        const image = new Image();
        image.src = url;
        await image.decode();
        const canvas = document.createElement('canvas');
        canvas.width = size;
        canvas.height = size;
        const ctx = canvas.getContext('2d');
        if (maskable) {
          ctx.fillStyle = '#1c2533';
          ctx.fillRect(0, 0, size, size);
        }
        ctx.drawImage(image, pad, pad, inner, inner);
        return canvas.toDataURL('image/png');
      },
      { url: dataUrl, size, inner, pad, maskable },
    );
    fs.writeFileSync(path.join(root, 'public', file), Buffer.from(png.split(',')[1], 'base64'));
    console.log(`public/${file} ${size}x${size}`);
  }
} finally {
  await browser.close();
}
