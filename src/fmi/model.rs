//! The small interface between the generic FMI 2.0 Co-Simulation layer and a
//! model, in the spirit of the Reference-FMUs' `model.h`: the layer checks
//! the instance, the call sequence and the table-level validity of every
//! value (type, causality, variability, range); the model sees only plain
//! Rust values and answers with `Result`s.

use std::fmt;
use std::path::PathBuf;

use super::variable::{Unit, Variable};

/// Log categories declared in modelDescription.xml (FMI 2.0 section 2.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogCategory {
    /// Events: impulses, latch release, lock impacts, phase changes.
    Events,
    /// Warnings (status fmi2Warning and physical warnings such as the outer
    /// wing entering the body).
    Warning,
    /// Errors (status fmi2Error): bad input, illegal call sequence.
    Error,
    /// Verbose progress (database builds and the like).
    All,
}

impl LogCategory {
    pub const ALL: [LogCategory; 4] = [
        LogCategory::Events,
        LogCategory::Warning,
        LogCategory::Error,
        LogCategory::All,
    ];

    /// The category's name in modelDescription.xml and in the logger callback.
    pub fn name(self) -> &'static str {
        match self {
            LogCategory::Events => "logEvents",
            LogCategory::Warning => "logStatusWarning",
            LogCategory::Error => "logStatusError",
            LogCategory::All => "logAll",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            LogCategory::Events => "events: impulses, latch release, lock impacts",
            LogCategory::Warning => "warnings, including physical ones",
            LogCategory::Error => "errors: bad input, illegal call sequence",
            LogCategory::All => "everything, including progress messages",
        }
    }
}

/// Where a model's messages go. The FMI layer forwards them to the master's
/// logger callback (always with a "%s" format).
pub trait Logger {
    fn log(&mut self, category: LogCategory, message: &str);
}

/// A logger that drops everything (for the physics core used outside an FMU).
pub struct NullLogger;

impl Logger for NullLogger {
    fn log(&mut self, _category: LogCategory, _message: &str) {}
}

/// A logger that keeps every message (tests, CLI).
#[derive(Default, Debug)]
pub struct VecLogger {
    pub messages: Vec<(LogCategory, String)>,
}

impl Logger for VecLogger {
    fn log(&mut self, category: LogCategory, message: &str) {
        self.messages.push((category, message.to_string()));
    }
}

/// An error a model reports: what was wrong and what to do. The FMI layer
/// turns it into fmi2Error plus a log message.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub message: String,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            message: message.into(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// The phase of the instance, as the model needs to know it when a value is
/// set (parameters may be fixed after initialization).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate, before fmi2EnterInitializationMode.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    Initialization,
    /// After fmi2ExitInitializationMode (stepping).
    Stepping,
}

/// What a model is given at instantiation.
#[derive(Clone, Debug, Default)]
pub struct InstantiateContext {
    pub instance_name: String,
    /// The FMU's `resources` folder as a local path, when the master gave one.
    pub resource_dir: Option<PathBuf>,
}

/// The result of a step that did not fail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepOutcome {
    /// The step reached t + h.
    Completed,
    /// The step could only reach `last_successful_time` (fmi2Discard); the
    /// state is that at `last_successful_time`.
    Discarded { last_successful_time: f64 },
}

/// A model that the generic FMI 2.0 CS layer can drive.
///
/// Value references passed to the getters and setters have already been
/// checked against `variables()` for type, causality, variability and range;
/// `validate_*` may refuse a value for model-specific reasons (a decreasing
/// cumulative impulse, say) and must not change anything, so that the layer
/// can check every value of a call before it applies any.
pub trait Fmi2Model: Sized + Send + 'static {
    /// `modelIdentifier`: the name of the shared library and of the symbols'
    /// prefix.
    const MODEL_IDENTIFIER: &'static str;

    /// The variable table (one source of truth).
    fn variables() -> &'static [Variable];

    /// The unit table referenced by `Variable::unit`.
    fn units() -> &'static [Unit];

    /// The GUID that modelDescription.xml carries.
    fn guid() -> String {
        super::variable::table_guid(Self::MODEL_IDENTIFIER, Self::variables())
    }

    /// A new instance with every variable at its start value.
    fn instantiate(context: &InstantiateContext) -> Result<Self, ModelError>;

    /// Start and stop time from fmi2SetupExperiment.
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) {
        let _ = (start_time, stop_time);
    }

    fn get_real(&mut self, vr: u32) -> f64;
    fn get_boolean(&mut self, vr: u32) -> bool;

    /// Model-specific checks of a value about to be set; must not mutate.
    fn validate_real(&self, vr: u32, value: f64, phase: Phase) -> Result<(), ModelError> {
        let _ = (vr, value, phase);
        Ok(())
    }
    fn validate_boolean(&self, vr: u32, value: bool, phase: Phase) -> Result<(), ModelError> {
        let _ = (vr, value, phase);
        Ok(())
    }

    fn set_real(&mut self, vr: u32, value: f64);
    fn set_boolean(&mut self, vr: u32, value: bool);

    /// Integer variables (none by default).
    fn get_integer(&mut self, vr: u32) -> i32 {
        let _ = vr;
        0
    }
    fn validate_integer(&self, vr: u32, value: i32, phase: Phase) -> Result<(), ModelError> {
        let _ = (vr, value, phase);
        Ok(())
    }
    fn set_integer(&mut self, vr: u32, value: i32) {
        let _ = (vr, value);
    }

    /// Called by fmi2ExitInitializationMode: parameters are final, build what
    /// depends on them.
    fn exit_initialization(&mut self, logger: &mut dyn Logger) -> Result<(), ModelError>;

    /// Advance from `current_time` (the model's own time) by `step_size` > 0.
    /// On `Err` the model state must be the one it had before the call.
    fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        logger: &mut dyn Logger,
    ) -> Result<StepOutcome, ModelError>;

    /// The model's current time.
    fn time(&self) -> f64;

    /// The complete state (everything a later `deserialize` needs to
    /// continue bit-exactly), as flat, versioned bytes.
    fn serialize(&self) -> Vec<u8>;

    /// Restore a state written by `serialize`, possibly by another process.
    /// A truncated or foreign buffer is an error and changes nothing.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}
