//! A small native FMI master (foldingwing::master) that runs a full
//! simulation of an FMU's binary: what scripts/valgrind.sh runs under
//! valgrind memcheck, so that every byte the FMU touches is checked.
//!
//! ```sh
//! cargo build --lib --example native_master
//! target/debug/examples/native_master target/debug/libfoldingwing.so
//! target/debug/examples/native_master build/FoldingWing.fmu 0.3
//! target/debug/examples/native_master build/FoldingWing.fmu 0.3 0.1  # schedule tolerance
//! target/debug/examples/native_master build/FoldingWing.fmu 0.9 0.03 10+4  # modal reduction
//! ```
//!
//! It deploys the wing in flight (V = 250 m/s, rho = 1.1 kg/m3) to the stop
//! time, takes an FMU state on the way, serializes it and carries the run on
//! from the bytes in a second instance (which must end bit for bit where
//! the first does), resets the first and runs it again without air, makes a
//! few calls the FMU must refuse, and frees everything. Exit status 1 if a
//! result is wrong.

use std::process::ExitCode;

use foldingwing::master::{Error, Fmu, Instance};

/// Communication step, s.
const H: f64 = 1e-3;

const OUTPUTS: [&str; 11] = [
    "theta1",
    "phi",
    "theta1_dot",
    "deploy_time",
    "root.force_x",
    "root.moment_z",
    "fold_pin.moment",
    "energy.kinetic",
    "alpha1",
    "tip.deflection",
    "aero.lift",
];

fn outputs(wing: &Instance) -> Result<Vec<f64>, Error> {
    OUTPUTS.iter().map(|n| wing.get(n)).collect()
}

/// Steps from the FMU's time to `stop`.
fn run_to(wing: &Instance, stop: f64) -> Result<(), Error> {
    let mut t = wing.time()?;
    while t < stop - 0.5 * H {
        wing.do_step(t, H)?;
        t = wing.time()?;
    }
    Ok(())
}

/// The out-of-plane model's settings of the command line.
#[derive(Clone, Copy, Default)]
struct Settings {
    /// `aeroelastic.schedule_tolerance`, when given (a coarser schedule
    /// recomputes the out-of-plane step's exponential less often: under
    /// valgrind each takes seconds).
    tolerance: Option<f64>,
    /// `aeroelastic.modes` and `aeroelastic.folded_modes` (0: the full
    /// model).
    modes: (i32, i32),
}

fn apply_settings(wing: &Instance, settings: Settings) -> Result<(), Error> {
    if let Some(t) = settings.tolerance {
        wing.set("aeroelastic.schedule_tolerance", t)?;
    }
    let (modes, folded) = settings.modes;
    if modes != 0 {
        wing.set("aeroelastic.modes", f64::from(modes))?;
    }
    if folded != 0 {
        wing.set("aeroelastic.folded_modes", f64::from(folded))?;
    }
    Ok(())
}

fn simulate(fmu: &Fmu, stop: f64, settings: Settings) -> Result<bool, Error> {
    let mut good = true;
    let wing = fmu.instantiate("wing")?;
    apply_settings(&wing, settings)?;
    wing.set("V", 250.0)?;
    wing.set("rho", 1.1)?;
    wing.set("alpha", 0.02)?;
    wing.initialize(0.0, Some(stop))?;

    run_to(&wing, 0.05)?;
    let state = wing.get_state()?;
    let bytes = wing.serialize_state(&state)?;
    run_to(&wing, stop)?;
    let first = outputs(&wing)?;

    // The same run from the serialized state, in another instance.
    let copy = fmu.instantiate("copy")?;
    apply_settings(&copy, settings)?;
    copy.initialize(0.0, Some(stop))?;
    let restored = copy.deserialize_state(&bytes)?;
    copy.set_state(&restored)?;
    copy.free_state(restored)?;
    run_to(&copy, stop)?;
    let second = outputs(&copy)?;
    if first
        .iter()
        .map(|x| x.to_bits())
        .ne(second.iter().map(|x| x.to_bits()))
    {
        eprintln!("the restored run ends elsewhere: {first:?} vs {second:?}");
        good = false;
    }

    // Back to the state taken on the way, then a reset and a run in vacuum.
    wing.set_state(&state)?;
    wing.free_state(state)?;
    wing.reset()?;
    apply_settings(&wing, settings)?;
    wing.set("aero.enabled", 0.0)?;
    wing.initialize(0.0, None)?;
    run_to(&wing, stop)?;
    let vacuum = outputs(&wing)?;

    // Calls the FMU must refuse, each with a message.
    let refusals = [
        wing.set("rho", -1.0).err(),
        wing.set("V", f64::NAN).err(),
        wing.do_step(0.0, H).err(),
        wing.do_step(wing.time()?, -1.0).err(),
        wing.set("spring.k", 1.0).err(),
        wing.deserialize_state(b"not a state").err(),
    ];
    for (i, r) in refusals.iter().enumerate() {
        match r {
            Some(Error::Call {
                message: Some(_), ..
            }) => {}
            other => {
                eprintln!("bad call {i} was not refused with a message: {other:?}");
                good = false;
            }
        }
    }
    wing.terminate()?;

    println!(
        "t = {stop} s, step {H} s, out-of-plane aeroelastic model {}",
        if wing.get("aeroelastic.active")? != 0.0 {
            "on"
        } else {
            "off"
        }
    );
    for (k, name) in OUTPUTS.iter().enumerate() {
        println!(
            "  {name:>16} = {:>14.6e} (in flight)  {:>14.6e} (no air)",
            first[k], vacuum[k]
        );
    }
    let events = wing.log().len() + copy.log().len();
    println!("{events} messages logged");
    Ok(good)
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "target/debug/libfoldingwing.so".into());
    let stop: f64 = args
        .next()
        .map_or(0.3, |s| s.parse().expect("stop time, s"));
    let tolerance: Option<f64> = args
        .next()
        .map(|s| s.parse().expect("aeroelastic.schedule_tolerance"));
    // `m` or `m+f`: aeroelastic.modes and aeroelastic.folded_modes.
    let modes = args.next().map_or((0, 0), |s| {
        let (m, f) = s.split_once('+').unwrap_or((&s, "0"));
        (
            m.parse().expect("aeroelastic.modes"),
            f.parse().expect("aeroelastic.folded_modes"),
        )
    });
    let settings = Settings { tolerance, modes };
    let fmu = match Fmu::load(&path) {
        Ok(fmu) => fmu,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    match simulate(&fmu, stop, settings) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
