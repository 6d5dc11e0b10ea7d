// The walker's colours, apart from its three.js figure (figure.ts) so the page's legend
// (view-bar.ts) names them without loading three.js on the main thread, which draws nothing.

/** Left leg: the gait-cycle chart's left colour (blue), so chart and view read alike. */
export const LEFT_LEG_COLOR = 0x1f6feb;
/** Right leg: the chart's right hue (orange; the e2e pixel test looks for it). */
export const RIGHT_LEG_COLOR = 0xff5a1f;
export const BODY_COLOR = 0x7d8899;
