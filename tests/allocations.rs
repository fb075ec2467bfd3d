//! The out-of-plane steps allocate nothing on their hot path: once an
//! instance has its discretization, a step served within the schedule
//! tolerance (corrected to the current V and rho, correction orders 4, 5
//! and 6) and the outputs read after it take no memory from the heap, nor does
//! the modal step with constant inputs. Counted by this test binary's
//! allocator, per thread (the tests run side by side).
//!
//! On the coarse model of `tests/fmu_timedomain.rs` (19 coordinates), and
//! on the shipped database reduced to 10 modes and unreduced where it is
//! built (`cargo test --release`).

mod common;

use common::coarse::{database, wing_options};
use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::{Database, FILE_NAME};
use foldingwing::timedomain::outofplane::{OutOfPlaneModel, MODAL_AFTER};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

/// The system allocator, counting the allocations of each thread.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // (During a thread's teardown the counter may be gone: not counted.)
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

/// An instance of `mdl` with `aeroelastic.modes` = `modes` and correction
/// order `order`, deployed by the built-in charge (5 ms steps to 0.195
/// s), then at V = 250 m/s, rho = 1.1 kg/m3, alpha = 0.02 rad, schedule
/// tolerance 0.3 (so that the steps below need no new discretization).
fn deployed(mdl: &Arc<OutOfPlaneModel>, modes: i32, order: i32) -> (FoldingWing, f64) {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(mdl.clone());
    for (r, value) in [
        (vr::AEROELASTIC_MODES, modes),
        (vr::CORRECTION_ORDER, order),
    ] {
        m.set_integer(r, value);
    }
    let start = [
        (vr::V, 250.0),
        (vr::RHO, 1.1),
        (vr::ALPHA, 0.02),
        (vr::SCHEDULE_TOLERANCE, 0.3),
    ];
    for (r, value) in start {
        m.set_real(r, value);
    }
    m.exit_initialization(&mut NullLogger).unwrap();
    assert!(m.get_boolean(vr::AEROELASTIC_ACTIVE));
    let mut t = 0.0;
    for _ in 0..39 {
        m.do_step(t, 5e-3, &mut NullLogger).unwrap();
        t += 5e-3;
    }
    assert!(m.get_boolean(vr::DEPLOYED));
    (m, t)
}

/// The outputs a 6-DOF coupling reads after each step.
const COUPLED: [u32; 5] = [
    vr::ALPHA1,
    vr::TIP_DEFLECTION,
    vr::AERO_LIFT,
    vr::ROOT_FORCE_Z,
    vr::ROOT_MOMENT_X,
];

/// 1 ms steps from `t` at the (V, rho) of `inputs`, the five outputs a
/// 6-DOF coupling reads after each: (the end time, the allocations on
/// this thread, the new discretizations). The outputs must be finite.
fn steps(m: &mut FoldingWing, t: f64, inputs: impl Iterator<Item = (f64, f64)>) -> (f64, u64, u64) {
    let exponentials = |m: &FoldingWing| m.out_of_plane().map_or(0, |o| o.recomputed);
    let (before, exps) = (allocations(), exponentials(m));
    let mut t = t;
    let mut sink = 0.0;
    for (v, rho) in inputs {
        m.set_real(vr::V, v);
        m.set_real(vr::RHO, rho);
        m.do_step(t, 1e-3, &mut NullLogger).unwrap();
        t += 1e-3;
        sink += COUPLED.iter().map(|&r| m.get_real(r)).sum::<f64>();
    }
    let counts = (allocations() - before, exponentials(m) - exps);
    assert!(sink.is_finite());
    (t, counts.0, counts.1)
}

/// Steps with V and rho changing at every step within the tolerance
/// (corrected), then held (the settling discretization, then after
/// [`MODAL_AFTER`] repeats the modal step), then moving again within the
/// tolerance (that step corrected): the corrected and the repeated steps
/// allocate nothing once warm. At order 5 the corrected steps split off
/// at least `min_pairs` stiff pairs (so that the split is what is
/// counted).
fn no_allocation_on_the_hot_path(mdl: &Arc<OutOfPlaneModel>, modes: i32, min_pairs: usize) {
    let manoeuvre = |k: usize| {
        let s = k as f64 * 1e-3;
        (
            250.0 + 2.0 * (4.0 * std::f64::consts::PI * s).sin(),
            1.1 * (1.0 - 0.05 * s),
        )
    };
    for order in [4, 5, 6] {
        let (mut m, t) = deployed(mdl, modes, order);
        // Warm: the discretization and the work spaces' first sizes.
        let (t, _, _) = steps(&mut m, t, (0..5).map(manoeuvre));
        let (t, corrected, exps) = steps(&mut m, t, (5..45).map(manoeuvre));
        assert_eq!(exps, 0, "a new discretization in the corrected steps");
        let pairs = m.out_of_plane().unwrap().stiff_pairs();
        // Held: discretized at the held schedule, then modal.
        let (v, rho) = manoeuvre(45);
        let hold = |count: usize| std::iter::repeat_n((v, rho), count);
        let (t, _, _) = steps(&mut m, t, hold(MODAL_AFTER as usize + 100));
        let (t, held, _) = steps(&mut m, t, hold(50));
        let modal = m.out_of_plane().unwrap().is_modal();
        // Moved again within the tolerance: the held step corrected (a
        // modal one stays modal).
        let moved_by = |k: usize| (v * (1.0 + 1e-3 * k as f64), rho);
        let (t, _, _) = steps(&mut m, t, (1..2).map(moved_by));
        let (_, moved, exps) = steps(&mut m, t, (2..22).map(moved_by));
        assert_eq!(exps, 0, "a new discretization in the moved steps");
        println!(
            "modes {modes}, order {order}: {corrected} allocations in 40 corrected steps ({pairs} stiff pairs), {held} in 50 held steps, {moved} in 20 corrected after them (modal: {modal}, then {})",
            m.out_of_plane().unwrap().is_modal()
        );
        // (Order 5 split off stiff pairs where the model has them.)
        assert!(
            order < 5 || pairs >= min_pairs,
            "modes {modes}: {pairs} stiff pairs"
        );
        assert_eq!(
            corrected, 0,
            "modes {modes}, order {order}: corrected steps"
        );
        assert_eq!(held, 0, "modes {modes}, order {order}: held steps");
        assert_eq!(
            moved, 0,
            "modes {modes}, order {order}: corrected after the hold"
        );
    }
}

#[test]
fn on_the_coarse_model_the_steps_allocate_nothing() {
    let p = Params::default();
    let st = WingStructure::new(&p, &wing_options()).unwrap();
    let mdl = Arc::new(OutOfPlaneModel::new(st, database()).unwrap());
    no_allocation_on_the_hot_path(&mdl, 0, 1);
}

#[test]
fn on_the_shipped_database_the_steps_allocate_nothing() {
    let Some(dir) = common::aero_resources() else {
        return;
    };
    let db = Database::read(&dir.join(FILE_NAME)).unwrap();
    let st = WingStructure::new(&Params::default(), &WingOptions::default()).unwrap();
    let mdl = Arc::new(OutOfPlaneModel::new(st, Arc::new(db)).unwrap());
    // (Stiff pairs at 1 ms: 6 at m = 10, 27 unreduced.)
    for (modes, pairs) in [(10, 6), (0, 27)] {
        no_allocation_on_the_hot_path(&mdl, modes, pairs);
    }
}
