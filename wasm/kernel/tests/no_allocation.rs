//! The step loop allocates nothing: evaluating a genome (thousands of physics steps) makes no
//! heap allocation at all, counted by a global allocator that wraps the system one. Only the
//! measuring thread counts: the test harness allocates on its own threads meanwhile.

use kernel::genome::Genome;
use kernel::rng::SplitMix64;
use kernel::Settings;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static MEASURING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if MEASURING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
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
    MEASURING.with(|m| m.set(true));
    let mut steps = 0.0;
    for g in &genomes {
        steps += kernel::evaluate(g, &settings).time * 240.0;
    }
    MEASURING.with(|m| m.set(false));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    // The counter itself counts: one allocation on this thread is seen.
    MEASURING.with(|m| m.set(true));
    drop(Vec::<u8>::with_capacity(16));
    MEASURING.with(|m| m.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), after + 1);
    assert!(steps > 10_000.0, "the loop really ran ({steps} steps)");
    assert_eq!(after - before, 0, "allocations during {steps} physics steps");
}
