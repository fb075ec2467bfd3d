//! Long runs through the C API (libfoldingwing.so driven by
//! `foldingwing::master`):
//!
//! - the deployed wing, stepped for a long time, never gives a non-finite
//!   value, with aerodynamics on or off; with them off (and `damping = 0`
//!   where the model has structural damping) its mechanical energy, the sum
//!   of every output named `energy.*`, drifts by less than 1e-6;
//! - free motion with elastic locks (`lock.restitution = 1`) and
//!   aerodynamics off goes through thousands of impacts: the energy changes
//!   only at the plastic stops, and between them drifts by less than 1e-6.
//!
//! The energy is read from whatever `energy.*` outputs exist, so the elastic
//! and torsion modes, once they have energy outputs, are covered too (the
//! lock impacts that end the deployment excite them).
//!
//! The quick versions run in the default suite; the long ones (a million
//! communication steps each) with
//! `cargo test --release --test long_runs -- --ignored --nocapture`.
#![cfg(all(
    feature = "fmi-export",
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

mod common;

use foldingwing::master::{Fmu, Instance, VariableType};

/// Communication step, s.
const H: f64 = 1e-3;

/// What a run needs to read back each step.
struct Probe {
    reals: Vec<u32>,
    names: Vec<String>,
    /// Indices into `reals` of the `energy.*` outputs.
    energies: Vec<usize>,
    kinetic: Option<usize>,
}

impl Probe {
    fn new(fmu: &Fmu) -> Probe {
        let reals: Vec<_> = fmu
            .description()
            .variables
            .iter()
            .filter(|v| v.variable_type == VariableType::Real)
            .collect();
        let energies: Vec<usize> = (0..reals.len())
            .filter(|&i| reals[i].causality == "output" && reals[i].name.starts_with("energy."))
            .collect();
        assert!(!energies.is_empty(), "the FMU has no energy.* outputs");
        Probe {
            kinetic: reals.iter().position(|v| v.name == "energy.kinetic"),
            names: reals.iter().map(|v| v.name.clone()).collect(),
            reals: reals.iter().map(|v| v.value_reference).collect(),
            energies,
        }
    }

    /// Every Real, asserting each is finite.
    fn read(&self, wing: &Instance, values: &mut [f64]) {
        wing.get_real_into(&self.reals, values).unwrap();
        if let Some(k) = values.iter().position(|x| !x.is_finite()) {
            panic!(
                "{} = {} at t = {}",
                self.names[k],
                values[k],
                wing.time().unwrap()
            );
        }
    }

    fn energy(&self, values: &[f64]) -> f64 {
        self.energies.iter().map(|&i| values[i]).sum()
    }
}

/// Sets what exists of `settings` (parameters the model may not have yet,
/// such as `damping`, are skipped).
fn set_existing(wing: &Instance, settings: &[(&str, f64)]) {
    for (name, value) in settings {
        if wing.fmu().description().variable(name).is_some() {
            wing.set(name, *value)
                .unwrap_or_else(|e| panic!("{name} = {value}: {e}"));
        }
    }
}

