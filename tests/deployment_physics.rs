//! The large motion checked against independent references: point-mass
//! sums, finite differences, momentum balance, static balance, an
//! independent integrator with bisection, and conservation of energy.

use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger, VecLogger};
use foldingwing::fmu_model::variables::{variables, vr};
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::deployment::{constrained_dynamics, Deployment, Hold};
use foldingwing::model::dynamics::{inertial_forces, kinetic_energy, mass_matrix, Environment};
use foldingwing::model::loads::pin_loads;
use foldingwing::model::params::Params;
use nalgebra::{Matrix2, Vector2, Vector3};
use std::f64::consts::PI;

/// Position of a material point, written from MODEL.md section 1 directly:
/// inner (s, c) -> Rz(theta1)(s, c); outer -> O2 + Rz(theta1) Rz(pi - phi)(s, c).
fn point(p: &Params, outer: bool, s: f64, c: f64, q: Vector2<f64>) -> Vector3<f64> {
    let rot = |a: f64, x: f64, y: f64| (x * a.cos() - y * a.sin(), x * a.sin() + y * a.cos());
    if !outer {
        let (x, y) = rot(q.x, s, c);
        Vector3::new(x, y, 0.0)
    } else {
        let (x2, y2) = rot(PI - q.y, s, c);
        let (x, y) = rot(q.x, x2, y2);
        let (ox, oy) = rot(q.x, p.inner_span, 0.0);
        Vector3::new(ox + x, oy + y, p.thickness)
    }
}

/// The plates cut into n by n point masses: (plate, s, c, mass).
fn cloud(p: &Params, n: usize) -> Vec<(bool, f64, f64, f64)> {
    let mut pts = Vec::with_capacity(2 * n * n);
    for (outer, l, c, m) in [
        (false, p.inner_span, p.inner_chord, p.inner_mass()),
        (true, p.outer_span, p.outer_chord, p.outer_mass()),
    ] {
        for i in 0..n {
            for k in 0..n {
                let s = (i as f64 + 0.5) / n as f64 * l;
                let cc = ((k as f64 + 0.5) / n as f64 - 0.5) * c;
                pts.push((outer, s, cc, m / (n * n) as f64));
            }
        }
    }
    pts
}

/// Kinetic energy of the cloud, velocities by central differences in time.
fn cloud_energy(
    p: &Params,
    pts: &[(bool, f64, f64, f64)],
    q: Vector2<f64>,
    qd: Vector2<f64>,
) -> f64 {
    let h = 1e-6;
    pts.iter()
        .map(|&(o, s, c, m)| {
            let v = (point(p, o, s, c, q + qd * h) - point(p, o, s, c, q - qd * h)) / (2.0 * h);
            0.5 * m * v.norm_squared()
        })
        .sum()
}

