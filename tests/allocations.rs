//! The out-of-plane steps allocate nothing on their hot path: once an
//! instance has its discretization, a step served within the schedule
//! tolerance (corrected to the current V and rho, correction orders 4 and
//! 5) and the outputs read after it take no memory from the heap, nor does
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
    m.set_integer(vr::AEROELASTIC_MODES, modes);
    m.set_integer(vr::CORRECTION_ORDER, order);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    m.set_real(vr::SCHEDULE_TOLERANCE, 0.3);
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

/// One 1 ms step at (V, rho) and the five outputs a 6-DOF coupling reads.
fn step(m: &mut FoldingWing, t: f64, v: f64, rho: f64) -> f64 {
    m.set_real(vr::V, v);
    m.set_real(vr::RHO, rho);
    m.do_step(t, 1e-3, &mut NullLogger).unwrap();
    [
        vr::ALPHA1,
        vr::TIP_DEFLECTION,
        vr::AERO_LIFT,
        vr::ROOT_FORCE_Z,
        vr::ROOT_MOMENT_X,
    ]
    .into_iter()
    .map(|r| m.get_real(r))
    .sum()
}

fn exponentials(m: &FoldingWing) -> u64 {
    m.out_of_plane().map_or(0, |o| o.recomputed)
}

/// Steps with V and rho changing at every step within the tolerance
/// (corrected), then held (the settling discretization, then after
/// [`MODAL_AFTER`] repeats the modal step), then moving again within the
/// tolerance (that step corrected): the corrected and the repeated steps
/// allocate nothing once warm.
fn no_allocation_on_the_hot_path(mdl: &Arc<OutOfPlaneModel>, modes: i32) {
    for order in [4, 5] {
        let (mut m, mut t) = deployed(mdl, modes, order);
        let inputs = |k: usize| {
            let s = k as f64 * 1e-3;
            (
                250.0 + 2.0 * (4.0 * std::f64::consts::PI * s).sin(),
                1.1 * (1.0 - 0.05 * s),
            )
        };
        // Warm: the discretization and the work spaces' first sizes.
        let mut sink = 0.0;
        for k in 0..5 {
            let (v, rho) = inputs(k);
            sink += step(&mut m, t, v, rho);
            t += 1e-3;
        }
        let (before, exps) = (allocations(), exponentials(&m));
        for k in 5..45 {
            let (v, rho) = inputs(k);
            sink += step(&mut m, t, v, rho);
            t += 1e-3;
        }
        let corrected = allocations() - before;
        assert_eq!(
            exponentials(&m),
            exps,
            "a new discretization in the corrected steps"
        );
        // Held: discretized at the held schedule, then modal.
        let (v, rho) = inputs(45);
        for _ in 0..MODAL_AFTER as usize + 100 {
            sink += step(&mut m, t, v, rho);
            t += 1e-3;
        }
        let before = allocations();
        for _ in 0..50 {
            sink += step(&mut m, t, v, rho);
            t += 1e-3;
        }
        let held = allocations() - before;
        let modal = m.out_of_plane().unwrap().is_modal();
        // Moved again within the tolerance: the held step corrected (a
        // modal one stays modal).
        sink += step(&mut m, t, v * 1.001, rho);
        t += 1e-3;
        let (before, exps) = (allocations(), exponentials(&m));
        for k in 1..21 {
            sink += step(&mut m, t, v * (1.0 + 1e-3 * k as f64), rho);
            t += 1e-3;
        }
        let moved = allocations() - before;
        assert_eq!(
            exponentials(&m),
            exps,
            "a new discretization in the moved steps"
        );
        assert!(sink.is_finite());
        println!(
            "modes {modes}, order {order}: {corrected} allocations in 40 corrected steps, {held} in 50 held steps, {moved} in 20 corrected after them (modal: {modal}, then {})",
            m.out_of_plane().unwrap().is_modal()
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
    no_allocation_on_the_hot_path(&mdl, 0);
}

#[test]
fn on_the_shipped_database_the_steps_allocate_nothing() {
    let Some(dir) = common::aero_resources() else {
        return;
    };
    let db = Database::read(&dir.join(FILE_NAME)).unwrap();
    let st = WingStructure::new(&Params::default(), &WingOptions::default()).unwrap();
    let mdl = Arc::new(OutOfPlaneModel::new(st, Arc::new(db)).unwrap());
    for modes in [10, 0] {
        no_allocation_on_the_hot_path(&mdl, modes);
    }
}
