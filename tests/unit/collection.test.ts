// The collection file on an in-memory IndexedDB: 200 saved gaits go to one file and
// come back the same collection, merging recognises genome codes already there, and damaged or
// foreign files are refused whole with a message saying why and the collection untouched, while
// a file with some bad entries keeps the good ones and names the others.
import 'fake-indexeddb/auto';
import { IDBFactory as FakeIDBFactory } from 'fake-indexeddb';
import { beforeAll, describe, expect, it } from 'vitest';
import { GaitStore, type NewGait, type SavedGait } from '../../web/store/db';
import { MAX_COLLECTION_BYTES, collectionText, importCollection, type CodeCheck, type ImportResult } from '../../web/store/collection';
import { importedText, problemText } from '../../web/store/collection-files';
import { exportJson } from '../../web/store/saved-gaits';
import { loadLanguage, setLang } from '../../web/lib/i18n';
import { loadKernel } from '../support/kernel-node';

const k = loadKernel();
const checkCode: CodeCheck = async (code) => {
  try {
    k.decodeCode(code);
    return null;
  } catch (error) {
    return (error as Error).message;
  }
};

/** `n` different gaits: real genome codes (generation 0 of a seed), every kind of title, style
 *  targets asked, not asked and from before they existed, a metric that is not a number. */
function collection(n: number, seed = 7): NewGait[] {
  const gb = k.genomeBytes();
  const pop = k.initialPopulation(seed, n);
  const names = k.metricNames();
  return Array.from({ length: n }, (_, i) => {
    const gait: NewGait = {
      name: i % 5 === 0 ? `歩き ${i} “typed”` : `Generation ${i + 1}, seed ${seed}`,
      defaultTitle: i % 5 === 0 ? null : (['generation', 'link', 'run'] as const)[i % 3],
      code: k.encodeCode(pop.slice(i * gb, (i + 1) * gb)),
      target: 0.2 + (i % 8) * 0.1,
      seed,
      pop: 100 + i,
      gens: 50,
      generation: i % 7 === 0 ? -1 : i,
      metrics: names.map((_, m) => (i === 3 && m === 1 ? Number.NaN : i * 0.5 + m / 7)),
      excludedReason: i % 11 === 0 ? 'hip too low' : '',
      kind: i % 2 === 0 ? 'saved' : 'run',
      savedAt: 1_700_000_000_000 + i * 1000,
    };
    if (i % 4 === 1) Object.assign(gait, { cadence: 110, kneeLift: null });
    if (i % 4 === 2) Object.assign(gait, { cadence: null, kneeLift: 55 });
    return gait;
  });
}

async function filled(gaits: readonly NewGait[]): Promise<GaitStore> {
  const store = await GaitStore.open(new FakeIDBFactory());
  for (const g of gaits) await store.add(g);
  return store;
}

/** A store's collection as a person sees it: every field but the id each browser gives. */
async function contents(store: GaitStore): Promise<Omit<SavedGait, 'id'>[]> {
  return (await store.list()).map(({ id: _id, ...rest }) => rest);
}

const file = (text: string): Blob => new Blob([text]);

async function load(store: GaitStore, blob: Pick<Blob, 'size' | 'text'>, name = 'gaits.json'): Promise<{ text: string; result: ImportResult | null }> {
  const r = await importCollection(store, blob, checkCode);
  return 'problem' in r ? { text: problemText(name, r.problem), result: null } : { text: importedText(name, r), result: r };
}

beforeAll(async () => {
  await loadLanguage('ja');
  setLang('en');
});

