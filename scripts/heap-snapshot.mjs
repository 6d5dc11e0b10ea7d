// A heap snapshot of a page over CDP, summed by kind of node ("object:Promise", "code:system /
// InstructionStream", ...), after a forced garbage collection: for `npm run heap` and for the
// e2e memory test. `code` sums V8's compiled code and bytecode; `other` is everything else.

/** @param {{ send(method: string, params?: object): Promise<any>, on(event: string, fn: (e: any) => void): void, off(event: string, fn: (e: any) => void): void }} cdp */
export async function heapSnapshot(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const chunks = [];
  const onChunk = (e) => chunks.push(e.chunk);
  cdp.on('HeapProfiler.addHeapSnapshotChunk', onChunk);
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  cdp.off('HeapProfiler.addHeapSnapshotChunk', onChunk);
  const text = chunks.join('');
  const snap = JSON.parse(text);
  const fields = snap.snapshot.meta.node_fields;
  const types = snap.snapshot.meta.node_types[0];
  const typeAt = fields.indexOf('type');
  const nameAt = fields.indexOf('name');
  const sizeAt = fields.indexOf('self_size');
  let code = 0;
  let other = 0;
  /** @type {Map<string, { count: number, size: number }>} */
  const byKind = new Map();
  for (let i = 0; i < snap.nodes.length; i += fields.length) {
    const type = types[snap.nodes[i + typeAt]];
    const size = snap.nodes[i + sizeAt];
    if (type === 'code') code += size;
    else other += size;
    const key = `${type}:${String(snap.strings[snap.nodes[i + nameAt]]).slice(0, 60)}`;
    const kind = byKind.get(key) ?? { count: 0, size: 0 };
    kind.count++;
    kind.size += size;
    byKind.set(key, kind);
  }
  return { code, other, byKind, text };
}
