// The rooms of web/ point one way and keep their threads apart (docs/web.md, "Rooms"). lib at
// the bottom (page-wide pieces: the kernel's facts, i18n, errors, the canvas views' start), the
// run (evolve) on it, the walker view and the charts on the run, the other capabilities on them,
// and app, the top, wiring them. Within a room, code in `worker/` runs in a worker, code in
// `shared/` on either thread, and the rest on the page; a room with no `worker/` or `shared/`
// runs on the page. This scan reads every import in web/ (static, dynamic, and the
// `new URL('./x.ts', import.meta.url)` a worker is started from) and fails on any that points up
// or sideways, and on worker or shared code that imports page code. madge (in `npm test`) finds
// cycles between files; this finds a wrong direction between rooms, which may be no cycle yet.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT } from '../support/kernel-node';

/** What each room of web/ may import from web/, besides itself. `main.ts` is the page's entry,
 *  `bench` the bench page's. An entry `room/worker` allows only that room's worker code: the
 *  kernel worker hosts the export's .glb writer. The table is docs/web.md's drawing; a new room
 *  must be added to both. */
const VIEWS = ['walker', 'chart', 'evolve', 'lib'];
const ALLOWED: Record<string, readonly string[]> = {
  lib: [],
  evolve: ['lib', 'export/worker'],
  walker: ['evolve', 'lib'],
  chart: ['evolve', 'lib'],
  network: VIEWS,
  population: VIEWS,
  gallery: VIEWS,
  paper: VIEWS,
  share: VIEWS,
  export: VIEWS,
  store: VIEWS,
  tour: VIEWS,
  app: ['walker', 'chart', 'network', 'population', 'gallery', 'paper', 'share', 'export', 'store', 'tour', 'evolve', 'lib'],
  bench: ['evolve', 'lib'],
  'main.ts': ['app', 'lib'],
};
/** The only rooms that may reach the built kernel (wasm/pkg, and the replay kernel's wasm in
 *  wasm/pkg-replay) directly. */
const KERNEL_IMPORTERS = ['evolve', 'bench'];
/** The bench page also runs a kernel on its own thread (one worker's throughput, measured beside
 *  the pool's): its page code may use the kernel worker's code. */
const KERNEL_ON_PAGE = ['bench'];

/** The room a path (relative to web/) is in: its top folder, or the file at the top. */
function roomOf(rel: string): string {
  return rel.split('/')[0]!;
}

/** The thread a path runs on: 'worker' or 'shared' by its folder, 'any' in lib (page-wide, no
 *  thread of its own), else 'page'. */
function threadOf(rel: string): 'page' | 'worker' | 'shared' | 'any' {
  const parts = rel.split('/');
  if (parts[0] === 'lib') return 'any';
  if (parts.includes('worker')) return 'worker';
  if (parts.includes('shared')) return 'shared';
  return 'page';
}

interface Import {
  spec: string;
  /** `import type` / `export type`: erased, so it runs on no thread. */
  typeOnly: boolean;
  /** `new URL('./x.ts', import.meta.url)`: a worker started from here, not code run here. */
  workerStart: boolean;
}

