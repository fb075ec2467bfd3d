//! How fast the FMU runs through its C API from a Rust master (no Python
//! overhead), at 1 ms communication steps, and how accurate it is then.
//!
//! ```sh
//! cargo run --release -- database --out build/resources/aero.db
//! cargo build --release --lib && cargo run -p fmu --release
//! cargo run --release --example bench_fmu [build/FoldingWing.fmu] [seconds]
//! ```
//!
//! Cases (each in a fresh instance, V = 250 m/s, rho = 1.1 kg/m3,
//! alpha = 0.02 rad, a = 340.29 m/s; five outputs read every step as a
//! 6-DOF coupling would):
//! - deployed, constant inputs (the deployment and the first 0.6 s of 1 ms
//!   steps are not timed: they hold the one-time costs, the exponential
//!   for that step size and, after `MODAL_AFTER` steps with the same
//!   schedule, the modal decomposition);
//! - deployed, V and rho changed at every step;
//! - deployed, inputs held after V and rho moved (as in the case before,
//!   for `MOVE` s, not timed): the cached step serves the held schedule
//!   corrected for `HELD_AFTER` steps, then it is discretized there (and
//!   turns modal after `MODAL_AFTER` more);
//! - during the deployment (0 to 0.2 s).
//!
//! With a third argument, a database file (say a minimum-state one,
//! `foldwing database --form minstate --states 16 --out /tmp/ms16.db`), the
//! same cases run in-process through the model trait with that database,
//! exact schedule, for the state count's effect.
//!
//! `FOLDWING_BENCH_VARYING_SPAN=5` runs the case with V and rho changing
//! for 5 s instead of 0.2 s (at most the second argument; the accuracy
//! columns compare the first 0.2 s), to profile its loop.
//!
//! `FOLDWING_BENCH_CASES=constant` (a substring of the names) runs only
//! those cases; `FOLDWING_BENCH_TOLERANCES=0.01,0.1` runs those schedule
//! tolerances instead of 0 and the default (in-process: the first of
//! them instead of 0).
//!
//! `FOLDWING_BENCH_SCHEMES=0,1,2` runs the timed cases with those
//! `aeroelastic.deployment_step` (default: the FMU's, not set);
//! `FOLDWING_BENCH_REFERENCE_STEP=2e-5` and
//! `FOLDWING_BENCH_REFERENCE_SCHEME=2` set the reference's step and scheme
//! (default 0.1 ms and the FMU's).
//!
//! `FOLDWING_BENCH_LAG_MODES=4` sets `aeroelastic.lag_modes` for the
//! reduced runs (and their own reference).
//!
//! `FOLDWING_BENCH_TURN=0.0125` sets `aeroelastic.deployment_turn` for
//! every run (the 0.1 ms reference's steps turn by less than 0.01 rad:
//! split at the kinks alone whatever it is).
//!
//! `FOLDWING_BENCH_MODES=0,8,10,12,10+4` runs the aeroelastic cases with
//! those `aeroelastic.modes` (the modal reduction; `m+f`: with
//! `aeroelastic.folded_modes` f; default 0 alone). In the FMU
//! the error columns are then against the full model's 0.1 ms reference
//! (the truncation and the integrator) and against the same reduced
//! model's 0.1 ms reference, made alike (the integrator alone);
//! in-process the last column is the reduced model's difference to the
//! full one (m = 0, the same 1 ms steps and tolerance; largest over 10 ms
//! samples / largest of the full model's), and a row of the deployment
//! core alone is the baseline.
//!
//! Each is timed with the out-of-plane aeroelastic model and without it
//! (`aeroelastic.enabled = false`, the deployment core alone: the baseline,
//! measured in the same run). Accuracy: the same run at 0.1 ms steps, exact
//! schedule, is the reference, with the inputs of the 1 ms communication
//! points held over their ten steps (the FMI semantics of the 1 ms run):
//! for constant and changing inputs it measures the schedule tolerance's
//! error (and rounding), for the deployment the error of freezing the
//! configuration at each step's midpoint.

use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::master::{Error, Fmu, Instance};
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::OutOfPlaneModel;
use std::sync::Arc;
use std::time::Instant;

const H: f64 = 1e-3;
/// Untimed 1 ms steps before the constant-input case (> MODAL_AFTER).
const WARM: f64 = 0.6;
const OUTPUTS: [&str; 5] = [
    "alpha1",
    "tip.deflection",
    "aero.lift",
    "root.force_z",
    "root.moment_x",
];

