// Share links (web/share): a link replays exactly what `sanwalk replay CODE` prints; more than
// a thousand bad links each give a message and never throw; the share URL stays short; the
// message API takes only its documented shapes; "evolve from here" seeds generation 0.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernel, evolveInNode } from '../support/kernel-node';
import { cliEvolveCode } from '../support/cli';
import { cliReplay } from '../support/cli-replay';
import { EMBED_SIZES, MAX_LINK_CHARS, MAX_SHARE_URL, decodeLink, embedSnippet, gaitUrl, isLocalHost, readLink } from '../../web/share/link';
import { loadLink } from '../../web/share/load-link';
import { facade } from '../../web/evolve/worker/facade';
import { parseInbound } from '../../web/share/api';
import { seededPopulation } from '../../web/evolve/worker/seeded';
import { t } from '../../web/lib/i18n';

const k = loadKernel();
const BASE = 'http://127.0.0.1:41234/sub/dir/';
let gb: number;
let codes: string[];
let genomes: Uint8Array[];

beforeAll(() => {
  gb = k.genomeBytes();
  const pop = k.initialPopulation(11, 8);
  genomes = Array.from({ length: 8 }, (_, i) => pop.slice(i * gb, (i + 1) * gb));
  codes = genomes.map((g) => k.encodeCode(g));
});

describe('a share link replays exactly', () => {
  it('gives the numbers `sanwalk replay CODE` prints, for an evolved gait and generation-0 ones', async () => {
    const evolved = cliEvolveCode({ step: 0.5, pop: 40, gens: 3, seed: 1 });
    for (const code of [evolved, codes[0]!, codes[1]!]) {
      const cli = cliReplay(code);
      const link = gaitUrl(BASE, code, { step: 0.5, pop: 40, gens: 3, seed: 1 }).url;
      const page = await loadLink(facade, link, 0.5);
      expect(page.ok).toBe(true);
      if (!page.ok) continue;
      expect(page.code).toBe(code);
      expect(page.metrics.distance).toBe(cli.distance);
      expect(page.metrics.steps).toBe(cli.steps);
      expect(page.metrics.stepLength).toBe(cli.step_length);
      expect(page.metrics.excluded === 0).toBe(cli.walked);
      if (!cli.walked) expect(page.metrics.excludedReason).toBe(cli.excluded_reason);
    }
  });

  it('reads every form of a link to the same genome and settings', () => {
    const code = codes[2]!;
    const forms = [
      `${BASE}?step=0.6&pop=40&gens=3&seed=9#g=${code}`,
      `?step=0.6&pop=40&gens=3&seed=9#g=${code}`,
      `?step=0.6&pop=40&gens=3&seed=9&code=${code}`,
      `#g=${code}`,
      `g=${code}`,
      code,
      `  ${code}\n`,
    ];
    for (const form of forms) {
      const r = decodeLink(form, k.decodeCode);
      expect(r.ok, form).toBe(true);
      if (r.ok) expect(Array.from(r.genome)).toEqual(Array.from(genomes[2]!));
    }
    expect(readLink(forms[0])).toEqual({ code, settings: { step: '0.6', pop: '40', gens: '3', seed: '9' } });
    // #g= wins over an older ?code= in the same link.
    expect(readLink(`?code=${codes[3]}#g=${code}`)).toMatchObject({ code });
  });

  it('replays at the link step length when it has one, else at the given target', async () => {
    const a = await loadLink(facade, `?step=0.3#g=${codes[0]}`, 0.7);
    const b = await loadLink(facade, `#g=${codes[0]}`, 0.7);
    expect(a.ok && a.target).toBe(0.3);
    expect(b.ok && b.target).toBe(0.7);
  });
});

describe('share URLs', () => {
  it('are at most 300 characters, with the run settings, for a typical address', () => {
    for (const code of codes) {
      const u = gaitUrl('https://someone.github.io/sanwalk/', code, { step: 0.55, pop: 10000, gens: 10000, seed: 4294967295 });
      expect(u.fits).toBe(true);
      expect(u.url.length).toBeLessThanOrEqual(MAX_SHARE_URL);
      expect(u.url).toContain('seed=4294967295');
      expect(u.url.endsWith(`#g=${code}`)).toBe(true);
    }
  });

  it('drop the settings when the address is long, and say when even that does not fit', () => {
    const code = codes[0]!;
    const mid = `https://example.org/${'x'.repeat(130)}/`;
    const u = gaitUrl(mid, code, { step: 0.5, pop: 1000, gens: 100, seed: 1 });
    expect(u.fits).toBe(true);
    expect(u.url).toBe(`${mid}#g=${code}`);
    const long = gaitUrl(`https://example.org/${'x'.repeat(300)}/`, code, null);
    expect(long.fits).toBe(false);
  });

  it('make an <iframe> snippet with the URL escaped for an attribute', () => {
    const snippet = embedSnippet(`${BASE}?embed=1&step=0.5#g=${codes[0]}`);
    expect(snippet).toMatch(/^<iframe src="[^"<>]+" title="sanwalk"[^<>]*><\/iframe>$/);
    expect(snippet).toContain('?embed=1&amp;step=0.5#g=');
    // Markup in the URL stays inside the attribute, escaped: one element, no script.
    const hostile = embedSnippet('"><script>x</script>');
    expect(hostile).toMatch(/^<iframe src="&quot;&gt;&lt;script&gt;x&lt;\/script&gt;" [^<>]*><\/iframe>$/);
    expect(hostile).not.toContain('<script');
  });
});

