// The frame clock of a worker that draws a 3D scene (the main view's and the lineup's):
// dedicated workers have requestAnimationFrame where OffscreenCanvas is supported; else a timer.

type FrameCallback = (time: number) => void;
const scope = self as unknown as { requestAnimationFrame?: (cb: FrameCallback) => number };

/** Calls `cb` at the next frame with its time (ms). */
export function nextFrame(cb: FrameCallback): void {
  if (scope.requestAnimationFrame) scope.requestAnimationFrame(cb);
  else setTimeout(() => cb(performance.now()), 16);
}

/** The longest step the clock takes between two frames (s). Playback follows the clock, so a
 *  slow renderer (ten frames a second, or fewer) plays the walk at its real pace with fewer
 *  frames; only a longer gap (a tab in the background, a debugger's pause) is cut to this,
 *  so the walk does not leap ahead when the page is seen again. */
export const MAX_FRAME_SECONDS = 0.5;

/** The seconds of clock between the frames at `last` and `now` (ms), as playback takes them. */
export function frameSeconds(now: number, last: number): number {
  return Math.min(MAX_FRAME_SECONDS, Math.max(0, (now - last) / 1000));
}