/// How long V and rho move before the held case's inputs are held, s.
const MOVE: f64 = 0.1;

#[derive(Clone, Copy, PartialEq)]
enum Case {
    Constant,
    Varying,
    Held,
    Deploying,
}

fn inputs(t: f64) -> (f64, f64) {
    // A slow manoeuvre: V and rho change every step.
    (
        250.0 + 20.0 * (2.0 * std::f64::consts::PI * 2.0 * t).sin(),
        1.1 * (1.0 - 0.05 * t),
    )
}

/// The (`aeroelastic.modes`, `aeroelastic.folded_modes`) of
/// FOLDWING_BENCH_MODES: `m` or `m+f`, comma-separated (default 0 alone).
fn bench_modes() -> Vec<(i32, i32)> {
    std::env::var("FOLDWING_BENCH_MODES")
        .ok()
        .map(|v| {
            v.split(',')
                .filter_map(|t| {
                    let (m, f) = t.split_once('+').unwrap_or((t, "0"));
                    Some((m.trim().parse().ok()?, f.trim().parse().ok()?))
                })
                .collect()
        })
        .unwrap_or_else(|| vec![(0, 0)])
}

thread_local! {
    /// The (`aeroelastic.modes`, `aeroelastic.folded_modes`) the FMU
    /// instances of [`instance`] get.
    static MODES: std::cell::Cell<(i32, i32)> = const { std::cell::Cell::new((0, 0)) };
    /// The `aeroelastic.deployment_step` they get (None: the FMU's default,
    /// not set, so that an FMU without the variable runs too).
    static SCHEME: std::cell::Cell<Option<i32>> = const { std::cell::Cell::new(None) };
}

/// FOLDWING_BENCH_LAG_MODES=4: that `aeroelastic.lag_modes` for every
/// reduced run (the reduced model's own reference too).
fn lag_modes() -> Option<i32> {
    env_list("FOLDWING_BENCH_LAG_MODES").and_then(|v| v.first().copied())
}

/// A comma-separated list of integers from the environment variable.
fn env_list(name: &str) -> Option<Vec<i32>> {
    std::env::var(name)
        .ok()
        .map(|v| v.split(',').filter_map(|t| t.trim().parse().ok()).collect())
}

fn instance<'a>(
    fmu: &'a Fmu,
    name: &str,
    aeroelastic: bool,
    tolerance: f64,
) -> Result<Instance<'a>, Error> {
    let w = fmu.instantiate(name)?;
    w.set("aeroelastic.schedule_tolerance", tolerance)?;
    let (modes, folded) = MODES.with(|m| m.get());
    if modes != 0 {
        w.set("aeroelastic.modes", f64::from(modes))?;
    }
    if folded != 0 {
        w.set("aeroelastic.folded_modes", f64::from(folded))?;
    }
    if let Some(lags) = lag_modes().filter(|_| modes != 0) {
        w.set("aeroelastic.lag_modes", f64::from(lags))?;
    }
    if let Some(scheme) = SCHEME.with(|s| s.get()) {
        w.set("aeroelastic.deployment_step", f64::from(scheme))?;
    }
    if let Some(turn) = std::env::var("FOLDWING_BENCH_TURN")
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
    {
        w.set("aeroelastic.deployment_turn", turn)?;
    }
    // FOLDWING_BENCH_CORRECTION=5: that `aeroelastic.correction_order` for
    // the runs within a schedule tolerance (not the references, nor the
    // exact schedule).
    if let Some(order) = env_list("FOLDWING_BENCH_CORRECTION").and_then(|v| v.first().copied()) {
        if tolerance > 1e-9 && aeroelastic {
            w.set("aeroelastic.correction_order", f64::from(order))?;
        }
    }
    w.set("V", 250.0)?;
    w.set("rho", 1.1)?;
    w.set("alpha", 0.02)?;
    let vr = fmu.value_reference("aeroelastic.enabled")?;
    w.set_boolean(&[vr], &[aeroelastic])?;
    w.initialize(0.0, None)?;
    Ok(w)
}

