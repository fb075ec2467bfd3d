//! What the tests that drive libfoldingwing.so through `foldingwing::master`
//! share: where the library is, and a few steps of a run.
#![allow(dead_code)] // each test file uses a part

use std::path::PathBuf;

use foldingwing::master::{Fmu, Instance, Status, VariableType};

/// The cdylib that this test executable was built with.
pub fn library_path() -> PathBuf {
    // The test executable is target/<profile>/deps/<name>-<hash>. `cargo
    // test` builds the library's cdylib right beside it, in deps/, and does
    // not copy it up to target/<profile>/ (only `cargo build` does), so the
    // copy up there may be stale or missing: take the one in deps/ first.
    let exe = std::env::current_exe().expect("the test executable's path");
    let deps = exe.parent().expect("target/<profile>/deps");
    let beside = deps.join("libfoldingwing.so");
    if beside.exists() {
        return beside;
    }
    deps.parent()
        .expect("target/<profile>")
        .join("libfoldingwing.so")
}

/// The outputs `bench_fmu` compares: alpha1, tip.deflection, aero.lift,
/// root.force_z, root.moment_x.
pub const BENCH_OUTPUTS: [u32; 5] = {
    use foldingwing::fmu_model::variables::vr;
    [
        vr::ALPHA1,
        vr::TIP_DEFLECTION,
        vr::AERO_LIFT,
        vr::ROOT_FORCE_Z,
        vr::ROOT_MOMENT_X,
    ]
};

/// `bench_fmu`'s manoeuvre, V (m/s) and rho (kg/m^3) `t` s into it: V =
/// 250 + 20 sin(4 pi t), rho falling 5 % per second from 1.1.
pub fn bench_inputs(t: f64) -> (f64, f64) {
    (
        250.0 + 20.0 * (4.0 * std::f64::consts::PI * t).sin(),
        1.1 * (1.0 - 0.05 * t),
    )
}

pub fn load() -> Fmu {
    Fmu::load(library_path()).unwrap_or_else(|e| panic!("{e}"))
}

/// Value references of every Real and of every Boolean variable.
pub fn real_and_boolean_vrs(fmu: &Fmu) -> (Vec<u32>, Vec<u32>) {
    let of = |t: VariableType| {
        fmu.description()
            .variables
            .iter()
            .filter(|v| v.variable_type == t)
            .map(|v| v.value_reference)
            .collect()
    };
    (of(VariableType::Real), of(VariableType::Boolean))
}

/// Every Real and Boolean variable, bit for bit.
pub fn fingerprint(instance: &Instance) -> Vec<u64> {
    let (reals, bools) = real_and_boolean_vrs(instance.fmu());
    let r = instance.get_real(&reals).expect("fmi2GetReal");
    let b = instance.get_boolean(&bools).expect("fmi2GetBoolean");
    r.iter()
        .map(|v| v.to_bits())
        .chain(b.iter().map(|&x| u64::from(x)))
        .collect()
}

/// One step of `h` from the FMU's time; panics unless it is OK or Warning.
pub fn step(instance: &Instance, h: f64) -> Status {
    let t = instance.time().expect("fmi2GetRealStatus");
    instance
        .do_step(t, h)
        .unwrap_or_else(|e| panic!("fmi2DoStep at t = {t}: {e}"))
}

