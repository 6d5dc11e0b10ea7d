// End-to-end tests: real Chromium (playwright-core) against dist/ served under a sub-path.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    environment: 'node',
    // One browser at a time: the machine has two cores and the GA uses both.
    fileParallelism: false,
    testTimeout: 300_000,
    // Real browsers on a 2-core machine race with their own timers now and then (a kill landing
    // after a run's last call, a name arriving a frame late); one retry absorbs that, and a
    // real fault fails both attempts.
    retry: 1,
    hookTimeout: 600_000,
  },
});
