//! 10,000 instantiate / set up / initialize / step / free cycles of
//! libfoldingwing.so do not grow the process: what an instance allocates
//! (its table index, FMU states, log buffers, the integrator's state) goes
//! back when it is freed.
//!
//! The resident set size comes from /proc/self/statm. This file holds one
//! test in the default suite, so that no other test allocates in this
//! process meanwhile (and one ignored, to be run alone).
#![cfg(all(
    feature = "fmi-export",
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

mod common;

use foldingwing::master::{Fmu, Options};

/// The page size, from the auxiliary vector (AT_PAGESZ = 6).
fn page_size() -> usize {
    let auxv = std::fs::read("/proc/self/auxv").expect("/proc/self/auxv");
    auxv.chunks_exact(16)
        .map(|e| {
            let word = |b: &[u8]| u64::from_ne_bytes(b.try_into().unwrap());
            (word(&e[..8]), word(&e[8..]))
        })
        .find(|&(key, _)| key == 6)
        .map_or(4096, |(_, value)| value as usize)
}

/// Resident set size in bytes (the second field of /proc/self/statm, in
/// pages).
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: usize = statm
        .split_whitespace()
        .nth(1)
        .and_then(|f| f.parse().ok())
        .expect("statm's resident field");
    pages * page_size()
}

/// One life of an instance: instantiate, set up, initialize, a step that
/// fires the charge and integrates the start of the deployment, an FMU
/// state taken, serialized, restored and freed, a refused call (which logs
/// an error), free.
/// With `aero` (the options that hand the FMU its database) the
/// out-of-plane aeroelastic model runs too: the instance takes the
/// process-wide database and structure, and allocates its own state, the
/// step's exponential and the output maps.
fn cycle(fmu: &Fmu, aero: Option<&Options>, i: usize) {
    let wing = match aero {
        Some(o) => fmu.instantiate_with("cycle", o),
        None => fmu.instantiate("cycle"),
    }
    .expect("fmi2Instantiate");
    wing.set("V", 100.0 + (i % 7) as f64).unwrap();
    // Start just before the charge fires (4.2 ms), so that one step of
    // 1 ms integrates the first 0.8 ms of motion.
    wing.initialize(0.004, None).unwrap();
    assert_eq!(common::aeroelastic_active(&wing), aero.is_some());
    wing.do_step(0.004, 1e-3).unwrap();
    let s = wing.get_state().unwrap();
    let bytes = wing.serialize_state(&s).unwrap();
    let s2 = wing.deserialize_state(&bytes).unwrap();
    wing.set_state(&s2).unwrap();
    wing.free_state(s2).unwrap();
    // `s` is left for fmi2FreeInstance to free.
    assert!(wing.set("rho", -1.0).is_err());
    assert!(wing.get("theta1").unwrap() > 0.0);
    wing.terminate().unwrap();
}

/// `cycles` cycles after `warm_up` ones; asserts and reports the growth.
fn cycles_do_not_grow_the_process(aero: Option<&Options>, warm_up: usize, cycles: usize) {
    let fmu = common::load();
    // Warm-up: the allocator's arenas, the loader's and the std's lazy
    // buffers (and the process-wide database) reach their steady size.
    for i in 0..warm_up {
        cycle(&fmu, aero, i);
    }
    let before = resident_bytes();
    for i in 0..cycles {
        cycle(&fmu, aero, i);
    }
    let after = resident_bytes();
    let growth = after.saturating_sub(before);
    eprintln!(
        "aeroelastic model {}: RSS before {before} B, after {after} B, growth {growth} B over {cycles} cycles",
        if aero.is_some() { "on" } else { "off" }
    );
    // A leak of even 100 bytes per cycle would show as 1 MB over 10,000
    // cycles (one of the aeroelastic step's matrices, 0.6 MB, at once).
    assert!(
        growth < 512 * 1024,
        "the process grew by {growth} bytes over {cycles} cycles ({} B per cycle)",
        growth / cycles
    );
}

/// Whether a file named `libfoldingwing.so` is mapped into this process.
fn library_mapped() -> bool {
    std::fs::read_to_string("/proc/self/maps")
        .expect("/proc/self/maps")
        .lines()
        .any(|l| l.ends_with("/libfoldingwing.so"))
}

/// glibc's `struct mallinfo2` (glibc 2.33 and later).
#[repr(C)]
struct MallInfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> MallInfo2;
}

/// Bytes the C heap has handed out and not had back (blocks in use in the
/// arenas plus mmapped blocks). The library allocates with the same
/// malloc. Unlike the resident set, this does not depend on when the
/// allocator returns freed memory to the system (glibc raises its mmap
/// threshold after a large block is freed: later ones then stay resident).
fn heap_in_use() -> usize {
    // SAFETY: mallinfo2 takes no arguments and returns a plain struct.
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

/// Loads the library, runs a cycle with the aeroelastic model (which fills
/// the process-wide caches of the database and the structure, some 28 MB),
/// unloads it, `loads` times: a host that loads the FMU afresh for every
/// simulation (fmpy's `simulate_fmu`) must not lose the caches at each
/// unload. The library empties them in its ELF destructor; before it did,
/// valgrind reported them lost at `dlclose` and the heap grew by their
/// size per load.
fn reloads_do_not_grow_the_heap(options: &foldingwing::master::Options, loads: usize) {
    let life = |i: usize| {
        let fmu = common::load();
        cycle(&fmu, Some(options), i);
        drop(fmu);
        !library_mapped()
    };
    // Warm-up: the loader's and the std's lazy buffers.
    let mut unloaded = life(0) & life(1);
    let (heap_before, rss_before) = (heap_in_use(), resident_bytes());
    for i in 0..loads {
        unloaded &= life(i + 2);
    }
    let (heap_after, rss_after) = (heap_in_use(), resident_bytes());
    let growth = heap_after.saturating_sub(heap_before);
    eprintln!(
        "library loaded and unloaded {loads} times with the aeroelastic model: heap in use before \
         {heap_before} B, after {heap_after} B, growth {growth} B (RSS {rss_before} B, then \
         {rss_after} B; unmapped at each unload: {unloaded})"
    );
    if !unloaded {
        // The loader kept the library (a thread-local destructor pins it,
        // say): then its caches are still reachable, and nothing is lost.
        eprintln!("NOTE: the loader did not unmap libfoldingwing.so; the reload check is moot");
    }
    // The caches are some 28 MB, lost at every unload without the
    // destructor (8 loads grew the process by 218 MB).
    assert!(
        growth < 1024 * 1024,
        "the heap grew by {growth} bytes over {loads} loads ({} B per load)",
        growth / loads
    );
}

#[test]
fn ten_thousand_instance_cycles_do_not_grow_the_process() {
    cycles_do_not_grow_the_process(None, 500, 10_000);
    // With the out-of-plane model, fewer in the default suite: each cycle
    // computes a step's exponential (the ignored test below runs 10,000).
    if let Some(options) = common::aero_options() {
        cycles_do_not_grow_the_process(Some(&options), 200, 500);
        reloads_do_not_grow_the_heap(&options, 12);
    }
}

/// Run it alone (`-- --ignored`), so that no other test allocates meanwhile.
#[test]
#[ignore = "10,000 cycles with the aeroelastic model: cargo test --release --test memory -- --ignored"]
fn ten_thousand_instance_cycles_with_the_aeroelastic_model_do_not_grow_the_process() {
    // Skipped, with a note, without the database (common::aero_resources).
    if let Some(options) = common::aero_options() {
        cycles_do_not_grow_the_process(Some(&options), 200, 10_000);
    }
}
