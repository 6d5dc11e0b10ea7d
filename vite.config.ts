// Builds the static site: relative base so dist/ works under any sub-path, ES-module workers.
import fs from 'node:fs';
import path from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { exampleWalk } from './scripts/example-walk.mjs';
import { withoutNames } from './scripts/wasm-names.mjs';

/** `virtual:sanwalk-example`: the walk the page opens on with no genome in its URL, chosen from
 *  the committed paper run when the site is built (scripts/example-walk.mjs). */
function exampleWalkModule(): Plugin {
  const id = 'virtual:sanwalk-example';
  return {
    name: 'sanwalk-example-walk',
    resolveId: (source) => (source === id ? `\0${id}` : null),
    load(source) {
      if (source !== `\0${id}`) return null;
      const { file, example } = exampleWalk(process.cwd());
      this.addWatchFile(file);
      return `export default ${JSON.stringify(example)};`;
    },
  };
}

/** The built kernel without its debugger names (scripts/wasm-names.mjs): the first screen's
 *  bytes, not its code. */
function kernelWithoutNames(): Plugin {
  let outDir = 'dist';
  return {
    name: 'sanwalk-kernel-without-names',
    apply: 'build',
    configResolved(config) {
      outDir = path.resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      const assets = path.join(outDir, 'assets');
      if (!fs.existsSync(assets)) return;
      for (const f of fs.readdirSync(assets)) if (f.endsWith('.wasm')) fs.writeFileSync(path.join(assets, f), withoutNames(fs.readFileSync(path.join(assets, f))));
    },
  };
}

/** Offline after a first visit, and installable: Workbox's service worker (`sw.js`) precaches the
 *  built site (the page, its scripts and styles, the kernel's wasm, the workers, the icons and the
 *  Japanese words) and answers every navigation with the precached page, so a reload with no
 *  network shows the app and runs it. The page registers it after load (web/lib/offline.ts), so
 *  the first screen loads nothing more; a new deployment's worker waits until the person takes
 *  it ("a new version: reload"). Everything is relative to the worker's own folder, so the site
 *  works offline under any sub-path. */
function offline(): Plugin[] {
  // The page adds the manifest's link itself when it registers the worker (web/lib/offline.ts):
  // the first screen does not fetch it.
  const noManifestLink: Plugin = {
    name: 'sanwalk-manifest-link-later',
    apply: 'build',
    enforce: 'post',
    transformIndexHtml: { order: 'post', handler: (html) => html.replace(/<link rel="manifest"[^>]*>/, '') },
  };
  return [
    ...VitePWA({
      strategies: 'generateSW',
      registerType: 'prompt',
      // web/lib/offline.ts registers it (after load, with the update offer in the page's words).
      injectRegister: false,
      filename: 'sw.js',
      manifestFilename: 'manifest.webmanifest',
      // The icons are in public/ and so in the precache's glob already.
      includeManifestIcons: false,
      manifest: {
        id: './',
        name: 'sanwalk — evolving human walking',
        short_name: 'sanwalk',
        description: 'Human walking gaits evolved by a genetic algorithm, in your browser.',
        lang: 'en',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#f4f6fa',
        theme_color: '#1c2533',
        icons: [
          { src: 'icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: 'icon-512.png', sizes: '512x512', type: 'image/png' },
          { src: 'icon-maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
          { src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml' },
        ],
      },
      workbox: {
        globPatterns: ['**/*.{html,js,css,wasm,svg,png,woff,woff2,ttf,webmanifest}'],
        // The benchmark page is a tool, not the app: not cached for offline use.
        globIgnores: ['bench.html', 'assets/bench-*'],
        // The kernel's wasm and three.js are well over Workbox's 2 MiB default for one file.
        maximumFileSizeToCacheInBytes: 16 * 1024 * 1024,
        // A link's query (?embed=1, ?step=0.3, ?show=network) is the same page.
        ignoreURLParametersMatching: [/.*/],
        navigateFallback: 'index.html',
        navigateFallbackDenylist: [/bench\.html$/],
        cleanupOutdatedCaches: true,
        clientsClaim: true,
      },
    }),
    noManifestLink,
  ];
}

export default defineConfig({
  base: './',
  plugins: [exampleWalkModule(), kernelWithoutNames(), ...offline()],
  publicDir: 'public',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // The wasm kernel must stay a separate file fetched by the worker, never inlined as base64.
    assetsInlineLimit: 0,
    // three.js alone is ~500 kB minified; one page, one chunk is fine for a static site.
    chunkSizeWarningLimit: 900,
    // The app, and the benchmark page `npm run bench` drives (anyone can open it too).
    rollupOptions: {
      input: { main: 'index.html', bench: 'bench.html' },
    },
  },
  worker: {
    format: 'es',
    plugins: () => [exampleWalkModule()],
  },
  server: {
    fs: { allow: ['.'] },
  },
});
