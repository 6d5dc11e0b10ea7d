// UI strings in English and Japanese (the paper's language). The default follows
// navigator.language; the choice can be switched at run time and is kept in the URL (?lang=).

export type Lang = 'en' | 'ja';

const en = {
  title: 'sanwalk',
  subtitle: 'Human walking gaits evolved by a genetic algorithm',
  paper: 'after Ueda, Lee & Yachida, “Human Walking Animation with Genetic Algorithm”',
  settings: 'Settings',
  stepLength: 'Target step length',
  presets: 'Paper presets',
  population: 'Population',
  generations: 'Generations',
  seed: 'Seed',
  workers: 'Workers',
  evolve: 'Evolve',
  pause: 'Pause',
  resume: 'Resume',
  reset: 'Reset',
  progress: 'Progress',
  generationOf: 'Generation {i} of {n}',
  notStarted: 'Ready — press Evolve',
  loading: 'Loading the kernel…',
  paused: 'Paused',
  done: 'Done',
  evalsPerSecond: '{n} evaluations/s',
  timeLeft: '{t} left',
  best: 'Best',
  mean: 'Mean',
  fitness: 'Fitness',
  bestStepLength: 'Best step length',
  target: 'Target',
  generation: 'Generation',
  metres: 'm',
  bestGait: 'Best gait',
  noGaitYet: 'The best gait walks here once the first generation is evaluated.',
  play: 'Play',
  pauseView: 'Pause',
  replay: 'Replay',
  speed: 'Speed',
  distance: 'Distance',
  steps: 'Steps',
  cadence: 'Cadence',
  perMinute: '/min',
  excluded: 'Excluded',
  outcome: 'Outcome',
  walking: 'not excluded',
  fromGeneration: 'from generation {g}',
  genomeCode: 'Genome code',
  stance: 'stance',
  language: 'Language',
  errorMustBeNumber: '{field} must be a number.',
  errorRange: '{field} must be between {min} and {max}.',
  errorInteger: '{field} must be a whole number.',
  errorFixInputs: 'Fix the highlighted settings to evolve.',
  errorWasm: 'The walking kernel (WebAssembly) could not be loaded: {message}',
  errorWorker: 'A worker stopped working: {message}',
  errorWebgl: 'The 3D view needs WebGL, which this browser could not start: {message}. Evolution and the chart still work.',
  errorGeneric: 'Something went wrong: {message}',
  dismiss: 'Dismiss',
  sharedGait: 'Genome from the link',
} as const;

export type MessageKey = keyof typeof en;

const ja: Record<MessageKey, string> = {
  title: 'sanwalk',
  subtitle: '遺伝的アルゴリズムで進化する人間の歩行',
  paper: '上田・李・谷内田「遺伝的アルゴリズムを用いた人間の歩行アニメーション」に基づく',
  settings: '設定',
  stepLength: '目標の歩幅',
  presets: '論文の設定',
  population: '個体数',
  generations: '世代数',
  seed: '乱数シード',
  workers: 'ワーカー数',
  evolve: '進化開始',
  pause: '一時停止',
  resume: '再開',
  reset: 'リセット',
  progress: '進行状況',
  generationOf: '第 {i} 世代 / {n}',
  notStarted: '準備完了 — 「進化開始」を押してください',
  loading: 'カーネルを読み込み中…',
  paused: '一時停止中',
  done: '完了',
  evalsPerSecond: '毎秒 {n} 評価',
  timeLeft: '残り {t}',
  best: '最良',
  mean: '平均',
  fitness: '適応度',
  bestStepLength: '最良個体の歩幅',
  target: '目標',
  generation: '世代',
  metres: 'm',
  bestGait: '最良の歩行',
  noGaitYet: '第 0 世代の評価が終わると、ここで最良の歩行が歩きます。',
  play: '再生',
  pauseView: '停止',
  replay: '最初から',
  speed: '速度',
  distance: '距離',
  steps: '歩数',
  cadence: 'ケイデンス',
  perMinute: '/分',
  excluded: '除外',
  outcome: '判定',
  walking: '除外なし',
  fromGeneration: '第 {g} 世代の個体',
  genomeCode: '遺伝子コード',
  stance: '立脚',
  language: '言語',
  errorMustBeNumber: '{field}は数値で入力してください。',
  errorRange: '{field}は {min} から {max} の範囲で入力してください。',
  errorInteger: '{field}は整数で入力してください。',
  errorFixInputs: '赤く示された設定を直すと進化を開始できます。',
  errorWasm: '歩行カーネル (WebAssembly) を読み込めませんでした: {message}',
  errorWorker: 'ワーカーが停止しました: {message}',
  errorWebgl: '3D 表示に必要な WebGL を開始できませんでした: {message}。進化とグラフは動作します。',
  errorGeneric: 'エラーが発生しました: {message}',
  dismiss: '閉じる',
  sharedGait: 'リンクの遺伝子',
};

const dictionaries: Record<Lang, Record<MessageKey, string>> = { en, ja };

let current: Lang = 'en';
const listeners = new Set<() => void>();

export function detectLang(query: URLSearchParams, navigatorLanguage: string | undefined): Lang {
  const asked = query.get('lang');
  if (asked === 'en' || asked === 'ja') return asked;
  return navigatorLanguage?.toLowerCase().startsWith('ja') ? 'ja' : 'en';
}

export function lang(): Lang {
  return current;
}

export function setLang(next: Lang): void {
  current = next;
  if (typeof document !== 'undefined') document.documentElement.lang = next;
  for (const l of listeners) l();
}

export function onLangChange(listener: () => void): void {
  listeners.add(listener);
}

/** The message in the current language, with `{name}` placeholders filled in. */
export function t(key: MessageKey, values: Record<string, string | number> = {}): string {
  return dictionaries[current][key].replace(/\{(\w+)\}/g, (_, name: string) => String(values[name] ?? `{${name}}`));
}

/** Fills every element carrying data-i18n="key" (text) or data-i18n-aria="key" (aria-label). */
export function translateTree(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>('[data-i18n]')) el.textContent = t(el.dataset.i18n as MessageKey);
  for (const el of root.querySelectorAll<HTMLElement>('[data-i18n-aria]')) el.setAttribute('aria-label', t(el.dataset.i18nAria as MessageKey));
}

/** Seconds as "1 m 05 s" / "42 s". */
export function formatDuration(seconds: number): string {
  if (!Number.isFinite(seconds) || seconds < 0) return '–';
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m} min ${String(s % 60).padStart(2, '0')} s`;
  return `${Math.floor(m / 60)} h ${String(m % 60).padStart(2, '0')} min`;
}
