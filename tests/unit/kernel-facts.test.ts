// Kernel facts come from the kernel: the paper's step lengths, the evaluation, replay and
// stability seconds, the body's lengths, the trace columns, Rust's number formatting and the
// metrics JSON exist once, in Rust, and reach the page through the bindings (kernelFacts(),
// trajectoryCsv, metricsJson). This scan fails if a TypeScript copy of one appears in web/.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT, loadKernel } from '../support/kernel-node';

function sources(dir: string): { file: string; text: string }[] {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return /\.(ts|js|mjs|html)$/.test(e.name) ? [{ file: path.relative(ROOT, p), text: fs.readFileSync(p, 'utf8') }] : [];
  });
}

/** Each copy this scan looks for: what it is, and a pattern that matches it in code. */
const COPIES: { what: string; pattern: RegExp; allowedIn?: string[] }[] = [
  { what: 'the paper step lengths', pattern: /0\.3\d*\s*,\s*0\.4\d*\s*,\s*0\.5/ },
  { what: 'a seconds constant (10 s evaluation, 20 s replay, 120 s stability)', pattern: /\b(EVALUATION|REPLAY|STABLE|VIEW|CYCLE|LINEUP)_SECONDS\s*=/ },
  { what: 'the body lengths (0.43 m thigh and shin)', pattern: /\b0\.43\b/ },
  { what: 'the BVH hip half width', pattern: /HIP_HALF_WIDTH\s*=/ },
  { what: "Rust's {:.6} formatting", pattern: /fixed6|half to even/i },
  { what: 'the trace column list', pattern: /'hip_x'/, allowedIn: ['web/lib/kernel-facts.ts'] },
  { what: "the CLI's metrics JSON (walked / excluded_reason)", pattern: /excluded_reason/ },
  { what: 'a trace column count', pattern: /TRACE_COLUMNS\s*=\s*\d/ },
];

describe('kernel facts', () => {
  it('have no TypeScript copy in web/', () => {
    const found: string[] = [];
    for (const { file, text } of sources(path.join(ROOT, 'web'))) {
      // Comments may name the facts; code may not restate them.
      const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
      for (const c of COPIES) {
        if (c.allowedIn?.includes(file)) continue;
        if (c.pattern.test(code)) found.push(`${file}: ${c.what} (${c.pattern})`);
      }
    }
    expect(found).toEqual([]);
  });

  it('are what the bindings say', () => {
    const k = loadKernel();
    const f = k.kernelFacts();
    expect(f.paperSteps).toEqual([0.3, 0.4, 0.5, 0.6, 0.7]);
    expect([f.evaluationSeconds, f.replaySeconds, f.stableSeconds]).toEqual([10, 20, 120]);
    // 240 physics steps a simulated second (the docs/model.md rate); the time left counts in them.
    expect(f.rateHz).toBe(240);
    expect(f.layout.columns).toBe(k.traceColumns());
    expect(f.exclusionReasons[0]).toBe('none');
    expect(f.exclusionReasons.slice(1)).toEqual([1, 2, 3, 4].map((c) => k.excludedReasonName(c)));
  });
});
