//! The sweep's flutter envelope (issue 6): every case gets the flutter
//! speed of the deployed wing at its density and speed of sound from the
//! database's flutter boundary, the margin 1 - V / V_f, and the plot.
//! The boundary itself is checked against the state space's eigenvalues in
//! the database's own tests; here: that a case which flutters is reported
//! as such by an independent eigenvalue check of the same model at that
//! speed, that cases with other structural parameters are refused, and
//! the picture's size.

use foldingwing::model::params::Params;
use foldingwing::plot::sweep::{flutter_envelope, ENVELOPE_SIZE};
use foldingwing::structure::WingStructure;
use foldingwing::sweep::{with_flutter, Dimension, Distribution, Sweep};
use foldingwing::timedomain::database::{Database, DatabaseOptions};
use foldingwing::timedomain::flutter_table::FlutterTableOptions;
use foldingwing::timedomain::statespace::{assemble_rational, Structure};

/// A one-configuration database (the deployed wing) on a coarse mesh, Mach
/// 0 and 0.5, with a flutter table at three densities.
fn small() -> (Params, DatabaseOptions, Database) {
    let p = Params::default();
    let o = DatabaseOptions {
        theta1: vec![p.lock_theta1],
        phi: vec![p.lock_phi],
        mach: vec![0.0, 0.5],
        mesh: foldingwing::aero::MeshOptions {
            strips: 8,
            chordwise: 4,
            ..Default::default()
        },
        flutter: Some(FlutterTableOptions {
            mach: vec![0.0, 0.5],
            rho: vec![0.3, 0.6, 1.2],
            ..FlutterTableOptions::default()
        }),
        ..DatabaseOptions::for_params(&p)
    };
    let db = Database::build(&p, &o, &mut |_| {}).expect("the small database builds");
    (p, o, db)
}

#[test]
fn cases_get_their_flutter_margin_and_the_envelope_is_drawn() {
    let (p, o, db) = small();
    let sweep = Sweep {
        stop_time: 0.01,
        ..Sweep::grid(vec![
            Dimension::new("V", Distribution::Values(vec![100.0, 1500.0])),
            Dimension::new("rho", Distribution::Values(vec![0.6, 1.2])),
            Dimension::new("sound_speed", Distribution::Values(vec![2000.0])),
        ])
    };
    let cases = sweep.cases();
    let points = sweep.flutter_points(&db, &o, &cases).unwrap();
    assert_eq!(points.len(), 4);
    let wing = WingStructure::new(&p, &o.wing).unwrap();
    let m = wing.matrices(p.lock_theta1, p.lock_phi).unwrap();
    let structure = Structure {
        mass: m.mass.clone(),
        damping: m.damping.clone(),
        stiffness: m.stiffness.clone(),
    };
    for (case, f) in cases.iter().zip(&points) {
        assert_eq!((f.speed, f.rho, f.sound_speed), (case[0], case[1], case[2]));
        assert!(f.flutter_speed > 0.0 && f.flutter_speed.is_finite());
        assert!((f.margin - (1.0 - f.speed / f.flutter_speed)).abs() < 1e-15);
        // Independently of the table: the full model's eigenvalues at the
        // case's own speed (Mach V / a, held at the grid's 0.5 above it as the table holds it) are unstable
        // exactly where the margin says so (cases far from the boundary).
        let mach = (f.speed / f.sound_speed).min(0.5);
        let aero = db.rational(p.lock_theta1, p.lock_phi, mach);
        // the eigenvalues of the full model (all 31 coordinates
        // and every lag state), not the table's modal projection.
        let growth = assemble_rational(&structure, &aero, db.semichord, f.speed, f.rho)
            .eigenvalues()
            .expect("the Schur form converges")
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max);
        if f.margin.abs() > 0.1 {
            assert_eq!(
                growth > 0.0,
                f.margin < 0.0,
                "V = {} m/s, rho = {}: margin {:.3}, largest real part {growth:.3} 1/s",
                f.speed,
                f.rho,
                f.margin
            );
        }
    }
    assert!(points.iter().any(|f| f.margin > 0.1));
    assert!(points.iter().any(|f| f.margin < -0.1));

    let table = with_flutter(sweep.table(&sweep.run(|| {}).unwrap()), &points);
    assert_eq!(table.column("flutter_margin").unwrap().len(), 4);

    let dir = std::env::temp_dir().join(format!("fw-sweep-flutter-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("flutter_envelope.png");
    let boundary: Vec<(f64, f64)> = [0.3, 0.6, 1.2]
        .iter()
        .map(|&rho| {
            (
                rho,
                db.flutter_speed(p.lock_theta1, p.lock_phi, rho, 2000.0),
            )
        })
        .collect();
    flutter_envelope(&points, &boundary, 2000.0, &path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert_eq!((w, h), ENVELOPE_SIZE);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_case_with_other_structural_parameters_is_refused() {
    let (_, o, db) = small();
    let sweep = Sweep::grid(vec![Dimension::new(
        "fold_pin.k",
        Distribution::Values(vec![1.0e3]),
    )]);
    let err = sweep.flutter_points(&db, &o, &sweep.cases()).unwrap_err();
    assert!(err.contains("its own database"), "{err}");
}
