//! A small FMI 2.0 Co-Simulation master over the C API: load an FMU's
//! binary, instantiate it with a logger that keeps every message, set and
//! get values by name or value reference, step, save and restore states.
//!
//! ```no_run
//! use foldingwing::master::Fmu;
//!
//! let fmu = Fmu::load("build/FoldingWing.fmu")?; // or an unzipped FMU, or the .so
//! let wing = fmu.instantiate("wing")?;
//! wing.set("V", 250.0)?;
//! wing.initialize(0.0, None)?;
//! let h = 1e-3;
//! for i in 0..300 {
//!     wing.do_step(i as f64 * h, h)?;
//! }
//! println!("theta1 = {} rad at t = {} s", wing.get("theta1")?, wing.time()?);
//! for entry in wing.log() {
//!     println!("[{}] {}", entry.category, entry.message);
//! }
//! # Ok::<(), foldingwing::master::Error>(())
//! ```
//!
//! - [`Fmu`]: a loaded binary and its description. [`Fmu::load`] takes a
//!   `.fmu` (unzipped into a temporary folder, removed on drop), an unzipped
//!   FMU folder, or a bare shared library of this crate (whose description is
//!   then the compiled-in FoldingWing table). [`Fmu::linked`] uses the
//!   `fmi2*` functions linked into this binary, without loading anything.
//! - [`Instance`]: one instance, freed on drop. Every call returns
//!   `Ok(Status::Ok | Status::Warning)` or an [`Error::Call`] that carries
//!   the status and the message the FMU logged with it. An `Instance` may move
//!   to another thread but is used from one at a time (it is not `Sync`), as
//!   the standard requires.
//! - [`Api`]: the raw function table, for calls the safe API cannot express.
//!
//! The logger callback of FMI 2.0 is variadic, and stable Rust cannot define
//! a variadic function. The master's logger takes the format and one pointer
//! argument as fixed parameters; on the x86_64 and AArch64 Linux ABIs a
//! variadic pointer argument is passed exactly like a fixed one. It expands
//! the format `"%s"` only (the one FoldingWing uses); any other format is
//! kept as it is, with [`LogEntry::expanded`] false, and its arguments are
//! never read. Hence this module exists on those targets only.

mod api;
mod description;

use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_void};
use std::path::{Path, PathBuf};
use std::ptr;

use crate::fmi::bindings::*;

pub use api::Api;
pub use description::{Description, ScalarVariable, VariableType};

/// The status of an FMI 2.0 call.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

