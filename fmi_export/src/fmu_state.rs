//! FMU states: the snapshot of everything that determines an instance's future, and the
//! byte envelope used both for `fmi2GetFMUstate` objects and for serialized states.
//!
//! Envelope (all integers little-endian):
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic `\x89FMU2ST\n` (the high byte and the newline catch 7-bit and text-mode damage) |
//! | 2 | format version ([`FORMAT_VERSION`]) |
//! | 2 | GUID length `g` |
//! | g | the FMU's GUID, UTF-8 |
//! | 8 | payload length `n` |
//! | 4 | CRC-32 (IEEE, `crc32fast`) of the payload |
//! | n | payload: postcard encoding of the snapshot |
//!
//! Zero bytes after the payload are accepted (a host may hand `fmi2SerializeFMUstate` a
//! larger buffer, which is zero-filled); anything else after it is refused.
//!
//! The GUID ties a state to the exact interface that produced it (a state of another FMU, or
//! of another build whose variables differ, is refused before its payload is looked at), the
//! version lets a later layout be told apart, the length catches truncation and trailing
//! junk, and the checksum catches corruption inside the payload. postcard writes `f64` as its
//! eight IEEE bytes, so a restored run continues bit for bit, in this process or another.
//!
//! An `fmi2FMUstate` object holds these same bytes, so get/set, serialize and deserialize
//! share one validated representation.
//!
//! Compatibility: a change of [`RunState`], [`State`] or [`Values`] must bump
//! [`FORMAT_VERSION`]. The model's own serde layout is covered only by the GUID: a model
//! whose internal state changes shape without any interface change must get a new GUID
//! (e.g. through its `ModelInfo::version`), or old states may fail to decode.

use crate::model::{FmuModel, Values};
use crate::state_machine::State;
use model_description::{ModelDescription, VarType};
use serde::{Deserialize, Serialize, de::DeserializeOwned};

pub const MAGIC: [u8; 8] = *b"\x89FMU2ST\n";
pub const FORMAT_VERSION: u16 = 1;

/// The layer's own part of the state: where the state machine and the clock stand.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    pub state: State,
    /// The current communication point.
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// Inputs were set since the outputs were last computed.
    pub outputs_stale: bool,
}

/// Borrowing twin of [`Snapshot`], so taking a state does not clone the model first. serde
/// encodes a reference exactly like the value, so the two types share one byte layout
/// (checked by a test).
#[derive(Serialize)]
struct SnapshotRef<'a, M> {
    run: RunState,
    values: &'a Values,
    model: &'a M,
}

/// A decoded FMU state.
#[derive(Debug, Deserialize)]
pub struct Snapshot<M> {
    pub(crate) run: RunState,
    pub(crate) values: Values,
    pub(crate) model: M,
}

impl<M> Snapshot<M> {
    pub fn state(&self) -> State {
        self.run.state
    }

    pub fn time(&self) -> f64 {
        self.run.time
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    pub fn model(&self) -> &M {
        &self.model
    }
}

/// Why a byte string is not a usable state of this FMU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StateError {
    Truncated { needed: usize, found: usize },
    BadMagic,
    UnsupportedVersion { found: u16 },
    WrongGuid { found: String, expected: String },
    LengthMismatch { declared: u64, found: usize },
    Checksum { stored: u32, computed: u32 },
    Payload(String),
    Inconsistent(String),
    TooLarge,
}

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateError::Truncated { needed, found } => write!(
                f,
                "state is truncated: needed at least {needed} bytes, got {found}"
            ),
            StateError::BadMagic => f.write_str("not an FMU state of this layer (bad magic)"),
            StateError::UnsupportedVersion { found } => write!(
                f,
                "state format version {found} is not supported (expected {FORMAT_VERSION})"
            ),
            StateError::WrongGuid { found, expected } => write!(
                f,
                "state belongs to another FMU: GUID {found}, expected {expected}"
            ),
            StateError::LengthMismatch { declared, found } => write!(
                f,
                "state payload length is {found} bytes but the header declares {declared}"
            ),
            StateError::Checksum { stored, computed } => write!(
                f,
                "state is corrupted: CRC-32 {computed:08x} does not match the stored {stored:08x}"
            ),
            StateError::Payload(e) => write!(f, "state payload cannot be decoded: {e}"),
            StateError::Inconsistent(e) => write!(f, "state is inconsistent: {e}"),
            StateError::TooLarge => f.write_str("state GUID is too long to encode"),
        }
    }
}

