//! Running the FoldingWing model in-process, as a master would (the same
//! code the FMU runs), and the result table with its CSV form.

use crate::fmi::{Causality, Fmi2Model, InstantiateContext, Logger, Phase, ValueType};
use crate::fmu_model::variables::variables;
use crate::fmu_model::FoldingWing;
use std::fmt::Write as _;
use std::path::Path;

/// A time series of named columns; the first column is `time`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Index of a column by name.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// A column's values by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.column_index(name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }

    /// CSV text: a header line, then one line per row (`{:e}`-free plain
    /// decimal with full precision).
    pub fn to_csv(&self) -> String {
        let mut s = self.names.join(",");
        s.push('\n');
        for row in &self.rows {
            for (i, v) in row.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                let _ = write!(s, "{v}");
            }
            s.push('\n');
        }
        s
    }

    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        std::fs::write(path, self.to_csv())
    }

    /// Read a CSV written by [`Table::to_csv`] or by fmpy's `write_csv`
    /// (quoted names, `True`/`False` for Booleans).
    pub fn from_csv(text: &str) -> Result<Table, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("the CSV file is empty")?;
        let names: Vec<String> = header
            .split(',')
            .map(|n| n.trim().trim_matches('"').to_string())
            .collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(format!(
                "the first column must be `time`, found `{}`",
                names.first().cloned().unwrap_or_default()
            ));
        }
        let mut rows = Vec::new();
        for (k, line) in lines.enumerate() {
            let row: Result<Vec<f64>, String> = line
                .split(',')
                .map(|v| {
                    let v = v.trim().trim_matches('"');
                    match v {
                        "True" | "true" => Ok(1.0),
                        "False" | "false" => Ok(0.0),
                        _ => v
                            .parse::<f64>()
                            .map_err(|_| format!("line {}: `{v}` is not a number", k + 2)),
                    }
                })
                .collect();
            let row = row?;
            if row.len() != names.len() {
                return Err(format!(
                    "line {}: {} values for {} columns",
                    k + 2,
                    row.len(),
                    names.len()
                ));
            }
            rows.push(row);
        }
        Ok(Table { names, rows })
    }

    pub fn read_csv(path: &Path) -> Result<Table, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Table::from_csv(&text)
    }
}

/// What to run.
#[derive(Clone, Debug)]
pub struct RunSpec {
    pub stop_time: f64,
    pub step: f64,
    /// Parameters and inputs set before initialization, by variable name.
    pub settings: Vec<(String, f64)>,
}

impl Default for RunSpec {
    fn default() -> Self {
        RunSpec {
            stop_time: 0.3,
            step: 1e-3,
            settings: Vec::new(),
        }
    }
}

/// Set a variable by name as a master would before initialization, with
/// the FMU's own checks.
pub fn set_by_name(model: &mut FoldingWing, name: &str, value: f64) -> Result<(), String> {
    let var = variables()
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("there is no variable `{name}`"))?;
    if var.causality == Causality::Output {
        return Err(format!("`{name}` is an output and cannot be set"));
    }
    match var.value_type {
        ValueType::Boolean => {
            model.set_boolean(var.value_reference, value != 0.0);
        }
        ValueType::Integer => {
            if !var.in_range(value) || value.fract() != 0.0 {
                return Err(format!(
                    "{name} = {value} is not an integer in its range {}",
                    var.range_text()
                ));
            }
            model
                .validate_integer(var.value_reference, value as i32, Phase::Instantiated)
                .map_err(|e| e.message)?;
            model.set_integer(var.value_reference, value as i32);
        }
        ValueType::Real => {
            if !var.in_range(value) {
                return Err(format!(
                    "{name} = {value} is outside its range {}",
                    var.range_text()
                ));
            }
            model
                .validate_real(var.value_reference, value, Phase::Instantiated)
                .map_err(|e| e.message)?;
            model.set_real(var.value_reference, value);
        }
    }
    Ok(())
}

/// All variables' current values, in table order.
fn sample(model: &mut FoldingWing, t: f64) -> Vec<f64> {
    let mut row = vec![t];
    for v in variables() {
        if v.causality == Causality::Parameter {
            continue;
        }
        row.push(match v.value_type {
            ValueType::Real => model.get_real(v.value_reference),
            ValueType::Boolean => model.get_boolean(v.value_reference) as u8 as f64,
            ValueType::Integer => f64::from(model.get_integer(v.value_reference)),
        });
    }
    row
}

/// Run from 0 to `spec.stop_time` at communication steps `spec.step`,
/// sampling every input and output at every communication point.
pub fn run(spec: &RunSpec, logger: &mut dyn Logger) -> Result<Table, String> {
    if !(spec.step > 0.0 && spec.step.is_finite()) {
        return Err(format!("the step must be positive, got {}", spec.step));
    }
    let mut model =
        FoldingWing::instantiate(&InstantiateContext::default()).map_err(|e| e.message)?;
    for (name, value) in &spec.settings {
        set_by_name(&mut model, name, *value)?;
    }
    model.setup_experiment(0.0, Some(spec.stop_time));
    model.exit_initialization(logger).map_err(|e| e.message)?;
    let mut names = vec!["time".to_string()];
    names.extend(
        variables()
            .iter()
            .filter(|v| v.causality != Causality::Parameter)
            .map(|v| v.name.to_string()),
    );
    let mut rows = vec![sample(&mut model, 0.0)];
    let n = (spec.stop_time / spec.step).round().max(1.0) as usize;
    let mut t = 0.0;
    for k in 1..=n {
        let next = if k == n {
            spec.stop_time
        } else {
            k as f64 * spec.step
        };
        model.do_step(t, next - t, logger).map_err(|e| e.message)?;
        t = next;
        rows.push(sample(&mut model, t));
    }
    Ok(Table { names, rows })
}