/// Runs `case` for `span` s of simulated time at step `h`; returns the
/// wall time of the timed part and the outputs every 10 ms. `dense`: the
/// reference, kept on the dense exponential step (V moves by one part in
/// 2^52 every step, within a schedule tolerance of 1e-12: the step is
/// reused but never repeats exactly, so it never turns modal), an
/// independent check of the modal step.
fn run(
    fmu: &Fmu,
    case: Case,
    aeroelastic: bool,
    tolerance: f64,
    h: f64,
    span: f64,
    dense: bool,
) -> Result<(Times, Vec<Vec<f64>>), Error> {
    let tolerance = if dense { 1e-12 } else { tolerance };
    let w = instance(fmu, "bench", aeroelastic, tolerance)?;
    let vrs: Vec<u32> = OUTPUTS
        .iter()
        .map(|n| fmu.value_reference(n))
        .collect::<Result<_, _>>()?;
    let vr_in = [fmu.value_reference("V")?, fmu.value_reference("rho")?];
    let mut t = 0.0;
    if case != Case::Deploying {
        // Deploy first (not timed), in 5 ms steps, then steps of h: the
        // exponential for the new step size (once per simulation) and,
        // with constant inputs, the switch to the modal step after
        // MODAL_AFTER steps (once) are not part of the per-step cost.
        while t < 0.195 - 1e-9 {
            w.do_step(t, 5e-3)?;
            t += 5e-3;
        }
        let span = if case == Case::Constant { WARM } else { 5e-3 };
        let warm = (span / h).round() as usize;
        for i in 0..warm {
            if dense {
                w.set_real(
                    &vr_in[..1],
                    &[250.0 * (1.0 + f64::EPSILON * (i % 2) as f64)],
                )?;
            }
            w.do_step(t, h)?;
            t = 0.195 + (i + 1) as f64 * h;
        }
    }
    let per = (H / h).round() as usize;
    // The held case's inputs: those of the Varying case at its last
    // communication point before MOVE.
    let held = inputs(((MOVE / H).round() - 1.0) * H);
    if case == Case::Held {
        for i in 0..(MOVE / h).round() as usize {
            let (v, rho) = inputs((i / per) as f64 * H);
            let v = if dense {
                v * (1.0 + f64::EPSILON * (i % 2) as f64)
            } else {
                v
            };
            w.set_real(&vr_in, &[v, rho])?;
            w.do_step(t, h)?;
            t += h;
        }
        w.set_real(&vr_in, &[held.0, held.1])?;
    }
    let t0 = t;
    let steps = (span / h).round() as usize;
    let mut out = vec![0.0; OUTPUTS.len()];
    let mut samples = Vec::new();
    let (start, cpu0) = (Instant::now(), cpu_seconds());
    for i in 0..steps {
        if case == Case::Varying && i % per == 0 {
            // At the 1 ms communication points, held in between.
            let (v, rho) = inputs((i / per) as f64 * H);
            w.set_real(&vr_in, &[v, rho])?;
        }
        if dense {
            let v = match case {
                Case::Varying => inputs((i / per) as f64 * H).0,
                Case::Held => held.0,
                _ => 250.0,
            };
            w.set_real(&vr_in[..1], &[v * (1.0 + f64::EPSILON * (i % 2) as f64)])?;
        }
        w.do_step(t, h)?;
        t = t0 + (i + 1) as f64 * h;
        w.get_real_into(&vrs, &mut out)?;
        if (i + 1) % (per * 10) == 0 {
            samples.push(out.clone());
        }
    }
    Ok((Times::since(start, cpu0), samples))
}

/// Per output: the largest difference over the samples divided by the
/// reference's largest magnitude.
fn rel_errors(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<f64> {
    (0..OUTPUTS.len())
        .map(|j| {
            let scale = b.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
            a.iter()
                .zip(b)
                .map(|(x, y)| (x[j] - y[j]).abs() / scale.max(f64::MIN_POSITIVE))
                .fold(0.0, f64::max)
        })
        .collect()
}

/// CPU time of this thread, s (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`):
/// on a shared machine the wall time also counts the waits for a core.
/// (/proc/thread-self/schedstat, read before, advanced here only at the
/// scheduler's 4 ms ticks: a baseline of a few ms read as 0, "inf".)
fn cpu_seconds() -> f64 {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    unsafe extern "C" {
        fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec to write.
    if unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) } != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Wall and CPU time of a timed part, s.
#[derive(Clone, Copy)]
struct Times {
    wall: f64,
    cpu: f64,
}

impl Times {
    fn since(start: Instant, cpu0: f64) -> Times {
        Times {
            wall: start.elapsed().as_secs_f64(),
            cpu: cpu_seconds() - cpu0,
        }
    }
}

fn rss_kb() -> f64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .nth(1)
                .map(|v| v.parse::<f64>().unwrap_or(0.0))
        })
        .unwrap_or(0.0)
        * 4.0
}