impl std::error::Error for StateError {}

/// Encodes a state. Fails only if the model's serde impl fails.
pub fn encode<M: Serialize>(
    guid: &str,
    run: RunState,
    values: &Values,
    model: &M,
) -> Result<Vec<u8>, StateError> {
    let guid_len = u16::try_from(guid.len()).map_err(|_| StateError::TooLarge)?;
    let mut out = Vec::with_capacity(64 + guid.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&guid_len.to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    let length_at = out.len();
    out.extend_from_slice(&[0; 12]);
    let payload_at = out.len();
    let snapshot = SnapshotRef { run, values, model };
    let mut out = postcard::to_extend(&snapshot, out)
        .map_err(|e| StateError::Payload(format!("cannot encode: {e}")))?;
    let payload_len = (out.len() - payload_at) as u64;
    let crc = crc32fast::hash(&out[payload_at..]);
    out[length_at..length_at + 8].copy_from_slice(&payload_len.to_le_bytes());
    out[length_at + 8..payload_at].copy_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// A bounds-checked reader over the envelope.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self.at.checked_add(n).ok_or(StateError::TooLarge)?;
        let slice = self.bytes.get(self.at..end).ok_or(StateError::Truncated {
            needed: end,
            found: self.bytes.len(),
        })?;
        self.at = end;
        Ok(slice)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
}

/// The length of the envelope at the start of `bytes` (header + declared payload), if its
/// header can be read. `fmi2SerializeFMUstate` may be given a larger buffer; the excess is
/// zero-filled and [`decode`] accepts such zero padding.
pub fn envelope_len(bytes: &[u8]) -> Option<usize> {
    let guid_len = u16::from_le_bytes(bytes.get(10..12)?.try_into().ok()?) as usize;
    let length_at = 12 + guid_len;
    let declared = u64::from_le_bytes(bytes.get(length_at..length_at + 8)?.try_into().ok()?);
    (length_at + 12).checked_add(usize::try_from(declared).ok()?)
}

/// Decodes and validates a state of the FMU whose GUID is `expected_guid` and whose variables
/// are declared in `description`. Never panics, whatever the bytes.
pub fn decode<M: DeserializeOwned>(
    bytes: &[u8],
    expected_guid: &str,
    description: &ModelDescription,
) -> Result<Snapshot<M>, StateError> {
    let mut r = Reader { bytes, at: 0 };
    if r.array::<8>()? != MAGIC {
        return Err(StateError::BadMagic);
    }
    let version = u16::from_le_bytes(r.array()?);
    if version != FORMAT_VERSION {
        return Err(StateError::UnsupportedVersion { found: version });
    }
    let guid_len = u16::from_le_bytes(r.array()?) as usize;
    let guid = r.take(guid_len)?;
    if guid != expected_guid.as_bytes() {
        return Err(StateError::WrongGuid {
            found: String::from_utf8_lossy(guid).into_owned(),
            expected: expected_guid.to_string(),
        });
    }
    let declared = u64::from_le_bytes(r.array()?);
    let stored = u32::from_le_bytes(r.array()?);
    let rest = &bytes[r.at..];
    let payload = usize::try_from(declared)
        .ok()
        .and_then(|n| rest.get(..n))
        .filter(|p| rest[p.len()..].iter().all(|&b| b == 0))
        .ok_or(StateError::LengthMismatch {
            declared,
            found: rest.len(),
        })?;
    let computed = crc32fast::hash(payload);
    if computed != stored {
        return Err(StateError::Checksum { stored, computed });
    }
    let (snapshot, rest): (Snapshot<M>, _) =
        postcard::take_from_bytes(payload).map_err(|e| StateError::Payload(e.to_string()))?;
    if !rest.is_empty() {
        return Err(StateError::Payload(format!(
            "{} unread bytes after the snapshot",
            rest.len()
        )));
    }
    check_consistency(&snapshot, description)?;
    Ok(snapshot)
}

/// A payload with a valid checksum can still be crafted; make sure nothing in it can later
/// index out of bounds or poison the clock.
fn check_consistency<M>(s: &Snapshot<M>, d: &ModelDescription) -> Result<(), StateError> {
    let lengths = [
        ("Real", s.values.reals.len(), d.count(VarType::Real)),
        (
            "Integer",
            s.values.integers.len(),
            d.count(VarType::Integer),
        ),
        (
            "Boolean",
            s.values.booleans.len(),
            d.count(VarType::Boolean),
        ),
    ];
    for (ty, found, declared) in lengths {
        if found != declared {
            return Err(StateError::Inconsistent(format!(
                "{found} {ty} values, the FMU declares {declared}"
            )));
        }
    }
    let run = &s.run;
    let times = [Some(run.time), Some(run.start_time), run.stop_time];
    if times.into_iter().flatten().any(|t| !t.is_finite()) {
        return Err(StateError::Inconsistent("non-finite time".into()));
    }
    check_values(&s.values, d)
}

/// The values a state carries obey what `fmi2Set*` enforces: every Real finite, and every
/// value within its declared min/max. A state from this layer always does; a crafted one
/// must not smuggle in what a Set would have refused.
fn check_values(values: &Values, d: &ModelDescription) -> Result<(), StateError> {
    for v in d.variables {
        let i = v.vr as usize;
        let x = match v.ty {
            VarType::Real => values.reals.get(i).copied(),
            VarType::Integer => values.integers.get(i).map(|&n| f64::from(n)),
            VarType::Boolean => continue,
        };
        // A vr outside the arrays only if the declaration is not dense, which the layer
        // refuses at instantiation; here it must still not panic.
        let x = x.unwrap_or(f64::NAN);
        let (min, max) = (
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY),
        );
        if !x.is_finite() || x < min || x > max {
            return Err(StateError::Inconsistent(format!(
                "{} (vr {}) = {x} is not a value it can have",
                v.name, v.vr
            )));
        }
    }
    Ok(())
}

