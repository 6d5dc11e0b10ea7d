// A small DOM helper shared by the page's panels (export menu, gallery, paper mode, chart).

/** A new `tag` element with `className`, appended to `parent` if given. */
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, className: string, parent?: HTMLElement): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  parent?.append(e);
  return e;
}
