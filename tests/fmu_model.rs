//! The FoldingWing model behind the FMI layer: its table, its state bytes
//! and its refusals, through the same trait the FMI layer calls.

use foldingwing::fmi::{Causality, Fmi2Model, InstantiateContext, NullLogger, Phase, ValueType};
use foldingwing::fmu_model::variables::{variables, vr};
use foldingwing::fmu_model::FoldingWing;
use std::collections::HashSet;

/// INTERFACE.md's names (a contract with outside tools), except those the
/// out-of-plane issues add with their physics.
const CONTRACT: &[&str] = &[
    "V",
    "rho",
    "impulse",
    "piston_force",
    "alpha",
    "sound_speed",
    "body.accel_x",
    "body.accel_y",
    "body.accel_z",
    "body.omega_x",
    "body.omega_y",
    "body.omega_z",
    "inner.span",
    "inner.chord",
    "outer.span",
    "outer.chord",
    "thickness",
    "density",
    "spring.k",
    "spring.eta",
    "spring.free_angle",
    "lock.theta1",
    "lock.phi",
    "lock.restitution",
    "latch.release_theta1",
    "latch.release_time",
    "piston.arm",
    "actuator.impulse",
    "actuator.fire_time",
    "aero.enabled",
    "aero.edge_cd",
    "theta1",
    "theta2",
    "phi",
    "theta1_dot",
    "theta2_dot",
    "phi_dot",
    "inner_locked",
    "outer_locked",
    "deployed",
    "deploy_time",
    "root.force_x",
    "root.force_y",
    "root.force_z",
    "root.moment_x",
    "root.moment_y",
    "root.moment_z",
    "fold_pin.moment",
];

fn new() -> FoldingWing {
    FoldingWing::instantiate(&InstantiateContext::default()).unwrap()
}

fn value(m: &mut FoldingWing, r: u32, t: ValueType) -> f64 {
    match t {
        ValueType::Real => m.get_real(r),
        ValueType::Boolean => m.get_boolean(r) as u8 as f64,
        ValueType::Integer => f64::from(m.get_integer(r)),
    }
}

#[test]
fn the_table_keeps_the_interface_contract() {
    let names: HashSet<&str> = variables().iter().map(|v| v.name).collect();
    assert_eq!(names.len(), variables().len(), "names are unique");
    let vrs: HashSet<(u32, bool)> = variables()
        .iter()
        .map(|v| (v.value_reference, v.value_type == ValueType::Real))
        .collect();
    assert_eq!(
        vrs.len(),
        variables().len(),
        "value references are unique per type"
    );
    for name in CONTRACT {
        assert!(names.contains(name), "INTERFACE.md's `{name}` is missing");
    }
    for v in variables() {
        assert!(!v.description.is_empty(), "{} has no description", v.name);
        if v.unit == "rad" {
            assert_eq!(v.display_unit, Some("deg"), "{}", v.name);
        }
        if v.causality != Causality::Output {
            assert!(
                v.in_range(v.start) || v.value_type == ValueType::Boolean,
                "{} start outside its range",
                v.name
            );
        }
    }
}

#[test]
fn a_new_instance_reports_the_tables_start_values() {
    let mut m = new();
    for v in variables() {
        let got = value(&mut m, v.value_reference, v.value_type);
        if v.causality == Causality::Output {
            // Calculated outputs: the documented value after instantiation.
            assert!(
                (got - v.start).abs() <= 1e-12 * v.start.abs().max(1.0),
                "{}: {got} vs {}",
                v.name,
                v.start
            );
        } else {
            assert_eq!(got, v.start, "{}", v.name);
        }
    }
}

fn deploy_partly() -> FoldingWing {
    let mut m = new();
    m.set_real(vr::V, 150.0);
    m.set_real(vr::BODY_ACCEL_X, 200.0);
    m.setup_experiment(0.0, None);
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut t = 0.0;
    for _ in 0..60 {
        m.do_step(t, 1e-3, &mut NullLogger).unwrap();
        t += 1e-3;
    }
    m
}

fn outputs(m: &mut FoldingWing) -> Vec<u64> {
    variables()
        .iter()
        .map(|v| value(m, v.value_reference, v.value_type).to_bits())
        .collect()
}

