//! Instances of a [`Target`] and runs of them, observed bit for bit.

use crate::envelope;
use crate::targets::{Target, Value};
use fmi_export::fmu_state::RunState;
use fmi_host::{Instance, Status};
use model_description::VarType;

/// Every variable's value after a step: the Reals' bit patterns, then the Integers, then the
/// Booleans. Two runs agree bit for bit exactly when their traces are equal.
pub type Bits = Vec<u64>;

/// A fresh instance, debug logging off.
pub fn instance(t: &Target, name: &str) -> Instance<'static> {
    t.fmu()
        .instantiate(&format!("{}.{name}", t.name), &t.guid())
        .unwrap_or_else(|log| panic!("{}: fmi2Instantiate failed: {log:?}", t.name))
}

/// `(type, vr)` of the variable named `name`.
pub fn lookup(t: &Target, name: &str) -> (VarType, u32) {
    let v = t
        .description
        .by_name(name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", t.name));
    (v.ty, v.vr)
}

/// Sets one parameter by name; the status of the Set call.
pub fn set_value(i: &mut Instance<'_>, t: &Target, name: &str, value: Value) -> Status {
    let (ty, vr) = lookup(t, name);
    match (ty, value) {
        (VarType::Real, Value::Real(x)) => i.set_real(&[vr], &[x]),
        (VarType::Integer, Value::Integer(n)) => i.set_integer(&[vr], &[n]),
        (VarType::Boolean, Value::Boolean(b)) => i.set_boolean(&[vr], &[b]),
        _ => panic!("{}: {name} is {ty:?}, not {value:?}", t.name),
    }
}

/// Sets the run's parameters (Instantiated).
pub fn configure(i: &mut Instance<'_>, t: &Target, parameters: &[(&str, Value)]) {
    for &(name, value) in parameters {
        let s = set_value(i, t, name, value);
        assert_eq!(s, Status::Ok, "{}: {name}: {:?}", t.name, i.messages());
    }
}

/// Instantiated, experiment set up from t = 0 (no stop time), parameters set.
pub fn configured(t: &Target, name: &str) -> Instance<'static> {
    let mut i = instance(t, name);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    configure(&mut i, t, t.parameters);
    i
}

/// Leaves initialization mode, asserting success.
pub fn initialize(i: &mut Instance<'_>, t: &Target) {
    assert_eq!(i.enter_initialization_mode(), Status::Ok, "{}", t.name);
    let s = i.exit_initialization_mode();
    assert!(s.is_success(), "{}: {s:?} {:?}", t.name, i.messages());
}

/// StepComplete at t = 0.
pub fn stepping(t: &Target, name: &str) -> Instance<'static> {
    let mut i = configured(t, name);
    initialize(&mut i, t);
    i
}

/// The input value references, in the order of `t.inputs`.
pub fn input_vrs(t: &Target) -> Vec<u32> {
    t.inputs
        .iter()
        .map(|name| {
            let (ty, vr) = lookup(t, name);
            assert_eq!(ty, VarType::Real, "{name}");
            vr
        })
        .collect()
}

/// Sets the inputs of communication point `k`.
pub fn set_inputs(i: &mut Instance<'_>, t: &Target, vrs: &[u32], k: usize) -> Status {
    let values: Vec<f64> = (0..vrs.len()).map(|n| (t.signal)(k, n)).collect();
    i.set_real(vrs, &values)
}

/// Every value of the instance, as [`Bits`].
pub fn snapshot(i: &mut Instance<'_>, t: &Target) -> Bits {
    let count = |ty| t.description.count(ty) as u32;
    let reals: Vec<u32> = (0..count(VarType::Real)).collect();
    let ints: Vec<u32> = (0..count(VarType::Integer)).collect();
    let bools: Vec<u32> = (0..count(VarType::Boolean)).collect();
    let mut r = vec![0.0; reals.len()];
    let mut n = vec![0; ints.len()];
    let mut b = vec![0; bools.len()];
    assert!(i.get_real(&reals, &mut r).is_success(), "{}", t.name);
    assert!(i.get_integer(&ints, &mut n).is_success(), "{}", t.name);
    assert!(i.get_boolean(&bools, &mut b).is_success(), "{}", t.name);
    r.iter()
        .map(|x| x.to_bits())
        .chain(n.iter().map(|&x| u64::from(x as u32)))
        .chain(b.iter().map(|&x| u64::from(x as u32)))
        .collect()
}

/// Steps `from .. from + n` with the target's signal, asserting success; the snapshot after
/// each step.
pub fn run(i: &mut Instance<'_>, t: &Target, from: usize, n: usize) -> Vec<Bits> {
    let vrs = input_vrs(t);
    (from..from + n)
        .map(|k| {
            assert_eq!(set_inputs(i, t, &vrs, k), Status::Ok, "{}", t.name);
            let s = i.do_step(t.time(k), t.step);
            assert!(
                s.is_success(),
                "{} step {k}: {s:?} {:?}",
                t.name,
                i.messages()
            );
            snapshot(i, t)
        })
        .collect()
}

/// The instance's serialized FMU state (the instance stays where it is).
pub fn saved_bytes(i: &mut Instance<'_>) -> Result<Vec<u8>, Status> {
    let s = i.get_state()?;
    let bytes = i.serialize_state(&s);
    assert_eq!(i.free_state(s), Status::Ok);
    bytes
}

/// Where the instance's state machine and clock stand, read through a serialized FMU
/// state; `None` if the FMU refuses to give its state (in Fatal).
pub fn state_of(i: &mut Instance<'_>) -> Option<RunState> {
    let bytes = saved_bytes(i).ok()?;
    Some(envelope::run_state(&bytes).expect("the FMU's own state is well formed"))
}

/// The last message logged with status Error.
pub fn last_error(i: &Instance<'_>) -> String {
    i.messages()
        .iter()
        .rev()
        .find(|m| m.status == Status::Error)
        .map(|m| m.message.clone())
        .unwrap_or_default()
}

/// Puts a fresh instance into the state described by `bytes` (a serialized state of `t`).
/// The handle is made and freed by a second instance, so this works for Fatal too (where
/// the restored instance itself may no longer free anything).
pub fn restored(t: &Target, name: &str, bytes: &[u8]) -> Instance<'static> {
    let mut helper = instance(t, "restorer");
    let s = helper
        .deserialize_state(bytes)
        .unwrap_or_else(|s| panic!("{}: deserialize: {s:?} {:?}", t.name, helper.messages()));
    let mut i = instance(t, name);
    assert_eq!(i.set_state(&s), Status::Ok, "{}", t.name);
    assert_eq!(helper.free_state(s), Status::Ok);
    i
}

/// A serialized StepComplete state of `t` after one step, made once per process.
pub fn sample_state(t: &Target) -> &'static [u8] {
    use std::sync::OnceLock;
    static STATES: [OnceLock<Vec<u8>>; crate::targets::TARGET_COUNT] =
        [const { OnceLock::new() }; crate::targets::TARGET_COUNT];
    let k = crate::TARGETS
        .iter()
        .position(|u| u.library == t.library)
        .expect("one of TARGETS");
    STATES[k].get_or_init(|| {
        let mut i = stepping(t, "sample");
        run(&mut i, t, 0, 1);
        saved_bytes(&mut i).expect("a state")
    })
}

/// The `fmi2Status` number of `s` (`Pending` = 5; anything else as it came).
pub fn raw_status(s: Status) -> u32 {
    match s {
        Status::Ok => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
        Status::Pending => 5,
        Status::Other(n) => n,
    }
}
