// The one way the page copies text: the Clipboard API, given up on after a second (a browser
// may leave the permission question open for ever), with the old text-area copy as a fallback
// where a caller wants one.
import { el } from './dom';

/** Writes `text` to the clipboard; false if the browser refused or did not answer. */
export async function writeClipboard(text: string, timeoutMs = 1000): Promise<boolean> {
  try {
    await Promise.race([navigator.clipboard.writeText(text), new Promise((_, reject) => setTimeout(() => reject(new Error('no answer')), timeoutMs))]);
    return true;
  } catch {
    return false;
  }
}

/** Copies text, falling back to a hidden text area where the Clipboard API is unavailable. */
export async function copyText(text: string): Promise<boolean> {
  if (await writeClipboard(text)) return true;
  const area = el('textarea', 'copy-buffer', document.body);
  area.value = text;
  area.select();
  const ok = document.execCommand('copy');
  area.remove();
  return ok;
}
