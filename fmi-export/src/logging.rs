//! Messages through the importer's logger, filtered by the standard log categories that
//! `fmi2SetDebugLogging` switches.
//!
//! Defaults: `fmi2Instantiate(loggingOn = true)` enables every category; `loggingOn = false` enables the
//! status categories (logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal) and disables
//! logEvents, so that the reason of a non-OK status always reaches the importer unless it switches the
//! category off. `fmi2SetDebugLogging(on, 0, NULL)` sets every category to `on`; with categories given it
//! sets exactly those (others unchanged); `logAll` stands for every category. An unknown category is an
//! error naming the known ones.

use crate::abi::{fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::fmi3::abi::fmi3LogMessageCallback;
use crate::status::Status;
use std::ffi::CString;

/// A standard FMI 2.0 log category (modelDescription `<LogCategories>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Informational messages: lifecycle transitions, step details.
    Events,
    /// Messages that come with fmi2Warning.
    StatusWarning,
    /// Messages that come with fmi2Discard.
    StatusDiscard,
    /// Messages that come with fmi2Error.
    StatusError,
    /// Messages that come with fmi2Fatal.
    StatusFatal,
}

impl Category {
    /// Every category in modelDescription order (logAll is not a category of its own).
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::StatusWarning,
        Category::StatusDiscard,
        Category::StatusError,
        Category::StatusFatal,
    ];

    /// The name in `<LogCategories>` and in `fmi2SetDebugLogging`.
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusWarning => "logStatusWarning",
            Category::StatusDiscard => "logStatusDiscard",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
        }
    }

    /// The description written into `<LogCategories>`.
    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "Lifecycle transitions and step information",
            Category::StatusWarning => "Messages that accompany fmi2Warning",
            Category::StatusDiscard => "Messages that accompany fmi2Discard",
            Category::StatusError => "Messages that accompany fmi2Error",
            Category::StatusFatal => "Messages that accompany fmi2Fatal",
        }
    }

    /// The category of a message that accompanies `status`.
    pub fn of_status(status: Status) -> Category {
        match status {
            Status::Ok | Status::Pending => Category::Events,
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Name of the pseudo-category that stands for all categories.
pub const LOG_ALL: &str = "logAll";
/// Description of `logAll` in `<LogCategories>`.
pub const LOG_ALL_DESCRIPTION: &str = "All messages";

/// Which categories are switched on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CategoryFilter {
    enabled: [bool; 5],
}

impl CategoryFilter {
    /// The filter `fmi2Instantiate` starts with (see the module documentation).
    pub fn at_instantiation(logging_on: bool) -> Self {
        let mut enabled = [true; 5];
        enabled[Category::Events.index()] = logging_on;
        CategoryFilter { enabled }
    }

    /// Whether messages of `category` pass.
    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category.index()]
    }

    /// `fmi2SetDebugLogging`: with no categories every category becomes `on`; otherwise each named one
    /// (`logAll` = every category). Unknown names leave the filter unchanged and are reported.
    pub fn set(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; 5];
            return Ok(());
        }
        let mut next = self.enabled;
        for name in categories {
            if *name == LOG_ALL {
                next = [on; 5];
            } else if let Some(c) = Category::ALL.iter().find(|c| c.name() == *name) {
                next[c.index()] = on;
            } else {
                let known: Vec<&str> = Category::ALL
                    .iter()
                    .map(|c| c.name())
                    .chain([LOG_ALL])
                    .collect();
                return Err(format!(
                    "fmi2SetDebugLogging: unknown log category \"{name}\"; the categories are: {}",
                    known.join(", ")
                ));
            }
        }
        self.enabled = next;
        Ok(())
    }
}

/// The importer's logging callback, of either FMI version.
#[derive(Clone, Copy, Debug)]
enum Callback {
    /// FMI 2.0: variadic, printf-style, with the instance name.
    Fmi2(fmi2CallbackLogger),
    /// FMI 3.0: the message as it is, no instance name.
    Fmi3(fmi3LogMessageCallback),
}

/// The importer's logger bound to one instance.
#[derive(Clone, Debug)]
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// The category switches.
    pub filter: CategoryFilter,
}

// SAFETY: the environment pointer is only handed back to the importer's logger, which the FMI standard
// lets the importer call from whichever thread drives the instance.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `instance_name` that calls `callback` (NULL = drop messages).
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        filter: CategoryFilter,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: c_string(instance_name),
            filter,
        }
    }

    /// A logger for an FMI 3.0 instance `instance_name` that calls `callback` (NULL = drop messages).
    pub fn fmi3(
        callback: fmi3LogMessageCallback,
        environment: *mut std::ffi::c_void,
        instance_name: &str,
        filter: CategoryFilter,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            environment,
            instance_name: c_string(instance_name),
            filter,
        }
    }

    /// A logger that drops everything (for tests of model code).
    pub fn silent() -> Self {
        Logger::new(
            None,
            std::ptr::null_mut(),
            "",
            CategoryFilter::at_instantiation(false),
        )
    }

    /// The instance name given to `fmi2Instantiate`.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// Send `message` with `status` under the category of that status, if the category is enabled.
    pub fn log(&self, status: Status, message: &str) {
        self.log_in(Category::of_status(status), status, message);
    }

    /// Send `message` with `status` under `category`, if the category is enabled.
    pub fn log_in(&self, category: Category, status: Status, message: &str) {
        if !self.filter.is_enabled(category) {
            return;
        }
        let category = c_string(category.name());
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                // The logger is printf-like: a '%' in the text must not be read as a conversion.
                let text = c_string(&message.replace('%', "%%"));
                // SAFETY: all strings are valid NUL-terminated strings that outlive the call; the
                // importer promised a callable logger in fmi2Instantiate.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status.code(),
                        category.as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let text = c_string(message);
                // SAFETY: as above, promised in fmi3InstantiateCoSimulation.
                unsafe {
                    callback(
                        self.environment,
                        status.code() as crate::fmi3::abi::fmi3Status,
                        category.as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}

/// A C string of `text`, with interior NUL bytes replaced by spaces.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logging_off_keeps_status_categories() {
        let f = CategoryFilter::at_instantiation(false);
        assert!(!f.is_enabled(Category::Events));
        assert!(f.is_enabled(Category::StatusError));
        assert!(f.is_enabled(Category::StatusDiscard));
    }

    #[test]
    fn set_named_categories_and_log_all() {
        let mut f = CategoryFilter::at_instantiation(true);
        f.set(false, &["logEvents", "logStatusWarning"]).unwrap();
        assert!(!f.is_enabled(Category::Events));
        assert!(!f.is_enabled(Category::StatusWarning));
        assert!(f.is_enabled(Category::StatusError));
        f.set(false, &["logAll"]).unwrap();
        assert!(Category::ALL.iter().all(|c| !f.is_enabled(*c)));
        f.set(true, &[]).unwrap();
        assert!(Category::ALL.iter().all(|c| f.is_enabled(*c)));
    }

    #[test]
    fn unknown_category_is_rejected_and_changes_nothing() {
        let mut f = CategoryFilter::at_instantiation(true);
        let err = f.set(false, &["logEvents", "logVerbose"]).unwrap_err();
        assert!(
            err.contains("logVerbose") && err.contains("logStatusDiscard"),
            "{err}"
        );
        assert!(f.is_enabled(Category::Events));
    }
}
