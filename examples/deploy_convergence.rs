//! How the out-of-plane outputs during the deployment (0 to 0.2 s) converge
//! with the step size, through the model trait (in-process, the exact
//! schedule), against a run with small steps.
//!
//! ```sh
//! cargo run --release --example deploy_convergence -- build/resources/aero.db \
//!     [steps in ms, comma-separated: 1,0.5,0.25,0.1] [reference step, ms: 0.02] \
//!     [modes: 0 or m+f] [aeroelastic.deployment_step list: 3,1,0] [the reference's: 3]
//! ```
//!
//! Per output: the largest difference over the 10 ms samples divided by the
//! reference's largest magnitude, the ratio to the next smaller step's (4
//! for second order, 16 for fourth), and at the largest step the sample
//! time where the difference is largest.

use foldingwing::fmi::{Fmi2Model, InstantiateContext, NullLogger};
use foldingwing::fmu_model::variables::vr;
use foldingwing::fmu_model::FoldingWing;
use foldingwing::model::params::Params;
use foldingwing::structure::{WingOptions, WingStructure};
use foldingwing::timedomain::database::Database;
use foldingwing::timedomain::outofplane::OutOfPlaneModel;
use std::sync::Arc;
use std::time::Instant;

const OUTPUTS: [(&str, u32); 6] = [
    ("alpha1", vr::ALPHA1),
    ("tip.deflection", vr::TIP_DEFLECTION),
    ("aero.lift", vr::AERO_LIFT),
    ("root.force_z", vr::ROOT_FORCE_Z),
    ("root.moment_x", vr::ROOT_MOMENT_X),
    ("root.moment_y", vr::ROOT_MOMENT_Y),
];

/// The outputs every 10 ms of the deployment at step `h`, with
/// `aeroelastic.deployment_step` `order`, and the wall time.
fn run(mdl: &Arc<OutOfPlaneModel>, modes: (i32, i32), h: f64, order: i32) -> (Vec<Vec<f64>>, f64) {
    let mut m = FoldingWing::instantiate(&InstantiateContext::default()).unwrap();
    m = m.with_model(mdl.clone());
    m.set_integer(vr::AEROELASTIC_MODES, modes.0);
    m.set_integer(vr::AEROELASTIC_FOLDED_MODES, modes.1);
    m.set_integer(vr::DEPLOYMENT_STEP, order);
    m.set_real(vr::V, 250.0);
    m.set_real(vr::RHO, 1.1);
    m.set_real(vr::ALPHA, 0.02);
    m.set_real(vr::SCHEDULE_TOLERANCE, 0.0);
    m.exit_initialization(&mut NullLogger).unwrap();
    let steps = (0.2 / h).round() as usize;
    let per = (0.01 / h).round() as usize;
    let start = Instant::now();
    let mut samples = Vec::new();
    for i in 0..steps {
        m.do_step(i as f64 * h, h, &mut NullLogger).unwrap();
        if (i + 1) % per == 0 {
            samples.push(OUTPUTS.iter().map(|(_, r)| m.get_real(*r)).collect());
        }
    }
    (samples, start.elapsed().as_secs_f64())
}

/// Per output: the largest difference / the reference's largest magnitude,
/// and the index of the sample where it is largest.
fn errors(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<(f64, usize)> {
    (0..OUTPUTS.len())
        .map(|j| {
            let scale = b.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
            a.iter()
                .zip(b)
                .enumerate()
                .map(|(k, (x, y))| ((x[j] - y[j]).abs() / scale.max(f64::MIN_POSITIVE), k))
                .fold((0.0, 0), |m, e| if e.0 > m.0 { e } else { m })
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let db = args
        .get(1)
        .map_or("build/resources/aero.db", |s| s.as_str());
    let list = |i: usize, default: &str| -> Vec<f64> {
        args.get(i)
            .map_or(default, |s| s.as_str())
            .split(',')
            .filter_map(|t| t.trim().parse().ok())
            .collect()
    };
    let steps = list(2, "1,0.5,0.25,0.1");
    let reference = list(3, "0.02")[0];
    let modes = args.get(4).map_or((0, 0), |t| {
        let (m, f) = t.split_once('+').unwrap_or((t, "0"));
        (m.parse().unwrap(), f.parse().unwrap())
    });
    let orders: Vec<i32> = list(5, "3,1,0").iter().map(|&o| o as i32).collect();
    let ref_order = list(6, "3")[0] as i32;
    let database = Database::read(std::path::Path::new(db)).unwrap();
    let st = WingStructure::new(&Params::default(), &WingOptions::default()).unwrap();
    let mdl = Arc::new(
        OutOfPlaneModel::reduced_folded(st, Arc::new(database), modes.0 as usize, modes.1 as usize)
            .unwrap(),
    );
    println!(
        "modes {}+{} ({} states); reference: {reference} ms, deployment_step {ref_order}",
        modes.0,
        modes.1,
        mdl.states()
    );
    let (fine, t) = run(&mdl, modes, reference * 1e-3, ref_order);
    println!("(reference: {t:.1} s wall)");
    let names: Vec<&str> = OUTPUTS.iter().map(|(n, _)| *n).collect();
    for &order in &orders {
        println!();
        println!(
            "order {order}: | h (ms) | wall (s) | {} |",
            names.join(" | ")
        );
        let mut rows = Vec::new();
        for &h in &steps {
            let (samples, t) = run(&mdl, modes, h * 1e-3, order);
            let e = errors(&samples, &fine);
            rows.push((h, t, e));
        }
        for (k, (h, t, e)) in rows.iter().enumerate() {
            let cells: Vec<String> = e
                .iter()
                .enumerate()
                .map(|(j, (v, at))| {
                    let ratio = rows
                        .get(k + 1)
                        .map(|r| format!(" (x{:.1})", v / r.2[j].0))
                        .unwrap_or_default();
                    let when = if k == 0 {
                        format!(" @{} ms", (at + 1) * 10)
                    } else {
                        String::new()
                    };
                    format!("{v:.2e}{ratio}{when}")
                })
                .collect();
            println!("| {h} | {t:.1} | {} |", cells.join(" | "));
        }
    }
}