/// Decodes a serialized state of model `M`, validating everything the FFI path validates.
/// Safe for any input (a fuzz target's entry point).
pub fn decode_state<M: FmuModel>(bytes: &[u8]) -> Result<Snapshot<M>, StateError> {
    let description = M::description();
    checked(decode(bytes, &description.guid(), description)?)
}

/// A decoded snapshot whose model also passes its own [`FmuModel::check_restored`].
pub(crate) fn checked<M: FmuModel>(snapshot: Snapshot<M>) -> Result<Snapshot<M>, StateError> {
    snapshot
        .model
        .check_restored()
        .map_err(StateError::Inconsistent)?;
    Ok(snapshot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_description::{ModelInfo, Variable};

    static INFO: ModelInfo = crate::project_info("t", "", "");
    // The sample's values are one of each: a Real and a Boolean.
    model_description::variables! {
        static VARS;
        #[allow(dead_code)]
        U: Real = Variable::real_input("u", 0.0),
        #[allow(dead_code)]
        B: Boolean = Variable::boolean_output("b"),
    }
    static DESC: ModelDescription = ModelDescription {
        info: &INFO,
        variables: &VARS,
    };
    const GUID: &str = "{1234}";

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Model {
        x: f64,
        n: u64,
    }

    fn sample() -> (RunState, Values, Model) {
        let run = RunState {
            state: State::StepComplete,
            time: 0.1 + 0.2,
            start_time: 0.0,
            stop_time: Some(10.0),
            tolerance: None,
            outputs_stale: true,
        };
        let values = Values {
            reals: vec![-0.0],
            integers: vec![],
            booleans: vec![true],
        };
        (run, values, Model { x: 1.0 / 3.0, n: 7 })
    }

    fn bytes() -> Vec<u8> {
        let (run, values, model) = sample();
        encode(GUID, run, &values, &model).unwrap()
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let s: Snapshot<Model> = decode(&bytes(), GUID, &DESC).unwrap();
        let (run, values, model) = sample();
        assert_eq!(s.run.time.to_bits(), run.time.to_bits());
        assert_eq!(s.values.reals[0].to_bits(), (-0.0f64).to_bits());
        assert_eq!(s.model.x.to_bits(), model.x.to_bits());
        assert_eq!((s.run, s.values, s.model), (run, values, model));
    }

    #[test]
    fn reference_and_owned_layouts_agree() {
        let (run, values, model) = sample();
        let by_ref = postcard::to_allocvec(&SnapshotRef {
            run,
            values: &values,
            model: &model,
        })
        .unwrap();
        #[derive(Serialize)]
        struct Owned {
            run: RunState,
            values: Values,
            model: Model,
        }
        let owned = postcard::to_allocvec(&Owned { run, values, model }).unwrap();
        assert_eq!(by_ref, owned);
    }

    #[test]
    fn every_truncation_is_refused() {
        let b = bytes();
        for len in 0..b.len() {
            let e = decode::<Model>(&b[..len], GUID, &DESC).unwrap_err();
            assert!(
                matches!(
                    e,
                    StateError::Truncated { .. } | StateError::LengthMismatch { .. }
                ),
                "{len}: {e}"
            );
        }
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let b = bytes();
        for i in 0..b.len() * 8 {
            let mut c = b.clone();
            c[i / 8] ^= 1 << (i % 8);
            assert!(decode::<Model>(&c, GUID, &DESC).is_err(), "bit {i}");
        }
    }

    #[test]
    fn specific_failures_are_named() {
        let b = bytes();
        let e = decode::<Model>(&b, "{other}", &DESC).unwrap_err();
        assert!(e.to_string().contains("another FMU"), "{e}");
        let mut v = b.clone();
        v[8] = 2;
        assert_eq!(
            decode::<Model>(&v, GUID, &DESC).unwrap_err(),
            StateError::UnsupportedVersion { found: 2 }
        );
        let mut t = b.clone();
        t.push(1);
        assert!(matches!(
            decode::<Model>(&t, GUID, &DESC).unwrap_err(),
            StateError::LengthMismatch { .. }
        ));
        let mut padded = b.clone();
        padded.extend_from_slice(&[0; 5]);
        assert!(
            decode::<Model>(&padded, GUID, &DESC).is_ok(),
            "zero padding"
        );
        assert_eq!(envelope_len(&padded), Some(b.len()));
        let mut c = b.clone();
        *c.last_mut().unwrap() ^= 0x40;
        let e = decode::<Model>(&c, GUID, &DESC).unwrap_err();
        assert!(e.to_string().contains("corrupted"), "{e}");
    }

    #[test]
    fn a_valid_checksum_over_wrong_content_is_still_refused() {
        // Re-encode with one Real too many, then present it as this FMU's state.
        let (run, mut values, model) = sample();
        values.reals.push(1.0);
        let b = encode(GUID, run, &values, &model).unwrap();
        let e = decode::<Model>(&b, GUID, &DESC).unwrap_err();
        assert!(matches!(e, StateError::Inconsistent(_)), "{e}");
        let (mut run, values, model) = sample();
        run.time = f64::NAN;
        let b = encode(GUID, run, &values, &model).unwrap();
        assert!(decode::<Model>(&b, GUID, &DESC).is_err());
        // A value no Set could have written: NaN in a Real.
        let (run, mut values, model) = sample();
        values.reals[0] = f64::NAN;
        let b = encode(GUID, run, &values, &model).unwrap();
        let e = decode::<Model>(&b, GUID, &DESC).unwrap_err();
        assert!(e.to_string().contains("u (vr 0) = NaN"), "{e}");
    }
}
