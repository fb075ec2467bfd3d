//! The description of an FMU's variables: one table per model that gives
//! value references, types, units, start values and descriptions to the FMI
//! layer, to modelDescription.xml and to the generated documentation.
//!
//! Plain data, no FMI C types.

/// The type of a variable as FMI 2.0 knows it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Boolean,
    /// Values and range integral (stored in the f64 fields).
    Integer,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization only.
    Fixed,
    /// May be changed between steps (parameters marked tunable).
    Tunable,
    /// Changes only at communication points (held by the master).
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// What an output depends on directly (ModelStructure/Outputs): the inputs
/// whose current value changes it without a step in between.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Not an output.
    NotApplicable,
    /// Depends on the state only (`dependencies=""`): no direct feedthrough.
    StateOnly,
    /// Depends on the state and on these inputs (by name).
    Inputs(&'static [&'static str]),
}

/// A unit with its SI base-unit exponents (FMI 2.0 `BaseUnit`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    /// A display unit offered for this unit: (name, factor) with
    /// value_in_display_unit = factor * value. `deg` for angles.
    pub display: Option<(&'static str, f64)>,
}

impl Unit {
    /// A unit with its SI base-unit exponents and an optional display unit.
    pub const fn new(
        name: &'static str,
        kg: i32,
        m: i32,
        s: i32,
        rad: i32,
        display: Option<(&'static str, f64)>,
    ) -> Unit {
        Unit {
            name,
            kg,
            m,
            s,
            rad,
            display,
        }
    }
}

/// One variable of the interface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Structured name (`root.force_x`), a contract with outside tools.
    pub name: &'static str,
    pub value_reference: u32,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Start value (Booleans as 0 or 1). Outputs that are calculated carry
    /// the value they have after instantiation, for the documentation.
    pub start: f64,
    /// Unit name from the model's unit table, "" for none.
    pub unit: &'static str,
    /// Display unit, e.g. `deg` for angles.
    pub display_unit: Option<&'static str>,
    /// Legal range, inclusive. `f64::NEG_INFINITY` / `f64::INFINITY` where open.
    pub min: f64,
    pub max: f64,
    pub description: &'static str,
    pub dependencies: Dependencies,
}

impl Variable {
    /// A Real variable with the usual attributes for its causality:
    /// parameters `initial="exact"`, outputs `initial="calculated"` with no
    /// direct feedthrough (change `dependencies` where an output has some),
    /// and `deg` (`deg/s`) as display unit of angles (rates).
    #[allow(clippy::too_many_arguments)]
    pub const fn real(
        name: &'static str,
        value_reference: u32,
        causality: Causality,
        variability: Variability,
        start: f64,
        unit: &'static str,
        min: f64,
        max: f64,
        description: &'static str,
    ) -> Variable {
        let (initial, dependencies) = match causality {
            Causality::Output => (Some(Initial::Calculated), Dependencies::StateOnly),
            Causality::Parameter => (Some(Initial::Exact), Dependencies::NotApplicable),
            Causality::Input => (None, Dependencies::NotApplicable),
        };
        let display_unit = match unit.as_bytes() {
            b"rad" => Some("deg"),
            b"rad/s" => Some("deg/s"),
            _ => None,
        };
        Variable {
            name,
            value_reference,
            value_type: ValueType::Real,
            causality,
            variability,
            initial,
            start,
            unit,
            display_unit,
            min,
            max,
            description,
            dependencies,
        }
    }

    /// Whether `value` lies in the documented range of this variable.
    pub fn in_range(&self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }

    /// The range as a human-readable string, for error messages.
    pub fn range_text(&self) -> String {
        let fmt = |v: f64| {
            if v == f64::INFINITY {
                "inf".to_string()
            } else if v == f64::NEG_INFINITY {
                "-inf".to_string()
            } else {
                format!("{v}")
            }
        };
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("[{}, {}]{unit}", fmt(self.min), fmt(self.max))
    }
}

/// A stable identifier of a variable table: FNV-1a over every attribute that
/// a master relies on, formatted like a GUID. The FMU checks the GUID it is
/// instantiated with against this, and modelDescription.xml carries it, so a
/// table change can never pair an old description with a new binary.
pub fn table_guid(model_identifier: &str, variables: &[Variable]) -> String {
    let mut h1: u64 = 0xcbf2_9ce4_8422_2325;
    let mut h2: u64 = 0x8422_2325_cbf2_9ce4;
    let mut feed = |bytes: &[u8]| {
        for &b in bytes {
            h1 ^= u64::from(b);
            h1 = h1.wrapping_mul(0x0000_0100_0000_01b3);
            h2 ^= u64::from(b.rotate_left(3));
            h2 = h2.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    feed(model_identifier.as_bytes());
    for v in variables {
        let line = format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{:e}|{}|{:?}|{:e}|{:e}|{:?}\n",
            v.name,
            v.value_reference,
            v.value_type,
            v.causality,
            v.variability,
            v.initial,
            v.start,
            v.unit,
            v.display_unit,
            v.min,
            v.max,
            v.dependencies
        );
        feed(line.as_bytes());
    }
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (h1 >> 32) as u32,
        (h1 >> 16) as u16,
        h1 as u16,
        (h2 >> 48) as u16,
        h2 & 0xffff_ffff_ffff
    )
}
