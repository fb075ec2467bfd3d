//! `modelDescription.xml` for FMI 2.0 Co-Simulation (FMI 2.0.4 standard,
//! section 2.2 and 4.3.1), written with quick-xml.

use std::io;

use foldingwing::fmi::{Causality, Dependencies, Initial, ValueType, Variability, Variable};
use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;

use crate::check::{check_table, effective_initial, has_start};
use crate::{DescriptionError, ModelInfo, REGENERATE_COMMAND};

/// The description of `info`, after [`check_table`] accepted its table.
pub fn model_description_xml(info: &ModelInfo) -> Result<String, DescriptionError> {
    check_table(info)?;
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_description(&mut writer, info).expect("writing to memory cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    Ok(text)
}

/// A Real as XML Schema `xs:double`, exactly (the shortest text that reads
/// back to the same f64), in plain notation for ordinary magnitudes.
pub fn format_real(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || (1e-4..1e7).contains(&magnitude) {
        format!("{value}")
    } else if value.is_nan() {
        "NaN".into()
    } else if value.is_infinite() {
        if value > 0.0 { "INF" } else { "-INF" }.into()
    } else {
        format!("{value:e}")
    }
}

fn bool_text(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// Writes an empty element or one with children, with attributes given as
/// owned strings.
fn element<F>(
    writer: &mut Writer<Vec<u8>>,
    name: &str,
    attributes: &[(&str, String)],
    children: Option<F>,
) -> io::Result<()>
where
    F: FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
{
    let start = writer
        .create_element(name)
        .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())));
    match children {
        None => start.write_empty().map(|_| ()),
        Some(f) => start.write_inner_content(f).map(|_| ()),
    }
}

type Children = fn(&mut Writer<Vec<u8>>) -> io::Result<()>;

fn empty(
    writer: &mut Writer<Vec<u8>>,
    name: &str,
    attributes: &[(&str, String)],
) -> io::Result<()> {
    element::<Children>(writer, name, attributes, None)
}

fn comment(writer: &mut Writer<Vec<u8>>, text: &str) -> io::Result<()> {
    writer.write_event(Event::Comment(BytesText::from_escaped(text)))
}

fn write_description(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    comment(
        w,
        &format!(
            " Generated from the variable table by `{REGENERATE_COMMAND}`: do not edit by hand. "
        ),
    )?;
    let mut root = vec![
        ("fmiVersion", "2.0".to_string()),
        ("modelName", info.model_name.to_string()),
        ("guid", info.guid.clone()),
    ];
    if !info.description.is_empty() {
        root.push(("description", info.description.to_string()));
    }
    root.extend([
        ("version", info.version.to_string()),
        ("generationTool", info.generation_tool.clone()),
        ("variableNamingConvention", "structured".to_string()),
        ("numberOfEventIndicators", "0".to_string()),
    ]);
    element(
        w,
        "fmiModelDescription",
        &root,
        Some(|w: &mut Writer<Vec<u8>>| {
            write_co_simulation(w, info)?;
            write_units(w, info)?;
            write_log_categories(w, info)?;
            let e = &info.default_experiment;
            empty(
                w,
                "DefaultExperiment",
                &[
                    ("startTime", format_real(e.start_time)),
                    ("stopTime", format_real(e.stop_time)),
                    ("stepSize", format_real(e.step_size)),
                ],
            )?;
            write_variables(w, info)?;
            write_structure(w, info)
        }),
    )
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let mut attributes = vec![("modelIdentifier", info.model_identifier.to_string())];
    attributes.extend(
        info.co_simulation_attributes
            .iter()
            .map(|&(name, value)| (name, value.to_string())),
    );
    empty(w, "CoSimulation", &attributes)
}

fn write_units(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    element(
        w,
        "UnitDefinitions",
        &[],
        Some(|w: &mut Writer<Vec<u8>>| {
            for unit in info.units {
                element(
                    w,
                    "Unit",
                    &[("name", unit.name.to_string())],
                    Some(|w: &mut Writer<Vec<u8>>| {
                        let exponents: Vec<(&str, String)> = [
                            ("kg", unit.kg),
                            ("m", unit.m),
                            ("s", unit.s),
                            ("rad", unit.rad),
                        ]
                        .into_iter()
                        .filter(|&(_, e)| e != 0)
                        .map(|(name, e)| (name, e.to_string()))
                        .collect();
                        empty(w, "BaseUnit", &exponents)?;
                        if let Some((name, factor)) = unit.display {
                            empty(
                                w,
                                "DisplayUnit",
                                &[("name", name.to_string()), ("factor", format_real(factor))],
                            )?;
                        }
                        Ok(())
                    }),
                )?;
            }
            Ok(())
        }),
    )
}

fn write_log_categories(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    element(
        w,
        "LogCategories",
        &[],
        Some(|w: &mut Writer<Vec<u8>>| {
            for category in info.log_categories {
                empty(
                    w,
                    "Category",
                    &[
                        ("name", category.name().to_string()),
                        ("description", category.description().to_string()),
                    ],
                )?;
            }
            Ok(())
        }),
    )
}

fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability_text(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_text(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

fn write_variables(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    element(
        w,
        "ModelVariables",
        &[],
        Some(|w: &mut Writer<Vec<u8>>| {
            for (i, v) in info.variables.iter().enumerate() {
                comment(w, &format!(" index {} ", i + 1))?;
                write_variable(w, v)?;
            }
            Ok(())
        }),
    )
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let mut attributes = vec![
        ("name", v.name.to_string()),
        ("valueReference", v.value_reference.to_string()),
    ];
    if !v.description.is_empty() {
        attributes.push(("description", v.description.to_string()));
    }
    attributes.push(("causality", causality_text(v.causality).to_string()));
    attributes.push(("variability", variability_text(v.variability).to_string()));
    if let Some(initial) = v.initial {
        if v.causality != Causality::Input {
            attributes.push(("initial", initial_text(initial).to_string()));
        }
    }
    let start = has_start(v);
    element(
        w,
        "ScalarVariable",
        &attributes,
        Some(|w: &mut Writer<Vec<u8>>| match v.value_type {
            ValueType::Real => {
                let mut typed = Vec::new();
                if !v.unit.is_empty() {
                    typed.push(("unit", v.unit.to_string()));
                }
                if let Some(display) = v.display_unit {
                    typed.push(("displayUnit", display.to_string()));
                }
                if v.min.is_finite() {
                    typed.push(("min", format_real(v.min)));
                }
                if v.max.is_finite() {
                    typed.push(("max", format_real(v.max)));
                }
                if start {
                    typed.push(("start", format_real(v.start)));
                }
                empty(w, "Real", &typed)
            }
            ValueType::Boolean => {
                let typed: Vec<(&str, String)> = if start {
                    vec![("start", bool_text(v.start != 0.0).to_string())]
                } else {
                    Vec::new()
                };
                empty(w, "Boolean", &typed)
            }
            ValueType::Integer => {
                let mut typed = Vec::new();
                if v.min.is_finite() {
                    typed.push(("min", format!("{}", v.min as i64)));
                }
                if v.max.is_finite() {
                    typed.push(("max", format!("{}", v.max as i64)));
                }
                if start {
                    typed.push(("start", format!("{}", v.start as i64)));
                }
                empty(w, "Integer", &typed)
            }
        }),
    )
}

/// `ModelStructure`: Outputs with the table's direct dependencies, and the
/// InitialUnknowns (outputs with `initial="calculated"`). In Initialization
/// Mode an output may depend on every parameter (geometry, masses, stiffness
/// all enter the initial loads and positions) and on the inputs it depends
/// on directly.
fn write_structure(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let index_of = |name: &str| {
        info.variables
            .iter()
            .position(|v| v.name == name)
            .expect("check_table: dependencies name variables")
            + 1
    };
    let parameters: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(i, _)| i + 1)
        .collect();
    let outputs: Vec<(usize, &Variable)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    let direct_inputs = |v: &Variable| -> Vec<usize> {
        let mut inputs: Vec<usize> = match v.dependencies {
            Dependencies::Inputs(names) => names.iter().map(|n| index_of(n)).collect(),
            _ => Vec::new(),
        };
        inputs.sort_unstable();
        inputs
    };
    // `dependenciesKind` is spelled out for the outputs; for the initial
    // unknowns its absence means the same ("dependent") in fewer bytes.
    let unknown = |w: &mut Writer<Vec<u8>>, index: usize, dependencies: &[usize], kinds: bool| {
        let mut attributes = vec![("index", index.to_string())];
        let list: Vec<String> = dependencies.iter().map(usize::to_string).collect();
        attributes.push(("dependencies", list.join(" ")));
        if kinds && !dependencies.is_empty() {
            let kinds = vec!["dependent"; dependencies.len()];
            attributes.push(("dependenciesKind", kinds.join(" ")));
        }
        empty(w, "Unknown", &attributes)
    };

    element(
        w,
        "ModelStructure",
        &[],
        Some(|w: &mut Writer<Vec<u8>>| {
            element(
                w,
                "Outputs",
                &[],
                Some(|w: &mut Writer<Vec<u8>>| {
                    for &(index, v) in &outputs {
                        unknown(w, index, &direct_inputs(v), true)?;
                    }
                    Ok(())
                }),
            )?;
            element(
                w,
                "InitialUnknowns",
                &[],
                Some(|w: &mut Writer<Vec<u8>>| {
                    for &(index, v) in &outputs {
                        if effective_initial(v.causality, v.initial) != Some(Initial::Calculated) {
                            continue;
                        }
                        let mut knowns = parameters.clone();
                        knowns.extend(direct_inputs(v));
                        knowns.sort_unstable();
                        unknown(w, index, &knowns, false)?;
                    }
                    Ok(())
                }),
            )
        }),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_read_back_exactly() {
        for v in [
            0.0,
            1.224,
            340.29,
            1e9,
            1e-5,
            -1e5,
            3.490_658_503_988_659,
            std::f64::consts::PI,
            180.0 / std::f64::consts::PI,
            0.0042,
            4.0,
        ] {
            let text = format_real(v);
            assert_eq!(text.parse::<f64>().unwrap(), v, "{text}");
        }
        assert_eq!(format_real(1e9), "1e9");
        assert_eq!(format_real(0.003), "0.003");
        assert_eq!(format_real(4.0), "4");
    }
}