describe('a round trip through the collection file', () => {
  it('gives 200 saved gaits back the same collection, in another browser or the same', async () => {
    const gaits = collection(200);
    // The same gait saved twice under two names: both are the collection, both come back.
    gaits.push({ ...gaits[10]!, name: 'the same walk, saved again', defaultTitle: null, savedAt: 1_600_000_000_000 });
    const home = await filled(gaits);
    const before = await contents(home);
    expect(before).toHaveLength(201);
    const text = collectionText(await home.list());

    const away = await GaitStore.open(new FakeIDBFactory());
    const { text: said, result } = await load(away, file(text));
    expect(result).toEqual({ added: 201, duplicates: 0, bad: [] });
    expect(said).toBe('From “gaits.json”: 201 gaits added to the saved gaits.');
    expect(await contents(away)).toEqual(before);

    // Imported again (or back home): every code is there, nothing is added twice.
    for (const store of [away, home]) {
      const again = await load(store, file(text));
      expect(again.result).toEqual({ added: 0, duplicates: 201, bad: [] });
      expect(again.text).toBe('From “gaits.json”: no gait added to the saved gaits. 201 were already there (same genome code) and were not added again.');
      expect(await contents(store)).toEqual(before);
    }
  });

  it('merges into a collection that has some of them: only the new codes are added', async () => {
    const gaits = collection(60, 3);
    const text = collectionText(await (await filled(gaits)).list());
    const partly = await filled(gaits.slice(0, 25));
    const mine = await partly.add({ ...collection(1, 99)[0]!, name: 'only here' });
    const { result } = await load(partly, file(text));
    expect(result).toEqual({ added: 35, duplicates: 25, bad: [] });
    const after = await partly.list();
    expect(after).toHaveLength(61);
    expect(after.find((g) => g.id === mine)?.name).toBe('only here');
    expect(new Set(after.map((g) => g.code)).size).toBe(61);
  });
});

