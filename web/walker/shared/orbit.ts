// The view's orbit, zoom and pan: three's OrbitControls, loaded when the view is first touched
// (a pointer or the wheel on it, or one of its keys), not with the first screen. Until then the
// camera only follows the walker, looking at the target as the controls would. In a worker the
// events that arrive while the controls load are kept and handed to them once they listen, so the
// first drag or turn of the wheel is not lost; on the page (no OffscreenCanvas) they load at once.
import type * as THREE from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ElementProxy, type ForwardedEvent } from './pointer-proxy';

const FORWARDED: readonly ForwardedEvent['type'][] = ['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'wheel'];

export class Orbit {
  /** What the camera looks at and orbits about; the controls' own target once they are loaded. */
  target: THREE.Vector3;
  private controls: OrbitControls | null = null;
  private loading: Promise<OrbitControls | null> | null = null;
  private disposed = false;
  /** The events that came while the controls loaded, and what hands them over once they listen. */
  private readonly kept: ForwardedEvent[] = [];
  private handOver: () => void = () => undefined;

  /** `events`: the element the controls listen on (the canvas on the page, a stand-in fed with
   *  the page's events in a worker); none, no orbit. `changed`: the camera moved. */
  constructor(
    private readonly camera: THREE.PerspectiveCamera,
    target: THREE.Vector3,
    private readonly events: HTMLElement | ElementProxy | undefined,
    private readonly changed: () => void,
  ) {
    this.target = target;
    if (!(events instanceof ElementProxy)) {
      if (events) void this.load();
      return;
    }
    // A press or the wheel starts the controls; from then on every event is kept, in order, until
    // they listen (a move or a release before any press means nothing to them).
    const keep = (e: ForwardedEvent): void => {
      if (e.type !== 'pointerdown' && e.type !== 'wheel' && !this.loading) return;
      this.kept.push(e);
      void this.load();
    };
    for (const type of FORWARDED) events.addEventListener(type, keep);
    this.handOver = () => {
      for (const type of FORWARDED) events.removeEventListener(type, keep);
      for (const k of this.kept.splice(0)) events.dispatch(k);
    };
  }

  /** Points the camera at the target, within the controls' limits once they are loaded. */
  update(): void {
    if (this.controls) this.controls.update();
    else this.camera.lookAt(this.target);
  }

  /** Runs `move` with the controls (loading them first if need be). */
  use(move: (controls: OrbitControls) => void): void {
    if (this.controls) {
      move(this.controls);
      return;
    }
    void this.load().then((c) => {
      if (c) move(c);
    });
  }

  dispose(): void {
    this.disposed = true;
    this.controls?.dispose();
  }

  private load(): Promise<OrbitControls | null> {
    this.loading ??= import('three/examples/jsm/controls/OrbitControls.js').then(({ OrbitControls }) => {
      if (this.disposed) return null;
      const controls = new OrbitControls(this.camera, (this.events ?? null) as HTMLElement | null);
      controls.enabled = this.events !== undefined;
      controls.minDistance = 0.8;
      controls.maxDistance = 30;
      controls.maxPolarAngle = Math.PI / 2 - 0.02;
      controls.target.copy(this.target);
      this.target = controls.target;
      controls.addEventListener('change', this.changed);
      controls.update();
      this.controls = controls;
      this.handOver();
      this.changed();
      return controls;
    });
    return this.loading;
  }
}