/// The cases in-process with the model `mdl` (None: the deployment core
/// alone), reduced to `modes`: the times and the outputs every 10 ms.
fn in_process(
    mdl: Option<&Arc<OutOfPlaneModel>>,
    modes: (i32, i32),
    case: Case,
    span: f64,
) -> (Times, Vec<Vec<f64>>) {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    match mdl {
        Some(mdl) => m = m.with_model(mdl.clone()),
        None => m.set_boolean(vr::AEROELASTIC_ENABLED, false),
    }
    m.set_integer(vr::AEROELASTIC_MODES, modes.0);
    m.set_integer(vr::AEROELASTIC_FOLDED_MODES, modes.1);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    // The first of FOLDWING_BENCH_TOLERANCES, else the exact schedule.
    let tolerance = std::env::var("FOLDWING_BENCH_TOLERANCES")
        .ok()
        .and_then(|v| v.split(',').next()?.trim().parse().ok())
        .unwrap_or(0.0);
    m.set_real(vr::SCHEDULE_TOLERANCE, tolerance);
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut t = 0.0;
    if case != Case::Deploying {
        // As in `run`.
        while t < 0.195 - 1e-9 {
            m.do_step(t, 5e-3, &mut NullLogger).unwrap();
            t += 5e-3;
        }
        let warm = if case == Case::Constant { WARM } else { 5e-3 };
        for i in 0..(warm / H).round() as usize {
            m.do_step(t, H, &mut NullLogger).unwrap();
            t = 0.195 + (i + 1) as f64 * H;
        }
    }
    if let Some(oop) = m.out_of_plane() {
        println!(
            "(timed from t = {t:.3} s, the step {})",
            if oop.is_modal() { "modal" } else { "dense" }
        );
    }
    let t0 = t;
    let steps = (span / H).round() as usize;
    let (start, cpu0) = (Instant::now(), cpu_seconds());
    let mut sink = 0.0;
    let mut samples = Vec::new();
    for i in 0..steps {
        if case == Case::Varying {
            let (v, rho) = inputs(i as f64 * H);
            m.set_real(vr::V, v);
            m.set_real(vr::RHO, rho);
        }
        m.do_step(t, H, &mut NullLogger).unwrap();
        t = t0 + (i + 1) as f64 * H;
        let out = [
            vr::ALPHA1,
            vr::TIP_DEFLECTION,
            vr::AERO_LIFT,
            vr::ROOT_FORCE_Z,
            vr::ROOT_MOMENT_X,
        ]
        .map(|r| m.get_real(r));
        sink += out.iter().sum::<f64>();
        if (i + 1) % 10 == 0 {
            samples.push(out.to_vec());
        }
    }
    assert!(sink.is_finite());
    (Times::since(start, cpu0), samples)
}

