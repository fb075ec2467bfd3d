//! Results that depend only on the inputs, never on what a master read or
//! when, nor on a saved and restored state (issues 6 and 7), with the
//! out-of-plane aeroelastic model on and a schedule tolerance: each case
//! against the same run done another way, bit for bit; and the locked wing
//! against the conservation of its energy.
//!
//! Release builds with the database (`common::aero_resources`; skipped with
//! a note without it): `cargo test --release --test determinism`.

mod common;

use foldingwing::fmi::{Causality, Fmi2Model, InstantiateContext, ValueType, VecLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;

const H: f64 = 1e-3;

/// An instance with the database of `common::aero_resources` (None, the
/// test skipping, without one).
fn aero_instance() -> Option<FoldingWing> {
    let dir = common::aero_resources()?;
    let ctx = InstantiateContext {
        resource_dir: Some(dir.to_path_buf()),
        ..Default::default()
    };
    Some(FoldingWing::instantiate(&ctx).unwrap())
}

/// Every Real output, bit for bit.
fn outputs(m: &mut FoldingWing) -> Vec<(&'static str, u64)> {
    FoldingWing::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.value_type == ValueType::Real)
        .map(|v| (v.name, m.get_real(v.value_reference).to_bits()))
        .collect()
}

/// A wing that opens in flight, accelerating: the schedule moves in every
/// direction (theta1, phi, V, Mach) while the wing opens, then only in V.
fn wing(tolerance: f64) -> Option<FoldingWing> {
    let mut m = aero_instance()?;
    m.setup_experiment(0.0, None);
    m.set_real(vr::SCHEDULE_TOLERANCE, tolerance);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    assert!(m.get_boolean(vr::AEROELASTIC_ACTIVE));
    Some(m)
}

/// The inputs at step k.
fn set_inputs(m: &mut FoldingWing, k: usize) {
    let t = k as f64 * H;
    m.set_real(vr::V, 250.0 + 200.0 * t);
    m.set_real(vr::RHO, 1.1 - 0.2 * t);
    m.set_real(vr::SOUND_SPEED, 340.0 - 10.0 * t);
    m.set_real(vr::ALPHA, 0.03 + 0.05 * t);
    m.set_real(vr::BODY_ACCEL_Z, 40.0 * (30.0 * t).sin());
    m.set_real(vr::BODY_OMEGA_X, 2.0);
}

/// Steps k in `from..to`, reading every output after each when `read`.
fn run(m: &mut FoldingWing, from: usize, to: usize, read: bool) {
    for k in from..to {
        set_inputs(m, k);
        if read {
            outputs(m);
        }
        m.do_step(k as f64 * H, H, &mut VecLogger::default())
            .unwrap();
        if read {
            outputs(m);
        }
    }
}

/// Steps while the wing opens (about 0.1 s) and after it locked.
const STEPS: usize = 250;
/// Where the state is saved: the wing is opening.
const SAVE_AT: usize = 60;

fn state_bits(m: &FoldingWing) -> Vec<u64> {
    m.out_of_plane()
        .unwrap()
        .x()
        .iter()
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn the_outputs_do_not_depend_on_which_were_read_or_when() {
    for tolerance in [0.0, 0.01, 0.1] {
        let Some(mut every) = wing(tolerance) else {
            return;
        };
        run(&mut every, 0, STEPS, true);
        let mut at_end = wing(tolerance).unwrap();
        run(&mut at_end, 0, STEPS, false);
        assert!(every.get_boolean(vr::DEPLOYED));
        assert_eq!(
            state_bits(&every),
            state_bits(&at_end),
            "tolerance {tolerance}"
        );
        let (a, b) = (outputs(&mut every), outputs(&mut at_end));
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(
                x,
                y,
                "tolerance {tolerance}: {} is {} read every step, {} read at the end only",
                x.0,
                f64::from_bits(x.1),
                f64::from_bits(y.1)
            );
        }
    }
}

