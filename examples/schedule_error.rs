//! The schedule tolerance's error alone, in-process: deployed, then V and
//! rho changing at every 1 ms step as in `step_cost` and `bench_fmu`'s
//! case "V and rho every step", against the same model at the same 1 ms
//! steps with the exact schedule (tolerance 1e-12, V moved by one part in
//! 2^52 every other step so that no step is reused: every step
//! discretized at its own schedule, the dense exponential step). Both
//! runs integrate the same model the same way, so their difference is
//! the corrected step's error (and rounding).
//!
//! ```sh
//! cargo run --release --example schedule_error -- build/resources/aero.db \
//!     [aeroelastic.modes: 10] [schedule tolerance: 0.03] \
//!     [aeroelastic.lag_modes: 0] [correction order: 5] [steps: 300]
//! ```
//!
//! Prints, per output, the largest difference over every step divided by
//! the exact run's largest magnitude, and the exponentials the corrected
//! run computed.

use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::OutOfPlaneModel;
use std::sync::Arc;

const OUTPUTS: [(&str, u32); 5] = [
    ("alpha1", vr::ALPHA1),
    ("tip.deflection", vr::TIP_DEFLECTION),
    ("aero.lift", vr::AERO_LIFT),
    ("root.force_z", vr::ROOT_FORCE_Z),
    ("root.moment_x", vr::ROOT_MOMENT_X),
];

/// `step_cost`'s manoeuvre: V and rho at `t` s into the timed span.
fn inputs(t: f64) -> (f64, f64) {
    (
        250.0 + 20.0 * (2.0 * std::f64::consts::PI * 2.0 * t).sin(),
        1.1 * (1.0 - 0.05 * t),
    )
}

struct Setting {
    modes: i32,
    lag_modes: i32,
    order: i32,
    steps: usize,
}

/// The outputs after every timed step, and the exponentials computed in
/// the timed steps.
fn run(
    mdl: &Arc<OutOfPlaneModel>,
    s: &Setting,
    tolerance: Option<f64>,
) -> Result<(Vec<[f64; 5]>, u64), String> {
    let err = |e: foldingwing::fmi::ModelError| format!("{e:?}");
    let mut m = FoldingWing::instantiate(&InstantiateContext::default())
        .map_err(|e| format!("{e:?}"))?
        .with_model(mdl.clone());
    m.set_integer(vr::AEROELASTIC_MODES, s.modes);
    m.set_integer(vr::AEROELASTIC_LAG_MODES, s.lag_modes);
    m.set_integer(vr::CORRECTION_ORDER, s.order);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    m.set_real(vr::SCHEDULE_TOLERANCE, tolerance.unwrap_or(1e-12));
    m.exit_initialization(&mut NullLogger).map_err(err)?;
    // Deployed as in step_cost: 5 ms steps to 0.195 s, then 5 of 1 ms.
    let mut t = 0.0;
    for h in [5e-3; 39].into_iter().chain([1e-3; 5]) {
        m.do_step(t, h, &mut NullLogger).map_err(err)?;
        t += h;
    }
    let exponentials = |m: &FoldingWing| m.out_of_plane().map_or(0, |o| o.recomputed);
    let before = exponentials(&m);
    let mut out = Vec::with_capacity(s.steps);
    for i in 0..s.steps {
        let (v, rho) = inputs(i as f64 * 1e-3);
        let v = match tolerance {
            Some(_) => v,
            None => v * (1.0 + f64::EPSILON * (i % 2) as f64),
        };
        m.set_real(vr::V, v);
        m.set_real(vr::RHO, rho);
        m.do_step(t + i as f64 * 1e-3, 1e-3, &mut NullLogger)
            .map_err(err)?;
        out.push(OUTPUTS.map(|(_, r)| m.get_real(r)));
    }
    Ok((out, exponentials(&m) - before))
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, default: &str| args.get(k).cloned().unwrap_or_else(|| default.into());
    let parse = |k: usize, default: &str, name: &str| -> Result<f64, String> {
        arg(k, default).parse().map_err(|e| format!("{name}: {e}"))
    };
    let path = arg(1, "build/resources/aero.db");
    let setting = Setting {
        modes: parse(2, "10", "modes")? as i32,
        lag_modes: parse(4, "0", "lag_modes")? as i32,
        order: parse(5, "5", "order")? as i32,
        steps: parse(6, "300", "steps")? as usize,
    };
    let tolerance = parse(3, "0.03", "tolerance")?;
    let db = Database::read(std::path::Path::new(&path)).map_err(|e| e.to_string())?;
    let st = WingStructure::new(&Params::default(), &WingOptions::default())
        .map_err(|e| e.to_string())?;
    let mdl = Arc::new(OutOfPlaneModel::new(st, Arc::new(db))?);
    let (exact, _) = run(&mdl, &setting, None)?;
    let (served, exponentials) = run(&mdl, &setting, Some(tolerance))?;
    println!(
        "aeroelastic.modes {}, lag_modes {}, correction_order {}, schedule tolerance {tolerance}: {} steps of 1 ms, {exponentials} exponentials",
        setting.modes, setting.lag_modes, setting.order, setting.steps
    );
    for (j, (name, _)) in OUTPUTS.iter().enumerate() {
        let scale = exact.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        let worst = served
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a[j] - b[j]).abs())
            .fold(0.0, f64::max);
        println!(
            "{name}: {:.2e} of its largest magnitude {scale:.4e}",
            worst / scale.max(f64::MIN_POSITIVE)
        );
    }
    Ok(())
}
