// The walker view's keys (web/walker/shared/view-keys.ts): which key does what, and which are left to the
// page and the browser (the e2e view test presses them on the page).
import { describe, expect, it } from 'vitest';
import { viewKeyAction } from '../../web/walker/shared/view-keys';

const press = (key: string, mods: { ctrlKey?: boolean; altKey?: boolean; metaKey?: boolean } = {}) => viewKeyAction({ key, ctrlKey: false, altKey: false, metaKey: false, ...mods });

describe('the view’s keys', () => {
  it('orbit with the arrows, zoom with + = and -, and reset with 0 or Home', () => {
    expect(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'].map((k) => press(k))).toEqual(['orbitLeft', 'orbitRight', 'orbitUp', 'orbitDown']);
    expect(['+', '=', '-'].map((k) => press(k))).toEqual(['zoomIn', 'zoomIn', 'zoomOut']);
    expect(['0', 'Home'].map((k) => press(k))).toEqual(['reset', 'reset']);
  });

  it('leave every other key, and the browser’s shortcuts (Ctrl or Meta and +, Alt and an arrow), to the page', () => {
    for (const key of ['Tab', 'Enter', ' ', 'Escape', 'PageDown', 'End', '1', 'a', 'constructor', 'toString']) expect(press(key), key).toBeNull();
    expect(press('+', { ctrlKey: true })).toBeNull();
    expect(press('0', { metaKey: true })).toBeNull();
    expect(press('ArrowLeft', { altKey: true })).toBeNull();
  });
});
