// The replay kernel (wasm/pkg-replay: the bindings built without `evolve`, the first screen's
// kernel) against the whole kernel (wasm/pkg): the one glue drives both, and every call the
// replay kernel answers gives the same bytes as the whole kernel's, so a walk looks the same
// whichever kernel showed it. A walk on the body with feet is the whole kernel's alone.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { REPLAY_CALLS } from '../../web/evolve/shared/replay-kernel';
import { ROOT, WASM } from '../support/kernel-node';

const REPLAY_WASM = path.join(ROOT, 'wasm', 'pkg-replay', 'sanwalk_wasm_bg.wasm');

/** A wasm module's imports and exports, by name. */
function names(file: string): { imports: Set<string>; exports: Set<string> } {
  const module = new WebAssembly.Module(fs.readFileSync(file));
  return {
    imports: new Set(WebAssembly.Module.imports(module).map((i) => `${i.module}.${i.name}`)),
    exports: new Set(WebAssembly.Module.exports(module).map((e) => e.name)),
  };
}

/** Codes of committed walks: the paper's body's picked walks and the body with feet's. */
function codes(prefix: string): string[] {
  const dir = path.join(ROOT, 'docs', 'runs');
  return fs
    .readdirSync(dir)
    .filter((f) => f.startsWith(prefix) && f.endsWith('.json'))
    .flatMap((f) => (JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8')) as { code: string }[]).map((r) => r.code))
    .slice(0, 6);
}

type Kernel = typeof import('../../web/evolve/worker/kernel');

/** A fresh instance of the kernel's TypeScript side over `wasm` (each its own module graph). */
async function kernelOver(wasm: string): Promise<Kernel> {
  vi.resetModules();
  const k: Kernel = await import('../../web/evolve/worker/kernel');
  k.initKernelSync(fs.readFileSync(wasm));
  return k;
}

/** What the first screen and a link ask of a walk, from one kernel. */
function seen(k: Kernel, code: string): unknown[] {
  const g = k.decodeCode(code);
  const facts = k.kernelFacts();
  return [
    k.encodeCode(g),
    Array.from(k.trajectory(g, 20, 60)),
    Array.from(k.replay(g, 0.5, facts.replaySeconds)),
    Array.from(k.replay(g, 0.5, facts.evaluationSeconds)),
    Array.from(k.steps(g, 0.5, facts.replaySeconds)),
    Array.from(k.gaitCycle(g, 0.5, facts.replaySeconds)),
    Array.from(k.networkTrace(g, 20, 60)),
    Array.from(k.networkWeights(g)),
    k.walks(g, 0.5),
    k.stripSvg(g, 0.5, 8, 'strip'),
  ];
}

describe('the replay kernel', () => {
  it('is driven by the whole kernel’s glue: its imports and exports are a part of the whole kernel’s', () => {
    const whole = names(WASM);
    const replay = names(REPLAY_WASM);
    for (const i of replay.imports) expect(whole.imports.has(i), `import ${i}`).toBe(true);
    for (const e of replay.exports) expect(whole.exports.has(e), `export ${e}`).toBe(true);
    // It is smaller: no run, no export files, no body with feet.
    expect(replay.exports.size).toBeLessThan(whole.exports.size);
    expect(replay.exports.has('evolution_advance')).toBe(false);
    expect(replay.exports.has('bvh')).toBe(false);
    expect(fs.statSync(REPLAY_WASM).size).toBeLessThan(fs.statSync(WASM).size * 0.7);
  });

  it('answers every replay call with the whole kernel’s bytes, on the committed walks', async () => {
    const walks = codes('paper-');
    expect(walks.length).toBeGreaterThan(3);
    const whole = await kernelOver(WASM);
    const fromWhole = walks.map((c) => seen(whole, c));
    const facts = JSON.stringify(whole.kernelFacts());
    const replay = await kernelOver(REPLAY_WASM);
    expect(JSON.stringify(replay.kernelFacts())).toBe(facts);
    for (const [i, c] of walks.entries()) expect(seen(replay, c)).toEqual(fromWhole[i]);
  });

  it('walks only the paper’s body: a walk with feet is the whole kernel’s', async () => {
    const [paper] = codes('paper-');
    const [feet] = codes('feet-');
    const whole = await kernelOver(WASM);
    expect(whole.walksHere(whole.decodeCode(paper!))).toBe(true);
    expect(whole.walksHere(whole.decodeCode(feet!))).toBe(true);
    const replay = await kernelOver(REPLAY_WASM);
    expect(replay.walksHere(replay.decodeCode(paper!))).toBe(true);
    expect(replay.walksHere(replay.decodeCode(feet!))).toBe(false);
  });

  it('has every call the page routes to it', async () => {
    const replay = await kernelOver(REPLAY_WASM);
    const { facade } = await import('../../web/evolve/worker/facade');
    const [paper] = codes('paper-');
    const g = replay.decodeCode(paper!);
    // Each routed call runs on the replay kernel (none reaches a missing export).
    const calls: Partial<Record<string, unknown[]>> = {
      init: [],
      walks: [g, 0.5],
      replay: [g, 0.5, 10],
      trajectory: [g, 2, 30],
      walk: [g, 0.5, 2, 30, 2],
      network: [g, 2, 30],
      encodeCode: [g],
      decodeCode: [paper],
      excludedReasonName: [1],
      targetRange: [],
      replayMetrics: [g, 0.5],
      gaitCycle: [g, 0.5, 20],
      stripSvg: [g, 0.5, 8, 'strip'],
    };
    expect(new Set(Object.keys(calls))).toEqual(new Set(REPLAY_CALLS));
    for (const [name, args] of Object.entries(calls)) {
      await expect((facade[name as keyof typeof facade] as (...a: unknown[]) => Promise<unknown>)(...args!), name).resolves.toBeDefined();
    }
  });
});
