// A run's settings (the one settings type of the page, the run and the store): their bounds, defaults, and checking of what a person typed or put in the URL
// (?step=&cadence=&knee=&pop=&gens=&seed=&workers=&autostart=1). Pure functions, so they are unit-tested.
import type { MessageKey } from '../../lib/i18n';

export type SettingName = 'target' | 'cadence' | 'kneeLift' | 'population' | 'generations' | 'seed' | 'workers';

export interface SettingSpec {
  name: SettingName;
  /** URL query key. */
  query: string;
  label: MessageKey;
  min: number;
  max: number;
  integer: boolean;
  step: number;
  /** A style target: empty means not asked (null, the walk's natural value). */
  optional?: boolean;
}

export const SPECS: Record<SettingName, SettingSpec> = {
  // The target step length's bounds are the kernel's `targetRange()`, set by `setTargetBounds`
  // once a kernel is loaded (NaN until then: not checked, and Evolve waits for the kernel anyway).
  // Its URL key stays `step`, so every link made so far keeps working.
  target: { name: 'target', query: 'step', label: 'targetStepLength', min: Number.NaN, max: Number.NaN, integer: false, step: 0.01 },
  // The style targets beside the step length (`sanwalk evolve --cadence --knee-lift`): off when
  // empty; their bounds are the kernel's `styleRanges()` (`setStyleBounds`), NaN until it loaded.
  cadence: { name: 'cadence', query: 'cadence', label: 'styleCadence', min: Number.NaN, max: Number.NaN, integer: false, step: 1, optional: true },
  kneeLift: { name: 'kneeLift', query: 'knee', label: 'styleKneeLift', min: Number.NaN, max: Number.NaN, integer: false, step: 1, optional: true },
  population: { name: 'population', query: 'pop', label: 'population', min: 10, max: 10000, integer: true, step: 1 },
  generations: { name: 'generations', query: 'gens', label: 'generations', min: 1, max: 10000, integer: true, step: 1 },
  seed: { name: 'seed', query: 'seed', label: 'seed', min: 0, max: 4294967295, integer: true, step: 1 },
  workers: { name: 'workers', query: 'workers', label: 'workers', min: 1, max: 64, integer: true, step: 1 },
};

export interface Settings {
  /** The asked step length (m); the achieved one is a walk's `stepLength` metric. */
  target: number;
  /** Asked cadence (steps/min) and swing knee peak (degrees); null: not asked, walk naturally. */
  cadence: number | null;
  kneeLift: number | null;
  population: number;
  generations: number;
  seed: number;
  workers: number;
}

/** Sets the target step length's bounds from the kernel's `targetRange()` (`[min, max]` m): one
 *  rule for the kernel, the CLI and the form. */
export function setTargetBounds(range: ArrayLike<number>): void {
  const min = range[0];
  const max = range[1];
  if (min === undefined || max === undefined || !Number.isFinite(min) || !Number.isFinite(max) || !(min < max)) {
    throw new Error(`the kernel's target range is not a range: ${Array.from(range).join(', ')}`);
  }
  SPECS.target.min = min;
  SPECS.target.max = max;
}

/** Sets the style targets' bounds from the kernel's `styleRanges()` ([cadence min, max, knee
 *  lift min, max]): one rule with `sanwalk evolve --cadence --knee-lift`. */
export function setStyleBounds(ranges: ArrayLike<number>): void {
  const r = Array.from(ranges);
  if (r.length !== 4 || !r.every(Number.isFinite) || !(r[0]! < r[1]!) || !(r[2]! < r[3]!)) throw new Error(`the kernel's style ranges are not two ranges: ${r.join(', ')}`);
  [SPECS.cadence.min, SPECS.cadence.max, SPECS.kneeLift.min, SPECS.kneeLift.max] = r as [number, number, number, number];
}

/** Whether a spec's bounds are known (the step length's come from the kernel). */
export function boundsKnown(spec: SettingSpec): boolean {
  return Number.isFinite(spec.min) && Number.isFinite(spec.max);
}

/** The paper's experiment size (population 1000, 100 generations) at the middle step length. */
export function defaultSettings(cores: number): Settings {
  return {
    target: 0.5,
    cadence: null,
    kneeLift: null,
    population: 1000,
    generations: 100,
    seed: 1,
    workers: Math.max(SPECS.workers.min, Math.min(SPECS.workers.max, Math.floor(cores) || 2)),
  };
}

export interface SettingError {
  key: MessageKey;
  values: Record<string, string | number>;
}

/** Parses one value; a number (null: an optional one left empty) or an error saying what is
 *  wrong, for an inline message. */
export function parseSetting(spec: SettingSpec, text: string, fieldLabel: string): number | null | SettingError {
  const trimmed = text.trim();
  if (spec.optional && trimmed === '') return null;
  // Number('') is 0 and Number('0x10') is 16: accept plain decimals only.
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(trimmed)) return { key: 'errorMustBeNumber', values: { field: fieldLabel } };
  const value = Number(trimmed);
  if (!Number.isFinite(value)) return { key: 'errorMustBeNumber', values: { field: fieldLabel } };
  if (spec.integer && !Number.isInteger(value)) return { key: 'errorInteger', values: { field: fieldLabel } };
  if (boundsKnown(spec) && (value < spec.min || value > spec.max)) return { key: 'errorRange', values: { field: fieldLabel, min: spec.min, max: spec.max } };
  return value;
}

export function isSettingError(v: number | null | SettingError): v is SettingError {
  return typeof v === 'object' && v !== null;
}

/** Whether the URL asks for a run at once (`?autostart=1`). The settings themselves are read
 *  from the URL by the form, each field its own key (`SettingSpec.query`). */
export function autostartAsked(query: URLSearchParams): boolean {
  const auto = query.get('autostart');
  return auto === '1' || auto === 'true';
}

/**
 * A value from the URL brought within bounds: links get mangled or hand-edited, and a link
 * should still open a run, with a notice saying what was changed. Non-numbers cannot be
 * clamped (null: the field shows why instead). Whole-number settings are rounded.
 */
export function clampSetting(spec: SettingSpec, text: string): { value: number; text: string; clamped: boolean } | null {
  const trimmed = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(trimmed)) return null;
  const raw = Number(trimmed);
  if (Number.isNaN(raw)) return null;
  if (!boundsKnown(spec)) return { value: raw, text: trimmed, clamped: false };
  let value = Math.min(spec.max, Math.max(spec.min, raw));
  if (spec.integer) value = Math.min(spec.max, Math.max(spec.min, Math.round(value)));
  const clamped = value !== raw;
  return { value, text: clamped ? (spec.integer ? String(value) : value.toFixed(2)) : trimmed, clamped };
}

/** The query string for these settings (share links). */
export function toQuery(settings: Settings): string {
  const q = new URLSearchParams();
  for (const spec of Object.values(SPECS)) {
    const v = settings[spec.name];
    if (v !== null) q.set(spec.query, String(v));
  }
  return q.toString();
}