/// The resources folder holding the aerodynamic database the packaged FMU
/// ships (`aero.db`), for the tests that drive the bare library with the
/// out-of-plane aeroelastic model on: `$FOLDWING_RESOURCES`, else the
/// repository's `build/resources` (written by scripts/deploy.sh and
/// scripts/test.sh, or `foldwing database --out build/resources/aero.db`).
/// Its database must be the one the table's start values need (else the
/// FMU would build another, which takes minutes). `None`, with a note on
/// stderr, when there is none, and in a debug build (where the model's
/// 279 x 279 exponentials make these tests take many minutes: they run with
/// `cargo test --release`); `FOLDWING_REQUIRE_AERO=1` makes a missing
/// database a failure and runs them in a debug build too.
pub fn aero_resources() -> Option<&'static std::path::Path> {
    use foldingwing::fmu_model::variables::default_params;
    use foldingwing::timedomain::database::{shape_hash, Database, DatabaseOptions, FILE_NAME};
    use std::sync::OnceLock;
    static DIR: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    let found = DIR.get_or_init(|| {
        let dir = std::env::var_os("FOLDWING_RESOURCES").map_or_else(
            || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("build/resources"),
            PathBuf::from,
        );
        let file = dir.join(FILE_NAME);
        let db = Database::read(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        let p = default_params();
        let need = shape_hash(&p, &DatabaseOptions::for_params(&p));
        if db.hash != need {
            return Err(format!(
                "{} was built for other parameters (hash {:016x}, the start values need {need:016x}): rebuild it",
                file.display(),
                db.hash
            ));
        }
        std::fs::canonicalize(&dir).map_err(|e| format!("{}: {e}", dir.display()))
    });
    let required = std::env::var_os("FOLDWING_REQUIRE_AERO").is_some_and(|v| v == "1");
    if cfg!(debug_assertions) && !required {
        eprintln!(
            "SKIPPED: the out-of-plane aeroelastic part of this test runs in a release build \
             (cargo test --release)"
        );
        return None;
    }
    match found {
        Ok(dir) => Some(dir.as_path()),
        Err(why) => {
            let what = format!(
                "no aerodynamic database for the out-of-plane aeroelastic part of this test ({why}; \
                 `cargo run --release -- database --out build/resources/aero.db` writes it)"
            );
            if required {
                panic!("{what}");
            }
            eprintln!("SKIPPED: {what}");
            None
        }
    }
}

/// `fmi2Instantiate` options that hand the FMU `aero_resources()` as its
/// `fmuResourceLocation` (a `file:` URI).
pub fn aero_options() -> Option<foldingwing::master::Options> {
    use std::os::unix::ffi::OsStrExt;
    let dir = aero_resources()?;
    let mut uri = String::from("file://");
    for &b in dir.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    Some(foldingwing::master::Options {
        resource_uri: Some(uri),
        ..foldingwing::master::Options::default()
    })
}

/// Whether the out-of-plane aeroelastic model runs in `instance`
/// (`aeroelastic.active`, once initialized).
pub fn aeroelastic_active(instance: &Instance) -> bool {
    instance
        .get("aeroelastic.active")
        .expect("aeroelastic.active")
        != 0.0
}

/// The coarse aeroelastic test model of `tests/fmu_timedomain.rs` and
/// `tests/modal_reduction.rs`: 6 component modes per plate, a 6 x 3 box
/// mesh, one database grid point (the open wing at Mach 0).
pub mod coarse {
    use foldingwing::aero::MeshOptions;
    use foldingwing::model::params::Params;
    use foldingwing::structure::WingOptions;
    use foldingwing::timedomain::database::{Database, DatabaseOptions};
    use std::f64::consts::PI;
    use std::sync::{Arc, OnceLock};

    pub fn wing_options() -> WingOptions {
        WingOptions {
            component_modes: 6,
            ..WingOptions::default()
        }
    }

    pub fn mesh() -> MeshOptions {
        MeshOptions {
            strips: 6,
            chordwise: 3,
            ..MeshOptions::default()
        }
    }

    /// The coarse database (built once per test binary).
    pub fn database() -> Arc<Database> {
        static DB: OnceLock<Arc<Database>> = OnceLock::new();
        DB.get_or_init(|| {
            let p = Params::default();
            let o = DatabaseOptions {
                theta1: vec![p.lock_theta1],
                phi: vec![PI],
                mach: vec![0.0],
                mesh: mesh(),
                wing: wing_options(),
                ..DatabaseOptions::for_params(&p)
            };
            Arc::new(Database::build(&p, &o, &mut |_| {}).unwrap())
        })
        .clone()
    }
}
