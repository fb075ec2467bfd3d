//! The out-of-plane step while the configuration moves within it
//! (`aeroelastic.deployment_step`), against an independent reference: the
//! same coarse model (tests/common `coarse`: 19 coordinates, 152 states)
//! integrated by the classical Runge-Kutta method at 1 us steps, the
//! matrices and forces assembled afresh at every stage's configuration.
//! The fold angle follows a prescribed smooth path (phi = phi0 + 6 t +
//! 200 t^2, theta1 at its lock), in air at 200 m/s with a held incidence
//! and the missile turning (so that the forcing depends on the
//! configuration and its rates too); from rest, 20 ms.
//!
//! - a linear time-varying system with a closed-form solution, A(t) =
//!   exp(J t) A0 exp(-J t), b(t) = exp(J t) b0 (x = exp(J t) y with
//!   y' = (A0 - J) y + b0; A(t) at two times do not commute): the
//!   commutator-free Magnus step converges as h^4 (error ratio about 16
//!   per halving), the step frozen at the middle as h^2 (about 4).
//! - on the coarse model, whose stiff modes (the root and pin springs)
//!   settle within a step: the exponential time differencing about the
//!   end (`advance_end`, `aeroelastic.deployment_step` 1)
//!   converges (error ratio about 3 per halving) and is the closest at
//!   every step size; the step frozen at the middle (`advance`, 0) and the
//!   Magnus step (`advance_moving`, 2) stall near 1e-3 of the deflection
//!   (their stiff modes end in equilibrium with the middle's matrices, or
//!   those near 0.83 h, not the end's: first order there). The quadratic
//!   form (`advance_end_quadratic`, 3, the default) is closer still from
//!   1 ms down and converges beyond second order (ratios 4.6 to 8).
//! - the deployment through the model trait (coarse model, every form):
//!   tip.deflection and aero.lift at 1 ms within 5e-2 of the 0.25 ms run,
//!   and closer at 0.5 ms (printed: 6.7e-3, 9.3e-4, 4.4e-3, 6.6e-4 at
//!   1 ms for the forms 0 to 3).
//! - the moving step in pieces (`aeroelastic.deployment_step` 3 through
//!   the model trait, ignored: about 30 s in release): the coarse wing on
//!   a database whose grid lines the deployment crosses (theta1 at 60 deg
//!   and the lock, phi every 45 deg from 90 deg), in air and the missile
//!   turning, deployed past both locks at 1 ms steps, against RK4 at 1 us
//!   along the deployment's own path (recorded every 0.5 us), the
//!   coordinates and their rates every 1 ms: split at the schedule's kinks
//!   (events, grid lines) about 9 times closer than one piece per step,
//!   and by the default `aeroelastic.deployment_turn` too some 10 to 20
//!   times closer again.
//! - a state saved right after a moving step (its discretization about the
//!   end has no stiff pairs; a restore recomputes it with them) continues
//!   bit for bit as V then moves within the schedule tolerance: the step
//!   seeks its pairs when it first serves corrected (without that, the
//!   states differ from the first corrected step).
//! - `aeroelastic.deployment_step` outside 0 to 3 is refused by name
//!   through the C API; a state saved during the deployment continues bit
//!   for bit in an instance of another form (the form is in the state).

mod common;

use common::coarse::{database, wing_options};
use foldingwing::fmi::{Fmi2Model, InstantiateContext, VecLogger};
use foldingwing::fmu_model::variables::{vr, DEPLOYMENT_TURN};
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::WingStructure;
use foldingwing::timedomain::database::{Database, DatabaseOptions};
use foldingwing::timedomain::outofplane::{
    commutator_free_magnus4, frozen_step, Forcing, OutOfPlane, OutOfPlaneModel, Schedule, ITERATED,
};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;
use std::sync::Arc;

const SPAN: f64 = 0.02;

fn model() -> Arc<OutOfPlaneModel> {
    let st = WingStructure::new(&Params::default(), &wing_options()).unwrap();
    Arc::new(OutOfPlaneModel::new(st, database()).unwrap())
}

