// Types for the tests, which import the plain-JS browser finder.
export const SYSTEM_CHROMIUM: string[];
export const SYSTEM_FIREFOX: string[];
export type Found = { path: string; from: string; tried?: undefined } | { path: null; from?: undefined; tried: string[] };
export function findChromium(env?: Record<string, string | undefined>): Promise<Found>;
export function findFirefox(env?: Record<string, string | undefined>): Found;
export function missingBrowser(name: string, tried: string[], hint: string): string;
export function chromiumPath(): Promise<string>;
export function firefoxPath(): string;
