// Builds the static site: relative base so dist/ works under any sub-path, ES-module workers.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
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
  },
  server: {
    fs: { allow: ['.'] },
  },
});