impl Status {
    /// The status behind a raw `fmi2Status` (a value outside the standard's
    /// is taken as `Fatal`).
    pub fn from_raw(status: fmi2Status) -> Status {
        match status.0 {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }

    pub fn to_raw(self) -> fmi2Status {
        fmi2Status(match self {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
            Status::Pending => 5,
        })
    }

    /// The status of a call's result: its own when it ran, `Error` when the
    /// master refused it before calling.
    pub fn of<T>(result: &Result<T, Error>) -> Status {
        match result {
            Ok(_) => Status::Ok,
            Err(e) => e.status().unwrap_or(Status::Error),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What went wrong.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The FMU could not be loaded: file, archive, description or symbols.
    Load(String),
    /// A call returned fmi2Discard, fmi2Error, fmi2Fatal or fmi2Pending.
    Call {
        function: &'static str,
        status: Status,
        /// The last error (or warning) the FMU logged during the call.
        message: Option<String>,
    },
    /// The master refused before calling: an unknown name, a type this call
    /// does not handle, arrays of different lengths.
    Usage(String),
}

impl Error {
    /// The status of a failed call (`None` for load and usage errors).
    pub fn status(&self) -> Option<Status> {
        match self {
            Error::Call { status, .. } => Some(*status),
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Load(why) => write!(f, "cannot load the FMU: {why}"),
            Error::Call {
                function,
                status,
                message,
            } => {
                write!(f, "{function} returned {status}")?;
                match message {
                    Some(m) => write!(f, ": {m}"),
                    None => write!(f, " (the FMU logged no message)"),
                }
            }
            Error::Usage(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for Error {}

// ---- loading ---------------------------------------------------------------

/// A folder removed on drop.
#[derive(Debug)]
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Result<TempDir, Error> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let n = COUNT.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("foldingwing-fmu-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir)
            .map_err(|e| Error::Load(format!("cannot create {}: {e}", dir.display())))?;
        Ok(TempDir(dir))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The platform folder of FMI 2.0 for this build.
const PLATFORM: &str = if cfg!(target_arch = "x86_64") {
    "linux64"
} else {
    "linux32"
};

/// `file://` URI of an absolute path, percent-encoding all but the
/// unreserved characters and `/`.
fn file_uri(path: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// A loaded FMU binary and its description.
pub struct Fmu {
    api: Api,
    description: Description,
    library_path: Option<PathBuf>,
    resource_uri: Option<String>,
    // Dropped in this order: the library before the folder it came from.
    _library: Option<libloading::Library>,
    _unpacked: Option<TempDir>,
}

impl fmt::Debug for Fmu {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Fmu")
            .field("model_identifier", &self.description.model_identifier)
            .field("guid", &self.description.guid)
            .field("library_path", &self.library_path)
            .finish()
    }
}

impl Fmu {
    /// Loads an FMU: a `.fmu` archive, an unzipped FMU folder, or a bare
    /// shared library built from this crate (`libfoldingwing.so`, described
    /// by the compiled-in table; a different binary is then refused at
    /// instantiation, its GUID differing).
    pub fn load(path: impl AsRef<Path>) -> Result<Fmu, Error> {
        let path = path.as_ref();
        let io = |e: std::io::Error| Error::Load(format!("{}: {e}", path.display()));
        if path.is_dir() {
            return Fmu::load_folder(path, None);
        }
        let is_archive = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("fmu"));
        if is_archive {
            let file = std::fs::File::open(path).map_err(io)?;
            let mut archive = zip::ZipArchive::new(file)
                .map_err(|e| Error::Load(format!("{}: not a zip archive: {e}", path.display())))?;
            let dir = TempDir::new()?;
            archive
                .extract(&dir.0)
                .map_err(|e| Error::Load(format!("{}: cannot unzip: {e}", path.display())))?;
            let folder = dir.0.clone();
            return Fmu::load_folder(&folder, Some(dir));
        }
        if !path.is_file() {
            return Err(Error::Load(format!("{}: no such file", path.display())));
        }
        Fmu::load_library(path, Description::built_in(), None, None)
    }

    fn load_folder(folder: &Path, unpacked: Option<TempDir>) -> Result<Fmu, Error> {
        let xml_path = folder.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| Error::Load(format!("{}: {e}", xml_path.display())))?;
        let description = Description::parse(&xml)?;
        let library = folder
            .join("binaries")
            .join(PLATFORM)
            .join(format!("{}.so", description.model_identifier));
        let resources = folder.join("resources");
        let resource_uri = resources
            .is_dir()
            .then(|| std::fs::canonicalize(&resources).ok())
            .flatten()
            .map(|p| file_uri(&p));
        Fmu::load_library(&library, description, resource_uri, unpacked)
    }

    fn load_library(
        path: &Path,
        description: Description,
        resource_uri: Option<String>,
        unpacked: Option<TempDir>,
    ) -> Result<Fmu, Error> {
        // SAFETY: loading runs the library's initializers; an FMU binary is
        // trusted code by the nature of co-simulation.
        let library = unsafe { libloading::Library::new(path) }
            .map_err(|e| Error::Load(format!("{}: {e}", path.display())))?;
        // SAFETY: the fmi2* symbols of an FMI 2.0 binary have the header's types.
        let api = unsafe { Api::from_library(&library) }?;
        Ok(Fmu {
            api,
            description,
            library_path: Some(path.to_path_buf()),
            resource_uri,
            _library: Some(library),
            _unpacked: unpacked,
        })
    }

    /// The FoldingWing FMU linked into this binary (feature `fmi-export`),
    /// driven through the same C functions a loaded one exports.
    #[cfg(feature = "fmi-export")]
    pub fn linked() -> Fmu {
        Fmu {
            api: Api::linked(),
            description: Description::built_in(),
            library_path: None,
            resource_uri: None,
            _library: None,
            _unpacked: None,
        }
    }

    pub fn description(&self) -> &Description {
        &self.description
    }

    pub fn guid(&self) -> &str {
        &self.description.guid
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, Error> {
        self.description.variable(name).ok_or_else(|| {
            Error::Usage(format!(
                "{name:?} is not a variable of {} (see its modelDescription.xml)",
                self.description.model_identifier
            ))
        })
    }

    /// The value reference of the variable called `name`.
    pub fn value_reference(&self, name: &str) -> Result<u32, Error> {
        self.variable(name).map(|v| v.value_reference)
    }

    /// The shared library loaded (`None` for [`Fmu::linked`]).
    pub fn library_path(&self) -> Option<&Path> {
        self.library_path.as_deref()
    }

    /// The raw function table.
    pub fn api(&self) -> &Api {
        &self.api
    }

    /// `fmi2GetVersion`.
    pub fn version(&self) -> String {
        // SAFETY: returns a static NUL-terminated string.
        unsafe { text((self.api.get_version)()) }
    }

    /// `fmi2GetTypesPlatform`.
    pub fn types_platform(&self) -> String {
        // SAFETY: returns a static NUL-terminated string.
        unsafe { text((self.api.get_types_platform)()) }
    }

    /// A new instance with the logger on (every category) and the FMU's
    /// resources folder, if it has one.
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>, Error> {
        self.instantiate_with(name, &Options::default())
    }

    /// A new instance as `options` say.
    pub fn instantiate_with(&self, name: &str, options: &Options) -> Result<Instance<'_>, Error> {
        let sink = Box::new(Sink::default());
        let functions = fmi2CallbackFunctions {
            logger: if options.logger {
                logger_callback()
            } else {
                None
            },
            componentEnvironment: &*sink as *const Sink as *mut c_void,
            ..Default::default()
        };
        let cstring = |s: &str, what: &str| {
            CString::new(s).map_err(|_| Error::Usage(format!("{what} {s:?} contains a NUL byte")))
        };
        let c_name = cstring(name, "the instance name")?;
        let guid = cstring(
            options.guid.as_deref().unwrap_or(&self.description.guid),
            "the GUID",
        )?;
        let resources = match options
            .resource_uri
            .as_deref()
            .or(self.resource_uri.as_deref())
        {
            Some(uri) => Some(cstring(uri, "the resource URI")?),
            None => None,
        };
        // SAFETY: every pointer is valid for the call; the FMU copies the
        // callback struct, and `sink` outlives the instance (both are owned
        // by the Instance, which frees the FMU instance first).
        let component = unsafe {
            (self.api.instantiate)(
                c_name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &functions,
                0,
                fmi2Boolean::from(options.logging_on),
            )
        };
        if component.is_null() {
            return Err(Error::Call {
                function: "fmi2Instantiate",
                status: Status::Error,
                message: sink.last_message(0),
            });
        }
        Ok(Instance {
            fmu: self,
            component,
            sink,
        })
    }
}

/// How [`Fmu::instantiate_with`] instantiates.
#[derive(Clone, Debug)]
pub struct Options {
    /// `loggingOn` of fmi2Instantiate (errors are logged regardless).
    pub logging_on: bool,
    /// Pass the collecting logger (`false`: a NULL logger callback).
    pub logger: bool,
    /// The GUID to pass instead of the description's.
    pub guid: Option<String>,
    /// `fmuResourceLocation` instead of the FMU's resources folder.
    pub resource_uri: Option<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            logging_on: true,
            logger: true,
            guid: None,
            resource_uri: None,
        }
    }
}

/// A NUL-terminated C string as text.
///
/// # Safety
/// `p` is NULL or NUL-terminated.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: by the contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

// ---- the logger ------------------------------------------------------------

/// One message of the FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct LogEntry {
    pub status: Status,
    pub category: String,
    pub message: String,
    /// Whether the format was `"%s"` and the message is its argument; if
    /// not, `message` is the format, unexpanded.
    pub expanded: bool,
}

/// Where the logger callback puts the messages of one instance.
#[derive(Default)]
struct Sink {
    entries: RefCell<Vec<LogEntry>>,
}

impl Sink {
    /// The last error, or else the last warning, logged from index `from`.
    fn last_message(&self, from: usize) -> Option<String> {
        let entries = self.entries.borrow();
        let tail = entries.get(from..).unwrap_or(&[]);
        let pick = |s: Status| tail.iter().rev().find(|e| e.status == s);
        pick(Status::Error)
            .or_else(|| pick(Status::Fatal))
            .or_else(|| pick(Status::Warning))
            .map(|e| e.message.clone())
    }
}

/// The logger with the variadic part as one fixed pointer (see the module
/// documentation).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    argument: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: `env` is the Sink this master passed, alive while the
        // instance is.
        let sink = unsafe { &*(env as *const Sink) };
        // SAFETY: NUL-terminated strings or NULL, as the standard requires.
        let (category, format) = unsafe { (text(category), text(format)) };
        let expanded = format == "%s";
        let message = if expanded {
            // SAFETY: the format "%s" says the argument is a C string.
            unsafe { text(argument) }
        } else {
            format
        };
        if let Ok(mut entries) = sink.entries.try_borrow_mut() {
            entries.push(LogEntry {
                status: Status::from_raw(status),
                category,
                message,
                expanded,
            });
        }
    });
}