/// The span of the case with V and rho changing: 0.2 s, or
/// FOLDWING_BENCH_VARYING_SPAN (s; to profile the timed loop, whose 0.2 s
/// are otherwise a small part of a run), at most `span`.
fn varying_span(span: f64) -> f64 {
    std::env::var("FOLDWING_BENCH_VARYING_SPAN")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0.2f64)
        .min(span)
}

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).map_or("build/FoldingWing.fmu", |s| s.as_str());
    // The constant-input case runs this long (the others 0.2 s): a
    // baseline step takes some 0.1 us (1.5 us before the held-input fast path).
    let span: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(30.0);
    let fmu = Fmu::load(path)?;
    {
        let w = instance(&fmu, "probe", true, 0.0)?;
        w.do_step(0.0, H)?;
        let log = w.log();
        for e in log.iter().filter(|e| e.message.contains("states")) {
            println!("{}", e.message);
        }
        if !w.get_boolean(&[fmu.value_reference("aeroelastic.active")?])?[0] {
            println!("the aeroelastic model is not active (no resources/aero.db?)");
        }
        let mut t = H;
        while t < 0.2 {
            w.do_step(t, 5e-3)?;
            t += 5e-3;
        }
        println!(
            "deployed at V = 250 m/s, rho = 1.1 kg/m3: flutter.speed {:.1} m/s, flutter.margin {:.3}, mach {:.3}",
            w.get("flutter.speed")?,
            w.get("flutter.margin")?,
            w.get("mach")?
        );
    }
    // Memory per instance: RSS growth over 8 instances, each stepped once
    // (the dense step and the output maps cached), then deployed and past
    // the switch to the modal step.
    let before = rss_kb();
    let many: Vec<Instance> = (0..8)
        .map(|i| instance(&fmu, &format!("m{i}"), true, 0.0))
        .collect::<Result<_, _>>()?;
    for w in &many {
        w.do_step(0.0, H)?;
        let _ = w.get("aero.lift")?;
    }
    let dense = (rss_kb() - before) / 8.0;
    for w in &many {
        let mut t = H;
        while t < 0.2 {
            w.do_step(t, 5e-3)?;
            t += 5e-3;
        }
        for _ in 0..(WARM / H) as usize {
            w.do_step(t, H)?;
            t += H;
        }
        let _ = w.get("aero.lift")?;
    }
    let modal = (rss_kb() - before) / 8.0;
    drop(many);
    println!("memory: {dense:.0} kB per instance stepped once, {modal:.0} kB after the modal switch (RSS growth over 8 instances; the database is shared)");
    println!();
    println!("| case | simulated / CPU time (/ wall time), aeroelastic | baseline (deployment core alone) | ratio of CPU times | difference to the full model's reference (0.1 ms steps, or FOLDWING_BENCH_REFERENCE_STEP; largest over the samples / largest of the reference): {} | the same to the same (reduced) model's reference |", OUTPUTS.join(", "));
    println!("|---|---|---|---|---|---|");
    if let Some(file) = args.get(3) {
        let db =
            Database::read(std::path::Path::new(file)).map_err(|e| Error::Usage(e.to_string()))?;
        let p = Params::default();
        let st = WingStructure::new(&p, &WingOptions::default()).unwrap();
        let mdl = Arc::new(OutOfPlaneModel::new(st, Arc::new(db)).map_err(Error::Usage)?);
        println!(
            "in-process, the model trait, database {file}: {} states unreduced",
            mdl.states()
        );
        println!();
        println!("| case | aeroelastic.modes (states) | simulated / CPU time (/ wall) | baseline (deployment core alone) | ratio of CPU times | difference to aeroelastic.modes = 0: {} |", OUTPUTS.join(", "));
        println!("|---|---|---|---|---|---|");
        for (case, name, span) in [
            (Case::Constant, "deployed, constant inputs", span),
            (
                Case::Varying,
                "deployed, V and rho every step",
                varying_span(span),
            ),
            (Case::Deploying, "during the deployment", 0.2),
        ] {
            if let Ok(only) = std::env::var("FOLDWING_BENCH_CASES") {
                if !name.contains(only.as_str()) {
                    continue;
                }
            }
            let (base, _) = in_process(None, (0, 0), case, span);
            let mut full: Option<Vec<Vec<f64>>> = None;
            for modes in bench_modes() {
                let reduced = Arc::new(
                    OutOfPlaneModel::reduced_folded(
                        mdl.structure.clone(),
                        mdl.database.clone(),
                        modes.0 as usize,
                        modes.1 as usize,
                    )
                    .map_err(Error::Usage)?,
                );
                let (t, samples) = in_process(Some(&reduced), modes, case, span);
                let err = match &full {
                    Some(f) => rel_errors(&samples, f)
                        .iter()
                        .map(|e| format!("{e:.1e}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    None if modes.0 == 0 => {
                        full = Some(samples);
                        "(the reference)".to_string()
                    }
                    None => "(list 0 first)".to_string(),
                };
                println!(
                    "| {name} | {}{} ({}) | {:.2}x ({:.2}x wall) | {:.1}x ({:.1}x wall) | {:.4} | {err} |",
                    modes.0,
                    if modes.1 > 0 { format!(" + {} folded", modes.1) } else { String::new() },
                    reduced.states(),
                    span / t.cpu,
                    span / t.wall,
                    span / base.cpu,
                    span / base.wall,
                    base.cpu / t.cpu,
                );
            }
        }
        return Ok(());
    }
    let default_tol = foldingwing::fmu_model::variables::SCHEDULE_TOLERANCE;
    for (case, name, span) in [
        (Case::Constant, "deployed, constant inputs", span),
        (
            Case::Varying,
            "deployed, V and rho every step",
            varying_span(span),
        ),
        (
            Case::Held,
            "deployed, inputs held after V and rho moved",
            span,
        ),
        (Case::Deploying, "during the deployment (0 to 0.2 s)", 0.2),
    ] {
        // FOLDWING_BENCH_CASES=constant (a substring of the names) runs
        // only those cases.
        if let Ok(only) = std::env::var("FOLDWING_BENCH_CASES") {
            if !name.contains(only.as_str()) {
                continue;
            }
        }
        // The machine is shared: the baseline is the faster of two runs,
        // one before and one after the aeroelastic ones.
        let (mut base, _) = run(&fmu, case, false, 0.0, H, span, false)?;
        // The reference: exact schedule, 0.1 ms steps (or
        // FOLDWING_BENCH_REFERENCE_STEP s), dense, with
        // `aeroelastic.deployment_step` FOLDWING_BENCH_REFERENCE_SCHEME (else
        // the FMU's default).
        let reference_span = span.min(0.2);
        let h_ref: f64 = std::env::var("FOLDWING_BENCH_REFERENCE_STEP")
            .ok()
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or(H / 10.0);
        let reference_scheme =
            env_list("FOLDWING_BENCH_REFERENCE_SCHEME").and_then(|v| v.first().copied());
        SCHEME.with(|s| s.set(reference_scheme));
        let (_, fine) = run(&fmu, case, true, 0.0, h_ref, reference_span, true)?;
        let mut rows = Vec::new();
        // FOLDWING_BENCH_TOLERANCES=0.01,0.03 (comma-separated) runs those
        // schedule tolerances instead of 0 and the default.
        let tolerances: Vec<f64> = std::env::var("FOLDWING_BENCH_TOLERANCES")
            .ok()
            .map(|v| v.split(',').filter_map(|t| t.trim().parse().ok()).collect())
            .unwrap_or_else(|| vec![0.0, default_tol]);
        // FOLDWING_BENCH_SCHEMES=0,1,2: those `aeroelastic.deployment_step`
        // (default: the FMU's, not set).
        let schemes: Vec<Option<i32>> = env_list("FOLDWING_BENCH_SCHEMES")
            .map_or_else(|| vec![None], |v| v.into_iter().map(Some).collect());
        for modes in bench_modes() {
            MODES.with(|m| m.set(modes));
            // A reduced model's own reference (the same m, f, made as the
            // full one: the reference step and scheme, exact schedule,
            // dense): the difference to it is the integrator's (the
            // schedule tolerance, the correction, the deployment's step),
            // the difference to the full one the truncation.
            let own = if modes != (0, 0) {
                SCHEME.with(|s| s.set(reference_scheme));
                Some(run(&fmu, case, true, 0.0, h_ref, reference_span, true)?.1)
            } else {
                None
            };
            let show = |e: Vec<f64>| {
                e.iter()
                    .map(|e| format!("{e:.1e}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            for &scheme in &schemes {
                SCHEME.with(|s| s.set(scheme));
                for &tol in &tolerances {
                    if case == Case::Constant && tol != 0.0 {
                        continue;
                    }
                    let (wall, samples) = run(&fmu, case, true, tol, H, span, false)?;
                    let n = fine.len();
                    let err = show(rel_errors(&samples[..n], &fine));
                    let own_err = match &own {
                        Some(o) => show(rel_errors(&samples[..o.len()], o)),
                        None => "(the same)".to_string(),
                    };
                    let lags = match lag_modes() {
                        Some(l) if modes.0 != 0 => format!(", lag_modes {l}"),
                        _ => String::new(),
                    };
                    let label = match scheme {
                        Some(k) => {
                            format!("{}+{}{lags}, deployment_step {k}", modes.0, modes.1)
                        }
                        None => format!("{}+{}{lags}", modes.0, modes.1),
                    };
                    rows.push((label, tol, wall, err, own_err));
                }
            }
        }
        MODES.with(|m| m.set((0, 0)));
        SCHEME.with(|s| s.set(None));
        let again = run(&fmu, case, false, 0.0, H, span, false)?.0;
        base = Times {
            wall: base.wall.min(again.wall),
            cpu: base.cpu.min(again.cpu),
        };
        for (modes, tol, t, err, own_err) in rows {
            println!(
                "| {name}, schedule_tolerance {tol}, aeroelastic.modes {modes} | {:.2}x ({:.2}x wall) | {:.1}x ({:.1}x wall) | {:.4} | {err} | {own_err} |",
                span / t.cpu,
                span / t.wall,
                span / base.cpu,
                span / base.wall,
                base.cpu / t.cpu,
            );
        }
    }
    Ok(())
}
