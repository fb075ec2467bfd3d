//! The CPU cost of a corrected out-of-plane step in-process (the FMU's
//! model through its model trait, no C API): deployed, then V and rho
//! changing at every 1 ms step as in `bench_fmu`'s case "V and rho every
//! step", per `aeroelastic.correction_order`.
//!
//! ```sh
//! cargo run --release --example step_cost -- build/resources/aero.db \
//!     [aeroelastic.modes: 10] [schedule tolerance: 0.3] [orders: 4,5] \
//!     [steps: 1500] [runs: 5] [aeroelastic.lag_modes: 0]
//! ```
//!
//! A tolerance large enough that no step is discretized anew (0.3 for the
//! default span) measures the corrected step alone; each line gives the
//! fastest of the runs (the machines are shared) and the exponentials
//! computed in the timed steps, and the heap allocations per timed step
//! (counted by this example's allocator: none on the hot path).

use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::OutOfPlaneModel;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// The system allocator, counting allocations (this example's process
/// only: the library has no globals).
struct Counting(AtomicU64);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        self.0.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        self.0.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATIONS: Counting = Counting(AtomicU64::new(0));

/// `bench_fmu`'s manoeuvre: V and rho at `t` s into the timed span.
fn inputs(t: f64) -> (f64, f64) {
    (
        250.0 + 20.0 * (2.0 * std::f64::consts::PI * 2.0 * t).sin(),
        1.1 * (1.0 - 0.05 * t),
    )
}

/// One run: (us per timed step, exponentials in the timed steps,
/// allocations per timed step).
fn run(
    mdl: &Arc<OutOfPlaneModel>,
    modes: i32,
    tolerance: f64,
    order: i32,
    steps: usize,
    lag_modes: i32,
) -> Result<(f64, u64, f64), String> {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .map_err(|e| format!("{e:?}"))?
        .with_model(mdl.clone());
    m.set_integer(vr::AEROELASTIC_MODES, modes);
    m.set_integer(vr::CORRECTION_ORDER, order);
    m.set_integer(vr::AEROELASTIC_LAG_MODES, lag_modes);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    m.set_real(vr::SCHEDULE_TOLERANCE, tolerance);
    m.exit_initialization(&mut NullLogger)
        .map_err(|e| format!("{e:?}"))?;
    // Deployed as in bench_fmu: 5 ms steps to 0.195 s, then 5 of 1 ms.
    let mut t = 0.0;
    for _ in 0..39 {
        m.do_step(t, 5e-3, &mut NullLogger)
            .map_err(|e| format!("{e:?}"))?;
        t += 5e-3;
    }
    for _ in 0..5 {
        m.do_step(t, 1e-3, &mut NullLogger)
            .map_err(|e| format!("{e:?}"))?;
        t += 1e-3;
    }
    let exponentials = |m: &FoldingWing| m.out_of_plane().map_or(0, |o| o.recomputed);
    let before = exponentials(&m);
    let t0 = t;
    let allocations = ALLOCATIONS.0.load(Ordering::Relaxed);
    let start = Instant::now();
    let mut sink = 0.0;
    for i in 0..steps {
        let (v, rho) = inputs(i as f64 * 1e-3);
        m.set_real(vr::V, v);
        m.set_real(vr::RHO, rho);
        m.do_step(t0 + i as f64 * 1e-3, 1e-3, &mut NullLogger)
            .map_err(|e| format!("{e:?}"))?;
        for r in [
            vr::ALPHA1,
            vr::TIP_DEFLECTION,
            vr::AERO_LIFT,
            vr::ROOT_FORCE_Z,
            vr::ROOT_MOMENT_X,
        ] {
            sink += m.get_real(r);
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    let allocations = ALLOCATIONS.0.load(Ordering::Relaxed) - allocations;
    if !sink.is_finite() {
        return Err("non-finite outputs".into());
    }
    Ok((
        elapsed / steps as f64 * 1e6,
        exponentials(&m) - before,
        allocations as f64 / steps as f64,
    ))
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, default: &str| args.get(k).cloned().unwrap_or_else(|| default.into());
    let path = arg(1, "build/resources/aero.db");
    let modes: i32 = arg(2, "10").parse().map_err(|e| format!("modes: {e}"))?;
    let tolerance: f64 = arg(3, "0.3")
        .parse()
        .map_err(|e| format!("tolerance: {e}"))?;
    let orders: Vec<i32> = arg(4, "4,5")
        .split(',')
        .map(|o| o.trim().parse().map_err(|e| format!("orders: {e}")))
        .collect::<Result<_, _>>()?;
    let steps: usize = arg(5, "1500").parse().map_err(|e| format!("steps: {e}"))?;
    let runs: usize = arg(6, "5").parse().map_err(|e| format!("runs: {e}"))?;
    let lag_modes: i32 = arg(7, "0").parse().map_err(|e| format!("lag_modes: {e}"))?;
    let db = Database::read(std::path::Path::new(&path)).map_err(|e| e.to_string())?;
    let st = WingStructure::new(&Params::default(), &WingOptions::default())
        .map_err(|e| e.to_string())?;
    let mdl = Arc::new(OutOfPlaneModel::new(st, Arc::new(db))?);
    println!(
        "aeroelastic.modes {modes}, lag_modes {lag_modes}, schedule tolerance {tolerance}, {steps} steps of 1 ms, fastest of {runs} runs"
    );
    for &order in &orders {
        let mut best = f64::INFINITY;
        let (mut exps, mut allocs) = (0, 0.0);
        for _ in 0..runs.max(1) {
            let (us, e, a) = run(&mdl, modes, tolerance, order, steps, lag_modes)?;
            best = best.min(us);
            (exps, allocs) = (e, a);
        }
        println!(
            "correction_order {order}: {best:.2} us per step ({:.1}x real time), {exps} exponentials in the timed steps, {allocs:.1} allocations per step",
            1e3 / best
        );
    }
    Ok(())
}