/// Deploys the wing, then takes `steps` more steps checking that every value
/// stays finite; with `aero` off returns the largest energy drift relative
/// to the energy at deployment. With `aero` on, the out-of-plane
/// aeroelastic model runs too when the aerodynamic database is at hand
/// (with `aero` off the instance has no database: `damping = 0` would need
/// a database of its own; `out_of_plane_energy_drift` checks that motion).
fn deployed_wing(steps: usize, aero: bool) -> f64 {
    let fmu = common::load();
    let probe = Probe::new(&fmu);
    let options = if aero { common::aero_options() } else { None };
    let wing = match &options {
        Some(o) => fmu.instantiate_with("deployed", o).unwrap(),
        None => fmu.instantiate("deployed").unwrap(),
    };
    set_existing(
        &wing,
        &[
            ("aero.enabled", f64::from(u8::from(aero))),
            // (Its start value with the database: the one it was built for.)
            (
                "damping",
                if options.is_some() {
                    foldingwing::fmu_model::variables::default_params().damping
                } else {
                    0.0
                },
            ),
            ("V", 250.0),
            ("rho", 1.1),
            ("alpha", 0.03),
        ],
    );
    wing.initialize(0.0, None).unwrap();
    assert_eq!(common::aeroelastic_active(&wing), options.is_some());
    let mut values = vec![0.0; probe.reals.len()];
    let mut t = 0.0;
    while wing.get("deployed").unwrap() == 0.0 {
        assert!(t < 1.0, "not deployed after 1 s");
        wing.do_step(t, H).unwrap();
        t += H;
        probe.read(&wing, &mut values);
    }
    let e0 = probe.energy(&values);
    let mut worst: f64 = 0.0;
    let mut peak_kinetic: f64 = 0.0;
    for i in 0..steps {
        // Each step from the communication point the FMU reached, as a
        // master that sums steps would drift off it after 1e6 additions.
        let t = wing.time().unwrap();
        wing.do_step(t, H)
            .unwrap_or_else(|e| panic!("step {i} at t = {t}: {e}"));
        probe.read(&wing, &mut values);
        worst = worst.max((probe.energy(&values) - e0).abs());
        if let Some(k) = probe.kinetic {
            peak_kinetic = peak_kinetic.max(values[k]);
        }
    }
    let drift = worst / e0.abs().max(peak_kinetic).max(f64::MIN_POSITIVE);
    eprintln!(
        "deployed wing, aero {}, aeroelastic model {}: {steps} steps to t = {} s, energy at \
         deployment {e0} J, largest drift {worst:e} J ({drift:e} relative), peak kinetic energy \
         {peak_kinetic:e} J, at the end alpha1 = {:e} rad, aero.lift = {:e} N",
        if aero { "on" } else { "off" },
        if options.is_some() { "on" } else { "off" },
        wing.time().unwrap(),
        wing.get("alpha1").unwrap(),
        wing.get("aero.lift").unwrap(),
    );
    drift
}

/// Free motion with elastic locks and no air: returns (the largest energy
/// drift over the steps without a plastic impact, relative to the initial
/// energy; the number of elastic rebounds).
fn free_motion(steps: usize) -> (f64, usize) {
    let fmu = common::load();
    let probe = Probe::new(&fmu);
    let wing = fmu.instantiate("free").unwrap();
    set_existing(
        &wing,
        &[
            ("aero.enabled", 0.0),
            ("damping", 0.0),
            ("latch.release_time", 0.0),
            ("actuator.fire_time", 0.0),
            // No inner lock short of the body on the far side: the inner
            // wing swings through 180 deg and rebounds there.
            ("lock.theta1", std::f64::consts::PI),
            ("lock.restitution", 1.0),
        ],
    );
    wing.initialize(0.0, None).unwrap();
    // The charge fires at t = 0: a first tiny step applies it.
    wing.do_step(0.0, 1e-9).unwrap();
    let mut values = vec![0.0; probe.reals.len()];
    probe.read(&wing, &mut values);
    let e0 = probe.energy(&values);
    // Energy changes at plastic impacts are physics, not drift: the drift
    // is the sum of the changes over the steps without one.
    let (mut drift, mut worst): (f64, f64) = (0.0, 0.0);
    let (mut rebounds, mut plastic) = (0usize, 0usize);
    for i in 0..steps {
        wing.clear_log();
        let before = probe.energy(&values);
        let t = wing.time().unwrap();
        wing.do_step(t, H)
            .unwrap_or_else(|e| panic!("step {i} at t = {t}: {e}"));
        probe.read(&wing, &mut values);
        let log = wing.log();
        rebounds += log.iter().filter(|e| e.message.contains("rebound")).count();
        let dissipative = log.iter().any(|e| {
            e.message.contains("came to rest on its stop") || e.message.contains("lock engaged")
        });
        if dissipative {
            plastic += 1;
        } else {
            drift += probe.energy(&values) - before;
            worst = worst.max(drift.abs());
        }
    }
    let relative = worst / e0;
    eprintln!(
        "free motion: {steps} steps to t = {} s, {rebounds} elastic rebounds, {plastic} steps \
         with a plastic impact, initial energy {e0} J, largest drift between them {worst:e} J \
         ({relative:e} relative)",
        wing.time().unwrap()
    );
    (relative, rebounds)
}

