// The settings form: the run's settings (evolve/shared/settings.ts) in their fields, from the URL first
// (a number out of bounds clamped, with a notice), checked as they are typed with a message at
// each field, the step slider and the paper's presets. The rules are evolve/shared/settings.ts's; this
// file only moves text between them and the page.
import { SPECS, boundsKnown, clampSetting, isSettingError, parseSetting, setStyleBounds, setTargetBounds, type SettingError, type SettingName, type Settings } from '../evolve/shared/settings';
import { byId } from '../lib/dom';
import { t } from '../lib/i18n';

const FIELD_IDS: Record<SettingName, string> = {
  target: 'f-step',
  cadence: 'f-cadence',
  kneeLift: 'f-knee',
  population: 'f-pop',
  generations: 'f-gens',
  seed: 'f-seed',
  workers: 'f-workers',
};

function field(name: SettingName): HTMLInputElement {
  return byId(FIELD_IDS[name]) as HTMLInputElement;
}

/** A setting as its field shows it (the target with two decimals, as the slider moves it; a
 *  style target not asked is empty). */
function shown(name: SettingName, value: number | null): string {
  if (value === null) return '';
  return name === 'target' ? value.toFixed(2) : String(value);
}

export class SettingsForm {
  private readonly errors: Partial<Record<SettingName, SettingError>> = {};
  /** What was clamped in the link: said at once, and again when the run it asked for starts. */
  private clampNotices: string[] = [];
  private readonly stepRange = byId('f-step-range') as HTMLInputElement;
  private readonly presets = byId('presets');

  /** The text of each setting the URL gives (only keys present there), read once. */
  private readonly fromQuery: Partial<Record<SettingName, string>> = {};

  /** `query` is the page's URL query, read here straight into the fields (a setting's text goes
   *  from the URL to its field and is checked there like typed input); `notice` shows news (not
   *  an error) in the message area; `changed` runs after each check. */
  constructor(
    query: URLSearchParams,
    defaults: Settings,
    private readonly notice: (text: string) => void,
    private readonly changed: () => void,
  ) {
    for (const spec of Object.values(SPECS)) {
      const asked = query.get(spec.query);
      if (asked !== null) this.fromQuery[spec.name] = asked;
      let text = asked ?? shown(spec.name, defaults[spec.name]);
      // A number out of bounds in the link is clamped (with a notice); a non-number stays, and
      // its field says why. The target's bounds come from the kernel (applyTargetBounds). A style
      // target out of its range is not clamped but said at its field: it changes the walk asked for.
      const clamped = asked !== null && !spec.optional && boundsKnown(spec) ? clampSetting(spec, text) : null;
      if (clamped?.clamped) {
        this.clampNotices.push(t('settingClamped', { field: t(spec.label), value: text.trim(), min: spec.min, max: spec.max, used: clamped.text }));
        text = clamped.text;
      }
      field(spec.name).value = text;
      field(spec.name).addEventListener('input', () => this.validate());
    }
    for (const text of this.clampNotices) notice(text);
    this.stepRange.addEventListener('input', () => {
      field('target').value = Number(this.stepRange.value).toFixed(2);
      this.validate();
    });
  }

  /** Whether a field holds something that is not a valid setting. */
  get invalid(): boolean {
    return Object.keys(this.errors).length > 0;
  }

  /** The clamp notices, once: a run started from the link says them again, later runs do not. */
  takeClampNotices(): string[] {
    return this.clampNotices.splice(0);
  }

  /** Reads and checks every field, showing inline messages; the settings if all are valid. */
  validate(): Settings | null {
    const values: Partial<Record<SettingName, number | null>> = {};
    for (const spec of Object.values(SPECS)) {
      const el = field(spec.name);
      const parsed = parseSetting(spec, el.value, t(spec.label));
      const err = byId(`e-${spec.name}`);
      if (isSettingError(parsed)) {
        this.errors[spec.name] = parsed;
        err.textContent = t(parsed.key, parsed.values);
        err.hidden = false;
        el.setAttribute('aria-invalid', 'true');
      } else {
        delete this.errors[spec.name];
        err.hidden = true;
        el.removeAttribute('aria-invalid');
        values[spec.name] = parsed;
      }
    }
    const target = values.target ?? undefined;
    if (target !== undefined) {
      this.stepRange.value = String(target);
      byId('step-out').textContent = `${target.toFixed(2)} m`;
    }
    for (const b of this.presets.querySelectorAll<HTMLButtonElement>('button')) b.classList.toggle('active', target !== undefined && Math.abs(Number(b.dataset.step) - target) < 1e-9);
    const formError = byId('form-error');
    formError.hidden = !this.invalid;
    formError.textContent = this.invalid ? t('errorFixInputs') : '';
    this.changed();
    return this.invalid ? null : (values as unknown as Settings);
  }

  /** The settings if every field is valid, without touching the form (read on every generation). */
  read(): Settings | null {
    const values: Partial<Record<SettingName, number | null>> = {};
    for (const spec of Object.values(SPECS)) {
      const parsed = parseSetting(spec, field(spec.name).value, '');
      if (isSettingError(parsed)) return null;
      values[spec.name] = parsed;
    }
    return values as unknown as Settings;
  }

  /** Puts settings into the fields (a restored run) and checks them. */
  fill(settings: Settings): Settings | null {
    for (const spec of Object.values(SPECS)) field(spec.name).value = shown(spec.name, settings[spec.name]);
    return this.validate();
  }

  /** Puts settings from a link's text into their fields, checked like typed input. */
  apply(text: Partial<Record<SettingName, string>>): Settings | null {
    for (const [name, value] of Object.entries(text) as [SettingName, string][]) field(name).value = value;
    return this.validate();
  }

  /** The kernel's `targetRange()` becomes the target's bounds; a target from the link is clamped
   *  to them like the other values, with a notice. */
  applyTargetBounds(range: [number, number]): void {
    const spec = SPECS.target;
    setTargetBounds(range);
    this.stepRange.min = spec.min.toFixed(2);
    this.stepRange.max = spec.max.toFixed(2);
    const text = this.fromQuery.target;
    const clamped = text === undefined ? null : clampSetting(spec, text);
    if (text !== undefined && clamped?.clamped) {
      this.notice(t('settingClamped', { field: t(spec.label), value: text.trim(), min: spec.min, max: spec.max, used: clamped.text }));
      field('target').value = clamped.text;
    }
  }

  /** The kernel's `styleRanges()` become the style targets' bounds (and the fields' hints); a
   *  value from the link outside them is said at its field when the form is checked. */
  applyStyleBounds(ranges: [number, number, number, number]): void {
    setStyleBounds(ranges);
    for (const name of ['cadence', 'kneeLift'] as const) field(name).placeholder = t('styleNatural', { min: SPECS[name].min, max: SPECS[name].max });
  }

  /** The paper's step lengths as preset buttons (the kernel's, once a worker reported them). */
  showPresets(steps: readonly number[]): void {
    this.presets.replaceChildren();
    for (const p of steps) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'preset';
      b.textContent = p.toFixed(2);
      b.dataset.step = String(p);
      b.addEventListener('click', () => {
        field('target').value = p.toFixed(2);
        this.validate();
      });
      this.presets.append(b);
    }
  }
}