#[test]
fn kinetic_energy_equals_that_of_the_plates_cut_into_point_masses() {
    let p = Params::paper_section4(); // unequal span and chord ratios
    let pts = cloud(&p, 400);
    for &(th, phi, a, b) in &[
        (0.3, 0.0, 20.0, 0.0),
        (1.1, 1.7, -3.0, 25.0),
        (2.0, 3.1, 7.0, -9.0),
    ] {
        let q = Vector2::new(th, phi);
        let qd = Vector2::new(a, b);
        let reference = cloud_energy(&p, &pts, q, qd);
        let ours = kinetic_energy(&p, phi, qd);
        let rel = (ours - reference).abs() / reference;
        // The midpoint rule's error in the second moments is O(1/n^2).
        assert!(
            rel < 2e-6,
            "q = {q:?}: T = {ours}, point masses {reference}, rel {rel:e}"
        );
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_the_hessian_of_the_energy() {
    let p = Params::paper_section4();
    let pts = cloud(&p, 400);
    for &phi in &[0.0, 0.7, PI / 2.0, 2.5, PI] {
        let q = Vector2::new(0.4, phi);
        let m = mass_matrix(&p, phi);
        assert_eq!(m[(0, 1)], m[(1, 0)]);
        let eig = m.symmetric_eigenvalues();
        assert!(eig.iter().all(|&l| l > 0.0), "eigenvalues {eig:?}");
        // T is quadratic in q': second differences give its Hessian exactly
        // up to rounding.
        let t = |a: f64, b: f64| cloud_energy(&p, &pts, q, Vector2::new(a, b));
        let d = 1.0;
        let h11 = (t(d, 0.0) - 2.0 * t(0.0, 0.0) + t(-d, 0.0)) / (d * d);
        let h22 = (t(0.0, d) - 2.0 * t(0.0, 0.0) + t(0.0, -d)) / (d * d);
        let h12 = (t(d, d) - t(d, -d) - t(-d, d) + t(-d, -d)) / (4.0 * d * d);
        let hess = Matrix2::new(h11, h12, h12, h22);
        let rel = (m - hess).norm() / hess.norm();
        // Midpoint cells miss their own second moment, 1/(4 n^2) = 1.6e-6.
        assert!(
            rel < 4e-6,
            "phi = {phi}: M = {m}, Hessian = {hess}, rel {rel:e}"
        );
    }
}

#[test]
fn inertial_generalized_forces_equal_the_virtual_work_of_point_masses() {
    let p = Params::paper_table1();
    let pts = cloud(&p, 200);
    let env = Environment {
        specific_force: Vector3::new(300.0, -40.0, 25.0),
        body_rate: Vector3::new(3.0, -2.0, 5.0),
        ..Environment::default()
    };
    let q = Vector2::new(0.8, 1.3);
    let qd = Vector2::new(12.0, -7.0);
    let ours = inertial_forces(&p, &env, q, qd);
    let w = env.body_rate;
    let h = 1e-6;
    let mut reference = Vector2::zeros();
    for &(o, s, c, m) in &pts {
        let r = point(&p, o, s, c, q);
        let v = (point(&p, o, s, c, q + qd * h) - point(&p, o, s, c, q - qd * h)) / (2.0 * h);
        // Fictitious accelerations in the rotating, accelerating frame B.
        let a = -env.specific_force - w.cross(&w.cross(&r)) - 2.0 * w.cross(&v);
        for j in 0..2 {
            let mut e = Vector2::zeros();
            e[j] = h;
            let dr = (point(&p, o, s, c, q + e) - point(&p, o, s, c, q - e)) / (2.0 * h);
            reference[j] += m * a.dot(&dr);
        }
    }
    let rel = (ours - reference).norm() / reference.norm();
    assert!(
        rel < 1e-5,
        "ours {ours:?}, point masses {reference:?}, rel {rel:e}"
    );
}

fn fmu() -> FoldingWing {
    FoldingWing::instantiate(&InstantiateContext::default()).unwrap()
}

fn set(m: &mut FoldingWing, r: u32, v: f64) {
    use foldingwing::fmi::Phase;
    m.validate_real(r, v, Phase::Instantiated).unwrap();
    m.set_real(r, v);
}

fn initialize(m: &mut FoldingWing) {
    m.setup_experiment(0.0, None);
    m.exit_initialization(&mut NullLogger).unwrap();
}

fn total_energy(m: &mut FoldingWing) -> f64 {
    m.get_real(vr::ENERGY_KINETIC) + m.get_real(vr::ENERGY_SPRING)
}

#[test]
fn energy_is_conserved_in_free_motion_with_aero_off() {
    let mut m = fmu();
    m.set_boolean(vr::AERO_ENABLED, false);
    set(&mut m, vr::LATCH_RELEASE_TIME, 0.0);
    set(&mut m, vr::ACTUATOR_FIRE_TIME, 0.0);
    set(&mut m, vr::LOCK_THETA1, PI);
    // Elastic lock impacts conserve energy too: the run goes through them.
    set(&mut m, vr::LOCK_RESTITUTION, 1.0);
    initialize(&mut m);
    m.do_step(0.0, 1e-9, &mut NullLogger).unwrap();
    let e0 = total_energy(&mut m);
    let mut max_kinetic: f64 = 0.0;
    let mut worst: f64 = 0.0;
    let mut t = 1e-9;
    let mut log = VecLogger::default();
    while t < 0.1 {
        m.do_step(t, 1e-3, &mut log).unwrap();
        t += 1e-3;
        max_kinetic = max_kinetic.max(m.get_real(vr::ENERGY_KINETIC));
        worst = worst.max((total_energy(&mut m) - e0).abs());
    }
    let bounces = log
        .messages
        .iter()
        .filter(|(_, s)| s.contains("rebound"))
        .count();
    assert!(
        bounces >= 1,
        "the run should go through elastic lock impacts"
    );
    assert!(max_kinetic > 0.5, "the wing should move: {max_kinetic} J");
    let drift = worst / e0;
    assert!(
        drift < 1e-8,
        "relative energy drift {drift:e} (of the kinetic energy {:e})",
        worst / max_kinetic
    );
    assert!(
        worst / max_kinetic < 1e-8,
        "drift of {:e} of the largest kinetic energy",
        worst / max_kinetic
    );
}

#[test]
fn an_impulse_changes_generalized_momentum_by_j_times_the_arm() {
    let mut d = Deployment::new(Params::paper_table1(), 0.0);
    d.state.hold = [Hold::Free, Hold::Free];
    d.state.q = Vector2::new(0.7, 1.2);
    d.state.qd = Vector2::new(3.0, -2.0);
    let m = mass_matrix(&d.params, d.state.q.y);
    let before = m * d.state.qd;
    let j = 1.7;
    d.apply_impulse(j, false, &mut Vec::new());
    let after = m * d.state.qd;
    let dp = after - before;
    assert!((dp.x - j * d.params.piston_arm).abs() < 1e-15, "{dp:?}");
    assert!(dp.y.abs() < 1e-15, "{dp:?}");
}

/// Classical RK4 at a fixed small step with the same equations and
/// bisection on the step in which theta1 crosses a level.
fn rk4_crossing(
    p: &Params,
    mut t: f64,
    mut y: [f64; 4],
    hold: [Hold; 2],
    level: f64,
) -> (f64, [f64; 4]) {
    let env = Environment::default();
    let f = |y: &[f64; 4]| {
        let d = constrained_dynamics(
            p,
            &env,
            Vector2::new(y[0], y[1]),
            Vector2::new(y[2], y[3]),
            hold,
        );
        [y[2], y[3], d.qdd.x, d.qdd.y]
    };
    let step = |y: &[f64; 4], h: f64| {
        let add = |a: &[f64; 4], b: &[f64; 4], s: f64| {
            [
                a[0] + s * b[0],
                a[1] + s * b[1],
                a[2] + s * b[2],
                a[3] + s * b[3],
            ]
        };
        let k1 = f(y);
        let k2 = f(&add(y, &k1, h / 2.0));
        let k3 = f(&add(y, &k2, h / 2.0));
        let k4 = f(&add(y, &k3, h));
        let mut out = *y;
        for i in 0..4 {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    };
    let h = 2e-6;
    loop {
        let next = step(&y, h);
        if next[0] >= level {
            let (mut lo, mut hi) = (0.0, h);
            while hi - lo > 1e-15 {
                let mid = 0.5 * (lo + hi);
                if step(&y, mid)[0] >= level {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return (t + hi, step(&y, hi));
        }
        y = next;
        t += h;
    }
}

#[test]
fn release_and_lock_times_agree_with_an_independent_bisection() {
    let p = Params::paper_table1();
    let mut d = Deployment::new(p.clone(), 0.0);
    let mut events = Vec::new();
    d.advance(0.3, &Environment::default(), &mut events)
        .unwrap();
    let released = d.state.released_at.unwrap();
    let inner_lock = d.state.locked_at[0].unwrap();
    // Independent: the same impulse by hand, RK4 at 2 us, bisection.
    let m = mass_matrix(&p, 0.0);
    let rate = p.actuator_impulse * p.piston_arm / m[(0, 0)];
    let y0 = [0.0, 0.0, rate, 0.0];
    let (t_rel, y_rel) = rk4_crossing(
        &p,
        p.actuator_fire_time,
        y0,
        [Hold::Free, Hold::Latch],
        p.latch_release_theta1,
    );
    let (t_lock, _) = rk4_crossing(&p, t_rel, y_rel, [Hold::Free, Hold::Free], p.lock_theta1);
    assert!(
        (released - t_rel).abs() < 1e-9,
        "release {released} vs {t_rel}"
    );
    assert!(
        (inner_lock - t_lock).abs() < 1e-9,
        "inner lock {inner_lock} vs {t_lock}"
    );
}

#[test]
fn a_steady_body_acceleration_gives_the_pin_loads_of_a_static_balance() {
    let p = Params::paper_table1();
    let mut d = Deployment::new(p.clone(), 0.0);
    d.state.q = Vector2::new(p.lock_theta1, p.lock_phi);
    d.state.hold = [Hold::Lock, Hold::Lock];
    let f = Vector3::new(30.0 * 9.81, -120.0, 45.0);
    let env = Environment {
        specific_force: f,
        ..Environment::default()
    };
    let loads = pin_loads(&d, &env, &d.dynamics(&env));
    let (m1, m2) = (p.inner_mass(), p.outer_mass());
    let e = Vector3::new(p.lock_theta1.cos(), p.lock_theta1.sin(), 0.0);
    let r1 = e * (0.5 * p.inner_span);
    let o2 = e * p.inner_span + Vector3::new(0.0, 0.0, p.thickness);
    let r2 = o2 + e * (0.5 * p.outer_span);
    // Each plate carries -m f at its centroid; the missile takes it all.
    let force = -(f * (m1 + m2));
    let moment = r1.cross(&(-f * m1)) + r2.cross(&(-f * m2));
    assert!(
        (loads.root_force - force).norm() < 1e-12 * force.norm(),
        "{:?} vs {force:?}",
        loads.root_force
    );
    assert!(
        (loads.root_moment - moment).norm() < 1e-12 * moment.norm(),
        "{:?} vs {moment:?}",
        loads.root_moment
    );
    // The fold pin holds the outer plate against the moment of its load
    // about O2: the pin's moment on it is the opposite, and the phi sense
    // is -z.
    let pin = (r2 - o2).cross(&(-f * m2)).z;
    assert!(
        (loads.fold_pin_moment - pin).abs() < 1e-12 * pin.abs().max(1e-3),
        "{} vs {pin}",
        loads.fold_pin_moment
    );
}

#[test]
fn root_loads_balance_the_momentum_of_the_moving_plates() {
    // Free motion with a piston force and missile rotation: Newton-Euler
    // loads against Lagrange's equations (the free root pin carries no z
    // moment, so the missile feels only the piston's reaction) and against
    // centroid accelerations by finite differences of the trajectory.
    let mut p = Params::paper_table1();
    p.aero_enabled = false;
    let mut d = Deployment::new(p.clone(), 0.0);
    d.state.hold = [Hold::Free, Hold::Free];
    d.state.q = Vector2::new(0.9, 1.0);
    d.state.qd = Vector2::new(15.0, 8.0);
    let env = Environment {
        piston_force: 120.0,
        specific_force: Vector3::new(200.0, 30.0, -10.0),
        body_rate: Vector3::new(0.0, 0.0, 4.0),
        ..Environment::default()
    };
    let dynamics = d.dynamics(&env);
    let loads = pin_loads(&d, &env, &dynamics);
    let mz = -env.piston_force * p.piston_arm;
    assert!(
        (loads.root_moment.z - mz).abs() < 1e-9,
        "{} vs {mz}",
        loads.root_moment.z
    );

    let w = env.body_rate;
    let centroid_motion = |dep: &Deployment| {
        let cfg =
            foldingwing::model::geometry::Configuration::new(&p, dep.state.q.x, dep.state.q.y);
        [cfg.inner.centroid(), cfg.outer.centroid()]
    };
    let h = 1e-5;
    let at = |k: f64| {
        let mut e = d.clone();
        e.advance(k * h, &env, &mut Vec::new()).unwrap();
        centroid_motion(&e)
    };
    let y = [at(0.0), at(1.0), at(2.0), at(3.0)];
    let mut force = Vector3::zeros();
    for (i, m) in [p.inner_mass(), p.outer_mass()].into_iter().enumerate() {
        // Second-order forward differences.
        let v = (-3.0 * y[0][i] + 4.0 * y[1][i] - y[2][i]) / (2.0 * h);
        let a = (2.0 * y[0][i] - 5.0 * y[1][i] + 4.0 * y[2][i] - y[3][i]) / (h * h);
        let a_eff = env.specific_force + w.cross(&w.cross(&y[0][i])) + 2.0 * w.cross(&v) + a;
        force -= a_eff * m;
    }
    let rel = (loads.root_force - force).norm() / force.norm();
    assert!(
        rel < 1e-4,
        "{:?} vs {force:?} (rel {rel:e})",
        loads.root_force
    );
}

fn outputs(m: &mut FoldingWing) -> Vec<f64> {
    use foldingwing::fmi::{Causality, ValueType};
    variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| match v.value_type {
            ValueType::Real => m.get_real(v.value_reference),
            ValueType::Boolean => m.get_boolean(v.value_reference) as u8 as f64,
            ValueType::Integer => f64::from(m.get_integer(v.value_reference)),
        })
        .collect()
}

#[test]
fn outputs_do_not_depend_on_the_communication_step() {
    let grids: Vec<Vec<f64>> = {
        let uniform = |h: f64| {
            (0..)
                .map(|i| i as f64 * h)
                .take_while(|&t| t <= 0.3 + 1e-12)
                .collect::<Vec<_>>()
        };
        // Steps of varying size that still meet every 10 ms checkpoint.
        let mut varying = vec![0.0];
        let mut k = 0usize;
        for c in 1..=30 {
            let end = c as f64 * 0.01;
            let mut t = *varying.last().unwrap();
            while t < end - 1e-12 {
                let h = [3.7e-4, 1.3e-3, 2.9e-3, 7.1e-4, 4.3e-3][k % 5];
                k += 1;
                t = if t + h > end - 1e-5 { end } else { t + h };
                varying.push(t);
            }
        }
        vec![uniform(1e-4), uniform(1e-3), uniform(1e-2), varying]
    };
    let checkpoints: Vec<f64> = (0..=30).map(|i| i as f64 * 0.01).collect();
    let mut results: Vec<Vec<Vec<f64>>> = Vec::new();
    for grid in &grids {
        let mut m = fmu();
        set(&mut m, vr::V, 0.0);
        initialize(&mut m);
        let mut at = Vec::new();
        let mut next = 0;
        for w in grid.windows(2) {
            if next < checkpoints.len() && (w[0] - checkpoints[next]).abs() < 1e-9 {
                at.push(outputs(&mut m));
                next += 1;
            }
            m.do_step(w[0], w[1] - w[0], &mut NullLogger).unwrap();
        }
        if next < checkpoints.len() {
            at.push(outputs(&mut m));
        }
        results.push(at);
    }
    let reference = &results[0];
    for (g, r) in results.iter().enumerate().skip(1) {
        assert_eq!(r.len(), reference.len(), "grid {g}");
        for (k, (a, b)) in r.iter().zip(reference).enumerate() {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                let ok = (x - y).abs() <= 1e-6 * y.abs() || (x - y).abs() <= 1e-9;
                assert!(
                    ok,
                    "grid {g}, t = {}: output {i} is {x} against {y}",
                    checkpoints[k]
                );
            }
        }
    }
}

#[test]
fn the_default_run_shows_the_papers_timeline() {
    let mut m = fmu();
    initialize(&mut m);
    let mut log = VecLogger::default();
    let mut t = 0.0;
    while t < 0.0042 - 1e-12 {
        m.do_step(t, 1e-4, &mut log).unwrap();
        t += 1e-4;
        assert!(
            t > 0.0042 - 1e-9 || m.get_real(vr::THETA1) == 0.0,
            "no motion before 4.2 ms"
        );
    }
    while t < 0.3 - 1e-12 {
        m.do_step(t, 1e-3, &mut log).unwrap();
        t += 1e-3;
    }
    assert!((m.get_real(vr::LATCH_RELEASE_TIME_OUT) - 0.044).abs() < 1e-6);
    assert!((m.get_real(vr::DEPLOY_TIME) - 0.1249).abs() < 1e-6);
    assert!((m.get_real(vr::THETA1) - 119.5f64.to_radians()).abs() < 1e-12);
    assert!((m.get_real(vr::PHI) - PI).abs() < 1e-12);
    assert!(m.get_boolean(vr::DEPLOYED));
    assert!(m.get_real(vr::LOCK_INNER_IMPULSE) > 0.0 && m.get_real(vr::LOCK_OUTER_IMPULSE) > 0.0);
    let warnings = log
        .messages
        .iter()
        .filter(|(c, _)| *c == foldingwing::fmi::LogCategory::Warning)
        .count();
    assert_eq!(
        warnings, 0,
        "the outer plate must not enter the body: {:?}",
        log.messages
    );
}

#[test]
fn edge_drag_of_a_plate_spinning_in_still_air_matches_the_strip_integral() {
    // Folded plates spinning at w about the root pin in still air: every
    // strip at radius r moves edge-on at w r, so the resisting moment of
    // each plate is 1/2 rho w^2 (Cd t + 2 Cf c) l^4 / 4 (the tip edges move
    // chordwise only and carry nothing).
    use foldingwing::model::dynamics::air_loads;
    let p = Params::paper_table1();
    let env = Environment::default();
    let w = 20.0;
    let (q, _, _) = air_loads(&p, &env, Vector2::new(0.4, 0.0), Vector2::new(w, 0.0));
    let one = 0.5
        * env.air_density
        * w
        * w
        * (p.aero_edge_cd * p.thickness + 2.0 * p.aero_skin_cf * p.inner_chord)
        * p.inner_span.powi(4)
        / 4.0;
    assert!(
        (q.x + 2.0 * one).abs() < 1e-12 * one,
        "{} vs {}",
        q.x,
        -2.0 * one
    );
    // The outer plate alone spinning about O2 (phi' = -w turns it at +w
    // about z): its drag resists, i.e. pushes phi up, by the same moment.
    let (q2, _, _) = air_loads(&p, &env, Vector2::new(0.4, 0.0), Vector2::new(0.0, -w));
    assert!((q2.y - one).abs() < 1e-12 * one, "{} vs {}", q2.y, one);
}

#[test]
fn a_plate_broadside_to_the_stream_is_pushed_aft_by_its_edge_drag() {
    // At theta1 = 90 deg the span is across the stream (-V, 0, 0): the
    // leading edge carries 1/2 rho V^2 (Cd t + 2 Cf c) per unit span, aft,
    // and its moment about the root pin, 1/2 rho V^2 (...) l^2 / 2, turns
    // the wing further open (sweeping it back).
    use foldingwing::model::dynamics::air_loads;
    let mut p = Params::paper_table1();
    p.aero_skin_cf = 0.0;
    let env = Environment {
        speed: 200.0,
        ..Environment::default()
    };
    let (q, f, _) = air_loads(&p, &env, Vector2::new(PI / 2.0, PI), Vector2::zeros());
    let span = p.inner_span + p.outer_span;
    let per_length = 0.5 * env.air_density * env.speed.powi(2) * p.aero_edge_cd * p.thickness;
    let moment = per_length * span * span / 2.0;
    assert!((q.x - moment).abs() < 1e-9 * moment, "{} vs {moment}", q.x);
    assert!((f.x + per_length * span).abs() < 1e-9 * per_length * span);
    assert!(f.y.abs() < 1e-9 * per_length);
}