#[test]
fn state_bytes_restore_a_fresh_instance_bit_exactly() {
    let mut a = deploy_partly();
    let bytes = a.serialize();
    let mut b = new();
    b.deserialize(&bytes).unwrap();
    assert_eq!(outputs(&mut a), outputs(&mut b));
    let mut t = a.time();
    for _ in 0..100 {
        a.do_step(t, 1e-3, &mut NullLogger).unwrap();
        b.do_step(t, 1e-3, &mut NullLogger).unwrap();
        t += 1e-3;
        assert_eq!(outputs(&mut a), outputs(&mut b), "t = {t}");
    }
    assert!(
        a.get_boolean(vr::DEPLOYED),
        "the run goes through the locks"
    );
}

#[test]
fn truncated_or_foreign_state_bytes_are_refused_and_change_nothing() {
    let good = deploy_partly().serialize();
    let mut m = deploy_partly();
    let before = m.serialize();
    for cut in [0, 3, 6, 40, good.len() / 2, good.len() - 1] {
        assert!(m.deserialize(&good[..cut]).is_err(), "cut at {cut}");
    }
    let mut longer = good.clone();
    longer.push(0);
    assert!(m.deserialize(&longer).is_err());
    let mut foreign = good.clone();
    foreign[0] ^= 0xff;
    assert!(m.deserialize(&foreign).is_err());
    let mut bad_version = good.clone();
    bad_version[4] ^= 0x01;
    assert!(m.deserialize(&bad_version).is_err());
    // A NaN where the state time is kept (after the header, 19 Real
    // parameters, the aero flag, 12 inputs, the applied impulse and the
    // start time).
    let mut nan_time = good.clone();
    let k = 4 + 2 + 19 * 8 + 1 + 12 * 8 + 8 + 8;
    nan_time[k..k + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(m.deserialize(&nan_time).is_err());
    // An unknown hold code.
    let mut bad_hold = good.clone();
    bad_hold[k + 5 * 8] = 9;
    assert!(m.deserialize(&bad_hold).is_err());
    assert_eq!(m.serialize(), before);
}

#[test]
fn a_decreasing_cumulative_impulse_is_refused_with_its_name_and_range() {
    let mut m = new();
    m.validate_real(vr::IMPULSE, 2.0, Phase::Stepping).unwrap();
    m.set_real(vr::IMPULSE, 2.0);
    let e = m
        .validate_real(vr::IMPULSE, 1.0, Phase::Stepping)
        .unwrap_err();
    assert!(
        e.message.contains("impulse") && e.message.contains("[2, 10000]"),
        "{}",
        e.message
    );
    assert_eq!(m.get_real(vr::IMPULSE), 2.0);
}

#[test]
fn inconsistent_parameters_are_refused_at_initialization() {
    let mut m = new();
    m.set_real(vr::PISTON_ARM, 0.5);
    let e = m.exit_initialization(&mut NullLogger).unwrap_err();
    assert!(e.message.contains("piston.arm"), "{}", e.message);
}

#[test]
fn the_impulse_input_deploys_the_wing_without_the_builtin_charge() {
    let mut m = new();
    m.set_real(vr::ACTUATOR_IMPULSE, 0.0);
    m.setup_experiment(0.0, None);
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut t = 0.0;
    for k in 0..300 {
        if k == 5 {
            m.validate_real(vr::IMPULSE, 4.2, Phase::Stepping).unwrap();
            m.set_real(vr::IMPULSE, 4.2);
        }
        m.do_step(t, 1e-3, &mut NullLogger).unwrap();
        t += 1e-3;
        if k < 5 {
            assert_eq!(m.get_real(vr::THETA1), 0.0);
        }
    }
    assert!(m.get_boolean(vr::DEPLOYED));
    // The same impulse 0.8 ms later than the built-in charge (5 ms against
    // 4.2 ms): the same motion, shifted.
    let shifted = m.get_real(vr::DEPLOY_TIME) - 0.0008;
    assert!((shifted - 0.1249).abs() < 1e-9, "{shifted}");
}

#[test]
fn a_stowed_wing_in_a_wind_stays_exactly_at_rest_until_the_impulse() {
    // The stowed plates lie along the stream: the air only presses them on
    // their stop (round-off in the strip loads must not lift them off).
    let mut m = new();
    m.set_real(vr::ACTUATOR_IMPULSE, 0.0);
    m.set_real(vr::V, 50.0);
    m.set_real(vr::BODY_ACCEL_X, 300.0);
    m.setup_experiment(0.0, None);
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut t = 0.0;
    for _ in 0..100 {
        m.do_step(t, 1e-3, &mut NullLogger).unwrap();
        t += 1e-3;
        assert_eq!(m.get_real(vr::THETA1), 0.0, "t = {t}");
        assert_eq!(m.get_real(vr::PHI), 0.0, "t = {t}");
    }
}
