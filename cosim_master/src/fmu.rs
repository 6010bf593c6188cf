//! One FMU archive, unpacked and described once, shared by every run that uses it.
//!
//! The `fmi` crate does the unpacking, parses modelDescription.xml (fmi-schema) and finds
//! the platform's library; this module keeps what the master needs by name (value
//! reference and type of each variable) and caches the result per process, so a study of
//! thousands of runs unpacks each archive once.

use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::{Arc, LazyLock, Mutex};
use std::time::SystemTime;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;

use crate::error::Error;

/// A variable's declared type (FMI 2.0's five).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
            Kind::Enumeration => "Enumeration",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variable {
    pub value_reference: u32,
    pub kind: Kind,
}

/// An unpacked co-simulation FMU. The unpacked directory lives as long as this value.
#[derive(Debug)]
pub struct Fmu {
    import: Fmi2Import,
    pub path: PathBuf,
    pub model_name: String,
    pub generation_tool: Option<String>,
    pub model_identifier: String,
    pub(crate) guid: CString,
    pub(crate) resource_location: CString,
    variables: HashMap<String, Variable>,
}

impl Fmu {
    /// Unpacks and describes the archive at `path` (not cached: see [`Fmu::load`]).
    pub fn open(path: &Path) -> Result<Fmu, Error> {
        let unreadable =
            |why: String| Error::fmu(format!("{}: not a readable FMU ({why})", path.display()));
        let import: Fmi2Import =
            fmi::import::from_path(path).map_err(|e| unreadable(e.to_string()))?;
        let description = import.model_description();
        let model_name = description.model_name.clone();
        let Some(co_simulation) = description.co_simulation.as_ref() else {
            return Err(Error::fmu(format!(
                "{}: {model_name} is not a Co-Simulation FMU",
                path.display()
            )));
        };
        let variables = description
            .get_model_variables()
            .map(|v| {
                let kind = match v.elem {
                    ScalarVariableElement::Real(_) => Kind::Real,
                    ScalarVariableElement::Integer(_) => Kind::Integer,
                    ScalarVariableElement::Boolean(_) => Kind::Boolean,
                    ScalarVariableElement::String => Kind::String,
                    ScalarVariableElement::Enumeration => Kind::Enumeration,
                };
                let variable = Variable {
                    value_reference: v.value_reference,
                    kind,
                };
                (v.name.clone(), variable)
            })
            .collect();
        let nul = |what: &str| unreadable(format!("its {what} contains a NUL byte"));
        let guid = CString::new(description.guid.as_bytes()).map_err(|_| nul("guid"))?;
        let resource_location = CString::new(import.canonical_resource_path_string())
            .map_err(|_| nul("resource path"))?;
        Ok(Fmu {
            path: path.to_path_buf(),
            model_name,
            generation_tool: description.generation_tool.clone(),
            model_identifier: co_simulation.model_identifier.clone(),
            guid,
            resource_location,
            variables,
            import,
        })
    }

    /// The FMU at `path`, unpacked once per process and per file version: the cache key
    /// is the path with the file's size, modification time and inode, so an archive
    /// rebuilt or replaced at the same path is read again (without hashing the archive on
    /// every run).
    pub fn load(path: &Path) -> Result<Arc<Fmu>, Error> {
        let key = CacheKey::of(path)?;
        let mut cache = cache();
        if let Some(fmu) = cache.get(&key) {
            return Ok(Arc::clone(fmu));
        }
        let fmu = Arc::new(Fmu::open(path)?);
        cache.insert(key, Arc::clone(&fmu));
        Ok(fmu)
    }

    pub fn variable(&self, name: &str) -> Result<Variable, Error> {
        self.variables
            .get(name)
            .copied()
            .ok_or_else(|| Error::fmu(format!("{} has no variable '{name}'", self.model_name)))
    }

    /// The value references of the Real variables `names`, in order.
    pub fn reals(&self, names: &[&str]) -> Result<Vec<u32>, Error> {
        names
            .iter()
            .map(|name| self.variable(name).map(|v| v.value_reference))
            .collect()
    }

    pub fn declares(&self, name: &str) -> bool {
        self.variables.contains_key(name)
    }

    pub(crate) fn binding(&self) -> Result<fmi_sys::fmi2::Fmi2Binding, Error> {
        self.import.binding(&self.model_identifier).map_err(|e| {
            Error::fmu(format!(
                "{}: cannot load its library ({e})",
                self.model_name
            ))
        })
    }
}

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct CacheKey {
    path: PathBuf,
    len: u64,
    modified: Option<SystemTime>,
    inode: u64,
}

impl CacheKey {
    fn of(path: &Path) -> Result<CacheKey, Error> {
        let metadata = std::fs::metadata(path)
            .map_err(|e| Error::fmu(format!("cannot read the FMU {}: {e}", path.display())))?;
        let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        Ok(CacheKey {
            path,
            len: metadata.len(),
            modified: metadata.modified().ok(),
            inode: inode(&metadata),
        })
    }
}

#[cfg(unix)]
fn inode(metadata: &std::fs::Metadata) -> u64 {
    std::os::unix::fs::MetadataExt::ino(metadata)
}

#[cfg(not(unix))]
fn inode(_: &std::fs::Metadata) -> u64 {
    0
}

type Cache = HashMap<CacheKey, Arc<Fmu>>;

fn cache() -> std::sync::MutexGuard<'static, Cache> {
    static CACHE: LazyLock<Mutex<Cache>> = LazyLock::new(Mutex::default);
    // Inserting is the only mutation: a poisoned map is still a valid map.
    CACHE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Forgets every cached FMU; each is removed from disk once no run holds it any more. A
/// process calls this before it exits (statics are never dropped, so the unpacked copies
/// would otherwise stay in the temporary directory).
pub fn clear_cache() {
    cache().clear();
}
