// What paper mode tells the page as it starts and stops: kept apart from the card so the page's
// progress line can listen before the card's code has loaded.

/** Dispatched on `document` when paper mode starts or stops (detail: its state). */
export const PAPER_STATE_EVENT = 'sanwalk:paper-state';
