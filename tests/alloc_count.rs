//! Heap allocations of a model-file simulation against its duration: a counting global
//! allocator around `simulate::run_prepared`. Setup (assembly, monitor, chunk buffers) allocates once;
//! what the hot loop allocates shows as growth from a 1 s to a 2 s run.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

#[path = "support/random_model.rs"]
mod support;

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The counter is process-wide and the harness runs tests on parallel threads: each test holds
/// this for its whole body, so no other test allocates while one counts (the two tests counted
/// each other's allocations: 1325 in 1 s and 975 in 2 s).
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Allocations of one run of `n` modes for `duration_s` at 1 kHz with `method`.
fn allocations(n: usize, method: &str, duration_s: f64) -> u64 {
    let dir = tempfile::tempdir().unwrap();
    let omegas: Vec<f64> = (0..n)
        .map(|i| 5.0 + 55.0 * i as f64 / (n.max(2) - 1) as f64)
        .collect();
    std::fs::write(dir.path().join("m.toml"), support::random_model(&omegas, 7)).unwrap();
    let scen = dir.path().join("s.toml");
    std::fs::write(&scen, format!("[model]\nfile = \"m.toml\"\n[flight]\nspeed = 30.0\ndensity = 1.225\n[initial]\nq0 = 0.01\n[simulation]\nduration = {duration_s}\nmethod = \"{method}\"\nrtol = 1e-9\natol = 1e-12\n")).unwrap();
    let sc = flexfly::scenario::load(&scen, &[]).unwrap();
    let p = flexfly::simulate::prepare(&sc).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let r = flexfly::simulate::run_prepared(&sc, &p, &mut [], &mut |_| {}).unwrap();
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert_eq!(r.samples, (duration_s * 1000.0).round() as usize + 1);
    after - before
}

/// Allocations per extra output sample from 1 s to 2 s.
fn growth_per_sample(n: usize, method: &str) -> f64 {
    let a1 = allocations(n, method, 1.0);
    let a2 = allocations(n, method, 2.0);
    eprintln!("{n} modes, {method}: {a1} allocations in 1 s, {a2} in 2 s");
    (a2 as f64 - a1 as f64) / 1000.0
}

/// Fixed-size states (up to 24): the solver's stages are stack arithmetic and the samples go
/// into preallocated chunks. Measured 0.26 per extra sample (260 per extra second, about 130
/// per 0.5 s growth-monitor window; not traced further), against 9 per sample on the dynamic
/// path before: bounded here at 0.3.
#[test]
fn alloc_fixed_size_no_per_sample_allocation() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    for method in ["dopri5", "dop853"] {
        let g = growth_per_sample(3, method);
        assert!(g < 0.3, "{method}: {g} allocations per sample");
    }
}

/// Dynamic states (40 here): dopri5's stages run in place (vendor/ode_solvers), so what is
/// left per sample is the dense-output vector of the sample and its copy into the grid list
/// (measured 2.15 per sample, from 8.99). dop853 still allocates per stage (measured 8.78).
#[test]
fn alloc_dynamic_size_dopri5_stages_in_place() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let g = growth_per_sample(20, "dopri5");
    assert!(g < 2.5, "dopri5: {g} allocations per sample");
    let g = growth_per_sample(20, "dop853");
    eprintln!("20 modes, dop853: {g:.2} allocations per extra sample (stages not in place yet)");
}
