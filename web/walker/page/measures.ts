// The gait measures of one walk as the page shows them (main view, gallery cards, shared-link
// and embed players): the kernel's numbers (docs/interface.md), in plain words with units, as a
// compact definition list. One list of rows, so every place shows the same measures alike.
import { METRIC_KEYS, type GaitMetrics } from '../../lib/kernel-facts';
import { t, type MessageKey } from '../../lib/i18n';
import { closeInfo, setInfo } from '../../lib/info';
import './measures.css';

/** One row: its label, the value as text, and a hint (what people do, what it means). */
export interface MeasureRow {
  /** Stable name (the `data-measure` of its row, for tests). */
  id: string;
  label: MessageKey;
  value: string;
  hint: MessageKey;
}

function fixed(v: number, digits: number): string {
  return Number.isFinite(v) ? v.toFixed(digits) : '–';
}

function percent(share: number): string {
  return Number.isFinite(share) ? `${(share * 100).toFixed(0)}%` : '–';
}

/** The gait measures of a walk (its replay's metrics), in the order they are shown. */
export function measureRows(m: GaitMetrics): MeasureRow[] {
  return [
    { id: 'speed', label: 'walkSpeed', value: `${fixed(m.speed, 2)} m/s`, hint: 'hintSpeed' },
    { id: 'swing-knee-peak', label: 'mSwingKneePeak', value: `${fixed(m.swingKneePeak, 0)}°`, hint: 'hintSwingKneePeak' },
    { id: 'knee-at-strike', label: 'mKneeAtStrike', value: `${fixed(m.kneeAtStrike, 0)}°`, hint: 'hintKneeAtStrike' },
    { id: 'stance-knee', label: 'mStanceKnee', value: `${fixed(m.stanceKnee, 0)}°`, hint: 'hintStanceKnee' },
    { id: 'mid-swing-clearance', label: 'mClearance', value: `${fixed(m.midSwingClearance * 100, 1)} cm`, hint: 'hintClearance' },
    { id: 'scuff-share', label: 'mScuff', value: percent(m.scuffShare), hint: 'hintScuff' },
    { id: 'faults', label: 'mFaults', value: `${fixed(m.stumbles, 0)} · ${fixed(m.scuffs, 0)} · ${fixed(m.stutters, 0)}`, hint: 'hintFaults' },
    { id: 'asymmetry', label: 'mAsymmetry', value: percent(m.asymmetry), hint: 'hintAsymmetry' },
    { id: 'step-cv', label: 'mStepCv', value: percent(m.stepCv), hint: 'hintStepCv' },
    { id: 'human-rms', label: 'mHuman', value: `${fixed(m.humanRms, 0)}°`, hint: 'hintHuman' },
    { id: 'pelvis-torque', label: 'mPelvis', value: `${fixed(m.pelvisTorque, 0)} N m`, hint: 'hintPelvis' },
  ];
}

/** Fills `dl` with the rows (or dashes when there is no walk): `<div data-measure><dt><dd>`. */
export function renderMeasures(dl: HTMLElement, m: GaitMetrics | null): void {
  const rows = measureRows(m ?? blank());
  closeInfo(dl);
  const made = rows.map((r) => {
    const row = document.createElement('div');
    row.dataset.measure = r.id;
    const dt = document.createElement('dt');
    dt.textContent = t(r.label);
    const dd = document.createElement('dd');
    dd.textContent = m ? r.value : '–';
    row.append(dt, dd);
    return row;
  });
  dl.replaceChildren(...made);
  // Each row's hint on hover, and behind its ⓘ button for a tap or the keyboard.
  for (const [i, r] of rows.entries()) setInfo(made[i]!, t(r.label), t(r.hint));
}

/** A walk with no numbers yet (every row a dash). */
function blank(): GaitMetrics {
  const m = { excludedReason: '' } as GaitMetrics;
  for (const key of METRIC_KEYS) m[key] = NaN;
  return m;
}
