// The run's history (web/evolve/page/history.ts): every generation it is given, as points, in columns
// sized once for the run; exclusion counts by code; a saved run restored and continued.
import { describe, expect, it } from 'vitest';
import { EXCLUSION_CODES, RunHistory, type HistoryPoint } from '../../web/evolve/page/history';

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

  it('makes room for a run that went on past its end, keeping what it holds', () => {
    const h = new RunHistory(3);
    for (let g = 0; g < 3; g++) h.push(point(g, { excluded: [1, 0, g] }));
    h.reserve(2);
    expect(h.capacity).toBe(3);
    h.reserve(23);
    expect(h.capacity).toBe(23);
    for (let g = 3; g < 23; g++) h.push(point(g));
    expect(h.points().slice(0, 3)).toEqual([0, 1, 2].map((g) => point(g, { excluded: g === 0 ? [1] : [1, 0, g] })));
    expect(h.at(22)).toEqual(point(22));
    expect(() => h.push(point(23))).toThrow(/full/);
  });
});