describe('damaged and foreign files', () => {
  const good = collection(6, 5);
  const goodText = collectionText(good.map((g, i) => ({ ...g, id: i + 1 })));
  const parsed = (): { format: string; version: unknown; count: unknown; gaits: unknown[] } => JSON.parse(goodText);
  const json = (value: unknown): string => JSON.stringify(value);
  const withEntries = (entries: unknown[]): string => json({ ...parsed(), count: entries.length, gaits: entries });
  const entry = (i: number): Record<string, unknown> => parsed().gaits[i] as Record<string, unknown>;

  /** Each refused file: the message it gets. The collection must stay as it was. */
  const refused: [string, () => Pick<Blob, 'size' | 'text'>, RegExp][] = [
    [
      'cut short half-way',
      () => file(goodText.slice(0, goodText.length / 2)),
      /^“gaits\.json” was not imported: it is not a whole collection file; it may have been cut short while saving or changed by another program\. Nothing was changed\.$/,
    ],
    ['cut short by its last bracket', () => file(goodText.trimEnd().slice(0, -1)), /it is not a whole collection file/],
    ['empty', () => file(''), /“gaits\.json” was not imported: it is empty\. Nothing was changed\./],
    ['only blank lines', () => file('\n\n  \n'), /it is empty/],
    ['of a newer version', () => file(json({ ...parsed(), version: 2 })), /a version 2 collection, made by a newer sanwalk; this page reads version 1\. Nothing was changed\./],
    ['with its version as text', () => file(json({ ...parsed(), version: '1' })), /its version \("1"\) is not a version number, so the file is damaged/],
    ['of version 0', () => file(json({ ...parsed(), version: 0 })), /its version \(0\) is not a version number/],
    ['without a version', () => file(json({ ...parsed(), version: undefined })), /its version \(none\) is not a version number/],
    ['a picture', () => new Blob([new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13])]), /it is not a whole collection file/],
    ['gzip-compressed', () => new Blob([new Uint8Array([0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3])]), /it is not a whole collection file/],
    ['a JSON list', () => file(json(parsed().gaits)), /it is not a collection of sanwalk saved gaits \(made with “Export all”\)\. Nothing was changed\./],
    ['another program’s JSON', () => file(json({ name: 'settings', theme: 'dark' })), /not a collection of sanwalk saved gaits/],
    ['one gait’s export', () => file(oneGait), /it is one gait’s export \(a saved gait’s Export, or `sanwalk evolve --out`\), not a collection made with “Export all”/],
    ['50 MB', () => file('x'.repeat(50 * 1024 * 1024)), /it is 50\.0 MB, more than the 10 MB a collection file may be\. Nothing was changed\./],
    ['edited: an entry taken out, its count left', () => file(json({ ...parsed(), gaits: parsed().gaits.slice(1) })), /it says it holds 6 gaits but holds 5, so it was cut short or edited/],
    ['without its list of gaits', () => file(json({ ...parsed(), gaits: 'none' })), /it holds no list of saved gaits, so it was damaged or edited/],
    [
      'with no entry that is a gait',
      () => file(withEntries([null, { code: 'AA' }, 7])),
      /none of its 3 entries is a gait \(entry 1 \(not a gait\), entry 2 \(“name” missing or not valid\), entry 3 \(not a gait\)\)\. Nothing was changed\./,
    ],
  ];
  let oneGait = '';

  beforeAll(async () => {
    oneGait = await exportJson({ ...good[0]!, id: 1 }, k.metricsJson);
  });

  it('says a damaged file is damaged in plain words, in English and Japanese, never in the parser’s', async () => {
    const store = await filled(collection(2, 1));
    // A control character inside a string: the parser would say "Bad control character … position N".
    const damaged = file(`${goodText.slice(0, 40)}\u0001${goodText.slice(40)}`);
    try {
      for (const [language, words] of [
        ['en', /^“gaits\.json” was not imported: it is not a whole collection file/],
        ['ja', /^「gaits\.json」は読み込みませんでした: コレクションのファイルとして完全ではありません/],
      ] as const) {
        setLang(language);
        const { text } = await load(store, damaged);
        expect(text).toMatch(words);
        expect(text).not.toMatch(/position|control character|Unexpected token|in JSON/i);
      }
    } finally {
      setLang('en');
    }
  });

  it.each(refused)('refuses a file %s, says why, and changes nothing', async (_, make, message) => {
    const store = await filled(collection(4, 1));
    const before = await contents(store);
    const { text, result } = await load(store, make());
    expect(result).toBeNull();
    expect(text).toMatch(message);
    expect(await contents(store)).toEqual(before);
  });

  it('does not read a file too large at all', async () => {
    let read = false;
    const huge = {
      size: MAX_COLLECTION_BYTES + 1,
      text: (): Promise<string> => {
        read = true;
        return Promise.resolve(goodText);
      },
    };
    const { text } = await load(await GaitStore.open(new FakeIDBFactory()), huge);
    expect(text).toMatch(/was not imported: it is 10\.0 MB/);
    expect(read).toBe(false);
  });

  it('keeps the good entries and names the one bad among them (a genome code the kernel cannot read)', async () => {
    const store = await filled(collection(2, 1));
    const entries = parsed().gaits;
    entries.splice(3, 0, { ...entry(0), code: 'AAAA' });
    const { text, result } = await load(store, file(withEntries(entries)));
    expect(result?.added).toBe(6);
    expect(result?.bad.map((b) => [b.entry, b.field])).toEqual([[4, 'code']]);
    expect(text).toMatch(/^From “gaits\.json”: 6 gaits added to the saved gaits\. 1 entry was left out: entry 4 \(a genome code the kernel cannot read: .+\)\.$/);
    const codes = (await store.list()).map((g) => g.code);
    expect(codes).toHaveLength(8);
    expect(codes).not.toContain('AAAA');
  });

  it('names the first five bad entries and counts the rest; the good ones are kept', async () => {
    const store = await GaitStore.open(new FakeIDBFactory());
    const bad = [
      { ...entry(0), code: undefined },
      { ...entry(0), target: -1 },
      { ...entry(0), metrics: 'fast' },
      { ...entry(0), kind: 'favourite' },
      'a walk',
      { ...entry(0), savedAt: '2025-01-01' },
      { ...entry(0), defaultTitle: 'mine' },
    ];
    const { text, result } = await load(store, file(withEntries([entry(0), ...bad, entry(1), entry(2)])));
    expect(result?.added).toBe(3);
    expect(text).toBe(
      'From “gaits.json”: 3 gaits added to the saved gaits. 7 entries were left out: entry 2 (no genome code the kernel reads), entry 3 (“target” missing or not valid), entry 4 (“metrics” missing or not valid), entry 5 (“kind” missing or not valid), entry 6 (not a gait), and 2 more.',
    );
    expect((await store.list()).map((g) => g.code).sort()).toEqual([entry(0).code, entry(1).code, entry(2).code].sort());
  });

  it('says so in Japanese too', async () => {
    setLang('ja');
    try {
      const { text } = await load(await GaitStore.open(new FakeIDBFactory()), file(json({ ...parsed(), version: 3 })));
      expect(text).toBe('「gaits.json」は読み込みませんでした: 新しい sanwalk で作られたバージョン 3 のコレクションです。このページが読めるのはバージョン 1 です。何も変更していません。');
    } finally {
      setLang('en');
    }
  });
});
