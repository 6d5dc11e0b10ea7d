// The walker view from the keyboard: with the view focused, the arrow keys orbit the camera, + and
// - zoom, 0 or Home puts it back. The keys are read on the page and sent to the scene as moves,
// the same call whether it renders in a worker or on the page. three's own key listener
// (`OrbitControls.listenToKeyEvents`) pans with the bare arrow keys, so it is not used.

/** One key's move of the camera about its target (scene.ts `WalkerScene.nudge`). */
export type ViewMove = 'orbitLeft' | 'orbitRight' | 'orbitUp' | 'orbitDown' | 'zoomIn' | 'zoomOut';

/** What a key does to the view: a move, or back to the default view (the Reset view button). */
export type ViewKeyAction = ViewMove | 'reset';

const KEYS: Record<string, ViewKeyAction> = {
  ArrowLeft: 'orbitLeft',
  ArrowRight: 'orbitRight',
  ArrowUp: 'orbitUp',
  ArrowDown: 'orbitDown',
  '+': 'zoomIn',
  '=': 'zoomIn',
  '-': 'zoomOut',
  '0': 'reset',
  Home: 'reset',
};

/** The view's action for a key, or null for a key it leaves to the page. With Ctrl, Alt or Meta
 *  held it is the browser's or the system's (Ctrl and + zooms the page); Shift is not, since +
 *  needs it on many keyboards. */
export function viewKeyAction(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'altKey' | 'metaKey'>): ViewKeyAction | null {
  if (e.ctrlKey || e.altKey || e.metaKey) return null;
  return Object.hasOwn(KEYS, e.key) ? KEYS[e.key]! : null;
}

/** Calls `act` for each of the view's keys pressed while `canvas` has focus, and keeps those keys
 *  from scrolling the page; every other key (Tab among them) goes on as usual. Returns a function
 *  that stops. */
export function listenViewKeys(canvas: HTMLElement, act: (action: ViewKeyAction) => void): () => void {
  const down = (e: KeyboardEvent): void => {
    const action = viewKeyAction(e);
    if (action === null) return;
    e.preventDefault();
    act(action);
  };
  canvas.addEventListener('keydown', down);
  return () => canvas.removeEventListener('keydown', down);
}
