//! What the master needs from a modelDescription.xml: the model identifier,
//! the GUID and the scalar variables (name, value reference, type,
//! causality, variability, start, range).

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use super::Error;

/// The FMI type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub variable_type: VariableType,
    /// `parameter`, `calculatedParameter`, `input`, `output`, `local`,
    /// `independent` (FMI 2.0's default `local` when absent).
    pub causality: String,
    /// `constant`, `fixed`, `tunable`, `discrete`, `continuous` (default
    /// `continuous`).
    pub variability: String,
    /// Start value; Booleans as 0 or 1.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
}

/// The parts of a modelDescription.xml that a master uses.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// `modelIdentifier` of `<CoSimulation>`: the binary's file name.
    pub model_identifier: String,
    pub guid: String,
    pub variables: Vec<ScalarVariable>,
}

impl Description {
    /// The FoldingWing table compiled into this crate, for a bare shared
    /// library of this crate (which has no modelDescription.xml beside it).
    pub fn built_in() -> Description {
        use crate::fmi::{Causality, Fmi2Model, ValueType, Variability};
        use crate::fmu_model::FoldingWing;
        let finite = |x: f64| x.is_finite().then_some(x);
        let variables = FoldingWing::variables()
            .iter()
            .map(|v| ScalarVariable {
                name: v.name.to_string(),
                value_reference: v.value_reference,
                variable_type: match v.value_type {
                    ValueType::Real => VariableType::Real,
                    ValueType::Boolean => VariableType::Boolean,
                    ValueType::Integer => VariableType::Integer,
                },
                causality: match v.causality {
                    Causality::Parameter => "parameter",
                    Causality::Input => "input",
                    Causality::Output => "output",
                }
                .to_string(),
                variability: match v.variability {
                    Variability::Fixed => "fixed",
                    Variability::Tunable => "tunable",
                    Variability::Discrete => "discrete",
                    Variability::Continuous => "continuous",
                }
                .to_string(),
                start: Some(v.start),
                min: finite(v.min),
                max: finite(v.max),
                unit: (!v.unit.is_empty()).then(|| v.unit.to_string()),
            })
            .collect();
        Description {
            model_identifier: FoldingWing::MODEL_IDENTIFIER.to_string(),
            guid: FoldingWing::guid(),
            variables,
        }
    }

    /// Reads the text of a modelDescription.xml.
    pub fn parse(xml: &str) -> Result<Description, Error> {
        let bad = |why: String| Error::Load(format!("modelDescription.xml: {why}"));
        let mut reader = Reader::from_str(xml);
        let mut guid = None;
        let mut model_identifier = None;
        let mut variables = Vec::new();
        // The <ScalarVariable> being read, waiting for its type element.
        let mut open: Option<ScalarVariable> = None;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| bad(format!("not well-formed XML: {e}")))?;
            let (element, is_empty) = match &event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    if e.name().as_ref() == "ScalarVariable" {
                        let v = open
                            .take()
                            .ok_or_else(|| bad("stray </ScalarVariable>".into()))?;
                        variables.push(v);
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            match element.name().as_ref() {
                "fmiModelDescription" => {
                    guid = attribute(element, "guid")?;
                }
                "CoSimulation" => {
                    model_identifier = attribute(element, "modelIdentifier")?;
                }
                "ScalarVariable" => {
                    let name = attribute(element, "name")?
                        .ok_or_else(|| bad("a ScalarVariable without a name".into()))?;
                    let value_reference = attribute(element, "valueReference")?
                        .and_then(|s| s.trim().parse().ok())
                        .ok_or_else(|| bad(format!("{name}: no valid valueReference")))?;
                    let v = ScalarVariable {
                        value_reference,
                        variable_type: VariableType::Real,
                        causality: attribute(element, "causality")?.unwrap_or("local".into()),
                        variability: attribute(element, "variability")?
                            .unwrap_or("continuous".into()),
                        start: None,
                        min: None,
                        max: None,
                        unit: None,
                        name,
                    };
                    if is_empty {
                        return Err(bad(format!("{}: no type element", v.name)));
                    }
                    open = Some(v);
                }
                kind @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                    let Some(v) = open.as_mut() else { continue };
                    v.variable_type = match kind {
                        "Real" => VariableType::Real,
                        "Integer" => VariableType::Integer,
                        "Boolean" => VariableType::Boolean,
                        "String" => VariableType::String,
                        _ => VariableType::Enumeration,
                    };
                    let number = |s: Option<String>| -> Option<f64> {
                        let s = s?;
                        match s.trim() {
                            "true" => Some(1.0),
                            "false" => Some(0.0),
                            t => t.parse().ok(),
                        }
                    };
                    v.start = number(attribute(element, "start")?);
                    v.min = number(attribute(element, "min")?);
                    v.max = number(attribute(element, "max")?);
                    v.unit = attribute(element, "unit")?;
                }
                _ => {}
            }
        }
        Ok(Description {
            model_identifier: model_identifier.ok_or_else(|| {
                bad("no <CoSimulation modelIdentifier=...>: not a Co-Simulation FMU".into())
            })?,
            guid: guid.ok_or_else(|| bad("no guid".into()))?,
            variables,
        })
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// The unescaped value of attribute `name`, if present.
fn attribute(element: &BytesStart, name: &str) -> Result<Option<String>, Error> {
    for a in element.attributes() {
        let a = a.map_err(|e| Error::Load(format!("modelDescription.xml: bad attribute: {e}")))?;
        if a.key.as_ref() == name {
            let value = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|e| Error::Load(format!("modelDescription.xml: attribute {name}: {e}")))?;
            return Ok(Some(value.into_owned()));
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_identifier_guid_and_variables() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}">
  <CoSimulation modelIdentifier="Lib" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="V" valueReference="0" causality="input" variability="continuous">
      <Real start="0" min="0" max="3000" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="aero.enabled" valueReference="117" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="a&amp;b" valueReference="7">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let d = Description::parse(xml).unwrap();
        assert_eq!(d.model_identifier, "Lib");
        assert_eq!(d.guid, "{abc}");
        assert_eq!(d.variables.len(), 3);
        let v = d.variable("V").unwrap();
        assert_eq!(
            (v.value_reference, v.variable_type, v.max),
            (0, VariableType::Real, Some(3000.0))
        );
        assert_eq!(v.unit.as_deref(), Some("m/s"));
        let b = d.variable("aero.enabled").unwrap();
        assert_eq!(
            (b.variable_type, b.start),
            (VariableType::Boolean, Some(1.0))
        );
        let local = d.variable("a&b").unwrap();
        assert_eq!(
            (local.causality.as_str(), local.variability.as_str()),
            ("local", "continuous")
        );
    }

    #[test]
    fn a_model_exchange_only_description_is_refused() {
        let xml = r#"<fmiModelDescription guid="{x}"><ModelExchange modelIdentifier="M"/></fmiModelDescription>"#;
        assert!(Description::parse(xml)
            .unwrap_err()
            .to_string()
            .contains("Co-Simulation"));
    }

    #[test]
    fn the_built_in_table_is_foldingwings() {
        let d = Description::built_in();
        assert_eq!(d.model_identifier, "FoldingWing");
        assert!(d.variable("theta1").is_some());
        assert_eq!(d.variable("V").unwrap().max, Some(3000.0));
    }
}
