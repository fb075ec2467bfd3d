//! The out-of-plane aeroelastic motion inside the FMU's doStep, through
//! the same trait the FMI layer calls, on a coarse model (one grid point,
//! the open wing at Mach 0; 6 x 3 boxes per strip set, 6 component modes
//! per plate: 19 coordinates, 6 lags, 152 states) so that it stays quick.
//!
//! - The undamped structure in vacuum keeps its energy exactly, whatever
//!   the communication step, and the results do not depend on the step.
//! - A pulse response simulated through the FMU, fitted by a matrix pencil,
//!   gives the eigenvalues of the same state-space model (relative 1e-3),
//!   and it decays at 0.95 and grows at 1.05 of that model's flutter speed
//!   (sigma, the real part of an eigenvalue, 1/s, is what is printed).

mod common;

use common::coarse::{database, wing_options};
use foldingwing::fmi::{Fmi2Model, InstantiateContext, LogCategory, VecLogger};
use foldingwing::fmu_model::variables::{self, vr};
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::{OutOfPlaneModel, Schedule};
use foldingwing::timedomain::statespace::first_instability;
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::sync::Arc;

const RHO: f64 = 1.224;

fn model(p: &Params) -> Arc<OutOfPlaneModel> {
    let st = WingStructure::new(p, &wing_options()).unwrap();
    Arc::new(OutOfPlaneModel::new(st, database()).unwrap())
}

/// An initialized instance with the coarse model and parameters `p`,
/// deployed (the built-in charge, 5 ms steps to 0.2 s, in vacuum at rest).
fn deployed(p: &Params) -> FoldingWing {
    deployed_with(p, 0)
}

/// [`deployed`] with `aeroelastic.modes` = `modes`.
fn deployed_with(p: &Params, modes: i32) -> FoldingWing {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(model(p));
    m.set_integer(vr::AEROELASTIC_MODES, modes);
    m.setup_experiment(0.0, None);
    m.set_real(vr::DAMPING, p.damping);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    assert!(m.get_boolean(vr::AEROELASTIC_ACTIVE));
    let mut t = 0.0;
    while t < 0.2 - 1e-12 {
        m.do_step(t, 0.005, &mut VecLogger::default()).unwrap();
        t += 0.005;
    }
    assert!(m.get_boolean(vr::DEPLOYED));
    m
}

/// Energy of the out-of-plane motion about the static deflection under a
/// constant load g: 1/2 q'^T M q' + 1/2 (q - q_s)^T K (q - q_s).
fn energy(m: &FoldingWing, g: &nalgebra::DVector<f64>) -> f64 {
    let oop = m.out_of_plane().unwrap();
    let st = &oop.model.structure;
    let n = st.len();
    let k = st.stiffness(PI);
    let qs = k.clone().lu().solve(g).unwrap();
    let q = oop.x().rows(0, n) - qs;
    let x = oop.x();
    let qd = x.rows(n, n);
    0.5 * (qd.transpose() * st.mass() * qd)[(0, 0)] + 0.5 * (q.transpose() * &k * &q)[(0, 0)]
}

#[test]
fn the_undamped_structure_in_vacuum_keeps_its_energy_and_the_step_does_not_matter() {
    let p = Params {
        damping: 0.0,
        ..Params::default()
    };
    let start = deployed(&p);
    let t0 = start.time();
    // A step of 10 g normal to the wing plane at t0, held.
    let az = 98.1;
    let run = |h: f64, steps: usize| {
        let mut m = start.clone();
        m.set_real(vr::BODY_ACCEL_Z, az);
        m.set_real(vr::RHO, 0.0);
        let mut t = t0;
        for _ in 0..steps {
            m.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
        }
        m
    };
    let a = run(1e-3, 400);
    let b = run(2.5e-4, 1600);
    let c = run(4e-3, 100);
    let oop = a.out_of_plane().unwrap();
    let sch = Schedule {
        theta1: p.lock_theta1,
        phi: PI,
        speed: 0.0,
        density: 0.0,
        sound_speed: 340.0,
    };
    let f = foldingwing::timedomain::outofplane::Forcing {
        specific_force_z: az,
        ..Default::default()
    };
    let g = oop.forces(&sch, &f);
    let e0 = {
        // The energy after the first step of h = 4 ms (the rest of the
        // deployment's motion plus the load's potential).
        let mut m = start.clone();
        m.set_real(vr::BODY_ACCEL_Z, az);
        m.set_real(vr::RHO, 0.0);
        m.do_step(t0, 4e-3, &mut VecLogger::default()).unwrap();
        energy(&m, &g)
    };
    assert!(e0 > 0.0);
    let scale = a.out_of_plane().unwrap().x().amax();
    for (name, m) in [("h = 0.25 ms", &b), ("h = 4 ms", &c)] {
        let d = (m.out_of_plane().unwrap().x() - a.out_of_plane().unwrap().x()).amax();
        println!(
            "{name}: largest state difference from h = 1 ms {:.2e} of the largest state",
            d / scale
        );
        // The 0.25 ms run turns modal after MODAL_AFTER steps: its
        // transition matches the dense one to MODAL_MATCH of the
        // largest entry per step, and its roots (Rayleigh quotients)
        // differ from the dense step's in the last bits, a phase that
        // grows over the undamped run (4e-9 of the largest state here);
        // the dense runs agree to 1e-10.
        assert!(d <= 1e-8 * scale, "{name}: {d} against {scale}");
    }
    for (name, m) in [("h = 1 ms", &a), ("h = 0.25 ms", &b), ("h = 4 ms", &c)] {
        let e = energy(m, &g);
        println!("{name}: energy {e:.6e} J, drift {:.2e}", (e - e0) / e0);
        assert!(((e - e0) / e0).abs() < 1e-9, "{name}: {e} vs {e0}");
    }
    // The inner plate's 10 g load pushes the wing along -z: the tip
    // moves against the specific force.
    assert!(a.out_of_plane().unwrap().x().iter().all(|v| v.is_finite()));
}

/// Matrix pencil (Hua & Sarkar 1990) on samples `y` at step `h`, of the
/// order given by the singular values above 1e-10 of the largest (at most
/// `r_max`): the poles s = ln(z) / h.
fn matrix_pencil(y: &[f64], h: f64, r_max: usize) -> Vec<Complex64> {
    let n = y.len();
    let l = n / 3;
    let hank = DMatrix::from_fn(n - l, l + 1, |i, j| y[i + j]);
    let svd = hank.svd(false, true);
    let top = svd.singular_values[0];
    let r = svd
        .singular_values
        .iter()
        .filter(|&&x| x > 1e-10 * top)
        .count()
        .min(r_max);
    let v = svd.v_t.unwrap().transpose();
    let v = v.columns(0, r).into_owned();
    let v1 = v.rows(0, l).into_owned();
    let v2 = v.rows(1, l).into_owned();
    let a = v1.pseudo_inverse(1e-14).unwrap() * v2;
    a.complex_eigenvalues().iter().map(|z| z.ln() / h).collect()
}

/// The oscillatory eigenvalue with the largest real part.
fn critical(m: &OutOfPlaneModel, s: &Schedule) -> Complex64 {
    m.state_space(s)
        .unwrap()
        .0
        .eigenvalues()
        .expect("the Schur form converges")
        .into_iter()
        .filter(|z| z.im > 1.0)
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap()
}

#[test]
fn the_fmu_pulse_response_follows_the_state_space_eigenvalues_and_flutters_at_its_speed() {
    pulse_response(0);
}

/// The same with the modal reduction (`aeroelastic.modes` = 10 of the 19
/// coordinates): the FMU's response against the reduced state space's
/// eigenvalues.
#[test]
fn the_reduced_fmu_pulse_response_follows_the_reduced_state_space_eigenvalues() {
    pulse_response(10);
}

