// A view below the first screen starts when it is first needed: when it comes within a screen's
// height of the viewport (so it is drawn before it is seen), or when it is asked to draw (a run's
// first point, a PNG), whichever comes first. So the first screen loads only what it shows.

/** `near` resolves once `element` is within a screen's height of the viewport, or once `now()`
 *  is called. */
export function whenNear(element: Element): { near: Promise<void>; now: () => void } {
  let go: () => void = () => undefined;
  const near = new Promise<void>((resolve) => (go = resolve));
  if (typeof IntersectionObserver === 'undefined') {
    go();
    return { near, now: () => undefined };
  }
  const observer = new IntersectionObserver(
    (entries) => {
      if (entries.some((e) => e.isIntersecting)) now();
    },
    { rootMargin: '100% 0px' },
  );
  const now = (): void => {
    observer.disconnect();
    go();
  };
  observer.observe(element);
  return { near, now };
}