/** Bytes from the kernel's seeded generation 0: the tests' own randomness stays reproducible. */
function randomBytes(seed: number, n: number): Uint8Array {
  const pop = k.initialPopulation(seed, Math.ceil(n / gb) + 1);
  return pop.slice(0, n);
}

interface Bad {
  kind: string;
  link: string;
  /** What the message must say (undefined: any clear message). */
  says?: RegExp;
}

function badLinks(): Bad[] {
  const bad: Bad[] = [];
  const wrap = (code: string, i: number): string => (i % 3 === 0 ? `${BASE}?step=0.5#g=${code}` : i % 3 === 1 ? `#g=${code}` : code);
  // Truncated: every shorter prefix of two codes.
  for (const code of codes.slice(0, 2)) {
    for (let n = 1; n < code.length; n++) bad.push({ kind: 'truncated', link: wrap(code.slice(0, n), n), says: /length|version|character|last character/ });
    bad.push({ kind: 'truncated', link: `${BASE}#g=`, says: /no gait|empty/ });
  }
  // Bit-flipped: each of the 720 bits of one genome's bytes (re-encoded, so every character is
  // valid), and 7 bits of each character of another code's text.
  const bytes = genomes[3]!;
  for (let bit = 0; bit < bytes.length * 8; bit++) {
    const flipped = bytes.slice();
    flipped[bit >> 3]! ^= 1 << (bit & 7);
    bad.push({ kind: 'bit-flipped', link: wrap(Buffer.from(flipped).toString('base64url'), bit), says: bit < 8 ? /another version/ : /damaged/ });
  }
  const text = codes[4]!;
  for (let i = 0; i < text.length; i += 3) {
    for (let b = 0; b < 7; b++) {
      const c = String.fromCharCode(text.charCodeAt(i) ^ (1 << b));
      bad.push({ kind: 'bit-flipped text', link: wrap(text.slice(0, i) + c + text.slice(i + 1), i + b) });
    }
  }
  // From another version: every format byte this build does not read (it reads 3, the paper's
  // body's links, and 4); a wire genome relabelled 3 has the wrong length for format 3.
  for (let v = 0; v < 256; v++) {
    if (v === genomes[5]![0]) continue;
    const other = genomes[5]!.slice();
    other[0] = v;
    const says = v === 3 ? /wrong length/ : new RegExp(`another version of sanwalk \\(format ${v};`);
    bad.push({ kind: 'other version', link: wrap(Buffer.from(other).toString('base64url'), v), says });
  }
  // Random text, including markup, URL syntax, white space and non-ASCII.
  const noise = randomBytes(5, 200 * 64);
  const alphabet = 'abcXYZ019-_=&?#%+/ <>"\'`;:()[]{}$\\\n\t\u00e9\u6b69\u{1F6B6}';
  for (let r = 0; r < 200; r++) {
    const len = 1 + (noise[r * 64]! % 63);
    let s = '';
    for (let j = 1; j <= len; j++) s += [...alphabet][noise[r * 64 + j]! % [...alphabet].length];
    bad.push({ kind: 'random text', link: r % 2 ? s : `${BASE}#g=${s}` });
  }
  bad.push({ kind: 'random text', link: `#g=<img src=x onerror=alert(1)>` }, { kind: 'random text', link: `${BASE}?step=0.5`, says: /no gait/ });
  // Megabytes long.
  for (const n of [MAX_LINK_CHARS + 1, 1 << 20, 3 << 20]) bad.push({ kind: 'megabytes', link: `${BASE}#g=${'A'.repeat(n)}`, says: /characters long/ });
  bad.push({ kind: 'megabytes', link: `#g=${codes[0]}${'x'.repeat(2 << 20)}`, says: /characters long/ });
  bad.push({ kind: 'megabytes', link: `${'%'.repeat(1 << 20)}#g=${codes[0]}`, says: /characters long/ });
  return bad;
}

