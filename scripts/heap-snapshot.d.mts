// Types for the e2e tests, which import the plain-JS heap snapshot summary.
import type { CDPSession } from 'playwright-core';

export interface HeapSummary {
  /** Bytes of V8's compiled code and bytecode, and of everything else. */
  code: number;
  other: number;
  /** Nodes by kind ("object:Promise", ...): how many and their bytes. */
  byKind: Map<string, { count: number; size: number }>;
  /** The snapshot itself (JSON, for Chromium's memory panel). */
  text: string;
}
export function heapSnapshot(cdp: CDPSession): Promise<HeapSummary>;
