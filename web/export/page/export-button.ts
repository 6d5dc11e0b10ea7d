// The Export button in the view card's header, on the first screen; the menu it opens (menu.ts,
// with video.ts and formats.ts) is not, so its code loads when first needed (lib/lazy-part.ts):
// as a pointer or the focus comes to the button, or on its first opening. Opened before the
// code is in, the panel says it is loading and fills once it is; if the code cannot load, the
// panel says so.
import { el } from '../../lib/dom';
import { onLangChange, t } from '../../lib/i18n';
import { lazyPart } from '../../lib/lazy-part';
import type { ExportHooks } from './menu';
import './export-button.css';

/** Builds the Export button into `host` (the view card's header). */
export function mountExportButton(host: HTMLElement, hooks: ExportHooks): void {
  const menu = el('details', 'export-menu', host);
  menu.id = 'export-menu';
  const summary = el('summary', 'export-summary', menu);
  const panel = el('div', 'export-panel', menu);
  const loading = el('p', 'export-loading', panel);
  loading.setAttribute('role', 'status');
  let failed = false;
  const relabel = (): void => {
    summary.textContent = t('export');
    loading.textContent = t(failed ? 'partLoadFailed' : 'exportLoading');
  };
  relabel();
  onLangChange(relabel);
  const part = lazyPart(
    () =>
      import('./menu').then((m) => {
        loading.remove();
        m.mountExportMenu({ menu, summary, panel }, hooks);
      }),
    {
      hint: menu,
      failed: () => {
        failed = true;
        loading.classList.add('export-load-failed');
        relabel();
      },
    },
  );
  menu.addEventListener('toggle', () => {
    if (menu.open) void part.get().catch(() => undefined);
  });
}