fn pulse_response(modes: i32) {
    let p = Params::default();
    let start = deployed_with(&p, modes);
    let mdl = start.out_of_plane().unwrap().model.clone();
    let sch = |v: f64| Schedule {
        theta1: p.lock_theta1,
        phi: PI,
        speed: v,
        density: RHO,
        sound_speed: 340.29,
    };
    // The state-space flutter speed: scan 100 to 1950 m/s by 50, then
    // bisect on sigma = 0.
    let growth = |v: f64| critical(&mdl, &sch(v)).re;
    let vf = first_instability(growth, 100.0, |i| 100.0 + 50.0 * i as f64, 37, 1e-6)
        .expect("no flutter below 2000 m/s");
    let sf = critical(&mdl, &sch(vf));
    println!(
        "state space ({} states): flutter at {vf:.2} m/s, {:.2} Hz",
        mdl.states(),
        sf.im / (2.0 * PI)
    );
    // The FMU's flutter.speed (the database's boundary table, 10 normal
    // modes, Mach matched: the table's only Mach number is 0 here).
    let mut probe = start.clone();
    probe.set_real(vr::RHO, RHO);
    probe.set_real(vr::V, 0.5 * vf);
    let table = probe.get_real(vr::FLUTTER_SPEED);
    let margin = probe.get_real(vr::FLUTTER_MARGIN);
    println!(
        "flutter.speed {table:.2} m/s against the state space's {vf:.2} m/s ({:+.2e}); flutter.margin at V = V_f / 2: {margin:.4}",
        table / vf - 1.0
    );
    assert!((table / vf - 1.0).abs() < 0.02, "{table} vs {vf}");
    assert!((margin - (1.0 - 0.5 * vf / table)).abs() < 1e-12);
    let h = 1e-4;
    for ratio in [0.95, 1.05] {
        let v = ratio * vf;
        let want = critical(&mdl, &sch(v));
        let mut m = start.clone();
        m.set_real(vr::V, v);
        m.set_real(vr::RHO, RHO);
        // Mach 0 in the database: any sound speed gives the same point.
        let mut t = m.time();
        // The pulse: 100 g normal to the wing for one step.
        m.set_real(vr::BODY_ACCEL_Z, 981.0);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        m.set_real(vr::BODY_ACCEL_Z, 0.0);
        let mut y = Vec::new();
        let mut envelope = Vec::new();
        for i in 0..1600 {
            m.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
            let a = m.get_real(vr::ALPHA1);
            if i >= 1000 {
                y.push(a);
            }
            envelope.push(m.get_real(vr::TIP_DEFLECTION).abs());
        }
        let poles = matrix_pencil(&y, h, 12);
        let got = poles
            .iter()
            .filter(|z| z.im > 1.0)
            .min_by(|a, b| (*a - want).norm().total_cmp(&(*b - want).norm()))
            .copied()
            .unwrap();
        let err = (got - want).norm() / want.norm();
        // Growth of the envelope: the largest |w| over the last against
        // the first 20 ms of the window.
        let peak = |a: usize, b: usize| envelope[a..b].iter().cloned().fold(0.0, f64::max);
        let grows = peak(1400, 1600) > peak(1000, 1200);
        println!(
            "V = {ratio} V_f: eigenvalue sigma {:.3} 1/s, {:.3} Hz; FMU's pencil sigma {:.3} 1/s, {:.3} Hz: relative error {err:.2e}; envelope {}",
            want.re,
            want.im / (2.0 * PI),
            got.re,
            got.im / (2.0 * PI),
            if grows { "grows" } else { "decays" }
        );
        assert!(err < 1e-3, "{got} vs {want}");
        assert_eq!(grows, ratio > 1.0);
        assert_eq!(want.re > 0.0, ratio > 1.0);
    }
}

#[test]
fn without_resources_the_aeroelastic_model_is_off_and_says_so() {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    let mut log = VecLogger::default();
    m.exit_initialization(&mut log).unwrap();
    assert!(!m.get_boolean(vr::AEROELASTIC_ACTIVE));
    assert!(log
        .messages
        .iter()
        .any(|(c, t)| *c == LogCategory::Warning && t.contains("aeroelastic model is off")));
    // Required: a clear error.
    let mut m = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    m.set_boolean(vr::AEROELASTIC_ENABLED, true);
    let e = m
        .exit_initialization(&mut VecLogger::default())
        .unwrap_err();
    assert!(e.message.contains("aeroelastic.enabled = true"), "{e}");
    // Off: silent.
    let mut m = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    m.set_boolean(vr::AEROELASTIC_ENABLED, false);
    let mut log = VecLogger::default();
    m.exit_initialization(&mut log).unwrap();
    assert!(log.messages.is_empty(), "{:?}", log.messages);
}

