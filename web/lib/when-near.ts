// A view below the first screen starts when it is first needed: when it comes within a screen's
// height of the viewport (so it is drawn before it is seen), or when it is asked to draw (a run's
// first point, a PNG), whichever comes first. So the first screen loads only what it shows.
// Distances are measured on the page's settled layout: while the page is still putting itself
// together (the walker view starting, a phone's cards moving into their order) a card far down
// may briefly sit near the top, and would load for nothing.

/** When distances start to count (`holdNearUntil`); at once on a page that never says. */
let settled: Promise<void> = Promise.resolve();

/** Views made after this call (and before the next) watch their distance from the viewport only
 *  once `layout` has settled (resolved or failed), a task later. */
export function holdNearUntil(layout: Promise<unknown>): void {
  const later = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));
  settled = layout.then(later, later);
}

/** `near` resolves once `element` is within a screen's height of the viewport, or once `now()`
 *  is called. */
export function whenNear(element: Element): { near: Promise<void>; now: () => void } {
  let go: () => void = () => undefined;
  const near = new Promise<void>((resolve) => (go = resolve));
  if (typeof IntersectionObserver === 'undefined') {
    go();
    return { near, now: () => undefined };
  }
  let done = false;
  const observer = new IntersectionObserver(
    (entries) => {
      if (entries.some((e) => e.isIntersecting)) now();
    },
    { rootMargin: '100% 0px' },
  );
  const now = (): void => {
    done = true;
    observer.disconnect();
    go();
  };
  void settled.then(() => {
    if (!done) observer.observe(element);
  });
  return { near, now };
}
