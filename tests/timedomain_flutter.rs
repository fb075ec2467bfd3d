//! The time-domain model agrees with the frequency domain: the Roger
//! state-space model of the open wing flutters where p-k (on the DLM table
//! itself) says, its exactly discretized pulse response decays below the
//! flutter speed and grows above it, and a matrix pencil of that response
//! recovers the state-space eigenvalue (coarse mesh, fewer component
//! modes, so that it stays quick in debug).

use foldingwing::aero::MeshOptions;
use foldingwing::flutter::wing::{analyse, WingFlutterOptions};
use foldingwing::flutter::MachRule;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::{gaf_of_coordinates, DatabaseOptions};
use foldingwing::timedomain::rfa::{fit_roger_grid, RogerFit};
use foldingwing::timedomain::statespace::{assemble, flutter_speed, StateSpace, Structure};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

const RHO: f64 = 1.224;

struct Case {
    structure: Structure,
    fit: RogerFit,
    b: f64,
    fit_error: f64,
    ks: Vec<f64>,
    table: Vec<DMatrix<Complex64>>,
    pk_speed: f64,
    pk_freq_hz: f64,
}

fn case() -> Case {
    let p = Params::default();
    let mesh = MeshOptions {
        strips: 6,
        chordwise: 3,
        ..MeshOptions::default()
    };
    let wing_opts = WingOptions {
        component_modes: 6,
        ..WingOptions::default()
    };
    let o = DatabaseOptions {
        mesh: mesh.clone(),
        wing: wing_opts.clone(),
        ..DatabaseOptions::for_params(&p)
    };
    let wing = WingStructure::new(&p, &wing_opts).unwrap();
    let (b, table) = gaf_of_coordinates(&wing, p.lock_theta1, PI, 0.0, &o).unwrap();
    let (fits, errors) = fit_roger_grid(&o.k, std::slice::from_ref(&table), o.lags).unwrap();
    let m = wing.matrices(p.lock_theta1, PI).unwrap();
    let speeds: Vec<f64> = (0..80).map(|i| 100.0 + i as f64 * 12.0).collect();
    let r = analyse(
        &wing,
        p.lock_theta1,
        PI,
        RHO,
        &speeds,
        MachRule::Fixed(0.0),
        &WingFlutterOptions {
            mesh,
            modes: 8,
            ..Default::default()
        },
    )
    .unwrap();
    let f =
        r.pk.flutter()
            .expect("the open wing flutters below 1050 m/s");
    Case {
        structure: Structure {
            mass: m.mass,
            damping: m.damping,
            stiffness: m.stiffness,
        },
        fit: fits[0].clone(),
        b,
        fit_error: errors[0],
        ks: o.k.clone(),
        table,
        pk_speed: f.speed,
        pk_freq_hz: f.freq_hz,
    }
}

/// The response of coordinate 0 and the state norm to an initial unit
/// velocity of every coordinate, `steps` exact steps of `h`.
fn pulse(ss: &StateSpace, h: f64, steps: usize) -> (Vec<f64>, Vec<f64>) {
    let phi = ss.transition(h);
    let mut x = DVector::zeros(ss.len());
    for i in 0..ss.n {
        x[ss.n + i] = 1.0;
    }
    let (mut y, mut norm) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        y.push(x[0]);
        norm.push(x.rows(0, ss.n).norm());
        x = &phi * x;
    }
    (y, norm)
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

/// The eigenvalue with the largest real part among the oscillatory ones.
fn critical(ss: &StateSpace) -> Complex64 {
    ss.eigenvalues()
        .expect("the Schur form converges")
        .into_iter()
        .filter(|z| z.im > 1.0)
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap()
}

