// The layers of web/ point one way (docs/web.md, "Layers"): lib at the bottom, engine on it, the
// views on engine, the other capabilities on the views, and app, the top, wiring them. This scan
// reads every import in web/ (static, dynamic, and the `new URL('./x.ts', import.meta.url)` a
// worker is started from) and fails on any that points up or sideways. madge (in `npm test`)
// finds cycles between files; this finds a wrong direction between folders, which may be no
// cycle yet.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT } from '../support/kernel-node';

/** What each part of web/ may import from web/, besides itself. `main.ts` is the page's entry,
 *  `bench` the bench page's. The table is docs/web.md's drawing; a new folder must be added to
 *  both. */
const CAPABILITY = ['walker', 'chart', 'evolve', 'lib'];
const ALLOWED: Record<string, readonly string[]> = {
  lib: [],
  evolve: ['lib', 'export/worker'],
  walker: ['evolve', 'lib', 'network'],
  chart: ['evolve', 'lib'],
  network: CAPABILITY,
  population: CAPABILITY,
  gallery: CAPABILITY,
  paper: CAPABILITY,
  share: CAPABILITY,
  export: CAPABILITY,
  store: CAPABILITY,
  app: ['walker', 'chart', 'network', 'population', 'gallery', 'paper', 'share', 'export', 'store', 'evolve', 'lib'],
  bench: ['evolve', 'lib'],
  'main.ts': ['app', 'lib'],
};
/** The only parts that may reach the built kernel (wasm/pkg) directly. */
const KERNEL_IMPORTERS = ['evolve', 'bench'];

/** The part of web/ a path (relative to web/) is in: its top folder, or the file at the top. */
function partOf(rel: string): string {
  return rel.split('/')[0]!;
}

const IMPORT = /\b(?:from\s*|import\s*\(?\s*|new\s+URL\(\s*)['"](\.{1,2}\/[^'"]+)['"]/g;

/** The relative imports of a source text (comments dropped, so prose may name any folder). */
function importsOf(text: string): string[] {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
  return [...code.matchAll(IMPORT)].map((m) => m[1]!.split('?')[0]!);
}

/** Every import that breaks the table, as "file -> import (why)"; `files` maps a path relative
 *  to web/ to its text. */
function violations(files: Record<string, string>): string[] {
  const found: string[] = [];
  for (const [file, text] of Object.entries(files)) {
    const from = partOf(file);
    const allowed = ALLOWED[from];
    if (!allowed) {
      found.push(`${file}: web/${from} is in no layer (add it to ALLOWED and docs/web.md)`);
      continue;
    }
    for (const spec of importsOf(text)) {
      const target = path.posix.normalize(path.posix.join(path.posix.dirname(file), spec));
      if (target.startsWith('../')) {
        if (target.startsWith('../wasm/pkg/') && KERNEL_IMPORTERS.includes(from)) continue;
        found.push(`${file} -> ${spec} (outside web/: only ${KERNEL_IMPORTERS.join(' and ')} import the kernel)`);
        continue;
      }
      const to = partOf(target);
      if (to !== from && !allowed.some((a) => a === to || target.startsWith(`${a}/`))) found.push(`${file} -> ${spec} (${from} may import ${allowed.join(', ') || 'nothing in web/'})`);
    }
  }
  return found;
}

function sources(dir: string, out: Record<string, string> = {}): Record<string, string> {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) sources(p, out);
    else if (/\.ts$/.test(e.name)) out[path.relative(path.join(ROOT, 'web'), p).split(path.sep).join('/')] = fs.readFileSync(p, 'utf8');
  }
  return out;
}

describe('layers of web/', () => {
  it('point one way: no import goes up or sideways', () => {
    const files = sources(path.join(ROOT, 'web'));
    // The scan sees the page: every part, and the imports that are there.
    expect(Object.keys(files).length).toBeGreaterThan(40);
    expect(new Set(Object.keys(files).map(partOf))).toEqual(new Set(Object.keys(ALLOWED)));
    expect(importsOf(files['app/app.ts']!)).toContain('../evolve/page/run-controller');
    expect(violations(files)).toEqual([]);
  });

  it('catch an import that points the wrong way', () => {
    expect(
      violations({
        'lib/dom.ts': "import { t } from './i18n';\nimport { service } from '../evolve/page/service';",
        'evolve/worker/facade.ts': "const { exportGlb } = await import('../../export/worker/gltf');\nimport { menu } from '../../export/page/menu';",
        'share/share.ts': "import { galleryForDone } from '../gallery/page/gallery-panel';\n// from '../app/app' in a comment is prose",
        'gallery/page/x.ts': "import { startApp } from '../../app/app';",
        'walker/page/lineup-view.ts': "new Worker(new URL('../../app/worker.ts', import.meta.url));",
        'chart/shared/draw.ts': "import init from '../../../wasm/pkg/sanwalk_wasm.js';",
        'evolve/worker/worker.ts': "import wasmUrl from '../../../wasm/pkg/sanwalk_wasm_bg.wasm?url';",
        'ui/app.ts': '',
      }),
    ).toEqual([
      'lib/dom.ts -> ../evolve/page/service (lib may import nothing in web/)',
      'evolve/worker/facade.ts -> ../../export/page/menu (evolve may import lib, export/worker)',
      'share/share.ts -> ../gallery/page/gallery-panel (share may import walker, chart, evolve, lib)',
      'gallery/page/x.ts -> ../../app/app (gallery may import walker, chart, evolve, lib)',
      'walker/page/lineup-view.ts -> ../../app/worker.ts (walker may import evolve, lib, network)',
      'chart/shared/draw.ts -> ../../../wasm/pkg/sanwalk_wasm.js (outside web/: only evolve and bench import the kernel)',
      'ui/app.ts: web/ui is in no layer (add it to ALLOWED and docs/web.md)',
    ]);
  });
});