fn logger_callback() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: see the module documentation: on the targets this module is
    // built for, a call through the variadic type passes the first variadic
    // pointer where the fixed function reads its sixth parameter.
    Some(unsafe { std::mem::transmute::<Fixed, Variadic>(record as Fixed) })
}

// ---- an instance -----------------------------------------------------------

/// An FMU state handed out by an instance; give it back with
/// [`Instance::free_state`] (the FMU frees those left with the instance).
#[derive(Debug)]
pub struct FmuState(fmi2FMUstate);

impl FmuState {
    /// The raw handle.
    pub fn as_ptr(&self) -> fmi2FMUstate {
        self.0
    }
}

/// One instance of an FMU, freed (fmi2FreeInstance) on drop.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    component: fmi2Component,
    // Boxed: the FMU keeps its address as componentEnvironment.
    sink: Box<Sink>,
}

// SAFETY: FMI 2.0 lets an instance be used from any thread, one at a time
// (`Instance` is not `Sync`, so `&Instance` never crosses threads); the
// sink moves with it and is touched only from inside the instance's calls.
unsafe impl Send for Instance<'_> {}

impl fmt::Debug for Instance<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("component", &self.component)
            .finish()
    }
}

impl<'a> Instance<'a> {
    /// The raw `fmi2Component`.
    pub fn component(&self) -> fmi2Component {
        self.component
    }