const IMPORT = /\b(?:(import|export)\s+(type\s+)?[^'";]*?from\s*|import\s*\(?\s*|(new\s+URL)\(\s*)['"](\.{1,2}\/[^'"]+)['"]/g;

/** The relative imports of a source text (comments dropped, so prose may name any folder). */
function importsOf(text: string): Import[] {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
  return [...code.matchAll(IMPORT)].map((m) => ({ spec: m[4]!.split('?')[0]!, typeOnly: m[2] !== undefined, workerStart: m[3] !== undefined }));
}

/** Every import that breaks the table or the threads, as "file -> import (why)"; `files` maps a
 *  path relative to web/ to its text. */
function violations(files: Record<string, string>): string[] {
  const found: string[] = [];
  for (const [file, text] of Object.entries(files)) {
    const from = roomOf(file);
    const allowed = ALLOWED[from];
    if (!allowed) {
      found.push(`${file}: web/${from} is in no room (add it to ALLOWED and docs/web.md)`);
      continue;
    }
    for (const { spec, typeOnly, workerStart } of importsOf(text)) {
      const target = path.posix.normalize(path.posix.join(path.posix.dirname(file), spec));
      if (target.startsWith('../')) {
        if ((target.startsWith('../wasm/pkg/') || target.startsWith('../wasm/pkg-replay/')) && KERNEL_IMPORTERS.includes(from)) continue;
        found.push(`${file} -> ${spec} (outside web/: only ${KERNEL_IMPORTERS.join(' and ')} import the kernel)`);
        continue;
      }
      const to = roomOf(target);
      if (to !== from && !allowed.some((a) => a === to || target.startsWith(`${a}/`))) {
        found.push(`${file} -> ${spec} (${from} may import ${allowed.join(', ') || 'nothing in web/'})`);
        continue;
      }
      const [here, there] = [threadOf(file), threadOf(target)];
      if (typeOnly || (here === 'any' && there === 'any')) continue;
      if ((here === 'worker' || here === 'shared' || here === 'any') && there === 'page') found.push(`${file} -> ${spec} (${here} code imports no page code)`);
      else if (here === 'page' && there === 'worker' && !workerStart && !KERNEL_ON_PAGE.includes(from)) found.push(`${file} -> ${spec} (page code only starts a worker or imports its types)`);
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

describe('rooms of web/', () => {
  it('point one way and keep their threads apart: no import goes up, sideways, or from a worker to the page', () => {
    const files = sources(path.join(ROOT, 'web'));
    // The scan sees the page: every room, every thread, and the imports that are there.
    expect(Object.keys(files).length).toBeGreaterThan(40);
    expect(new Set(Object.keys(files).map(roomOf))).toEqual(new Set(Object.keys(ALLOWED)));
    expect(new Set(Object.keys(files).map(threadOf))).toEqual(new Set(['page', 'worker', 'shared', 'any']));
    expect(importsOf(files['app/app.ts']!).map((i) => i.spec)).toContain('../evolve/page/run-controller');
    expect(importsOf(files['walker/page/walker-view.ts']!)).toContainEqual({ spec: '../worker/render-worker.ts', typeOnly: false, workerStart: true });
    expect(violations(files)).toEqual([]);
  });

  it('catch an import that points the wrong way or crosses threads', () => {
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
        'walker/shared/scene.ts': "import type { Playback } from '../page/view-bar';\nimport { mountViewBar } from '../page/view-bar';",
        'population/worker/w.ts': "import { service } from '../../evolve/page/service';\nimport type { Settings } from '../../evolve/shared/settings';",
        'chart/page/fitness-chart.ts':
          "import type { ChartWorkerApi } from '../worker/chart-worker';\nimport { api } from '../worker/chart-worker';\nnew Worker(new URL('../worker/chart-worker.ts', import.meta.url));",
      }),
    ).toEqual([
      'lib/dom.ts -> ../evolve/page/service (lib may import nothing in web/)',
      'evolve/worker/facade.ts -> ../../export/page/menu (evolve may import lib, export/worker)',
      'share/share.ts -> ../gallery/page/gallery-panel (share may import walker, chart, evolve, lib)',
      'gallery/page/x.ts -> ../../app/app (gallery may import walker, chart, evolve, lib)',
      'walker/page/lineup-view.ts -> ../../app/worker.ts (walker may import evolve, lib)',
      'chart/shared/draw.ts -> ../../../wasm/pkg/sanwalk_wasm.js (outside web/: only evolve and bench import the kernel)',
      'ui/app.ts: web/ui is in no room (add it to ALLOWED and docs/web.md)',
      'walker/shared/scene.ts -> ../page/view-bar (shared code imports no page code)',
      'population/worker/w.ts -> ../../evolve/page/service (worker code imports no page code)',
      'chart/page/fitness-chart.ts -> ../worker/chart-worker (page code only starts a worker or imports its types)',
    ]);
  });
});