/// The schedule and forcing at time t of the prescribed path.
fn at(t: f64) -> (Schedule, Forcing) {
    let p = Params::default();
    let phi0 = p.lock_phi - 0.3;
    let s = Schedule {
        theta1: p.lock_theta1,
        phi: phi0 + 6.0 * t + 200.0 * t * t,
        speed: 200.0,
        density: 1.1,
        sound_speed: 340.0,
    };
    let f = Forcing {
        incidence: 0.02,
        specific_force_z: 30.0,
        body_rate: [1.5, -2.0, 4.0],
        theta1_dot: 0.0,
        phi_dot: 6.0 + 400.0 * t,
    };
    (s, f)
}

/// x' = A(t) x + B(t) g(t) by RK4 at step `h`.
fn reference(m: &Arc<OutOfPlaneModel>, h: f64) -> DVector<f64> {
    let oop = OutOfPlane::new(m.clone());
    let rhs = |t: f64, x: &DVector<f64>| -> DVector<f64> {
        let (s, f) = at(t);
        let (ss, _) = m.state_space(&s).unwrap();
        let f_alpha = m.database.extras(s.theta1, s.phi, s.mach()).f_alpha;
        let g = oop.forces_with(&s, &f, &f_alpha);
        &ss.a * x + &ss.b * g
    };
    let mut x = DVector::zeros(m.states());
    let steps = (SPAN / h).round() as usize;
    for i in 0..steps {
        let t = i as f64 * h;
        let k1 = rhs(t, &x);
        let k2 = rhs(t + 0.5 * h, &(&x + &k1 * (0.5 * h)));
        let k3 = rhs(t + 0.5 * h, &(&x + &k2 * (0.5 * h)));
        let k4 = rhs(t + h, &(&x + &k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    x
}

#[derive(Clone, Copy, Debug)]
enum Scheme {
    Midpoint,
    EndEtd,
    EndQuadratic,
    Magnus4,
}

fn run(m: &Arc<OutOfPlaneModel>, scheme: Scheme, h: f64) -> DVector<f64> {
    let mut oop = OutOfPlane::new(m.clone());
    let steps = (SPAN / h).round() as usize;
    let c = 3f64.sqrt() / 6.0;
    for i in 0..steps {
        let t = i as f64 * h;
        let (s0, f0) = at(t);
        let (s1, f1) = at(t + h);
        let mid = Schedule {
            theta1: 0.5 * (s0.theta1 + s1.theta1),
            phi: 0.5 * (s0.phi + s1.phi),
            ..s0
        };
        let fm = Forcing {
            phi_dot: 0.5 * (f0.phi_dot + f1.phi_dot),
            ..f0
        };
        match scheme {
            Scheme::Midpoint => oop.advance(h, &mid, &fm),
            Scheme::EndEtd => oop.advance_end(h, (&s0, &f0), (&s1, &f1), (&mid, &fm)),
            Scheme::EndQuadratic => {
                let (sm, fmm) = at(t + 0.5 * h);
                oop.advance_end_quadratic(h, (&s0, &f0), (&s1, &f1), (&mid, &fm), (&sm, &fmm))
            }
            Scheme::Magnus4 => {
                let (a, fa) = at(t + (0.5 - c) * h);
                let (b, fb) = at(t + (0.5 + c) * h);
                oop.advance_moving(h, [(&a, &fa), (&b, &fb)], (&mid, &fm))
            }
        }
        .unwrap();
    }
    oop.x()
}

/// Largest difference of the coordinates q / their largest reference value.
fn error(m: &OutOfPlaneModel, x: &DVector<f64>, r: &DVector<f64>) -> f64 {
    let n = m.coordinates();
    let scale = r.rows(0, n).amax();
    (x.rows(0, n) - r.rows(0, n)).amax() / scale
}

#[test]
fn the_magnus_step_is_fourth_order_on_a_closed_form_time_varying_system() {
    let a0 = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -3.0, -0.5, 1.0, 0.5, 0.0, -2.0]);
    let j = DMatrix::from_row_slice(3, 3, &[0.0, 3.0, 0.0, -3.0, 0.0, 1.5, 0.0, -1.5, 0.0]);
    let b0 = DVector::from_column_slice(&[1.0, -0.5, 2.0]);
    let x0 = DVector::from_column_slice(&[0.3, 0.1, -0.2]);
    let a_at = |t: f64| (&j * t).exp() * &a0 * (&j * -t).exp();
    let b_at = |t: f64| (&j * t).exp() * &b0;
    let span = 2.0;
    // y(span) by the augmented exponential of [[A0 - J, b0], [0, 0]] span.
    let mut aug = DMatrix::zeros(4, 4);
    aug.view_mut((0, 0), (3, 3)).copy_from(&((&a0 - &j) * span));
    aug.view_mut((0, 3), (3, 1)).copy_from(&(&b0 * span));
    let e = aug.exp();
    let y = e.view((0, 0), (3, 3)) * &x0 + e.view((0, 3), (3, 1));
    let exact = (&j * span).exp() * y;
    let c = 3f64.sqrt() / 6.0;
    let err = |magnus: bool, steps: usize| -> f64 {
        let h = span / steps as f64;
        let mut x = x0.clone();
        for i in 0..steps {
            let t = i as f64 * h;
            x = if magnus {
                let (t1, t2) = (t + (0.5 - c) * h, t + (0.5 + c) * h);
                let (a1, b1, a2, b2) = (a_at(t1), b_at(t1), a_at(t2), b_at(t2));
                commutator_free_magnus4([(&a1, &b1), (&a2, &b2)], h, &x)
            } else {
                frozen_step(&a_at(t + 0.5 * h), &b_at(t + 0.5 * h), h, &x)
            };
        }
        (x - &exact).amax() / exact.amax()
    };
    for (magnus, expected) in [(true, 16.0), (false, 4.0)] {
        let e: Vec<f64> = [20, 40, 80, 160].iter().map(|&n| err(magnus, n)).collect();
        let ratios: Vec<f64> = e.windows(2).map(|w| w[0] / w[1]).collect();
        println!("magnus {magnus}: errors {e:?}, ratios {ratios:?}");
        for q in ratios {
            assert!(
                (q / expected).log2().abs() < 0.25,
                "ratio {q}, expected {expected}"
            );
        }
    }
}

#[test]
fn on_the_stiff_coarse_model_the_step_about_the_end_converges_and_is_closest() {
    let m = model();
    // (Against RK4 at 0.5 us: 3.5e-13 of the largest coordinate.)
    let r = reference(&m, 1e-6);
    let steps = [2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4];
    let mut errors = Vec::new();
    for scheme in [
        Scheme::Midpoint,
        Scheme::EndEtd,
        Scheme::EndQuadratic,
        Scheme::Magnus4,
    ] {
        let e: Vec<f64> = steps
            .iter()
            .map(|&h| error(&m, &run(&m, scheme, h), &r))
            .collect();
        let ratios: Vec<f64> = e.windows(2).map(|w| w[0] / w[1]).collect();
        let show = |v: &[f64]| v.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>();
        println!(
            "{scheme:?}: errors {:?} at h = {steps:?} s, ratios {:?}",
            show(&e),
            show(&ratios)
        );
        errors.push(e);
    }
    let [mid, end, quadratic, magnus] = [&errors[0], &errors[1], &errors[2], &errors[3]];
    for k in 1..steps.len() {
        assert!(
            end[k] < mid[k] && end[k] < magnus[k],
            "h = {}: {} {} {}",
            steps[k],
            end[k],
            mid[k],
            magnus[k]
        );
    }
    for w in end[1..].windows(2) {
        assert!(w[0] / w[1] > 2.4, "{end:?}");
    }
    // The quadratic form from 1 ms down: closer than the linear one, and
    // beyond second order (its predictor's error shows at 2 ms).
    for k in 1..steps.len() {
        assert!(quadratic[k] < end[k], "{quadratic:?} {end:?}");
    }
    for w in quadratic[1..].windows(2) {
        assert!(w[0] / w[1] > 4.4, "{quadratic:?}");
    }
}

/// The coarse model's wing in flight (V = 200 m/s, rho = 1.1 kg/m3,
/// alpha = 0.02) with `aeroelastic.deployment_step` `step` and whatever
/// else `more` sets, initialized.
fn wing(step: i32, more: impl FnOnce(&mut FoldingWing)) -> FoldingWing {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(model());
    m.set_integer(vr::DEPLOYMENT_STEP, step);
    m.set_real(vr::V, 200.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    more(&mut m);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    m
}

/// The outputs of a deployment through the model trait at step h, every
/// 10 ms (tip.deflection, aero.lift).
fn deployment(step: i32, h: f64) -> Vec<[f64; 2]> {
    let mut m = wing(step, |m| m.set_real(vr::SCHEDULE_TOLERANCE, 0.0));
    let per = (0.01 / h).round() as usize;
    let mut out = Vec::new();
    for i in 0..(0.2 / h).round() as usize {
        m.do_step(i as f64 * h, h, &mut VecLogger::default())
            .unwrap();
        if (i + 1) % per == 0 {
            out.push([m.get_real(vr::TIP_DEFLECTION), m.get_real(vr::AERO_LIFT)]);
        }
    }
    assert!(m.get_boolean(vr::DEPLOYED));
    out
}

#[test]
fn the_deployment_through_the_model_trait_converges_with_the_step() {
    for step in [0, 1, 2, 3] {
        let fine = deployment(step, 2.5e-4);
        let scale: [f64; 2] =
            std::array::from_fn(|j| fine.iter().map(|r| r[j].abs()).fold(0.0, f64::max));
        let err = |h: f64| -> f64 {
            deployment(step, h)
                .iter()
                .zip(&fine)
                .flat_map(|(a, b)| (0..2).map(move |j| (a[j] - b[j]).abs() / scale[j]))
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err(1e-3), err(5e-4));
        println!("deployment_step {step}: 1 ms {e1:.3e}, 0.5 ms {e2:.3e} against 0.25 ms");
        assert!(e1.is_finite() && e1 < 5e-2 && e2 < e1, "{step}: {e1} {e2}");
    }
}

#[test]
fn an_out_of_range_deployment_step_is_refused_by_name_through_the_c_api() {
    let fmu = common::load();
    let w = fmu.instantiate("step").unwrap();
    let r = fmu.value_reference("aeroelastic.deployment_step").unwrap();
    for bad in [-1, 4, 1000] {
        assert!(w.set_integer(&[r], &[bad]).is_err(), "{bad}");
        let said = w.log().iter().any(|e| {
            e.message.contains("aeroelastic.deployment_step") && e.message.contains("[0, 3]")
        });
        assert!(said, "{:#?}", w.log());
    }
    w.setup_experiment(0.0, None).unwrap();
    w.enter_initialization_mode().unwrap();
    assert_eq!(w.get_integer(&[r]).unwrap(), vec![3]);
    for good in [0, 1, 2, 3] {
        w.set_integer(&[r], &[good]).unwrap();
        assert_eq!(w.get_integer(&[r]).unwrap(), vec![good]);
    }
}

/// A state saved in the middle of the deployment (the moving steps, the
/// default form) continues bit for bit after a restore into another
/// instance, and the form is part of the state.
#[test]
fn a_state_saved_during_the_deployment_continues_bit_for_bit() {
    let make = |step: i32| wing(step, |_| {});
    let h = 1e-3;
    let mut a = make(3);
    for i in 0..90 {
        a.do_step(i as f64 * h, h, &mut VecLogger::default())
            .unwrap();
    }
    let saved = a.serialize();
    let mut b = make(0);
    b.deserialize(&saved).unwrap();
    assert_eq!(b.get_integer(vr::DEPLOYMENT_STEP), 3);
    for i in 90..150 {
        a.do_step(i as f64 * h, h, &mut VecLogger::default())
            .unwrap();
        b.do_step(i as f64 * h, h, &mut VecLogger::default())
            .unwrap();
        for r in [
            vr::TIP_DEFLECTION,
            vr::AERO_LIFT,
            vr::ROOT_FORCE_Z,
            vr::ALPHA1,
        ] {
            assert_eq!(a.get_real(r).to_bits(), b.get_real(r).to_bits(), "step {i}");
        }
    }
}

/// The coarse wing's database on a grid whose lines the deployment
/// crosses: theta1 at 60 deg and the lock, phi every 45 deg from 90 deg
/// (linear between them: the moving matrices' slope jumps at each line,
/// and theta1 below 60 deg, phi below 90 deg are clamped).
fn kinked_database() -> Arc<Database> {
    let p = Params::default();
    let o = DatabaseOptions {
        theta1: vec![60f64.to_radians(), p.lock_theta1],
        phi: vec![PI / 2.0, 0.75 * PI, PI],
        mach: vec![0.0],
        mesh: common::coarse::mesh(),
        wing: wing_options(),
        flutter: None,
        ..DatabaseOptions::for_params(&p)
    };
    Arc::new(Database::build(&p, &o, &mut |_| {}).unwrap())
}

const TURNING: [(u32, f64); 4] = [
    (vr::BODY_ACCEL_Z, 30.0),
    (vr::BODY_OMEGA_X, 1.5),
    (vr::BODY_OMEGA_Y, -2.0),
    (vr::BODY_OMEGA_Z, 4.0),
];

/// The coarse wing on `m` in flight and turning, deployment_step 3, the
/// exact schedule; `aeroelastic.enabled` and `aeroelastic.deployment_turn`
/// as given.
fn turning_wing(m: &Arc<OutOfPlaneModel>, aeroelastic: bool, turn: f64) -> FoldingWing {
    let mut w = FoldingWing::instantiate(&InstantiateContext::default())
        .unwrap()
        .with_model(m.clone());
    w.set_boolean(vr::AEROELASTIC_ENABLED, aeroelastic);
    w.set_integer(vr::DEPLOYMENT_STEP, 3);
    w.set_real(vr::DEPLOYMENT_TURN, turn);
    w.set_real(vr::SCHEDULE_TOLERANCE, 0.0);
    w.set_real(vr::V, 200.0);
    w.set_real(vr::RHO, 1.1);
    w.set_real(vr::ALPHA, 0.02);
    for (r, v) in TURNING {
        w.set_real(r, v);
    }
    w.exit_initialization(&mut VecLogger::default()).unwrap();
    w
}

/// The schedule and forcing of the turning wing at deployment angles and
/// rates `c` = (theta1, phi, theta1', phi') and `sound_speed`.
fn turning(sound_speed: f64, c: [f64; 4]) -> (Schedule, Forcing) {
    let s = Schedule {
        theta1: c[0],
        phi: c[1],
        speed: 200.0,
        density: 1.1,
        sound_speed,
    };
    let f = Forcing {
        incidence: 0.02,
        specific_force_z: TURNING[0].1,
        body_rate: [TURNING[1].1, TURNING[2].1, TURNING[3].1],
        theta1_dot: c[2],
        phi_dot: c[3],
    };
    (s, f)
}

/// The deployment's path every `dt` from 0 to `span` (the deployment core
/// alone: the out-of-plane motion does not feed back into it).
fn path(m: &Arc<OutOfPlaneModel>, dt: f64, span: f64) -> Vec<[f64; 4]> {
    let mut w = turning_wing(m, false, DEPLOYMENT_TURN);
    let read = |w: &mut FoldingWing| {
        [vr::THETA1, vr::PHI, vr::THETA1_DOT, vr::PHI_DOT].map(|r| w.get_real(r))
    };
    let mut out = vec![read(&mut w)];
    for i in 0..(span / dt).round() as usize {
        w.do_step(i as f64 * dt, dt, &mut VecLogger::default())
            .unwrap();
        out.push(read(&mut w));
    }
    out
}

/// x' = A(s(t)) x + B(s(t)) g(t) by RK4 at step 2 dt along `path` (its
/// points every dt), x at every multiple of `every` steps of dt.
fn runge_kutta_along(
    m: &Arc<OutOfPlaneModel>,
    sound_speed: f64,
    path: &[[f64; 4]],
    dt: f64,
    every: usize,
) -> Vec<DVector<f64>> {
    let oop = OutOfPlane::new(m.clone());
    let rhs = |c: [f64; 4], x: &DVector<f64>| -> DVector<f64> {
        let (s, f) = turning(sound_speed, c);
        let (ss, _) = m.state_space(&s).unwrap();
        let f_alpha = m.database.extras(s.theta1, s.phi, s.mach()).f_alpha;
        &ss.a * x + &ss.b * oop.forces_with(&s, &f, &f_alpha)
    };
    let h = 2.0 * dt;
    let mut x = DVector::zeros(m.states());
    let mut out = vec![x.clone()];
    for k in (0..path.len() - 2).step_by(2) {
        let k1 = rhs(path[k], &x);
        let k2 = rhs(path[k + 1], &(&x + &k1 * (0.5 * h)));
        let k3 = rhs(path[k + 1], &(&x + &k2 * (0.5 * h)));
        let k4 = rhs(path[k + 2], &(&x + &k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        if (k + 2) % every == 0 {
            out.push(x.clone());
        }
    }
    out
}

/// Largest difference over the samples of the coordinates (`part` 0) or
/// their rates (1), over the reference's largest.
fn path_error(m: &OutOfPlaneModel, a: &[DVector<f64>], r: &[DVector<f64>], part: usize) -> f64 {
    let n = m.coordinates();
    let scale = r
        .iter()
        .map(|x| x.rows(part * n, n).amax())
        .fold(0.0, f64::max);
    a.iter()
        .zip(r)
        .map(|(x, y)| (x.rows(part * n, n) - y.rows(part * n, n)).amax())
        .fold(0.0, f64::max)
        / scale
}

#[test]
#[ignore = "about 30 s in release: scripts/test.sh runs it with the ignored tests"]
fn the_moving_step_split_at_its_kinks_follows_runge_kutta_along_the_deployment() {
    let st = WingStructure::new(&Params::default(), &wing_options()).unwrap();
    let m = Arc::new(OutOfPlaneModel::new(st, kinked_database()).unwrap());
    let a_sound = turning_wing(&m, true, DEPLOYMENT_TURN).get_real(vr::SOUND_SPEED);
    // The deployment to past both locks (the coarse wing's at 73 and
    // 100 ms), its path every 0.5 us.
    let (dt, span, h): (f64, f64, f64) = (5e-7, 0.11, 1e-3);
    let per = (h / dt).round() as usize;
    let fine = path(&m, dt, span);
    let reference = runge_kutta_along(&m, a_sound, &fine, dt, per);
    // (RK4 at twice the step, against it: the reference's own error.)
    let coarse: Vec<[f64; 4]> = fine.iter().step_by(2).copied().collect();
    let check = runge_kutta_along(&m, a_sound, &coarse, 2.0 * dt, per / 2);
    let own = [0, 1].map(|p| path_error(&m, &check, &reference, p));
    // Through the model trait: split at the kinks only
    // (`aeroelastic.deployment_turn` above any step's turn), and by the
    // default turn too.
    let steps = (span / h).round() as usize;
    let through = |turn: f64| {
        let mut wing = turning_wing(&m, true, turn);
        let mut xs = vec![wing.out_of_plane().unwrap().x()];
        for i in 0..steps {
            wing.do_step(i as f64 * h, h, &mut VecLogger::default())
                .unwrap();
            xs.push(wing.out_of_plane().unwrap().x());
        }
        xs
    };
    let split = through(10.0);
    let turned = through(DEPLOYMENT_TURN);
    // The same steps in one piece each, as before the split: the ends and
    // the middle from the path.
    let mut oop = OutOfPlane::new(m.clone());
    let mut whole = vec![oop.x()];
    for i in 0..steps {
        let (a, b, c) = (fine[i * per], fine[(i + 1) * per], fine[i * per + per / 2]);
        let (s0, f0) = turning(a_sound, a);
        let (s1, f1) = turning(a_sound, b);
        let (sm, fm) = turning(a_sound, c);
        let mean: [f64; 4] = std::array::from_fn(|j| 0.5 * (a[j] + b[j]));
        let (smid, fmid) = turning(a_sound, mean);
        if a[..2] == b[..2] {
            oop.advance(h, &smid, &fmid).unwrap();
        } else {
            oop.advance_end_quadratic(h, (&s0, &f0), (&s1, &f1), (&smid, &fmid), (&sm, &fm))
                .unwrap();
        }
        whole.push(oop.x());
    }
    let e_split = [0, 1].map(|p| path_error(&m, &split, &reference, p));
    let e_whole = [0, 1].map(|p| path_error(&m, &whole, &reference, p));
    let e_turned = [0, 1].map(|p| path_error(&m, &turned, &reference, p));
    println!(
        "against RK4 at 1 us (coordinates, rates): one piece per step {:.2e}, {:.2e}; split at the kinks {:.2e}, {:.2e}; and by turn {:.2e}, {:.2e}; RK4 at 2 us {:.2e}, {:.2e}",
        e_whole[0], e_whole[1], e_split[0], e_split[1], e_turned[0], e_turned[1], own[0], own[1]
    );
    // (RK4 across an event inside its step is first order there, so its
    // 1 us error is about its difference to 2 us: measured 0.8 % and 1.2 %
    // of the split's. The split at the kinks against one piece: 0.11 and
    // 0.12; by turn too against the kinks only: 0.046 and 0.10.)
    for p in 0..2 {
        assert!(own[p] < 0.03 * e_split[p], "{own:?} {e_split:?}");
        assert!(e_split[p] < 0.2 * e_whole[p], "{e_split:?} {e_whole:?}");
        assert!(e_turned[p] < 0.2 * e_split[p], "{e_turned:?} {e_split:?}");
    }
}

/// After a moving step, whose discretization about its end takes no stiff
/// pairs, the wing at rest there and V moving within the schedule
/// tolerance: the step serves corrected, with the pairs it then seeks, as
/// a state restored right after the moving step finds them (its caches
/// recomputed at their keys, with the pairs): both continue bit for bit.
#[test]
fn a_state_saved_after_a_moving_step_continues_bit_for_bit_as_v_moves() {
    let m = model();
    let fresh = || {
        let mut o = OutOfPlane::new(m.clone());
        o.order = ITERATED;
        o.tolerance = 0.03;
        o
    };
    let h = 1e-3;
    let mut oop = fresh();
    // Moving from rest for 10 ms along the prescribed path.
    for i in 0..10 {
        let t = i as f64 * h;
        let ((s0, f0), (s1, f1), (sm, fm)) = (at(t), at(t + h), at(t + 0.5 * h));
        oop.advance_end_quadratic(h, (&s0, &f0), (&s1, &f1), (&sm, &fm), (&sm, &fm))
            .unwrap();
    }
    let (s_end, f_end) = at(10.0 * h);
    let f_rest = Forcing {
        phi_dot: 0.0,
        ..f_end
    };
    // Saved here, restored into another instance.
    let saved = (oop.stored_state().clone(), oop.cache_keys());
    let mut restored = fresh();
    *restored.stored_state_mut() = saved.0;
    restored.restore_caches(saved.1 .0, saved.1 .1).unwrap();
    assert!(
        restored.stiff_pairs() > 0,
        "the coarse model has stiff pairs at 1 ms"
    );
    // At rest at the end configuration, V moving by up to 2 %.
    for k in 0..30 {
        let s = Schedule {
            speed: s_end.speed * (1.0 + 0.02 * (0.3 * k as f64).sin()),
            ..s_end
        };
        for o in [&mut oop, &mut restored] {
            o.advance(h, &s, &f_rest).unwrap();
        }
        let (a, b) = (oop.x(), restored.x());
        assert!(
            a.iter()
                .zip(b.iter())
                .all(|(p, q)| p.to_bits() == q.to_bits()),
            "step {k}: the continued and the restored states differ"
        );
    }
    // (The continued step sought its pairs once it served corrected.)
    assert_eq!(oop.stiff_pairs(), restored.stiff_pairs());
}