    pub fn fmu(&self) -> &'a Fmu {
        self.fmu
    }

    /// Every message the FMU logged so far.
    pub fn log(&self) -> Vec<LogEntry> {
        self.sink.entries.borrow().clone()
    }

    /// Forgets the messages logged so far.
    pub fn clear_log(&self) {
        self.sink.entries.borrow_mut().clear();
    }

    /// Runs one call and turns its status into a result.
    fn call(
        &self,
        function: &'static str,
        body: impl FnOnce() -> fmi2Status,
    ) -> Result<Status, Error> {
        let from = self.sink.entries.borrow().len();
        let status = Status::from_raw(body());
        match status {
            Status::Ok | Status::Warning => Ok(status),
            _ => Err(Error::Call {
                function,
                status,
                message: self.sink.last_message(from),
            }),
        }
    }

    fn variable(&self, name: &str) -> Result<&'a ScalarVariable, Error> {
        self.fmu.variable(name)
    }

    /// `fmi2SetupExperiment` without a tolerance.
    pub fn setup_experiment(
        &self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, Error> {
        let (defined, stop) = match stop_time {
            Some(t) => (1, t),
            None => (0, 0.0),
        };
        // SAFETY: a live instance of this FMU.
        self.call("fmi2SetupExperiment", || unsafe {
            (self.fmu.api.setup_experiment)(self.component, 0, 0.0, start_time, defined, stop)
        })
    }

    pub fn enter_initialization_mode(&self) -> Result<Status, Error> {
        // SAFETY: a live instance of this FMU.
        self.call("fmi2EnterInitializationMode", || unsafe {
            (self.fmu.api.enter_initialization_mode)(self.component)
        })
    }

    pub fn exit_initialization_mode(&self) -> Result<Status, Error> {
        // SAFETY: a live instance of this FMU.
        self.call("fmi2ExitInitializationMode", || unsafe {
            (self.fmu.api.exit_initialization_mode)(self.component)
        })
    }

    /// fmi2SetupExperiment, fmi2EnterInitializationMode and
    /// fmi2ExitInitializationMode: set parameters before, inputs before or
    /// after.
    pub fn initialize(&self, start_time: f64, stop_time: Option<f64>) -> Result<Status, Error> {
        self.setup_experiment(start_time, stop_time)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()
    }

    pub fn terminate(&self) -> Result<Status, Error> {
        // SAFETY: a live instance of this FMU.
        self.call("fmi2Terminate", || unsafe {
            (self.fmu.api.terminate)(self.component)
        })
    }

    pub fn reset(&self) -> Result<Status, Error> {
        // SAFETY: a live instance of this FMU.
        self.call("fmi2Reset", || unsafe {
            (self.fmu.api.reset)(self.component)
        })
    }

    /// fmi2SetDebugLogging; no categories means all of them.
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<Status, Error> {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| {
                CString::new(*c).map_err(|_| Error::Usage(format!("category {c:?} has a NUL byte")))
            })
            .collect::<Result<_, _>>()?;
        let pointers: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `pointers` holds `len` valid C strings for the call.
        self.call("fmi2SetDebugLogging", || unsafe {
            (self.fmu.api.set_debug_logging)(
                self.component,
                fmi2Boolean::from(on),
                pointers.len(),
                pointers.as_ptr(),
            )
        })
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Result<Status, Error> {
        same_length(vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2SetReal", || unsafe {
            (self.fmu.api.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Result<Status, Error> {
        same_length(vrs.len(), values.len())?;
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| fmi2Boolean::from(b)).collect();
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2SetBoolean", || unsafe {
            (self.fmu.api.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_ptr())
        })
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Result<Status, Error> {
        same_length(vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2SetInteger", || unsafe {
            (self.fmu.api.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, Error> {
        let mut raw = vec![0; vrs.len()];
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2GetInteger", || unsafe {
            (self.fmu.api.get_integer)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        })?;
        Ok(raw)
    }

    /// fmi2GetReal into `values` (no allocation).
    pub fn get_real_into(&self, vrs: &[u32], values: &mut [f64]) -> Result<Status, Error> {
        same_length(vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2GetReal", || unsafe {
            (self.fmu.api.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, Error> {
        let mut values = vec![f64::NAN; vrs.len()];
        self.get_real_into(vrs, &mut values)?;
        Ok(values)
    }

    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<bool>, Error> {
        let mut raw: Vec<fmi2Boolean> = vec![0; vrs.len()];
        // SAFETY: both arrays hold vrs.len() values.
        self.call("fmi2GetBoolean", || unsafe {
            (self.fmu.api.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        })?;
        Ok(raw.iter().map(|&b| b != 0).collect())
    }

    /// Sets the Real or Boolean variable called `name` (a Boolean is true
    /// for any value but 0).
    pub fn set(&self, name: &str, value: f64) -> Result<Status, Error> {
        let v = self.variable(name)?;
        match v.variable_type {
            VariableType::Real => self.set_real(&[v.value_reference], &[value]),
            VariableType::Boolean => self.set_boolean(&[v.value_reference], &[value != 0.0]),
            VariableType::Integer if value.fract() == 0.0 && value.abs() < 2.1e9 => {
                self.set_integer(&[v.value_reference], &[value as i32])
            }
            t => Err(Error::Usage(format!(
                "{name} is of type {t:?} (value {value}); set handles Real, Boolean and Integer"
            ))),
        }
    }

    /// The value of the Real or Boolean variable called `name` (Booleans as
    /// 0 or 1).
    pub fn get(&self, name: &str) -> Result<f64, Error> {
        let v = self.variable(name)?;
        match v.variable_type {
            VariableType::Real => Ok(self.get_real(&[v.value_reference])?[0]),
            VariableType::Boolean => Ok(f64::from(u8::from(
                self.get_boolean(&[v.value_reference])?[0],
            ))),
            VariableType::Integer => Ok(f64::from(self.get_integer(&[v.value_reference])?[0])),
            t => Err(Error::Usage(format!(
                "{name} is of type {t:?}; get handles Real, Boolean and Integer"
            ))),
        }
    }

    /// fmi2DoStep from `t` by `h` (noSetFMUStatePriorToCurrentPoint false).
    /// A discarded step is `Err` with `Status::Discard`.
    pub fn do_step(&self, t: f64, h: f64) -> Result<Status, Error> {
        // SAFETY: a live instance of this FMU.
        self.call("fmi2DoStep", || unsafe {
            (self.fmu.api.do_step)(self.component, t, h, 0)
        })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the time the FMU reached.
    pub fn time(&self) -> Result<f64, Error> {
        let mut t = f64::NAN;
        // SAFETY: `t` is writable.
        self.call("fmi2GetRealStatus", || unsafe {
            (self.fmu.api.get_real_status)(
                self.component,
                fmi2StatusKind::fmi2LastSuccessfulTime,
                &mut t,
            )
        })?;
        Ok(t)
    }

    /// fmi2GetFMUstate: a new snapshot.
    pub fn get_state(&self) -> Result<FmuState, Error> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        // SAFETY: `s` is writable and NULL (asks for a new state).
        self.call("fmi2GetFMUstate", || unsafe {
            (self.fmu.api.get_fmu_state)(self.component, &mut s)
        })?;
        Ok(FmuState(s))
    }

    /// fmi2GetFMUstate over an existing snapshot.
    pub fn update_state(&self, state: &mut FmuState) -> Result<Status, Error> {
        // SAFETY: `state.0` is writable and one of this instance's states.
        self.call("fmi2GetFMUstate", || unsafe {
            (self.fmu.api.get_fmu_state)(self.component, &mut state.0)
        })
    }

    pub fn set_state(&self, state: &FmuState) -> Result<Status, Error> {
        // SAFETY: a state handed out by this instance.
        self.call("fmi2SetFMUstate", || unsafe {
            (self.fmu.api.set_fmu_state)(self.component, state.0)
        })
    }

    pub fn free_state(&self, state: FmuState) -> Result<Status, Error> {
        let mut s = state.0;
        // SAFETY: a state handed out by this instance.
        self.call("fmi2FreeFMUstate", || unsafe {
            (self.fmu.api.free_fmu_state)(self.component, &mut s)
        })
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate.
    pub fn serialize_state(&self, state: &FmuState) -> Result<Vec<u8>, Error> {
        let mut size = 0usize;
        // SAFETY: `size` is writable.
        self.call("fmi2SerializedFMUstateSize", || unsafe {
            (self.fmu.api.serialized_fmu_state_size)(self.component, state.0, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: `bytes` holds `size` bytes.
        self.call("fmi2SerializeFMUstate", || unsafe {
            (self.fmu.api.serialize_fmu_state)(
                self.component,
                state.0,
                bytes.as_mut_ptr().cast(),
                size,
            )
        })?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate: a new snapshot from bytes.
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState, Error> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        // SAFETY: `bytes` holds `len` bytes; `s` is writable and NULL.
        self.call("fmi2DeSerializeFMUstate", || unsafe {
            (self.fmu.api.de_serialize_fmu_state)(
                self.component,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut s,
            )
        })?;
        Ok(FmuState(s))
    }
}

fn same_length(a: usize, b: usize) -> Result<(), Error> {
    if a == b {
        Ok(())
    } else {
        Err(Error::Usage(format!(
            "{a} value references but {b} values: give one value per reference"
        )))
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once; the sink outlives the call.
        unsafe { (self.fmu.api.free_instance)(self.component) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statuses_round_trip_through_their_raw_codes() {
        for s in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ] {
            assert_eq!(Status::from_raw(s.to_raw()), s);
        }
        assert_eq!(Status::from_raw(fmi2Status(77)), Status::Fatal);
    }

    #[test]
    fn file_uris_escape_what_a_uri_cannot_hold() {
        assert_eq!(
            file_uri(Path::new("/tmp/a b/r%s")),
            "file:///tmp/a%20b/r%25s"
        );
    }

    #[cfg(feature = "fmi-export")]
    #[test]
    fn the_linked_fmu_runs_and_reports_refusals_with_their_message() {
        let fmu = Fmu::linked();
        assert_eq!(fmu.version(), "2.0");
        let wing = fmu.instantiate("linked").unwrap();
        wing.initialize(0.0, None).unwrap();
        wing.do_step(0.0, 1e-3).unwrap();
        assert_eq!(wing.time().unwrap(), 1e-3);
        let e = wing.set("V", -1.0).unwrap_err();
        assert_eq!(e.status(), Some(Status::Error));
        assert!(e.to_string().contains("V = -1"), "{e}");
        assert!(matches!(wing.set("no.such", 1.0), Err(Error::Usage(_))));
        assert_eq!(wing.get("deployed").unwrap(), 0.0);
    }
}
