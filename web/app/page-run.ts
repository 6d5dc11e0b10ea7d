// The run the page shows: its settings (the form's until a run starts, a link's when one set
// them) and its latest generation event. Progress, the metrics and share read it; the run's
// controls write it.
import type { GenerationEvent } from '../evolve/page/run-controller';
import type { Settings } from '../evolve/shared/settings';

export class PageRun {
  /** The settings of the run on show, or of the next one (null while the form is invalid). */
  settings: Settings | null = null;
  /** The latest generation of this page's run (null before one, after Reset). */
  last: GenerationEvent | null = null;
  /** The paper mode's state ('running' while it runs beside the page's run). */
  paperState = 'idle';
}