#[test]
fn the_state_space_model_flutters_at_the_pk_speed_and_its_pulse_response_follows_its_eigenvalues() {
    let c = case();
    println!(
        "Roger fit error {:.3} % (worst element over k <= 0.5), lags {:?}",
        100.0 * c.fit_error,
        c.fit.lags
    );
    let vf = flutter_speed(&c.structure, &c.fit, c.b, RHO, 100.0, 1100.0, 20)
        .expect("the state-space model flutters below 1100 m/s");
    let at = assemble(&c.structure, &c.fit, c.b, vf, RHO);
    let s = critical(&at);
    println!(
        "state space: {vf:.2} m/s {:.2} Hz ({} states); p-k: {:.2} m/s {:.2} Hz",
        s.im / (2.0 * PI),
        at.len(),
        c.pk_speed,
        c.pk_freq_hz
    );
    assert!(
        (vf - c.pk_speed).abs() <= 0.02 * c.pk_speed,
        "state space {vf} vs p-k {}",
        c.pk_speed
    );
    assert!((s.im / (2.0 * PI) - c.pk_freq_hz).abs() <= 0.02 * c.pk_freq_hz);

    let h = 1e-4;
    for (factor, grows) in [(0.95, false), (1.05, true)] {
        let ss = assemble(&c.structure, &c.fit, c.b, factor * vf, RHO);
        let s = critical(&ss);
        let (y, norm) = pulse(&ss, h, 4000);
        // Envelope growth between two late windows of 0.1 s.
        let peak = |a: usize, b: usize| norm[a..b].iter().cloned().fold(0.0, f64::max);
        let rate = (peak(3000, 4000) / peak(2000, 3000)).ln() / 0.1;
        println!(
            "{factor} V_f: critical root sigma {:.4} 1/s (zeta = {:.3e}), {:.2} Hz; \
             envelope rate {rate:.4} 1/s",
            s.re,
            -s.re / s.norm(),
            s.im / (2.0 * PI)
        );
        assert_eq!(rate > 0.0, grows, "envelope rate {rate} at {factor} V_f");
        assert_eq!(s.re > 0.0, grows);
        // The pencil of the response after the first 0.1 s finds the
        // critical root.
        let poles = matrix_pencil(&y[1000..1600], h, 40);
        let best = poles
            .iter()
            .min_by(|a, b| (*a - s).norm().total_cmp(&(*b - s).norm()))
            .unwrap();
        println!("pencil {best:.5}, eigenvalue {s:.5}");
        assert!(
            (best - s).norm() <= 1e-3 * s.norm(),
            "pencil {best} vs eigenvalue {s}"
        );
    }
}

#[test]
fn coefficients_interpolated_between_fold_angles_give_the_pk_flutter_speed_between_them() {
    // A database on phi = 160 and 170 deg; at 165 deg (off the grid) the
    // linearly interpolated Roger coefficients with the exact K(165 deg)
    // flutter where p-k on the doublet lattice at 165 deg says. (Measured:
    // 0.8 % off with this 10 deg spacing, 1.7 % with 15 deg, 5 % with the
    // default database's 30 deg: docs/timedomain.md.)
    use foldingwing::timedomain::database::Database;
    let p = Params::default();
    let mesh = MeshOptions {
        strips: 6,
        chordwise: 3,
        ..MeshOptions::default()
    };
    let wing_opts = WingOptions {
        component_modes: 6,
        ..WingOptions::default()
    };
    let deg = PI / 180.0;
    let o = DatabaseOptions {
        theta1: vec![p.lock_theta1],
        phi: vec![160.0 * deg, 170.0 * deg],
        mach: vec![0.0],
        mesh: mesh.clone(),
        wing: wing_opts.clone(),
        flutter: None,
        ..DatabaseOptions::for_params(&p)
    };
    let db = Database::build(&p, &o, &mut |_| {}).unwrap();
    let phi = 165.0 * deg;
    let fit = db
        .interpolate(p.lock_theta1, phi, 0.0)
        .expect("a Roger database");
    let wing = WingStructure::new(&p, &wing_opts).unwrap();
    let m = wing.matrices(p.lock_theta1, phi).unwrap();
    let s = Structure {
        mass: m.mass,
        damping: m.damping,
        stiffness: m.stiffness,
    };
    let vf = flutter_speed(&s, &fit, db.semichord, RHO, 100.0, 1100.0, 20)
        .expect("flutters below 1100 m/s");
    let speeds: Vec<f64> = (0..80).map(|i| 100.0 + i as f64 * 12.0).collect();
    let r = analyse(
        &wing,
        p.lock_theta1,
        phi,
        RHO,
        &speeds,
        MachRule::Fixed(0.0),
        &WingFlutterOptions {
            mesh,
            modes: 8,
            ..Default::default()
        },
    )
    .unwrap();
    let pk = r.pk.flutter().expect("p-k flutters below 1050 m/s").speed;
    println!(
        "phi 165 deg: interpolated state space {vf:.2} m/s, p-k {pk:.2} m/s; grid fit errors {:?}",
        db.points.iter().map(|p| p.fit_error).collect::<Vec<_>>()
    );
    assert!((vf - pk).abs() <= 0.02 * pk, "{vf} vs {pk}");
}