describe('bad links', () => {
  it('more than 1,000 generated bad links each give a clear message and never throw', async () => {
    const bad = badLinks();
    expect(bad.length).toBeGreaterThanOrEqual(1000);
    console.log(`bad links: ${bad.length}`);
    const kinds = new Map<string, number>();
    for (const b of bad) {
      // Never rejects: a bad link is an answer saying what is wrong.
      const result = await loadLink(facade, b.link, 0.5);
      expect(result.ok, `${b.kind} decoded: ${b.link.slice(0, 160)}`).toBe(false);
      if (result.ok) continue;
      const message = t(result.error.key, result.error.values);
      expect(message.length).toBeGreaterThan(20);
      expect(message).not.toMatch(/\{\w+\}/); // every placeholder filled
      if (b.says) expect(message, `${b.kind}: ${b.link.slice(0, 80)}`).toMatch(b.says);
      kinds.set(b.kind, (kinds.get(b.kind) ?? 0) + 1);
    }
    for (const kind of ['truncated', 'bit-flipped', 'bit-flipped text', 'other version', 'random text', 'megabytes']) expect(kinds.get(kind) ?? 0).toBeGreaterThanOrEqual(5);
  });

  it('refuses a megabyte link quickly, before it reaches the kernel', () => {
    let called = 0;
    const started = performance.now();
    const r = decodeLink(`#g=${'A'.repeat(4 << 20)}`, () => {
      called++;
      return new Uint8Array();
    });
    expect(r.ok).toBe(false);
    expect(called).toBe(0);
    expect(performance.now() - started).toBeLessThan(200);
  });

  it('a non-string link (from a message) is a message too, not an exception', () => {
    for (const v of [undefined, null, 42, {}, ['#g=x']]) expect(decodeLink(v, k.decodeCode).ok).toBe(false);
  });
});

describe('message API', () => {
  it('accepts exactly the documented shapes', () => {
    expect(parseInbound({ type: 'sanwalk:load', link: '#g=abc' })).toEqual({ type: 'sanwalk:load', link: '#g=abc' });
    expect(parseInbound({ type: 'sanwalk:start' })).toEqual({ type: 'sanwalk:start' });
    expect(parseInbound({ type: 'sanwalk:pause' })).toEqual({ type: 'sanwalk:pause' });
  });

  it('ignores everything else', () => {
    const wrong: unknown[] = [
      null,
      undefined,
      'sanwalk:start',
      42,
      ['sanwalk:start'],
      {},
      { type: 'sanwalk:Start' },
      { type: 'sanwalk:ready', version: 1 },
      { type: 'sanwalk:load' },
      { type: 'sanwalk:load', link: 7 },
      { type: 'sanwalk:load', link: { toString: () => '#g=' } },
      { type: 'sanwalk:start', extra: 1 },
      { type: 'sanwalk:pause', link: '' },
      { type: 'sanwalk:load', link: '#g=a', html: '<b>' },
      Object.assign(Object.create({ inherited: 1 }) as object, { type: 'sanwalk:start' }),
      new Date(),
    ];
    for (const w of wrong) expect(parseInbound(w), JSON.stringify(w) ?? String(w)).toBeNull();
  });
});

describe('evolve from here', () => {
  it('replaces individual 0 of generation 0 and nothing else', () => {
    const pop = k.initialPopulation(3, 10);
    const seeded = seededPopulation(pop, genomes[6]!, gb);
    expect(Array.from(seeded.slice(0, gb))).toEqual(Array.from(genomes[6]!));
    expect(Array.from(seeded.slice(gb))).toEqual(Array.from(pop.slice(gb)));
    expect(Array.from(pop.slice(0, gb))).not.toEqual(Array.from(genomes[6]!)); // the input is untouched
    expect(() => seededPopulation(pop, genomes[6]!.slice(1), gb)).toThrow(RangeError);
  });

  it('is deterministic, and its first generation is at least as good as the shared gait', async () => {
    const start = cliEvolveCode({ step: 0.5, pop: 40, gens: 3, seed: 1 });
    const genome = k.decodeCode(start);
    const run = async (): Promise<{ best: number[]; code: string }> => {
      const population = seededPopulation(k.initialPopulation(2, 30), genome, gb);
      const best: number[] = [];
      let last: Uint8Array | null = null;
      for await (const g of evolveInNode(1, { target: 0.5, population: 30, generations: 3, seed: 2 }, { generation: 0, population })) {
        best.push(g.best);
        last = g.bestGenome;
      }
      return { best, code: k.encodeCode(last!) };
    };
    const a = await run();
    const b = await run();
    expect(b).toEqual(a);
    const own = k.evaluate(genome, k.trial(0.5, 10))[0]!;
    expect(a.best[0]).toBeGreaterThanOrEqual(own);
    // Seeding changes the run: the unseeded run of the same settings differs.
    const plain: number[] = [];
    for await (const g of evolveInNode(1, { target: 0.5, population: 30, generations: 3, seed: 2 })) plain.push(g.best);
    expect(plain).not.toEqual(a.best);
  });
});

describe('embed sizes and local addresses', () => {
  it('the snippet takes the frame size asked for, 640×480 by default', () => {
    expect(embedSnippet('https://example.org/?embed=1')).toContain('width="640" height="480"');
    for (const size of EMBED_SIZES) expect(embedSnippet('https://example.org/?embed=1', 'sanwalk', size)).toContain(`width="${size.width}" height="${size.height}"`);
    expect(EMBED_SIZES.map((s) => `${s.width}x${s.height}`)).toEqual(['320x240', '640x480', '800x600']);
  });

  it('a local server is told apart from a published site', () => {
    for (const h of ['127.0.0.1', '127.1.2.3', 'localhost', 'app.localhost', '[::1]', '0.0.0.0']) expect(isLocalHost(h), h).toBe(true);
    for (const h of ['example.org', 'user.github.io', '192.168.1.4', '10.0.0.2']) expect(isLocalHost(h), h).toBe(false);
  });
});
