// The run's history (web/engine/history.ts): every generation it is given, as points, in columns
// sized once for the run; exclusion counts by code; a saved run restored and continued.
import { describe, expect, it } from 'vitest';
import { EXCLUSION_CODES, RunHistory, type HistoryPoint } from '../../web/engine/history';

function point(g: number, over: Partial<HistoryPoint> = {}): HistoryPoint {
  return { generation: g, best: 1 + g / 10, mean: g / 20, stepLength: 0.3 + g / 100, distance: 10 + g, excluded: [5, 0, 2], archived: Math.floor(g / 3), ...over };
}

describe('run history', () => {
  it('gives back every generation it was given, as points', () => {
    const h = new RunHistory(50);
    for (let g = 0; g < 50; g++) h.push(point(g));
    expect(h.length).toBe(50);
    for (let g = 0; g < 50; g++) expect(h.at(g)).toEqual(point(g));
    expect(h.points(20)).toEqual(Array.from({ length: 20 }, (_, g) => point(g)));
  });

  it('keeps exclusion counts by code, as long as the highest code that occurred', () => {
    const h = new RunHistory(3);
    h.push(point(0, { excluded: [10] }));
    h.push(point(1, { excluded: [3, 0, 0, 0, 7] }));
    // A code past the row's room is a kernel bug: counted as not excluded, not dropped.
    h.push(point(2, { excluded: [...new Array<number>(EXCLUSION_CODES).fill(0), 4] }));
    expect(h.at(0).excluded).toEqual([10]);
    expect(h.at(1).excluded).toEqual([3, 0, 0, 0, 7]);
    expect(h.at(2).excluded).toEqual([4]);
  });

  it('restores a saved run and goes on from it', () => {
    const saved = Array.from({ length: 7 }, (_, g) => point(g));
    const h = RunHistory.from(saved, 10);
    h.push(point(7));
    expect(h.points()).toEqual([...saved, point(7)]);
  });

  it('refuses generations out of order and past the run', () => {
    const h = new RunHistory(2);
    expect(() => h.push(point(1))).toThrow(/expected generation 0/);
    h.push(point(0));
    h.push(point(1));
    expect(() => h.push(point(2))).toThrow(/full/);
    expect(() => h.at(2)).toThrow(RangeError);
  });
});
