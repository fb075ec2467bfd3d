//! The optional modal reduction of the out-of-plane model
//! (`aeroelastic.modes`, [`OutOfPlaneModel::reduced`]): q = T eta on the
//! lowest normal modes of the deployed wing.
//!
//! - Independent of the time domain: the reduced state space's flutter
//!   speed at the deployed configuration approaches p-k on the doublet
//!   lattice's own table (frequency domain, its own normal modes and GAFs,
//!   no rational fit) as m grows, on the coarse model of
//!   `tests/fmu_timedomain.rs` (19 coordinates).
//! - With every mode (T square) the reduction is a similarity transform:
//!   the eigenvalues and the FMU's outputs equal the unreduced model's to
//!   rounding.
//! - A state saved with one m is refused by an instance with another.

mod common;

use common::coarse::{database, mesh, wing_options};
use foldingwing::flutter::wing::{analyse, WingFlutterOptions};
use foldingwing::flutter::MachRule;
use foldingwing::fmi::{Fmi2Model, InstantiateContext, VecLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::{OutOfPlaneModel, Schedule};
use foldingwing::timedomain::statespace::first_instability;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::sync::Arc;

const RHO: f64 = 1.224;

fn model(modes: usize) -> Arc<OutOfPlaneModel> {
    let st = WingStructure::new(&Params::default(), &wing_options()).unwrap();
    Arc::new(OutOfPlaneModel::reduced(st, database(), modes).unwrap())
}

/// The eigenvalues of the state space at `s`, balanced first (the rows of
/// q'' and of q differ by the structure's omega^2, up to 1e11 1/s^2: the
/// unbalanced QR rounds by eps times that, differently in each basis).
fn eigenvalues(m: &OutOfPlaneModel, s: &Schedule) -> Vec<Complex64> {
    let ss = m.state_space(s).unwrap().0;
    let mut a = ss.a.clone();
    nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
    let n = a.nrows();
    match nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 1000 * n) {
        Some(schur) => schur.complex_eigenvalues().iter().copied().collect(),
        // (Where the balanced form does not converge: unbalanced, unbounded.)
        None => ss.a.complex_eigenvalues().iter().copied().collect(),
    }
}

/// The oscillatory eigenvalue with the largest real part.
fn critical(m: &OutOfPlaneModel, s: &Schedule) -> Complex64 {
    eigenvalues(m, s)
        .into_iter()
        .filter(|z| z.im > 1.0)
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap()
}

/// The shipped database with the default parameters and structure (None
/// where it is not built: `common::aero_resources`).
fn shipped() -> Option<(Arc<Database>, Params, WingStructure)> {
    let dir = common::aero_resources()?;
    let db =
        Arc::new(Database::read(&dir.join(foldingwing::timedomain::database::FILE_NAME)).unwrap());
    let p = Params::default();
    let wing = WingStructure::new(&p, &WingOptions::default()).unwrap();
    Some((db, p, wing))
}

/// The deployed state-space flutter speed of `m` at Mach `mach` held
/// (the sound speed set to V / mach), density RHO: scanned 200 to 3950
/// m/s by 50, then bisected on sigma = 0; with the frequency there, Hz.
fn deployed_flutter(m: &OutOfPlaneModel, p: &Params, mach: f64) -> (f64, f64) {
    let sch = |v: f64| Schedule {
        theta1: p.lock_theta1,
        phi: p.lock_phi,
        speed: v,
        density: RHO,
        sound_speed: v / mach,
    };
    let growth = |v: f64| critical(m, &sch(v)).re;
    let vf = first_instability(growth, 200.0, |i| 200.0 + 50.0 * i as f64, 75, 1e-6)
        .expect("no flutter below 4000 m/s");
    (vf, critical(m, &sch(vf)).im / (2.0 * PI))
}

