// End-to-end tests: real Chromium (playwright-core) against dist/ served under a sub-path.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    environment: 'node',
    // One browser at a time: the machine has two cores and the GA uses both.
    fileParallelism: false,
    testTimeout: 300_000,
    // No retry: a test that fails once has found a race, and the race is fixed, not retried.
    hookTimeout: 600_000,
  },
});