/// The out-of-plane elastic motion of the deployed wing without air and
/// without damping, its four lowest normal modes excited (a 1 ms kick of
/// 2e4 m/s2 normal to the wing plane with the missile rolling and yawing
/// at 300 rad/s, then nothing), through the same trait the FMI layer calls
/// (in this process: the FMU has no output of the out-of-plane energy, nor
/// of the elastic velocities, to sum through the C API). The structure is
/// the FMU's (the database's options for the table's parameters, with
/// damping = 0); the database is the shipped one (not used: no air).
/// Returns the largest drift of 1/2 q'^T M q' + 1/2 q^T K q relative to
/// its value at the end of the kick.
fn out_of_plane_energy_drift(steps: usize) -> Option<f64> {
    use foldingwing::fmi::{Fmi2Model, InstantiateContext, VecLogger};
    use foldingwing::fmu_model::variables::{default_params, vr};
    use foldingwing::fmu_model::FoldingWing;
    use foldingwing::model::params::Params;
    use foldingwing::structure::WingStructure;
    use foldingwing::timedomain::database::{Database, DatabaseOptions, FILE_NAME};
    use foldingwing::timedomain::outofplane::OutOfPlaneModel;
    use std::sync::Arc;

    let dir = common::aero_resources()?;
    let p = Params {
        damping: 0.0,
        ..default_params()
    };
    let db = Arc::new(Database::read(&dir.join(FILE_NAME)).unwrap());
    let st = WingStructure::new(&p, &DatabaseOptions::for_params(&p).wing).unwrap();
    let model = Arc::new(OutOfPlaneModel::new(st, db).unwrap());
    let mut wing = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(model);
    let log = &mut VecLogger::default();
    wing.setup_experiment(0.0, None);
    wing.set_real(vr::DAMPING, 0.0);
    // (At its start value, 0.01: at the coarsest, 0.1, the deployed wing
    // keeps matrices computed short of the locks, and the energy of the
    // stiffness at the locks is then not the one conserved.)
    wing.set_boolean(vr::AERO_ENABLED, false);
    wing.exit_initialization(log).unwrap();
    assert!(wing.get_boolean(vr::AEROELASTIC_ACTIVE));
    let mut t = 0.0;
    while !wing.get_boolean(vr::DEPLOYED) {
        assert!(t < 1.0, "not deployed after 1 s");
        wing.do_step(t, H, log).unwrap();
        t = wing.time();
    }
    // The kick and the rates (the rates twist the wing through the
    // centrifugal loads on its chordwise mass moments).
    let kick = [
        (vr::BODY_ACCEL_Z, 2e4),
        (vr::BODY_OMEGA_X, 300.0),
        (vr::BODY_OMEGA_Z, 300.0),
    ];
    for (r, x) in kick {
        wing.set_real(r, x);
    }
    wing.do_step(wing.time(), H, log).unwrap();
    for (r, _) in kick {
        wing.set_real(r, 0.0);
    }
    let phi = wing.get_real(vr::PHI);
    let energy = |w: &FoldingWing| {
        let oop = w.out_of_plane().unwrap();
        let st = &oop.model.structure;
        let n = st.len();
        let x = oop.x();
        let (q, qd) = (x.rows(0, n), x.rows(n, n));
        0.5 * (qd.transpose() * st.mass() * qd)[(0, 0)]
            + 0.5 * (q.transpose() * st.stiffness(phi) * q)[(0, 0)]
    };
    let e0 = energy(&wing);
    let (mut worst, mut alpha1, mut tip): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for i in 0..steps {
        let t = wing.time();
        wing.do_step(t, H, log)
            .unwrap_or_else(|e| panic!("step {i} at t = {t}: {e}"));
        log.messages.clear();
        let e = energy(&wing);
        assert!(e.is_finite(), "energy {e} at t = {}", wing.time());
        worst = worst.max((e - e0).abs());
        alpha1 = alpha1.max(wing.get_real(vr::ALPHA1).abs());
        tip = tip.max(wing.get_real(vr::TIP_DEFLECTION).abs());
    }
    assert_eq!(wing.get_real(vr::PHI), phi, "the wing moved in its plane");
    // The energy of each of the six lowest normal modes (eta = Phi^T M q,
    // 1/2 (eta'^2 + omega^2 eta^2)): the four lowest excited.
    let oop = wing.out_of_plane().unwrap();
    let st = &oop.model.structure;
    let n = st.len();
    let modes = st.normal_modes(phi, 6).unwrap();
    let pm = modes.shapes.transpose() * st.mass();
    let x = oop.x();
    let (eta, etad) = (&pm * x.rows(0, n), &pm * x.rows(n, n));
    let shares: Vec<f64> = (0..6)
        .map(|k| 0.5 * (etad[k].powi(2) + (modes.omega[k] * eta[k]).powi(2)) / e0)
        .collect();
    eprintln!(
        "modal energy shares (of {e0:e} J), modes at {:?} Hz: {shares:.3?}",
        modes
            .omega
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect::<Vec<_>>()
    );
    assert!(
        shares[..4].iter().all(|&s| s > 1e-3),
        "a mode is not excited: {shares:.3?}"
    );
    // Both kinds of motion carry energy: a torsion of the root and a
    // deflection of the tip well above rounding.
    assert!(
        alpha1 > 1e-9 && tip > 1e-9,
        "alpha1 {alpha1:e} rad, tip {tip:e} m"
    );
    let drift = worst / e0;
    eprintln!(
        "out-of-plane motion, no air, no damping: {steps} steps to t = {} s, energy {e0:e} J, \
         largest drift {worst:e} J ({drift:e} relative), largest |alpha1| {alpha1:e} rad, \
         |tip.deflection| {tip:e} m",
        wing.time()
    );
    Some(drift)
}