#[test]
fn the_minimum_state_model_flutters_at_the_pk_speed() {
    use foldingwing::timedomain::database::rational_fit_error;
    use foldingwing::timedomain::flutter_table::flutter_speed_rational;
    use foldingwing::timedomain::minstate::{fit_grid, MinStateOptions};
    use foldingwing::timedomain::rational::RationalAero;
    let c = case();
    for states in [8, 16] {
        let o = MinStateOptions {
            states,
            ..MinStateOptions::default()
        };
        let g = fit_grid(&c.ks, &[c.table.as_slice()], &o, &mut |_| {});
        let f = &g.fits[0];
        let aero = RationalAero {
            a0: f.a[0].clone(),
            a1: f.a[1].clone(),
            a2: f.a[2].clone(),
            roots: g.shared.roots.clone(),
            e: g.shared.e.clone(),
            d: f.d.clone(),
        };
        let err = rational_fit_error(&aero, &c.ks, &c.table);
        let vf = flutter_speed_rational(&c.structure, &aero, c.b, RHO, 100.0, 1100.0, 24, 1e-6)
            .expect("the minimum-state model flutters below 1100 m/s");
        println!(
            "minimum state, {states} lag states ({} states in all): fit error {:.3} %, \
             flutter {vf:.2} m/s; p-k {:.2} m/s",
            2 * c.structure.mass.nrows() + states,
            100.0 * err,
            c.pk_speed
        );
        assert_eq!(err, g.errors[0]);
        assert!(
            (vf - c.pk_speed).abs() <= 0.02 * c.pk_speed,
            "minimum state {vf} vs p-k {}",
            c.pk_speed
        );
    }
}

#[test]
#[ignore = "about 10 s in release, minutes in debug: run with --release -- --ignored"]
fn the_flutter_table_gives_the_state_space_flutter_speed_off_its_grid() {
    // A database on phi = 115 and 125 deg (near the wing's lowest flutter
    // speed, where it flutters at subsonic matched Mach numbers) with its
    // flutter table (8 normal modes, densities 0.025 .. 1.6 by factors of
    // 2); at phi = 120 deg and densities between the table's, with the
    // Mach number matched to the speed, the table's flutter speed V* is
    // where the full state-space model (all coordinates, the database's
    // Roger coefficients interpolated at M* = V* / a, K(120 deg) exact)
    // flutters.
    use foldingwing::timedomain::database::Database;
    use foldingwing::timedomain::flutter_table::{
        flutter_speed_rational, FlutterTableOptions, NO_FLUTTER,
    };
    use foldingwing::timedomain::rational::RationalAero;
    let p = Params::default();
    let mesh = MeshOptions {
        strips: 6,
        chordwise: 3,
        ..MeshOptions::default()
    };
    let wing_opts = WingOptions {
        component_modes: 6,
        ..WingOptions::default()
    };
    let deg = PI / 180.0;
    let o = DatabaseOptions {
        theta1: vec![p.lock_theta1],
        phi: vec![115.0 * deg, 125.0 * deg],
        mesh,
        wing: wing_opts.clone(),
        flutter: Some(FlutterTableOptions {
            modes: 8,
            ..FlutterTableOptions::default()
        }),
        ..DatabaseOptions::for_params(&p)
    };
    let db = Database::build(&p, &o, &mut |_| {}).unwrap();
    let wing = WingStructure::new(&p, &wing_opts).unwrap();
    let phi = 120.0 * deg;
    let m = wing.matrices(p.lock_theta1, phi).unwrap();
    let s = Structure {
        mass: m.mass,
        damping: m.damping,
        stiffness: m.stiffness,
    };
    for (rho, a) in [(1.224, 340.3), (0.6, 320.0), (0.3, 300.0)] {
        let v = db.flutter_speed(p.lock_theta1, phi, rho, a);
        let mach = v / a;
        println!(
            "rho {rho}: table {v:.1} m/s (M {mach:.3}); fixed-Mach speeds {:?}",
            db.flutter
                .as_ref()
                .unwrap()
                .inverse_speeds(p.lock_theta1, phi, rho)
                .iter()
                .map(|u| (1.0 / u).round())
                .collect::<Vec<_>>()
        );
        assert!(v < NO_FLUTTER, "rho {rho}: no flutter in the table");
        let fit = db
            .interpolate(p.lock_theta1, phi, mach)
            .expect("a Roger database");
        let aero = RationalAero::from_roger(&fit);
        let vss = flutter_speed_rational(&s, &aero, db.semichord, rho, 0.5 * v, 2.0 * v, 40, 1e-6)
            .expect("the state space flutters near the table's speed");
        println!(
            "rho {rho}, a {a}: table {v:.1} m/s (M {mach:.3}), state space at that Mach {vss:.1} m/s ({:+.2} %)",
            100.0 * (v / vss - 1.0)
        );
        assert!(
            (v - vss).abs() <= 0.03 * vss,
            "table {v} vs state space {vss}"
        );
    }
    // Vacuum-like density: no flutter up to the table's top speed.
    assert_eq!(
        db.flutter_speed(p.lock_theta1, phi, 1e-9, 340.0),
        NO_FLUTTER
    );
}
