// "Evolve from here": a run whose generation 0 is the usual `initialPopulation(seed, pop)` with
// individual 0 replaced by the shared genome; every later generation is bred by the kernel as
// in any run. Only bytes are moved here (no maths), so the run is as deterministic as any other.

/** Generation 0 of a run seeded with `genome` (a copy; `population` is not changed). */
export function seededPopulation(population: Uint8Array, genome: Uint8Array, genomeBytes: number): Uint8Array {
  if (genome.length !== genomeBytes) throw new RangeError(`a genome has ${genomeBytes} bytes, got ${genome.length}`);
  if (population.length < genomeBytes || population.length % genomeBytes !== 0) throw new RangeError(`a population of ${population.length} bytes is not whole genomes of ${genomeBytes}`);
  const out = population.slice();
  out.set(genome, 0);
  return out;
}
