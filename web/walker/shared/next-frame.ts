// The frame clock of a worker that draws a 3D scene (the main view's and the lineup's):
// dedicated workers have requestAnimationFrame where OffscreenCanvas is supported; else a timer.

type FrameCallback = (time: number) => void;
const scope = self as unknown as { requestAnimationFrame?: (cb: FrameCallback) => number };

/** Calls `cb` at the next frame with its time (ms). */
export function nextFrame(cb: FrameCallback): void {
  if (scope.requestAnimationFrame) scope.requestAnimationFrame(cb);
  else setTimeout(() => cb(performance.now()), 16);
}
