//! The step loop allocates nothing: evaluating a genome (thousands of physics steps) makes no
//! heap allocation at all, counted by a global allocator that wraps the system one.

use kernel::genome::Genome;
use kernel::rng::SplitMix64;
use kernel::Settings;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn evaluating_a_genome_allocates_nothing() {
    let settings = Settings::new(0.5, 10.0);
    let genomes: Vec<Genome> = (0..200).map(|i| Genome::random(&mut SplitMix64::stream(3, 0, i))).collect();
    // Warm up anything lazily initialised outside the kernel (the test harness, stdout).
    let _ = kernel::evaluate(&genomes[0], &settings);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut steps = 0.0;
    for g in &genomes {
        steps += kernel::evaluate(g, &settings).time * 240.0;
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(steps > 10_000.0, "the loop really ran ({steps} steps)");
    assert_eq!(after - before, 0, "allocations during {steps} physics steps");
}