#[test]
fn a_damaged_database_in_the_resources_is_an_error_at_initialization() {
    let dir = std::env::temp_dir().join(format!("fw-td-res-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("aero.db"), b"FWAERODB not a database at all......").unwrap();
    let ctx = InstantiateContext {
        resource_dir: Some(dir.clone()),
        ..Default::default()
    };
    let mut m = FoldingWing::instantiate(&ctx).unwrap();
    let e = m
        .exit_initialization(&mut VecLogger::default())
        .unwrap_err();
    assert!(e.message.contains("aero.db"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_state_restores_the_out_of_plane_states_bit_for_bit() {
    let p = Params::default();
    let mut m = deployed(&p);
    m.set_real(vr::BODY_ACCEL_Z, 500.0);
    let t = m.time();
    m.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
    let saved = m.serialize();
    let mut a = m.clone();
    a.do_step(t + 1e-3, 1e-3, &mut VecLogger::default())
        .unwrap();
    let mut b = deployed(&p);
    b.deserialize(&saved).unwrap();
    b.do_step(t + 1e-3, 1e-3, &mut VecLogger::default())
        .unwrap();
    assert_eq!(a.out_of_plane().unwrap().x(), b.out_of_plane().unwrap().x());
    assert!(a.get_real(vr::ALPHA1) != 0.0);
    // An instance without the model refuses those states.
    let mut c = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    c.set_boolean(vr::AEROELASTIC_ENABLED, false);
    c.exit_initialization(&mut VecLogger::default()).unwrap();
    assert!(c.deserialize(&saved).is_err());
}

#[test]
fn a_held_incidence_settles_on_the_static_aeroelastic_solution_and_the_root_carries_the_lift() {
    let p = Params::default();
    let mut m = deployed(&p);
    let (v, alpha) = (200.0, 0.02);
    m.set_real(vr::V, v);
    m.set_real(vr::RHO, RHO);
    m.set_real(vr::ALPHA, alpha);
    let mut t = m.time();
    // 2 % damping: the slowest mode (28 Hz) decays by e^-1 in 0.28 s.
    for _ in 0..400 {
        m.do_step(t, 0.01, &mut VecLogger::default()).unwrap();
        t += 0.01;
    }
    let oop = m.out_of_plane().unwrap();
    let mdl = oop.model.clone();
    let n = mdl.coordinates();
    let db = &mdl.database;
    let mach = v / 340.29;
    let aero = db.rational(p.lock_theta1, PI, mach);
    let extras = db.extras(p.lock_theta1, PI, mach);
    let qd = 0.5 * RHO * v * v;
    // (K - q_d A0) q = q_d f_alpha alpha: the lag states of a steady
    // deflection are zero (x_L' = R x_L + E q' with q' = 0).
    let k = mdl.structure.stiffness(PI) - &aero.a0 * qd;
    let qs = k.lu().solve(&(&extras.f_alpha * (qd * alpha))).unwrap();
    let q = oop.x().rows(0, n).into_owned();
    let err = (&q - &qs).amax() / qs.amax();
    let lift = qd * ((&extras.a0 * &qs)[0] + extras.y_alpha[0] * alpha);
    let fmu_lift = m.get_real(vr::AERO_LIFT);
    println!(
        "static deflection: FMU vs (K - q A0)^-1 q f_alpha alpha {err:.2e}; lift {fmu_lift:.4} N against {lift:.4} N; alpha1 {:.3e} rad",
        q[0]
    );
    assert!(err < 1e-6, "{err}");
    assert!((fmu_lift - lift).abs() < 1e-6 * lift.abs());
    assert!(lift.abs() > 0.0);
    // At rest the pin carries the lift on top of the rigid plates' loads
    // (in vacuum and at rest, the rigid share of force_z is zero).
    let fz = m.get_real(vr::ROOT_FORCE_Z);
    assert!(
        (fz - fmu_lift).abs() < 1e-6 * lift.abs() + 1e-9,
        "{fz} vs {fmu_lift}"
    );
}

/// Release only (`cargo test --release --test fmu_timedomain -- --ignored`):
/// a million 1 ms steps of the deployed wing in vacuum, undamped, after a
/// pulse that excites the bending and torsion modes: the energy of the
/// free motion stays put.
#[test]
#[ignore]
fn a_million_steps_of_the_undamped_structure_keep_its_energy() {
    let p = Params {
        damping: 0.0,
        ..Params::default()
    };
    let mut m = deployed(&p);
    m.set_real(vr::RHO, 0.0);
    let mut t = m.time();
    let h = 1e-3;
    // 100 g along z and a roll rate step for one step, then free.
    m.set_real(vr::BODY_ACCEL_Z, 981.0);
    m.set_real(vr::BODY_OMEGA_X, 5.0);
    m.set_real(vr::BODY_OMEGA_Z, 5.0);
    m.do_step(t, h, &mut VecLogger::default()).unwrap();
    t += h;
    m.set_real(vr::BODY_ACCEL_Z, 0.0);
    m.set_real(vr::BODY_OMEGA_X, 0.0);
    m.set_real(vr::BODY_OMEGA_Z, 0.0);
    let zero = nalgebra::DVector::zeros(m.out_of_plane().unwrap().model.coordinates());
    let e0 = energy(&m, &zero);
    let a0 = m.get_real(vr::ALPHA1).abs();
    let mut worst: f64 = 0.0;
    let mut alpha_max: f64 = 0.0;
    for i in 0..1_000_000 {
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        if i % 1000 == 0 {
            let e = energy(&m, &zero);
            worst = worst.max(((e - e0) / e0).abs());
            alpha_max = alpha_max.max(m.get_real(vr::ALPHA1).abs());
        }
    }
    let e = energy(&m, &zero);
    worst = worst.max(((e - e0) / e0).abs());
    println!(
        "1e6 steps of 1 ms: energy {e0:.6e} J, largest relative drift {worst:.2e}; alpha1 up to {alpha_max:.3e} rad (first {a0:.3e}); {} exponentials",
        m.out_of_plane().unwrap().recomputed
    );
    assert!(alpha_max > 0.0, "torsion excited");
    assert!(worst < 1e-6, "{worst}");
}

/// Statics, independent of the integrator and the aerodynamics: under a
/// uniform specific force f_z the root springs (the only moment path to
/// the missile: the root pin is a point constraint) carry the moment of
/// the plates' weight about O1, sum m_p (y_p, -x_p) f_z, whatever the
/// configuration. Checks the mass rows, the root coordinates and their
/// springs together.
#[test]
fn under_a_uniform_load_the_root_springs_carry_the_plates_moment_about_the_root() {
    use foldingwing::model::geometry::Configuration;
    use foldingwing::timedomain::outofplane::{Forcing, OutOfPlane};
    let p = Params::default();
    let mdl = model(&p);
    let oop = OutOfPlane::new(mdl.clone());
    let fz = 98.1;
    for (theta1, phi) in [(p.lock_theta1, PI), (1.2, 1.0), (0.3, 0.0)] {
        let s = Schedule {
            theta1,
            phi,
            speed: 0.0,
            density: 0.0,
            sound_speed: 340.0,
        };
        let g = oop.forces(
            &s,
            &Forcing {
                specific_force_z: fz,
                ..Default::default()
            },
        );
        let q = mdl.structure.stiffness(phi).lu().solve(&g).unwrap();
        let x1 = nalgebra::Vector3::new(theta1.cos(), theta1.sin(), 0.0);
        let y1 = nalgebra::Vector3::new(-theta1.sin(), theta1.cos(), 0.0);
        // The moment the springs exert on the wing balances that of the
        // inertial load -rho f_z at r: int r x (-rho f_z ez) = -f_z sum m_p (y_p, -x_p, 0).
        let springs = -(x1 * (p.torsion_k * q[0]) + y1 * (p.flap_k * q[1]));
        let cfg = Configuration::new(&p, theta1, phi);
        let mut load = nalgebra::Vector3::zeros();
        for pl in [cfg.inner, cfg.outer] {
            let c = pl.centroid();
            load -= nalgebra::Vector3::new(c.y, -c.x, 0.0) * (pl.mass * fz);
        }
        let err = (springs + load).norm() / load.norm();
        println!(
            "theta1 {:.1} deg, phi {:.1} deg: root spring moments {:.5?} N.m against the load's {:.5?}: {err:.1e}",
            theta1.to_degrees(),
            phi.to_degrees(),
            -springs,
            load
        );
        assert!(err < 1e-6, "{err}");
    }
}

#[test]
fn a_state_taken_with_lagging_caches_continues_bit_for_bit_with_the_schedule_tolerance() {
    let p = Params::default();
    let mut m = deployed(&p);
    assert_eq!(m.get_real(vr::SCHEDULE_TOLERANCE), 0.03);
    let h = 1e-3;
    let mut t = m.time();
    m.set_real(vr::ALPHA, 0.02);
    m.set_real(vr::V, 150.0);
    m.do_step(t, h, &mut VecLogger::default()).unwrap();
    t += h;
    // 0.3 % faster: within the tolerance, the matrices stay those of 150 m/s
    // (the step corrected to 150.5 m/s).
    m.set_real(vr::V, 150.5);
    let n0 = m.out_of_plane().unwrap().recomputed;
    m.do_step(t, h, &mut VecLogger::default()).unwrap();
    t += h;
    assert_eq!(m.out_of_plane().unwrap().recomputed, n0, "the cache lags");
    let _ = m.get_real(vr::AERO_LIFT);
    let saved = m.serialize();
    let mut b = deployed(&p);
    b.deserialize(&saved).unwrap();
    // (Past HELD_AFTER steps at 150.5 m/s, where both discretize at it:
    // at the same step, since the count of held steps is in the state.)
    let held = foldingwing::timedomain::outofplane::HELD_AFTER as usize;
    for _ in 0..held + 10 {
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        b.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        assert_eq!(m.get_real(vr::AERO_LIFT), b.get_real(vr::AERO_LIFT));
    }
    assert_eq!(m.out_of_plane().unwrap().recomputed, n0 + 1);
    assert_eq!(m.out_of_plane().unwrap().x(), b.out_of_plane().unwrap().x());
}

#[test]
fn entering_the_transonic_band_is_logged_once_per_crossing() {
    let p = Params::default();
    let mut m = deployed(&p);
    let mut t = m.time();
    let count = |m: &mut FoldingWing, v: f64, t: &mut f64| {
        m.set_real(vr::V, v);
        let mut log = VecLogger::default();
        m.do_step(*t, 1e-3, &mut log).unwrap();
        *t += 1e-3;
        log.messages
            .iter()
            .filter(|(c, s)| *c == LogCategory::Warning && s.contains("transonic"))
            .count()
    };
    assert_eq!(count(&mut m, 300.0, &mut t), 0); // M 0.88
    assert_eq!(count(&mut m, 340.0, &mut t), 1); // M 1.0: entered
    assert_eq!(count(&mut m, 350.0, &mut t), 0); // still inside
    assert_eq!(count(&mut m, 450.0, &mut t), 0); // M 1.32: left
    assert_eq!(count(&mut m, 400.0, &mut t), 1); // M 1.18: entered again
}

/// Outputs of `m` that the modal step must reproduce (those that a
/// uniform load normal to the wing excites).
fn probes(m: &mut FoldingWing) -> [f64; 4] {
    [
        vr::TIP_DEFLECTION,
        vr::ROOT_FORCE_Z,
        vr::ROOT_MOMENT_X,
        vr::ROOT_BENDING_MOMENT,
    ]
    .map(|r| m.get_real(r))
}

/// With the inputs held, after MODAL_AFTER steps with the same schedule
/// the step turns modal (a 2 x 2 product per pair of states): it
/// continues the dense exponential's trajectory to rounding. The reference
/// stays dense: V moves by one part in 2^52 every step, within a schedule
/// tolerance of 1e-12, so the step is reused but never repeats exactly.
/// At 200 m/s in vacuum (the lag roots at -beta V / b; the coarse model's
/// eigenvectors in air do not pass the modal gate, the default model's
/// do: `bench_fmu` compares that case with a dense reference).
#[test]
fn the_modal_step_continues_the_dense_one() {
    use foldingwing::timedomain::outofplane::MODAL_AFTER;
    let p = Params::default();
    let start = deployed(&p);
    let h = 1e-3;
    let setup = |m: &mut FoldingWing| {
        m.set_real(vr::V, 200.0);
        m.set_real(vr::RHO, 0.0);
        m.set_real(vr::ALPHA, 0.02);
        m.set_real(vr::BODY_ACCEL_Z, 50.0);
    };
    let mut a = start.clone();
    let mut b = start.clone();
    setup(&mut a);
    setup(&mut b);
    a.set_real(vr::SCHEDULE_TOLERANCE, 0.0);
    b.set_real(vr::SCHEDULE_TOLERANCE, 1e-12);
    let mut t = a.time();
    let steps = MODAL_AFTER as usize + 300;
    let mut worst = [0.0f64; 4];
    let mut scale = [0.0f64; 4];
    for i in 0..steps {
        b.set_real(vr::V, 200.0 * (1.0 + f64::EPSILON * (i % 2) as f64));
        a.do_step(t, h, &mut VecLogger::default()).unwrap();
        b.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        let (ya, yb) = (probes(&mut a), probes(&mut b));
        for k in 0..4 {
            worst[k] = worst[k].max((ya[k] - yb[k]).abs());
            scale[k] = scale[k].max(yb[k].abs());
        }
    }
    assert!(a.out_of_plane().unwrap().is_modal());
    assert!(!b.out_of_plane().unwrap().is_modal());
    let rel: Vec<f64> = worst.iter().zip(&scale).map(|(w, s)| w / s).collect();
    let shown: Vec<String> = rel.iter().map(|e| format!("{e:.1e}")).collect();
    println!(
        "modal against dense over {steps} steps (tip.deflection, root.force_z, root.moment_x, root.bending_moment): {}",
        shown.join(", ")
    );
    assert!(rel.iter().all(|&e| e < 1e-8), "{rel:?}");
}

/// A state saved just before the switch to the modal step, and one after
/// it, continue bit for bit in other instances, as the original did.
#[test]
fn the_state_restores_bit_for_bit_across_the_switch_to_the_modal_step() {
    use foldingwing::timedomain::outofplane::MODAL_AFTER;
    let p = Params::default();
    let mut m = deployed(&p);
    m.set_real(vr::V, 200.0);
    m.set_real(vr::RHO, 0.0);
    m.set_real(vr::BODY_ACCEL_Z, 50.0);
    let h = 1e-3;
    let mut t = m.time();
    let (before, after) = (MODAL_AFTER as usize - 2, MODAL_AFTER as usize + 5);
    let mut saved = Vec::new();
    let mut original = Vec::new();
    for i in 0..MODAL_AFTER as usize + 40 {
        if i == before || i == after {
            saved.push((i, t, m.serialize()));
        }
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        original.push(probes(&mut m));
    }
    assert!(m.out_of_plane().unwrap().is_modal());
    for (i0, t_saved, bytes) in saved {
        let mut a = deployed(&p);
        a.deserialize(&bytes).unwrap();
        let mut b = a.clone();
        let mut t = t_saved;
        for k in 0..30 {
            a.do_step(t, h, &mut VecLogger::default()).unwrap();
            b.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
            let y = probes(&mut a);
            assert_eq!(y, original[i0 + k], "saved at step {i0}, {k} steps on");
            assert_eq!(y, probes(&mut b));
        }
        assert!(a.out_of_plane().unwrap().is_modal());
    }
}

/// The out-of-plane model of the default parameters on the shipped
/// database (`common::aero_resources`), or None (skipped, with a note).
fn shipped_model() -> Option<OutOfPlaneModel> {
    let dir = common::aero_resources()?;
    let db = Database::read(&dir.join(foldingwing::timedomain::database::FILE_NAME)).unwrap();
    let st = WingStructure::new(&Params::default(), &WingOptions::default()).unwrap();
    Some(OutOfPlaneModel::new(st, Arc::new(db)).unwrap())
}

/// `bench_fmu`'s deployed case: the locked wing at V = 250 m/s, rho =
/// 1.1 kg/m3, a = 340.29 m/s.
fn bench_schedule(p: &Params) -> Schedule {
    Schedule {
        theta1: p.lock_theta1,
        phi: p.lock_phi,
        speed: 250.0,
        density: 1.1,
        sound_speed: 340.29,
    }
}

/// On the shipped database at the deployed schedule (V = 250 m/s,
/// rho = 1.1 kg/m3, 1 ms, `bench_fmu`'s case): the Taylor-16 exponential
/// agrees with nalgebra's Padé exponential, and the real modal form, with
/// Roger's lag clusters as blocks, reproduces that exponential
/// (V exp(L h) V^-1) to rounding, so the modal step is the dense one.
#[test]
fn on_the_shipped_database_the_modal_form_reproduces_the_pade_exponential() {
    use foldingwing::timedomain::statespace::{balance, exponential, real_modes};
    let Some(mdl) = shipped_model() else {
        return;
    };
    let p = Params::default();
    let s = bench_schedule(&p);
    let (ss, _) = mdl.state_space(&s).unwrap();
    let (n, h) = (ss.len(), 1e-3);
    let mut ab = &ss.a * h;
    let d = balance(&mut ab);
    let pade = ab.clone().exp();
    let top = pade.amax();
    let taylor = (exponential(&ab) - &pade).amax() / top;
    let m = real_modes(&ss.a, 1e7).expect("a well-conditioned modal form");
    let mut l = DMatrix::<f64>::zeros(n, n);
    for (&(o, w), b) in m.blocks.iter().zip(&m.matrices) {
        for i in 0..w {
            for j in 0..w {
                l[(o + i, o + j)] = b[w * i + j] * h;
            }
        }
    }
    // In the balanced coordinates: V_b = D^-1 V.
    let (mut vb, mut vbi) = (m.basis.clone(), m.inverse.clone());
    for (i, di) in d.iter().enumerate() {
        vb.row_mut(i).scale_mut(1.0 / di);
        vbi.column_mut(i).scale_mut(*di);
    }
    let modal = (&vb * l.exp() * &vbi - &pade).amax() / top;
    let largest = m.blocks.iter().map(|b| b.1).max().unwrap();
    println!(
        "{n} states, {} blocks (largest {largest}), condition {:.1e}: Taylor-16 against Padé {taylor:.1e}, modal against Padé {modal:.1e} of the largest entry",
        m.blocks.len(),
        m.condition
    );
    assert!(taylor < 1e-10, "{taylor}");
    assert!(modal < 1e-10, "{modal}");
}

/// On the shipped database at the deployed schedule, unreduced and
/// reduced to 10 and 10 + 4 folded modes: the block form of the augmented
/// exponential (`exponential_augmented`, the FMU's discretization: its
/// squarings chosen from the powers' norms) against nalgebra's Padé
/// exponential of the whole balanced augmented matrix [[A, B], [0, 0]] h.
#[test]
fn on_the_shipped_database_the_augmented_exponential_matches_pade() {
    use foldingwing::timedomain::statespace::{balance, exponential_augmented};
    let Some(full) = shipped_model() else {
        return;
    };
    let p = Params::default();
    let s = bench_schedule(&p);
    for (m, f) in [(0, 0), (10, 0), (10, 4)] {
        let mdl =
            OutOfPlaneModel::reduced_folded(full.structure.clone(), full.database.clone(), m, f)
                .unwrap();
        let (ss, _) = mdl.state_space(&s).unwrap();
        let (ns, n, h) = (ss.len(), ss.n, 1e-3);
        let mut aug = DMatrix::<f64>::zeros(ns + n, ns + n);
        aug.view_mut((0, 0), (ns, ns)).copy_from(&(&ss.a * h));
        // The input block scaled to A h's norm, as the FMU does.
        let bh = &ss.b * (h * (ss.a * h).norm() / (&ss.b * h).norm());
        aug.view_mut((0, ns), (ns, n)).copy_from(&bh);
        balance(&mut aug);
        let pade = aug.clone().exp();
        let (phi, gamma) = exponential_augmented(
            &aug.view((0, 0), (ns, ns)).into_owned(),
            &aug.view((0, ns), (ns, n)).into_owned(),
        );
        let top = pade.amax();
        let e_phi = (&phi - pade.view((0, 0), (ns, ns))).amax() / top;
        let e_gamma = (&gamma - pade.view((0, ns), (ns, n))).amax() / top;
        println!(
            "modes {m} + {f} ({ns} states): block Taylor against Padé {e_phi:.1e} (Phi), {e_gamma:.1e} (Gamma) of the largest entry"
        );
        assert!(e_phi < 1e-12 && e_gamma < 1e-12, "{e_phi} {e_gamma}");
    }
}

/// A modal step reused within the schedule tolerance (V moved by less
/// than it) with the cubic alone (order 4) stays modal, and a state saved
/// then continues bit for bit in another instance: the stored modal
/// coordinates are read in the same basis. At the default order (the
/// stiff pairs split out of the cubic, which the modal step's coordinates
/// do not do) the move is discretized anew, dense, at the new schedule,
/// and a state saved then continues bit for bit too.
#[test]
fn a_state_saved_while_a_modal_step_serves_within_the_tolerance_restores_bit_for_bit() {
    use foldingwing::timedomain::outofplane::{CUBIC, MODAL_AFTER};
    let p = Params::default();
    for order in [i32::from(CUBIC), variables::CORRECTION_ORDER] {
        let mut m = deployed(&p);
        m.set_integer(vr::CORRECTION_ORDER, order);
        m.set_real(vr::V, 200.0);
        m.set_real(vr::RHO, 0.0);
        m.set_real(vr::BODY_ACCEL_Z, 50.0);
        m.set_real(vr::SCHEDULE_TOLERANCE, 0.01);
        let h = 1e-3;
        let mut t = m.time();
        for _ in 0..MODAL_AFTER as usize + 5 {
            m.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
        }
        assert!(m.out_of_plane().unwrap().is_modal());
        let before = m.out_of_plane().unwrap().recomputed;
        m.set_real(vr::V, 200.5);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        let o = m.out_of_plane().unwrap();
        if order == i32::from(CUBIC) {
            assert!(o.is_modal() && o.recomputed == before, "order {order}");
        } else {
            assert!(!o.is_modal() && o.recomputed == before + 1, "order {order}");
        }
        let saved = m.serialize();
        let mut b = deployed(&p);
        b.deserialize(&saved).unwrap();
        for k in 0..20 {
            m.do_step(t, h, &mut VecLogger::default()).unwrap();
            b.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
            assert_eq!(
                probes(&mut m),
                probes(&mut b),
                "order {order}, {k} steps on"
            );
        }
        assert_eq!(m.out_of_plane().unwrap().x(), b.out_of_plane().unwrap().x());
    }
}

/// The forcing of the corrected-step tests: a held incidence of 0.02 rad
/// and a specific force of 500 m/s^2 along z.
fn incidence_and_load() -> foldingwing::timedomain::outofplane::Forcing {
    foldingwing::timedomain::outofplane::Forcing {
        incidence: 0.02,
        specific_force_z: 500.0,
        ..Default::default()
    }
}

/// The largest difference of `a` to `b` over the samples, over the largest
/// magnitude of `b`.
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let range = b.iter().fold(0.0f64, |r, x| r.max(x.abs()));
    // (A NaN difference is kept, not passed over as f64::max does: the
    // callers' bounds then fail.)
    a.iter().zip(b).fold(0.0f64, |e, (x, y)| {
        let d = (x - y).abs();
        if d > e || d.is_nan() {
            d
        } else {
            e
        }
    }) / range
}

/// The shipped database's model reduced to the `modes` lowest deployed
/// modes (None without the resources).
fn reduced_shipped(modes: usize) -> Option<Arc<OutOfPlaneModel>> {
    let dir = common::aero_resources()?;
    let db = Database::read(&dir.join(foldingwing::timedomain::database::FILE_NAME)).unwrap();
    let st = WingStructure::new(&Params::default(), &WingOptions::default()).unwrap();
    Some(Arc::new(
        OutOfPlaneModel::reduced(st, Arc::new(db), modes).unwrap(),
    ))
}

/// tip.deflection, aero.lift and alpha1 after each 1 ms step of `o` at
/// the schedules `schedule(i)`, i in `steps`, with `incidence_and_load`.
fn outputs_along(
    o: &mut foldingwing::timedomain::outofplane::OutOfPlane,
    steps: std::ops::RangeInclusive<usize>,
    schedule: impl Fn(usize) -> Schedule,
) -> [Vec<f64>; 3] {
    let f = incidence_and_load();
    let mut y = [Vec::new(), Vec::new(), Vec::new()];
    for i in steps {
        let s = schedule(i);
        o.advance(1e-3, &s, &f).unwrap();
        let out = o.outputs(&s, &f).unwrap();
        for (v, x) in y
            .iter_mut()
            .zip([out.tip_deflection, out.aero_lift, out.alpha1])
        {
            v.push(x);
        }
    }
    y
}

/// With V and rho moving at every step within the schedule tolerance, the
/// corrected step (ETD2RK on the move of the schedule, the default) follows
/// the exact exponential at each step's own schedule (tolerance 0: a new
/// exponential every step, an independent path that never evaluates the
/// correction): the lift and the tip deflection within 2e-4 of their
/// range over 300 steps and the final state within 1e-3 of its largest
/// entry (measured 9.6e-5, 1.1e-4, 5.9e-4), where freezing the matrices
/// (order 0) is off by 6e-2, 3.5e-2, 0.3; the exponential Euler step
/// (order 1) lies in between (1.8e-3, 2.8e-3, 7e-3).
#[test]
fn the_corrected_step_follows_the_exact_exponential_at_the_moving_schedule() {
    use foldingwing::timedomain::outofplane::OutOfPlane;
    let p = Params::default();
    let m = model(&p);
    let s0 = Schedule {
        theta1: p.lock_theta1,
        phi: p.lock_phi,
        speed: 200.0,
        density: 1.1,
        sound_speed: 340.0,
    };
    let f = incidence_and_load();
    let h = 1e-3;
    let schedule = |i: usize| {
        let t = i as f64 * h;
        Schedule {
            speed: 200.0 * (1.0 + 0.04 * (2.0 * PI * 5.0 * t).sin()),
            density: 1.1 * (1.0 - 0.1 * t),
            ..s0
        }
    };
    let run = |tolerance: f64, order: u8| {
        let mut o = OutOfPlane::new(m.clone());
        o.tolerance = tolerance;
        o.order = order;
        // A few steps at s0 from rest (the cached step's schedule).
        for _ in 0..3 {
            o.advance(h, &s0, &f).unwrap();
        }
        let mut lift = Vec::new();
        let mut tip = Vec::new();
        for i in 1..=300 {
            let s = schedule(i);
            o.advance(h, &s, &f).unwrap();
            let y = o.outputs(&s, &f).unwrap();
            lift.push(y.aero_lift);
            tip.push(y.tip_deflection);
        }
        (o, lift, tip)
    };
    let (exact, lift_ref, tip_ref) = run(0.0, 2);
    assert_eq!(exact.recomputed, 301, "a new exponential every step");
    let err = relative_error;
    let mut errors = Vec::new();
    for order in [0u8, 1, 2] {
        let (o, lift, tip) = run(0.1, order);
        assert_eq!(o.recomputed, 1, "one exponential, at s0");
        let x = o.x();
        let xr = exact.x();
        let state = (&x - &xr).amax() / xr.amax();
        let e = [err(&lift, &lift_ref), err(&tip, &tip_ref), state];
        println!(
            "order {order}: aero.lift {:.1e}, tip.deflection {:.1e}, final state {:.1e}",
            e[0], e[1], e[2]
        );
        errors.push(e);
    }
    let worst = |e: &[f64; 3]| e.iter().fold(0.0f64, |a, &b| a.max(b));
    assert!(worst(&errors[0]) > 1e-2, "frozen {:?}", errors[0]);
    let e = errors[2];
    assert!(e[0] < 2e-4 && e[1] < 2e-4 && e[2] < 1e-3, "ETD2RK {e:?}");
    assert!(worst(&errors[2]) < worst(&errors[1]) && worst(&errors[1]) < worst(&errors[0]));
}

/// On the shipped database reduced to 10 modes (`bench_fmu`'s case: V =
/// 250 + 20 sin(4 pi t) m/s, rho = 1.1 (1 - 0.05 t), 200 steps of 1 ms,
/// tolerance 0.03, from rest: the transient of the forcing's onset), the
/// cubic correction (the default order) follows the exact exponential at
/// each step's own schedule (tolerance 0, an independent path that never
/// evaluates a correction) to 1e-5 of the range on tip.deflection and
/// aero.lift and 1e-4 on alpha1, and is at least 10 times closer on all
/// three than ETD2RK's linear form (measured: cubic 2.8e-6, 3.8e-6,
/// alpha1 5.3e-5; ETD2RK 1.0e-4, 1.2e-4, 7.7e-4; before the placement ahead of session 9 3.1e-6 and 1.3e-4 on tip). The state turns by some
/// 0.8 rad per step in the flutter mode
/// there, where a linear form of x(s) misses theta^2 / 8 of dA x and a
/// cubic one theta^4 / 384.
#[test]
fn the_cubic_correction_follows_the_exact_exponential_on_the_shipped_model() {
    use foldingwing::timedomain::outofplane::{OutOfPlane, CUBIC};
    let Some(m) = reduced_shipped(10) else {
        return;
    };
    let s0 = bench_schedule(&Params::default());
    let schedule = |i: usize| {
        let t = i as f64 * 1e-3;
        Schedule {
            speed: 250.0 + 20.0 * (2.0 * PI * 2.0 * t).sin(),
            density: 1.1 * (1.0 - 0.05 * t),
            ..s0
        }
    };
    let run = |tolerance: f64, order: u8| {
        let mut o = OutOfPlane::new(m.clone());
        assert_eq!(o.order, CUBIC, "the default");
        o.tolerance = tolerance;
        o.order = order;
        let y = outputs_along(&mut o, 1..=200, schedule);
        (o.recomputed, y)
    };
    let (count, exact) = run(0.0, CUBIC);
    assert_eq!(count, 200, "a new exponential every step");
    let errors = |y: &[Vec<f64>; 3]| -> [f64; 3] {
        std::array::from_fn(|k| relative_error(&y[k], &exact[k]))
    };
    let (count, cubic) = run(0.03, CUBIC);
    assert!(count < 10, "{count} exponentials");
    let (_, linear) = run(0.03, 2);
    let (c, l) = (errors(&cubic), errors(&linear));
    println!(
        "cubic: tip {:.1e}, lift {:.1e}, alpha1 {:.1e}",
        c[0], c[1], c[2]
    );
    println!(
        "ETD2RK: tip {:.1e}, lift {:.1e}, alpha1 {:.1e}",
        l[0], l[1], l[2]
    );
    assert!(c[0] < 1e-5 && c[1] < 1e-5 && c[2] < 1e-4, "cubic {c:?}");
    assert!(
        (0..3).all(|k| c[k] * 10.0 < l[k]),
        "cubic {c:?}, ETD2RK {l:?}"
    );
}

/// On a ramp of V (250 to 290 m/s over 0.4 s, rho falling 4 %), the
/// reduced shipped model (m = 10), tolerance 0.01: a new discretization
/// placed ahead of the motion (`Schedule::ahead`, AHEAD = 0.8) serves
/// about 1 + AHEAD tolerances of it, so the ramp's ln(290 / 250) = 0.148
/// takes about 0.148 / (1.8 x 0.01) = 8.2 exponentials after the first,
/// where placing each at the schedule that left the last takes 14.8
/// (measured with AHEAD = 0: 15 in all). Each corrected step stays within
/// the tolerance of its cached schedule, so the outputs follow the exact
/// exponential at every step's schedule (an independent run, tolerance
/// 0) as closely as with AHEAD = 0 (measured: 9 exponentials; tip 4.9e-7,
/// lift 1.4e-6, alpha1 1.7e-5 of the range, against 5.2e-7, 1.5e-6,
/// 1.8e-5 with AHEAD = 0).
#[test]
fn a_discretization_placed_ahead_serves_a_ramp_with_fewer_exponentials() {
    use foldingwing::timedomain::outofplane::OutOfPlane;
    let Some(m) = reduced_shipped(10) else {
        return;
    };
    let s0 = bench_schedule(&Params::default());
    let steps = 400;
    let schedule = |i: usize| {
        let r = i as f64 / steps as f64;
        Schedule {
            speed: 250.0 + 40.0 * r,
            density: 1.1 * (1.0 - 0.04 * r),
            ..s0
        }
    };
    let run = |tolerance: f64| {
        let mut o = OutOfPlane::new(m.clone());
        o.tolerance = tolerance;
        let y = outputs_along(&mut o, 0..=steps, schedule);
        (o.recomputed, y)
    };
    let (_, exact) = run(0.0);
    let (count, y) = run(0.01);
    let e: [f64; 3] = std::array::from_fn(|k| relative_error(&y[k], &exact[k]));
    println!(
        "{count} exponentials; tip {:.1e}, lift {:.1e}, alpha1 {:.1e}",
        e[0], e[1], e[2]
    );
    assert!(count <= 10, "{count} exponentials (1 + 8.2 expected)");
    assert!(e[0] < 1e-5 && e[1] < 1e-5 && e[2] < 1e-4, "{e:?}");
}

/// Inputs held, then V stepped by 1.1 times the tolerance and held again
/// (m = 10, tolerance 0.03): the new discretization is at the new
/// schedule, not ahead of the jump (a point 0.8 jumps beyond would serve
/// it within the tolerance, corrected forever), so the held steps repeat
/// it exactly and the step turns modal after MODAL_AFTER of them, as with
/// the inputs held from the start.
#[test]
fn a_jump_from_held_inputs_is_discretized_at_the_new_schedule() {
    use foldingwing::timedomain::outofplane::{OutOfPlane, MODAL_AFTER};
    let Some(m) = reduced_shipped(10) else {
        return;
    };
    let s0 = bench_schedule(&Params::default());
    let s1 = Schedule {
        speed: s0.speed * (1.0 + 1.1 * 0.03),
        ..s0
    };
    let mut o = OutOfPlane::new(m);
    o.tolerance = 0.03;
    let jump = 5;
    let held = jump + MODAL_AFTER as usize + 2;
    outputs_along(&mut o, 0..=held, |i| if i < jump { s0 } else { s1 });
    assert_eq!(
        o.recomputed, 3,
        "at s0, at s1, and the switch to the modal step"
    );
    assert!(o.is_modal(), "the held schedule is served exactly");
}

/// Order STIFF (the stiff pairs' free motion exponentiated at the current
/// schedule) against the cubic (order 4, the default), both against the
/// exact exponential at every step's own schedule (tolerance 0, an
/// independent path that never evaluates a correction): m = 10, 300 steps
/// at 250 m/s, then 400 with V = 250 + 20 sin(4 pi t) and rho falling 5 %
/// per second (`bench_fmu`'s manoeuvre), tolerance 0.03. Measured:
/// tip.deflection 1.4e-7 against 3.3e-7, aero.lift 7.3e-8 against
/// 2.2e-7, alpha1 4.0e-7 against 4.3e-6 of their largest.
#[test]
fn the_stiff_pairs_exponentiated_follow_the_exact_exponential_closer_than_the_cubic() {
    use foldingwing::timedomain::outofplane::{OutOfPlane, CUBIC, ITERATED, STIFF};
    let Some(m) = reduced_shipped(10) else {
        return;
    };
    let s0 = bench_schedule(&Params::default());
    let warm = 300;
    let schedule = |i: usize| {
        let t = i.saturating_sub(warm) as f64 * 1e-3;
        Schedule {
            speed: 250.0 + 20.0 * (4.0 * PI * t).sin(),
            density: 1.1 * (1.0 - 0.05 * t),
            ..s0
        }
    };
    let run = |tolerance: f64, order: u8| {
        let mut o = OutOfPlane::new(m.clone());
        o.tolerance = tolerance;
        o.order = order;
        let y = outputs_along(&mut o, 0..=warm + 400, schedule);
        y.map(|v| v[warm..].to_vec())
    };
    let exact = run(0.0, CUBIC);
    let error = |y: &[Vec<f64>; 3]| -> [f64; 3] {
        std::array::from_fn(|k| relative_error(&y[k], &exact[k]))
    };
    let cubic = error(&run(0.03, CUBIC));
    let stiff = error(&run(0.03, STIFF));
    println!(
        "tip, lift, alpha1: stiff pairs {:.1e} {:.1e} {:.1e}, cubic {:.1e} {:.1e} {:.1e}",
        stiff[0], stiff[1], stiff[2], cubic[0], cubic[1], cubic[2]
    );
    assert!(stiff[2] < 0.2 * cubic[2], "alpha1 {stiff:?} {cubic:?}");
    assert!(
        stiff[0] < cubic[0] && stiff[1] < cubic[1],
        "{stiff:?} {cubic:?}"
    );
    assert!(stiff.iter().all(|&e| e < 1e-6), "{stiff:?}");
    // Order ITERATED (the cubic passed again through its corrected end
    // point): closer again at 0.03, and at 0.1 (one discretization for
    // the whole run, V moving by 8 %) about what order 5 gives at 0.03
    // (measured: alpha1 4.1e-7 against 4.0e-7, the others closer).
    let iterated = error(&run(0.03, ITERATED));
    let wide = error(&run(0.1, ITERATED));
    println!(
        "tip, lift, alpha1: iterated {:.1e} {:.1e} {:.1e}, at 0.1 {:.1e} {:.1e} {:.1e}",
        iterated[0], iterated[1], iterated[2], wide[0], wide[1], wide[2]
    );
    for k in 0..3 {
        assert!(iterated[k] < stiff[k], "{iterated:?} {stiff:?}");
        assert!(wide[k] < 1.25 * stiff[k], "{wide:?} {stiff:?}");
    }
}

/// Through the FMU on the shipped database (m = 10, lag_modes 4): the
/// deployment by the built-in charge, then V and rho at every 1 ms step
/// (`bench_fmu`'s manoeuvre) while the deployment's transient decays,
/// against the same instance's exact schedule (tolerance 1e-12, V moved
/// by one part in 2^52 every other step: every step discretized at its
/// own schedule, an independent path), 300 steps, every output every
/// step. At tolerance 0.03 order 5 leaves alpha1 and root.force_z above
/// 1e-6 of their largest (measured 2.3e-6, 1.4e-6); order ITERATED has
/// every output within 1e-6 (measured 5.3e-7 at most but root.force_z's
/// 8.3e-7), each closer than order 5, alpha1 4.4 times. Then the same
/// after 0.7 s of constant inputs, where the served step has turned
/// modal: the move away from it is discretized anew at the default order
/// (every output within 1e-6, measured 3.3e-7 at most but root.force_z's
/// 8.3e-7), where order 4's modal step, corrected by the cubic alone,
/// leaves alpha1 above 1e-6 (measured 7.1e-6; order 6 gave 6.8e-6 while
/// it kept correcting the modal step).
#[test]
fn after_the_deployment_the_iterated_cubic_keeps_every_output_within_1e_6_of_the_exact_schedule() {
    let Some(m) = shipped_model() else {
        return;
    };
    let m = Arc::new(m);
    let outputs = common::BENCH_OUTPUTS;
    let run = |tolerance: f64, order: i32, hold: usize| -> (Vec<Vec<f64>>, bool) {
        let mut f = FoldingWing::instantiate(&InstantiateContext::default())
            .unwrap()
            .with_model(m.clone());
        f.set_integer(vr::AEROELASTIC_MODES, 10);
        f.set_integer(vr::AEROELASTIC_LAG_MODES, 4);
        f.set_integer(vr::CORRECTION_ORDER, order);
        for (r, v) in [(vr::V, 250.0), (vr::RHO, 1.1), (vr::ALPHA, 0.02)] {
            f.set_real(r, v);
        }
        f.set_real(vr::SCHEDULE_TOLERANCE, tolerance);
        f.exit_initialization(&mut VecLogger::default()).unwrap();
        let mut t = 0.0;
        for h in [5e-3; 39].into_iter().chain([1e-3; 5]) {
            f.do_step(t, h, &mut VecLogger::default()).unwrap();
            t += h;
        }
        let exact = |i: usize| tolerance < 1e-9 && i % 2 == 1;
        for i in 0..hold {
            let v = if exact(i) {
                250.0 * (1.0 + f64::EPSILON)
            } else {
                250.0
            };
            f.set_real(vr::V, v);
            f.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
            t += 1e-3;
        }
        let modal = f.out_of_plane().unwrap().is_modal();
        let y = (0..300)
            .map(|i| {
                let s = i as f64 * 1e-3;
                let (v, rho) = common::bench_inputs(s);
                f.set_real(
                    vr::V,
                    if exact(i) {
                        v * (1.0 + f64::EPSILON)
                    } else {
                        v
                    },
                );
                f.set_real(vr::RHO, rho);
                f.do_step(t + s, 1e-3, &mut VecLogger::default()).unwrap();
                outputs.iter().map(|&r| f.get_real(r)).collect()
            })
            .collect();
        (y, modal)
    };
    let errors = |hold: usize, orders: [i32; 2]| {
        let (exact, _) = run(1e-12, 6, hold);
        let error = |order: i32| -> (Vec<f64>, bool) {
            let (y, modal) = run(0.03, order, hold);
            let e = (0..outputs.len())
                .map(|k| {
                    let column = |y: &[Vec<f64>]| y.iter().map(|r| r[k]).collect::<Vec<_>>();
                    relative_error(&column(&y), &column(&exact))
                })
                .collect();
            (e, modal)
        };
        orders.map(error)
    };
    let [(five, _), (six, _)] = errors(0, [5, 6]);
    println!("order 5 {five:?}, order 6 {six:?}");
    assert!(five[0] > 1e-6, "{five:?}");
    assert!(six.iter().all(|&e| e < 1e-6), "{six:?}");
    assert!(
        six.iter().zip(&five).all(|(s, f)| s < f),
        "{six:?} {five:?}"
    );
    assert!(six[0] < 0.3 * five[0], "{six:?} {five:?}");
    let [(four, modal_four), (held, modal_six)] = errors(700, [4, 6]);
    println!("after the hold: order 4 {four:?}, order 6 {held:?}");
    assert!(modal_four && modal_six, "the hold turned the step modal");
    assert!(four[0] > 1e-6, "{four:?}");
    assert!(held.iter().all(|&e| e < 1e-6), "{held:?}");
}

/// `aeroelastic.correction_order` through the FMU (the coarse model, the
/// default tolerance): 6 by default; 4 is kept in the state (a restored
/// instance reports it and continues bit for bit, V and rho changing at
/// every step), and a change drops the cached step (the next one is
/// discretized at the new order, as a restored state would be).
#[test]
fn the_correction_order_is_kept_in_the_state_and_a_change_rediscretizes() {
    let p = Params::default();
    let mut m = deployed(&p);
    assert_eq!(m.get_integer(vr::CORRECTION_ORDER), 6);
    let h = 1e-3;
    let inputs = |m: &mut FoldingWing, i: usize| {
        let t = i as f64 * h;
        m.set_real(vr::V, 250.0 + 20.0 * (4.0 * PI * t).sin());
        m.set_real(vr::RHO, 1.1 * (1.0 - 0.05 * t));
    };
    m.set_real(vr::ALPHA, 0.02);
    let mut t = m.time();
    for i in 0..20 {
        inputs(&mut m, i);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
    }
    let n0 = m.out_of_plane().unwrap().recomputed;
    m.set_integer(vr::CORRECTION_ORDER, 4);
    inputs(&mut m, 20);
    m.do_step(t, h, &mut VecLogger::default()).unwrap();
    t += h;
    assert_eq!(
        m.out_of_plane().unwrap().recomputed,
        n0 + 1,
        "discretized at order 4"
    );
    for i in 21..40 {
        inputs(&mut m, i);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
    }
    let saved = m.serialize();
    let mut b = deployed(&p);
    b.deserialize(&saved).unwrap();
    assert_eq!(b.get_integer(vr::CORRECTION_ORDER), 4);
    for i in 40..80 {
        inputs(&mut m, i);
        inputs(&mut b, i);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        b.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        assert_eq!(m.get_real(vr::ALPHA1), b.get_real(vr::ALPHA1));
    }
    assert_eq!(m.out_of_plane().unwrap().x(), b.out_of_plane().unwrap().x());
}

/// With `aeroelastic.correction_order` = 0 (the cached matrices frozen)
/// from the start, a state saved after the deployment continues bit for
/// bit while V moves within the tolerance. (A state saved right after a
/// moving step, whose step about the end carries its correction at every
/// order, is the case `advance` guards by using no correction at order
/// 0; this test does not reach it: the wing has been at rest since
/// 0.125 s.)
#[test]
fn order_zero_after_the_deployment_restores_bit_for_bit() {
    let p = Params::default();
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(model(&p));
    m.set_integer(vr::CORRECTION_ORDER, 0);
    m.setup_experiment(0.0, None);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    let mut t = 0.0;
    while t < 0.2 - 1e-12 {
        m.do_step(t, 0.005, &mut VecLogger::default()).unwrap();
        t += 0.005;
    }
    assert!(m.get_boolean(vr::DEPLOYED));
    let h = 1e-3;
    let mut b = m.clone();
    let saved = m.serialize();
    b.deserialize(&saved).unwrap();
    for i in 0..20 {
        let v = 250.0 * (1.0 + 0.001 * i as f64);
        m.set_real(vr::V, v);
        b.set_real(vr::V, v);
        m.do_step(t, h, &mut VecLogger::default()).unwrap();
        b.do_step(t, h, &mut VecLogger::default()).unwrap();
        t += h;
        assert_eq!(
            m.get_real(vr::AERO_LIFT),
            b.get_real(vr::AERO_LIFT),
            "step {i}"
        );
    }
}

/// Inputs held after a move within the tolerance (m = 10, tolerance
/// 0.03, V up by half the tolerance from held inputs): the cached step
/// serves the new schedule, corrected, for HELD_AFTER steps, then it is
/// discretized at it; the held steps are then exact and turn modal after
/// MODAL_AFTER of them, as with the inputs held from the start. Before
/// 2026-12 the corrected step served such a hold for good (never exact,
/// never modal: some 7 us per step instead of under 1 us).
#[test]
fn a_schedule_held_after_a_move_is_discretized_at_itself() {
    use foldingwing::timedomain::outofplane::{OutOfPlane, HELD_AFTER, MODAL_AFTER};
    let Some(m) = reduced_shipped(10) else {
        return;
    };
    let s0 = bench_schedule(&Params::default());
    let s1 = Schedule {
        speed: s0.speed * (1.0 + 0.5 * 0.03),
        ..s0
    };
    let mut o = OutOfPlane::new(m);
    o.tolerance = 0.03;
    let moved = 5;
    let key = |o: &OutOfPlane| o.cache_keys().0.unwrap();
    outputs_along(&mut o, 0..=moved + HELD_AFTER as usize - 1, |i| {
        if i < moved {
            s0
        } else {
            s1
        }
    });
    assert_eq!(o.recomputed, 1, "s1 served at s0's step, corrected");
    assert_eq!(key(&o).held, Some((s1, HELD_AFTER)));
    o.advance(1e-3, &s1, &incidence_and_load()).unwrap();
    assert_eq!(o.recomputed, 2, "discretized at the held schedule");
    assert_eq!((key(&o).schedule, key(&o).held), (s1, None));
    for _ in 0..MODAL_AFTER + 1 {
        o.advance(1e-3, &s1, &incidence_and_load()).unwrap();
    }
    assert_eq!(o.recomputed, 3, "and the switch to the modal step");
    assert!(o.is_modal(), "the held schedule is served exactly");
}

/// The correction of a modal step (in its coordinates) is that of the
/// dense step (the shipped database, deployed, 250 m/s): the same 300 steps of a moving schedule after 503 at s0,
/// once with s0 exactly (the step turns modal) and once with V off by one
/// part in 2^52 every other step (within the tolerance, never an exact
/// repeat: the step stays dense), agree to 1e-8 of the largest state
/// (measured 6.1e-10).
#[test]
fn the_modal_step_is_corrected_as_the_dense_one() {
    use foldingwing::timedomain::outofplane::{OutOfPlane, MODAL_AFTER};
    // The shipped database's model (the coarse one's eigenvectors in air
    // do not pass the modal gate).
    let Some(m) = shipped_model().map(Arc::new) else {
        return;
    };
    let p = Params::default();
    let s0 = bench_schedule(&p);
    let f = incidence_and_load();
    let h = 1e-3;
    let run = |jitter: bool| {
        let mut o = OutOfPlane::new(m.clone());
        o.tolerance = 0.1;
        for i in 0..MODAL_AFTER as usize + 3 {
            let s = Schedule {
                speed: s0.speed * (1.0 + f64::EPSILON * (jitter && i % 2 == 1) as u8 as f64),
                ..s0
            };
            o.advance(h, &s, &f).unwrap();
        }
        assert_eq!(o.is_modal(), !jitter);
        for i in 1..=300 {
            let t = i as f64 * h;
            let s = Schedule {
                speed: 250.0 * (1.0 + 0.04 * (2.0 * PI * 5.0 * t).sin()),
                density: 1.1 * (1.0 - 0.1 * t),
                ..s0
            };
            o.advance(h, &s, &f).unwrap();
        }
        assert_eq!(o.is_modal(), !jitter);
        o.x()
    };
    let (modal, dense) = (run(false), run(true));
    let d = (&modal - &dense).amax() / dense.amax();
    println!("modal against dense, corrected: {d:.1e}");
    assert!(d < 1e-8, "{d:e}");
}

/// With the inputs held, blocks of the modal step that reach a fixed point
/// (bit for bit) are copied instead of multiplied, and the outputs reuse
/// their share: the states and the outputs are the same bits as those of
/// a step that multiplies every block and sums every share (the same
/// instance with that knowledge dropped before each step:
/// `stored_state_mut`), on the shipped database.
#[test]
fn settled_modal_blocks_are_skipped_without_changing_a_bit() {
    // The shipped database's model at bench_fmu's deployed case (the
    // coarse one's eigenvectors in air do not pass the modal gate), full
    // and reduced to 10 deployed + 4 folded modes (the recommended
    // reduction: the same paths on its 112 states).
    let Some(full) = shipped_model() else {
        return;
    };
    let reduced =
        OutOfPlaneModel::reduced_folded(full.structure.clone(), full.database.clone(), 10, 4)
            .unwrap();
    for m in [full, reduced] {
        settled_blocks_skip_bit_for_bit(Arc::new(m));
    }
}

fn settled_blocks_skip_bit_for_bit(m: Arc<OutOfPlaneModel>) {
    use foldingwing::structure::PlateId;
    use foldingwing::timedomain::outofplane::{Forcing, OutOfPlane, MODAL_AFTER};
    let p = Params::default();
    let s = bench_schedule(&p);
    let f = Forcing {
        incidence: 0.02,
        specific_force_z: 50.0,
        ..Forcing::default()
    };
    let h = 1e-3;
    let states = m.states();
    let mut a = OutOfPlane::new(m);
    a.apply_point_impulse(&s, PlateId::Outer, 0.1, 0.0, 0.01)
        .unwrap();
    let mut b = a.clone();
    let mut most = 0;
    for i in 0..MODAL_AFTER as usize + 3000 {
        a.advance(h, &s, &f).unwrap();
        b.stored_state_mut();
        b.advance(h, &s, &f).unwrap();
        let bits =
            |o: &OutOfPlane| -> Vec<u64> { o.stored_state().iter().map(|v| v.to_bits()).collect() };
        assert_eq!(bits(&a), bits(&b), "step {i}");
        let (ya, yb) = (a.outputs(&s, &f).unwrap(), b.outputs(&s, &f).unwrap());
        assert_eq!(format!("{ya:?}"), format!("{yb:?}"), "step {i}");
        most = most.max(a.settled_blocks().0);
    }
    assert!(a.is_modal(), "{states} states: the step did not turn modal");
    let (_, blocks) = a.settled_blocks();
    println!("{states} states: settled up to {most} of {blocks} blocks");
    assert!(most > 0, "no block settled");
}
