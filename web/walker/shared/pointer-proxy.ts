// Orbit, zoom and pan for a scene drawn in a worker. three's OrbitControls listens on a DOM
// element, which a worker has none of; rather than move the main view's rendering back to the
// page (software WebGL would then block the page's main thread, the reason the view renders in a
// worker), the page forwards the few pointer and wheel fields OrbitControls reads, and the worker
// hands them to a stand-in element. The page backend (no OffscreenCanvas) uses the real canvas.

/** The fields of a pointer or wheel event OrbitControls reads, relative to the canvas. */
export interface ForwardedEvent {
  type: 'pointerdown' | 'pointermove' | 'pointerup' | 'pointercancel' | 'wheel';
  pointerId: number;
  pointerType: string;
  button: number;
  clientX: number;
  clientY: number;
  pageX: number;
  pageY: number;
  deltaX: number;
  deltaY: number;
  deltaMode: number;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
}

type Listener = (event: ForwardedEvent & { preventDefault(): void; stopPropagation(): void }) => void;

/** What OrbitControls needs of its element, in a worker: listeners, a size, a style, and a
 *  document to listen on while a pointer is down (itself). */
export class ElementProxy {
  readonly style: Record<string, string> = {};
  clientWidth = 1;
  clientHeight = 1;
  private readonly listeners = new Map<string, Set<Listener>>();

  get ownerDocument(): ElementProxy {
    return this;
  }

  addEventListener(type: string, listener: Listener): void {
    const set = this.listeners.get(type) ?? new Set<Listener>();
    this.listeners.set(type, set);
    set.add(listener);
  }

  removeEventListener(type: string, listener: Listener): void {
    this.listeners.get(type)?.delete(listener);
  }

  setPointerCapture(): void {}
  releasePointerCapture(): void {}

  getBoundingClientRect(): { left: number; top: number; width: number; height: number; right: number; bottom: number; x: number; y: number } {
    return { left: 0, top: 0, x: 0, y: 0, width: this.clientWidth, height: this.clientHeight, right: this.clientWidth, bottom: this.clientHeight };
  }

  setSize(width: number, height: number): void {
    this.clientWidth = width;
    this.clientHeight = height;
  }

  dispatch(event: ForwardedEvent): void {
    const e = { ...event, preventDefault: () => undefined, stopPropagation: () => undefined };
    for (const listener of [...(this.listeners.get(event.type) ?? [])]) listener(e);
  }
}

/** On the page: sends the canvas's pointer and wheel events to `send` (the worker); returns a
 *  function that stops. The canvas captures the pointer, so a drag continues outside it. */
export function forwardPointerEvents(canvas: HTMLCanvasElement, send: (event: ForwardedEvent) => void): () => void {
  const forward = (e: PointerEvent | WheelEvent): void => {
    const rect = canvas.getBoundingClientRect();
    const wheel = e instanceof WheelEvent;
    send({
      type: e.type as ForwardedEvent['type'],
      pointerId: wheel ? 0 : (e as PointerEvent).pointerId,
      pointerType: wheel ? 'mouse' : (e as PointerEvent).pointerType,
      button: e.button,
      clientX: e.clientX - rect.left,
      clientY: e.clientY - rect.top,
      pageX: e.clientX - rect.left,
      pageY: e.clientY - rect.top,
      deltaX: wheel ? e.deltaX : 0,
      deltaY: wheel ? e.deltaY : 0,
      deltaMode: wheel ? e.deltaMode : 0,
      ctrlKey: e.ctrlKey,
      metaKey: e.metaKey,
      shiftKey: e.shiftKey,
    });
  };
  const down = (e: PointerEvent): void => {
    canvas.setPointerCapture(e.pointerId);
    forward(e);
  };
  const move = (e: PointerEvent): void => {
    if (canvas.hasPointerCapture(e.pointerId)) forward(e);
  };
  const up = (e: PointerEvent): void => {
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    forward(e);
  };
  const wheel = (e: WheelEvent): void => {
    e.preventDefault();
    forward(e);
  };
  const menu = (e: Event): void => e.preventDefault();
  canvas.style.touchAction = 'none';
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('contextmenu', menu);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('contextmenu', menu);
  };
}
