//! Checks of a variable table against FMI 2.0's rules, so that a bad table
//! fails here with a message that names the variable, not later in a master.

use std::collections::HashSet;
use std::fmt;

use foldingwing::fmi::{Causality, Dependencies, Initial, ValueType, Variability};

use crate::ModelInfo;

/// What is wrong with a table, and where.
#[derive(Clone, Debug, PartialEq)]
pub enum DescriptionError {
    /// A rule of FMI 2.0 (or of the structured naming convention) broken by
    /// one variable.
    Variable { name: String, problem: String },
    /// A unit defined twice, or a display unit without a name.
    Unit { name: String, problem: String },
}

impl DescriptionError {
    fn variable(name: &str, problem: impl Into<String>) -> Self {
        DescriptionError::Variable {
            name: name.to_string(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DescriptionError::Variable { name, problem } => write!(
                f,
                "variable `{name}`: {problem} (fix its entry in the variable table)"
            ),
            DescriptionError::Unit { name, problem } => {
                write!(f, "unit `{name}`: {problem} (fix the unit table)")
            }
        }
    }
}

impl std::error::Error for DescriptionError {}

/// Checks every rule the generated description relies on: unique names and
/// value references, legal names for `variableNamingConvention="structured"`,
/// legal causality / variability / initial combinations, defined units and
/// display units, start values in range, and output dependencies that name
/// inputs.
pub fn check_table(info: &ModelInfo) -> Result<(), DescriptionError> {
    let mut unit_names = HashSet::new();
    for unit in info.units {
        if !unit_names.insert(unit.name) {
            return Err(DescriptionError::Unit {
                name: unit.name.to_string(),
                problem: "defined twice".into(),
            });
        }
        if let Some((display, factor)) = unit.display {
            if display.is_empty() || !factor.is_finite() || factor == 0.0 {
                return Err(DescriptionError::Unit {
                    name: unit.name.to_string(),
                    problem: format!("display unit `{display}` with factor {factor}"),
                });
            }
        }
    }

    let mut names = HashSet::new();
    let mut references = HashSet::new();
    for v in info.variables {
        let err = |problem: String| Err(DescriptionError::variable(v.name, problem));
        if !names.insert(v.name) {
            return err("the name is used twice".into());
        }
        if !is_structured_name(v.name) {
            return err("not a legal structured name (identifiers joined by `.`)".into());
        }
        if !references.insert((value_type_rank(v.value_type), v.value_reference)) {
            return err(format!(
                "value reference {} is used twice for this type",
                v.value_reference
            ));
        }
        if v.description.contains(['\n', '\r', '\t']) {
            return err("the description has a line break or tab".into());
        }

        let legal = match (v.causality, v.variability, v.initial) {
            (Causality::Parameter, Variability::Fixed | Variability::Tunable, i) => {
                matches!(i, None | Some(Initial::Exact))
            }
            (Causality::Input, Variability::Discrete | Variability::Continuous, i) => i.is_none(),
            (Causality::Output, Variability::Discrete | Variability::Continuous, _) => true,
            _ => false,
        };
        if !legal {
            return err(format!(
                "causality {:?} with variability {:?} and initial {:?} is not allowed by FMI 2.0",
                v.causality, v.variability, v.initial
            ));
        }
        if v.value_type == ValueType::Boolean && v.variability == Variability::Continuous {
            return err("a Boolean cannot be continuous (use discrete)".into());
        }

        match v.value_type {
            ValueType::Integer => {
                if !v.unit.is_empty() || v.display_unit.is_some() {
                    return err("an Integer here has no unit".into());
                }
                let integral = |x: f64| !x.is_finite() || x.fract() == 0.0;
                if !(integral(v.start) && integral(v.min) && integral(v.max)) {
                    return err("an Integer's start, min and max must be integers".into());
                }
            }
            ValueType::Boolean => {
                if !v.unit.is_empty() || v.display_unit.is_some() {
                    return err("a Boolean has no unit".into());
                }
                if v.start != 0.0 && v.start != 1.0 {
                    return err(format!("Boolean start {} is neither 0 nor 1", v.start));
                }
            }
            ValueType::Real => {
                if !v.unit.is_empty() {
                    let Some(unit) = info.units.iter().find(|u| u.name == v.unit) else {
                        return err(format!("unit `{}` is not in the unit table", v.unit));
                    };
                    if let Some(display) = v.display_unit {
                        if unit.display.map(|(name, _)| name) != Some(display) {
                            return err(format!(
                                "display unit `{display}` is not defined for unit `{}`",
                                v.unit
                            ));
                        }
                    }
                } else if v.display_unit.is_some() {
                    return err("a display unit without a unit".into());
                }
                if v.min.is_nan() || v.max.is_nan() || v.min > v.max {
                    return err(format!("range {} is empty", v.range_text()));
                }
                if has_start(v) && !v.in_range(v.start) {
                    return err(format!(
                        "start {} is outside its range {}",
                        v.start,
                        v.range_text()
                    ));
                }
            }
        }

        match (v.causality, v.dependencies) {
            (Causality::Output, Dependencies::NotApplicable) => {
                return err("an output needs its dependencies: StateOnly or Inputs(names)".into());
            }
            (Causality::Output, Dependencies::Inputs(inputs)) => {
                let mut seen = HashSet::new();
                for &input in inputs {
                    let found = info
                        .variables
                        .iter()
                        .find(|u| u.name == input && u.causality == Causality::Input);
                    if found.is_none() {
                        return err(format!("depends on `{input}`, which is not an input"));
                    }
                    if !seen.insert(input) {
                        return err(format!("depends on `{input}` twice"));
                    }
                }
            }
            (Causality::Output, Dependencies::StateOnly) => {}
            (_, Dependencies::NotApplicable) => {}
            (_, _) => return err("only outputs have dependencies".into()),
        }
    }
    Ok(())
}

/// Whether the variable carries a `start` attribute: inputs, and variables
/// with `initial="exact"` (parameters, exact outputs). FMI 2.0 forbids it on
/// `initial="calculated"`.
pub(crate) fn has_start(v: &foldingwing::fmi::Variable) -> bool {
    v.causality == Causality::Input
        || matches!(
            effective_initial(v.causality, v.initial),
            Some(Initial::Exact)
        )
}

/// `initial` with FMI 2.0's defaults filled in (parameters: exact, outputs:
/// calculated, inputs: none).
pub(crate) fn effective_initial(causality: Causality, initial: Option<Initial>) -> Option<Initial> {
    match (causality, initial) {
        (Causality::Input, _) => None,
        (_, Some(i)) => Some(i),
        (Causality::Parameter, None) => Some(Initial::Exact),
        (Causality::Output, None) => Some(Initial::Calculated),
    }
}

fn value_type_rank(t: ValueType) -> u8 {
    match t {
        ValueType::Real => 0,
        ValueType::Integer => 1,
        ValueType::Boolean => 2,
    }
}

/// A name of the structured convention without array subscripts:
/// identifiers (letter or `_` first, then letters, digits, `_`) joined by
/// `.`.
fn is_structured_name(name: &str) -> bool {
    name.split('.').all(|part| {
        let mut chars = part.chars();
        matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names_are_identifiers_joined_by_dots() {
        assert!(is_structured_name("root.force_x"));
        assert!(is_structured_name("V"));
        assert!(!is_structured_name("root..force"));
        assert!(!is_structured_name("2nd"));
        assert!(!is_structured_name("a b"));
        assert!(!is_structured_name(""));
    }

    #[test]
    fn the_foldingwing_table_obeys_fmi() {
        check_table(&ModelInfo::foldingwing()).unwrap();
    }

    fn with_variable(
        change: impl FnOnce(&mut foldingwing::fmi::Variable),
    ) -> Result<(), DescriptionError> {
        let mut info = ModelInfo::foldingwing();
        let mut variables = info.variables.to_vec();
        change(&mut variables[0]);
        let variables: &'static [_] = Box::leak(variables.into_boxed_slice());
        info.variables = variables;
        check_table(&info)
    }

    #[test]
    fn a_bad_entry_names_the_variable_and_the_fix() {
        let e = with_variable(|v| v.unit = "furlong").unwrap_err();
        assert_eq!(
            e.to_string(),
            "variable `V`: unit `furlong` is not in the unit table (fix its entry in the variable table)"
        );
        assert!(with_variable(|v| v.name = "rho").is_err());
        assert!(with_variable(|v| v.start = -1.0).is_err());
        assert!(with_variable(|v| v.initial = Some(Initial::Exact)).is_err());
        assert!(with_variable(|v| v.dependencies = Dependencies::StateOnly).is_err());
        assert!(with_variable(|v| v.display_unit = Some("deg")).is_err());
    }

    #[test]
    fn an_output_may_only_depend_on_inputs() {
        let mut info = ModelInfo::foldingwing();
        let mut variables = info.variables.to_vec();
        let out = variables
            .iter_mut()
            .find(|v| v.causality == Causality::Output)
            .unwrap();
        out.dependencies = Dependencies::Inputs(&["thickness"]);
        info.variables = Box::leak(variables.into_boxed_slice());
        let e = check_table(&info).unwrap_err();
        assert!(e.to_string().contains("`thickness`, which is not an input"));
    }
}
