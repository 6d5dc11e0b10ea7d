// What the walker's scene reports of itself: its playback clock (the view bar, the export's
// recording, the tests) and its camera and framing (the tests). Apart from the scene so the page
// reads these without three.js; and the parts of the walker a view marks (the network view's
// node pointed at).

/** What the page shows over the view (time, stance foot), sent back from the scene. */
export interface Playback {
  hasGait: boolean;
  time: number;
  /** The frame clock (ms, the drawing thread's `performance.now()`) of the frame that put the
   *  walk at `time`: read with it in one report, so the two always belong together. */
  clock: number;
  duration: number;
  stance: 'L' | 'R';
  playing: boolean;
  /** Playback speed (1: real time; 0.25: slow motion). */
  speed: number;
  /** The shown walk's footprints in all (the kernel's steps and faults), and how many are down. */
  footprints: { steps: number; faults: number; shown: number };
  /** Where playback is in the left leg's stride (0..1 from its heel strike), null outside one. */
  phase: number | null;
  view: ViewReport;
}

/** What the camera shows: the walker's projected height over the view's, and the camera's
 *  distance and angles about its target (the e2e tests check framing, orbit and zoom). */
export interface ViewReport {
  walkerHeightFraction: number;
  distance: number;
  /** Angle about the vertical axis from the side view (rad), and height above the ground plane. */
  azimuth: number;
  elevation: number;
  /** Whether the camera is where Reset view puts it. */
  isDefault: boolean;
  /** The smallest step-length label in view: its text's height on screen (CSS px, the font's
   *  size), null while none is (the e2e test holds a phone's to a readable size). */
  stepLabelPx: number | null;
  /** How many step-length labels in view overlap the walker's outline on screen (its bounding
   *  box's projection): 0, or labels cover the walker. */
  stepLabelsOverWalker: number;
  /** Every text label drawn in the view (metre marks, the step lengths shown): its box in CSS
   *  px from the view's top left, as last drawn (the e2e test holds them apart). */
  labels: readonly { text: string; x: number; y: number; width: number; height: number }[];
  /** The joint or foot marked for the network view's node pointed at ("0:foot": left foot), or null. */
  mark: string | null;
}

/** A part of the walker: a joint or the foot of one leg (0 left, 1 right), marked on the walker
 *  while the network view's node of it is pointed at. */
export interface WalkerPart {
  leg: 0 | 1;
  joint: 'hip' | 'knee' | 'foot';
}