#[test]
fn the_undamped_elastic_wing_in_vacuum_keeps_its_energy() {
    if let Some(drift) = out_of_plane_energy_drift(20_000) {
        assert!(drift < 1e-6, "energy drift {drift:e}");
    }
}

#[test]
#[ignore = "a million steps: cargo test --release --test long_runs -- --ignored"]
fn a_million_steps_of_the_undamped_elastic_wing_in_vacuum() {
    // Skipped, with a note, without the database (common::aero_resources).
    if let Some(drift) = out_of_plane_energy_drift(1_000_000) {
        assert!(drift < 1e-6, "energy drift {drift:e}");
    }
}

#[test]
fn the_deployed_wing_stays_finite_and_keeps_its_energy() {
    assert!(deployed_wing(20_000, false) < 1e-6);
    deployed_wing(20_000, true);
}

#[test]
fn free_motion_with_elastic_locks_keeps_its_energy_between_plastic_stops() {
    let (drift, rebounds) = free_motion(20_000);
    assert!(rebounds > 100, "only {rebounds} rebounds");
    assert!(drift < 1e-6, "energy drift {drift:e}");
}

#[test]
#[ignore = "a million steps: cargo test --release --test long_runs -- --ignored"]
fn a_million_steps_of_the_deployed_wing_without_air() {
    assert!(deployed_wing(1_000_000, false) < 1e-6);
}

#[test]
#[ignore = "a million steps: cargo test --release --test long_runs -- --ignored"]
fn a_million_steps_of_the_deployed_wing_in_the_air() {
    deployed_wing(1_000_000, true);
}

#[test]
#[ignore = "a million steps: cargo test --release --test long_runs -- --ignored"]
fn a_million_steps_of_free_motion_with_elastic_locks() {
    let (drift, rebounds) = free_motion(1_000_000);
    assert!(rebounds > 100, "only {rebounds} rebounds");
    assert!(drift < 1e-6, "energy drift {drift:e}");
}