/// p-k on the doublet lattice's own table (its 12 normal modes, Mach
/// `mach`, density RHO) at the deployed configuration: (speed, Hz).
fn deployed_pk(wing: &WingStructure, p: &Params, mach: f64) -> Option<(f64, f64)> {
    let speeds: Vec<f64> = (0..150).map(|i| 300.0 + i as f64 * 20.0).collect();
    analyse(
        wing,
        p.lock_theta1,
        p.lock_phi,
        RHO,
        &speeds,
        MachRule::Fixed(mach),
        &WingFlutterOptions {
            modes: 12,
            ..Default::default()
        },
    )
    .unwrap()
    .pk
    .flutter()
    .map(|f| (f.speed, f.freq_hz))
}

/// The state-space flutter speed of `m` at the deployed configuration
/// (Mach 0: the coarse database's only point), density `rho`: the lowest
/// speed where an oscillatory root crosses sigma = 0 (a scan by 25 m/s,
/// then bisection), as `tests/fmu_timedomain.rs` finds it.
fn state_space_flutter(m: &OutOfPlaneModel, rho: f64) -> f64 {
    let p = &m.structure.params;
    let sch = |v: f64| Schedule {
        theta1: p.lock_theta1,
        phi: p.lock_phi,
        speed: v,
        density: rho,
        sound_speed: 340.29,
    };
    let growth = |v: f64| critical(m, &sch(v)).re;
    let (mut lo, mut hi) = (100.0, 100.0);
    while growth(hi) < 0.0 {
        lo = hi;
        hi += 25.0;
        assert!(hi < 3000.0, "no flutter below 3000 m/s");
    }
    while hi - lo > 1e-7 * hi {
        let mid = 0.5 * (lo + hi);
        if growth(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn the_reduced_flutter_speed_approaches_pk_as_modes_are_added() {
    let p = Params::default();
    let wing = WingStructure::new(&p, &wing_options()).unwrap();
    // p-k on the doublet lattice's table (the frequency domain, no fit),
    // with 12 normal modes.
    let speeds: Vec<f64> = (0..100).map(|i| 200.0 + i as f64 * 10.0).collect();
    let pk = analyse(
        &wing,
        p.lock_theta1,
        PI,
        RHO,
        &speeds,
        MachRule::Fixed(0.0),
        &WingFlutterOptions {
            mesh: mesh(),
            modes: 12,
            ..Default::default()
        },
    )
    .unwrap()
    .pk
    .flutter()
    .expect("p-k flutters below 1200 m/s")
    .speed;
    let full = state_space_flutter(&model(0), RHO);
    println!(
        "p-k (12 modes) {pk:.2} m/s; state space, all {} coordinates: {full:.2} m/s ({:+.3} % against p-k)",
        wing.len(),
        100.0 * (full / pk - 1.0)
    );
    let mut last = f64::NAN;
    for m in [4, 6, 10, 15, 19] {
        let mdl = model(m);
        let v = state_space_flutter(&mdl, RHO);
        println!(
            "m = {m:2} ({:3} states): {v:.2} m/s, {:+.3} % against the full state space, {:+.3} % against p-k",
            mdl.states(),
            100.0 * (v / full - 1.0),
            100.0 * (v / pk - 1.0)
        );
        if m >= 10 {
            assert!((v / pk - 1.0).abs() < 0.01, "m = {m}: {v} vs p-k {pk}");
            assert!((v / full - 1.0).abs() < 0.01, "m = {m}: {v} vs {full}");
        }
        last = v;
    }
    // All modes: a similarity transform of the full model.
    assert!((last / full - 1.0).abs() < 1e-5, "{last} vs {full}");
}

#[test]
fn with_every_mode_the_reduction_is_a_similarity_transform() {
    let n = WingStructure::new(&Params::default(), &wing_options())
        .unwrap()
        .len();
    let (full, all) = (model(0), model(n));
    assert_eq!(full.states(), all.states());
    let p = Params::default();
    let s = Schedule {
        theta1: p.lock_theta1,
        phi: 0.75 * PI,
        speed: 300.0,
        density: RHO,
        sound_speed: 340.29,
    };
    // The oscillatory roots (the structure's modes in air; the lag roots
    // come in clusters of nearly repeated values, which rounding splits
    // by the square root of its size).
    let eig = |m: &OutOfPlaneModel| {
        let mut e = eigenvalues(m, &s);
        e.retain(|z| z.im > 1.0);
        e
    };
    let (a, b) = (eig(&full), eig(&all));
    assert_eq!(a.len(), b.len());
    let top = a.iter().map(|z| z.norm()).fold(0.0, f64::max);
    // Each eigenvalue against the nearest of the other set (the lag roots
    // come in clusters that no ordering pairs up).
    let worst = a
        .iter()
        .map(|x| {
            b.iter()
                .map(|y| (x - y).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    println!("eigenvalues, all modes against none: {worst:.2e} of the largest {top:.3e}");
    assert!(worst < 1e-8 * top, "{worst}");
    // The FMU's outputs through a deployment in air, an incidence and a
    // pulse.
    let run = |modes: i32| {
        let mut m = FoldingWing::instantiate(&InstantiateContext::default())
            .unwrap()
            .with_model(full.clone());
        m.setup_experiment(0.0, None);
        m.set_integer(vr::AEROELASTIC_MODES, modes);
        m.set_real(vr::V, 200.0);
        m.set_real(vr::ALPHA, 0.02);
        m.exit_initialization(&mut VecLogger::default()).unwrap();
        let mut out = Vec::new();
        let mut t = 0.0;
        for i in 0..300 {
            m.set_real(vr::BODY_ACCEL_Z, if i == 250 { 981.0 } else { 0.0 });
            m.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
            t += 1e-3;
            out.push(
                [
                    vr::TIP_DEFLECTION,
                    vr::AERO_LIFT,
                    vr::ROOT_FORCE_Z,
                    vr::ROOT_MOMENT_X,
                    vr::ALPHA1,
                    vr::BETA1,
                    vr::MODE1,
                ]
                .map(|r| m.get_real(r)),
            );
        }
        out
    };
    let (a, b) = (run(0), run(n as i32));
    for k in 0..7 {
        let top = a.iter().map(|r| r[k].abs()).fold(0.0, f64::max);
        let diff = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x[k] - y[k]).abs())
            .fold(0.0, f64::max);
        println!("output {k}: all modes against none {diff:.2e} of {top:.3e}");
        assert!(
            top > 0.0 && diff <= 1e-7 * top,
            "output {k}: {diff} of {top}"
        );
    }
}

#[test]
fn a_state_of_one_reduction_is_refused_by_another() {
    let make = |modes: i32| {
        let mut m = FoldingWing::instantiate(&InstantiateContext::default())
            .unwrap()
            .with_model(model(0));
        m.setup_experiment(0.0, None);
        m.set_integer(vr::AEROELASTIC_MODES, modes);
        m.exit_initialization(&mut VecLogger::default()).unwrap();
        m.do_step(0.0, 1e-3, &mut VecLogger::default()).unwrap();
        m
    };
    let (mut a, b) = (make(0), make(6));
    assert_eq!(b.out_of_plane().unwrap().model.modes(), 6);
    assert_eq!(b.out_of_plane().unwrap().model.states(), 48);
    let err = a.deserialize(&b.serialize()).unwrap_err().to_string();
    println!("{err}");
    assert!(err.contains("aeroelastic.modes = 6"), "{err}");
    // The same m restores.
    let mut c = make(6);
    c.deserialize(&b.serialize()).unwrap();
}

/// On the shipped database (31 coordinates, 248 states) at the deployed
/// configuration, Mach 0.5 held (the sound speed set to 2 V), sea level:
/// the reduced model's flutter speed against the full model's and p-k on
/// the doublet lattice's own table (the default mesh, 12 normal modes,
/// Mach 0.5), for m = 4 to 31.
#[test]
fn on_the_shipped_database_the_reduced_flutter_speed_approaches_the_full_one_and_pk() {
    let Some((db, p, wing)) = shipped() else {
        return;
    };
    let mach = 0.5;
    let flutter = |m: &OutOfPlaneModel| deployed_flutter(m, &p, mach);
    let full = OutOfPlaneModel::new(wing.clone(), db.clone()).unwrap();
    let (vf, hz) = flutter(&full);
    let pk = deployed_pk(&wing, &p, mach);
    println!(
        "Mach {mach}, rho {RHO}: full state space ({} states) {vf:.1} m/s at {hz:.1} Hz; p-k (12 modes) {pk:?}",
        full.states()
    );
    for m in [4, 6, 8, 10, 12, 15, 31] {
        let r = OutOfPlaneModel::reduced(wing.clone(), db.clone(), m).unwrap();
        let (v, f) = flutter(&r);
        let against_pk = pk.map_or(f64::NAN, |(s, _)| 100.0 * (v / s - 1.0));
        println!(
            "m = {m:2} ({:3} states): {v:.1} m/s at {f:.1} Hz: {:+.3} % against the full model, {against_pk:+.3} % against p-k",
            r.states(),
            100.0 * (v / vf - 1.0)
        );
        if m >= 10 {
            assert!((v / vf - 1.0).abs() < 0.01, "m = {m}: {v} vs {vf}");
        }
        if m == 31 {
            assert!((v / vf - 1.0).abs() < 1e-5, "m = {m}: {v} vs {vf}");
        }
    }
}

/// Through the C API: aeroelastic.modes is an Integer parameter, 0 at the
/// start, and a value outside 0 to 31 is an fmi2Error that names it and
/// its range, setting nothing.
#[test]
fn an_out_of_range_mode_count_is_refused_by_name_through_the_c_api() {
    let fmu = common::load();
    let w = fmu.instantiate("modes").unwrap();
    let r = fmu.value_reference("aeroelastic.modes").unwrap();
    for bad in [-1, 32, 1000] {
        assert!(w.set_integer(&[r], &[bad]).is_err(), "{bad}");
        let said = w
            .log()
            .iter()
            .any(|e| e.message.contains("aeroelastic.modes") && e.message.contains("[0, 31]"));
        assert!(said, "{:#?}", w.log());
    }
    w.setup_experiment(0.0, None).unwrap();
    w.enter_initialization_mode().unwrap();
    assert_eq!(w.get_integer(&[r]).unwrap(), vec![0]);
    w.set_integer(&[r], &[10]).unwrap();
    assert_eq!(w.get_integer(&[r]).unwrap(), vec![10]);
    // A Real call on it is refused too.
    assert!(w.set_real(&[r], &[10.0]).is_err());
}

/// `aeroelastic.lag_modes` ([`OutOfPlaneModel::with_lag_coordinates`]) on
/// the shipped database at m = 10: the lag states of the six modes above
/// the fitted reduced frequencies (946 to 2465 Hz) dropped, 44 states of
/// 80. Against independent references and the model with every lag:
/// - the deployed flutter speed (Mach 0.5, sea level) within 0.1 % of
///   all lags' and 1 % of p-k on the doublet lattice's own table (12
///   normal modes, no rational fit);
/// - through the FMU, deployed then V and rho changing every 1 ms step
///   (as `bench_fmu`), every output within 2e-4 of its largest with all
///   lags (4e-5 measured over 1.5 s);
/// - a state saved with one lag_modes is refused by an instance with
///   another, by name, and restored by one with the same;
/// - without a reduction it is ignored (248 states).
#[test]
fn on_the_shipped_database_dropping_the_fast_modes_lags_keeps_flutter_and_outputs() {
    let Some((db, p, wing)) = shipped() else {
        return;
    };
    let all = OutOfPlaneModel::reduced(wing.clone(), db.clone(), 10).unwrap();
    let four = OutOfPlaneModel::reduced(wing.clone(), db.clone(), 10)
        .unwrap()
        .with_lag_coordinates(4)
        .unwrap();
    assert_eq!((all.states(), four.states()), (80, 44));
    assert_eq!(four.lag_coordinates(), 4);
    // (Pruned once: a second pruning is refused, not mislabelled.)
    let again = OutOfPlaneModel::reduced(wing.clone(), db.clone(), 10)
        .unwrap()
        .with_lag_coordinates(4)
        .unwrap()
        .with_lag_coordinates(0);
    assert!(again.is_err());
    let mach = 0.5;
    let (v_all, v_four) = (
        deployed_flutter(&all, &p, mach).0,
        deployed_flutter(&four, &p, mach).0,
    );
    let pk = deployed_pk(&wing, &p, mach).expect("p-k flutters").0;
    println!("flutter: all lags {v_all:.2} m/s, 4 modes' lags {v_four:.2} m/s, p-k {pk:.2} m/s");
    assert!((v_four / v_all - 1.0).abs() < 1e-3, "{v_four} vs {v_all}");
    assert!((v_four / pk - 1.0).abs() < 1e-2, "{v_four} vs p-k {pk}");

    // Through the FMU.
    let full = Arc::new(OutOfPlaneModel::new(wing.clone(), db.clone()).unwrap());
    let make = |modes: i32, lags: i32| {
        let mut m = FoldingWing::instantiate(&InstantiateContext::default())
            .unwrap()
            .with_model(full.clone());
        m.setup_experiment(0.0, None);
        m.set_integer(vr::AEROELASTIC_MODES, modes);
        m.set_integer(vr::AEROELASTIC_LAG_MODES, lags);
        m.set_real(vr::V, 250.0);
        m.set_real(vr::RHO, 1.1);
        m.set_real(vr::ALPHA, 0.02);
        m.exit_initialization(&mut VecLogger::default()).unwrap();
        m
    };
    let outputs = common::BENCH_OUTPUTS;
    let run = |m: &mut FoldingWing| {
        let mut t = 0.0;
        for _ in 0..40 {
            m.do_step(t, 5e-3, &mut VecLogger::default()).unwrap();
            t += 5e-3;
        }
        let mut y = Vec::new();
        for i in 0..300 {
            let (v, rho) = common::bench_inputs(i as f64 * 1e-3);
            m.set_real(vr::V, v);
            m.set_real(vr::RHO, rho);
            m.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
            t += 1e-3;
            y.push(outputs.map(|r| m.get_real(r)));
        }
        (y, t)
    };
    let (mut a, mut b) = (make(10, 0), make(10, 4));
    assert_eq!(b.out_of_plane().unwrap().model.states(), 44);
    let ((ya, _), (yb, t)) = (run(&mut a), run(&mut b));
    for k in 0..outputs.len() {
        let top = ya.iter().map(|y| y[k].abs()).fold(0.0, f64::max);
        let diff = ya
            .iter()
            .zip(&yb)
            .map(|(x, y)| (x[k] - y[k]).abs())
            .fold(0.0, f64::max);
        println!("output {k}: {:.1e} of its largest", diff / top);
        assert!(
            top > 0.0 && diff <= 2e-4 * top,
            "output {k}: {diff} of {top}"
        );
    }
    // States: refused by another lag_modes, restored by the same.
    let saved = b.serialize();
    let mut c = make(10, 0);
    let err = c.deserialize(&saved).unwrap_err().to_string();
    assert!(err.contains("aeroelastic.lag_modes = 4"), "{err}");
    let mut d = make(10, 4);
    d.deserialize(&saved).unwrap();
    b.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
    d.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
    assert_eq!(b.out_of_plane().unwrap().x(), d.out_of_plane().unwrap().x());
    // Ignored without a reduction.
    assert_eq!(make(0, 4).out_of_plane().unwrap().model.states(), 248);
}