#[test]
fn a_state_restored_mid_run_ends_bit_identical() {
    for tolerance in [0.01, 0.1] {
        let Some(mut straight) = wing(tolerance) else {
            return;
        };
        run(&mut straight, 0, STEPS, true);
        // Saved while the wing opens, after reading the outputs, restored
        // into a fresh instance that reads nothing until the end.
        let mut first = wing(tolerance).unwrap();
        run(&mut first, 0, SAVE_AT, true);
        assert!(!first.get_boolean(vr::DEPLOYED) && first.get_real(vr::THETA1) > 0.1);
        let saved = first.serialize();
        let mut restored = wing(tolerance).unwrap();
        run(&mut restored, 0, 3, false);
        restored.deserialize(&saved).unwrap();
        run(&mut restored, SAVE_AT, STEPS, false);
        assert_eq!(
            state_bits(&straight),
            state_bits(&restored),
            "tolerance {tolerance}"
        );
        assert_eq!(
            outputs(&mut straight),
            outputs(&mut restored),
            "tolerance {tolerance}"
        );
    }
}

#[test]
fn the_outputs_in_initialization_mode_are_those_after_it() {
    let Some(mut m) = aero_instance() else {
        return;
    };
    m.setup_experiment(0.0, None);
    set_inputs(&mut m, 0);
    // Read, then a parameter changes (the model read for the outputs is
    // dropped and built again), then read again.
    outputs(&mut m);
    m.set_real(vr::ACTUATOR_IMPULSE, 4.0);
    let before = outputs(&mut m);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    assert!(m.get_boolean(vr::AEROELASTIC_ACTIVE));
    let after = outputs(&mut m);
    assert_eq!(before, after);
    // Not trivially: the incidence's lift is there before the first step.
    let lift = m.get_real(vr::AERO_LIFT);
    assert!(lift.abs() > 1e-3, "aero.lift {lift}");
}

/// The undamped wing in vacuum, once locked, keeps the energy of the
/// locked configuration's structure, 1/2 q'^T M q' + 1/2 q^T K(phi_lock) q,
/// to rounding (the exact exponential); matrices kept from short of the
/// locks (phi up to 0.1 rad off at the coarsest tolerance) conserve
/// another energy, and this one swings by percents.
#[test]
fn the_locked_wing_steps_with_the_locked_configurations_matrices() {
    use foldingwing::timedomain::outofplane::Schedule;
    for tolerance in [0.01, 0.1] {
        let Some(mut m) = aero_instance() else {
            return;
        };
        let log = &mut VecLogger::default();
        m.setup_experiment(0.0, None);
        m.set_real(vr::SCHEDULE_TOLERANCE, tolerance);
        m.set_real(vr::DAMPING, 0.0);
        m.set_boolean(vr::AERO_ENABLED, false);
        m.exit_initialization(log).unwrap();
        let mut k = 0;
        while !m.get_boolean(vr::DEPLOYED) {
            assert!(k < 1000, "not deployed after 1 s");
            m.do_step(k as f64 * H, H, log).unwrap();
            k += 1;
        }
        m.set_real(vr::BODY_ACCEL_Z, 2e4);
        m.set_real(vr::BODY_OMEGA_X, 300.0);
        m.do_step(k as f64 * H, H, log).unwrap();
        k += 1;
        m.set_real(vr::BODY_ACCEL_Z, 0.0);
        m.set_real(vr::BODY_OMEGA_X, 0.0);
        let p = m.params().clone();
        let energy = |m: &FoldingWing| {
            let oop = m.out_of_plane().unwrap();
            let st = &oop.model.structure;
            let n = st.len();
            let x = oop.x();
            let (q, qd) = (x.rows(0, n), x.rows(n, n));
            0.5 * (qd.transpose() * st.mass() * qd)[(0, 0)]
                + 0.5 * (q.transpose() * st.stiffness(p.lock_phi) * q)[(0, 0)]
        };
        let e0 = energy(&m);
        let mut worst: f64 = 0.0;
        for _ in 0..2000 {
            m.do_step(k as f64 * H, H, log).unwrap();
            k += 1;
            worst = worst.max((energy(&m) - e0).abs() / e0);
        }
        let (step, _) = m.out_of_plane().unwrap().cache_keys();
        let at: Schedule = step.unwrap().schedule;
        println!("tolerance {tolerance}: energy {e0:e} J, largest relative drift {worst:e}; matrices at theta1 {}, phi {}", at.theta1, at.phi);
        assert_eq!((at.theta1, at.phi), (p.lock_theta1, p.lock_phi));
        assert!(
            worst < 1e-6,
            "tolerance {tolerance}: energy drift {worst:e}"
        );
    }
}
