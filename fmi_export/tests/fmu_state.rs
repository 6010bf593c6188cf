//! FMU states through the C functions: get/set and serialize/deserialize restore a run bit
//! for bit; damaged or foreign bytes are refused with a reason.

mod common;

use common::{FirstOrder, fmu, last_error, run, signal, snapshot_bits, stepping, vr};
use fmi_export::{State, StateError, decode_state};
use fmi_host::Status;

const H: f64 = 0.01;

#[test]
fn get_and_set_state_rewind_a_run_bit_for_bit() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "rewind");
    run(&mut i, 0.0, H, 30, signal);
    let saved = i.get_state().unwrap();
    let first = run(&mut i, 30.0 * H, H, 40, |k| signal(k + 30));
    assert_eq!(i.set_state(&saved), Status::Ok);
    let again = run(&mut i, 30.0 * H, H, 40, |k| signal(k + 30));
    assert_eq!(first, again);
    // The handle can be reused by fmi2GetFMUstate and restored many times.
    let mut handle = saved;
    assert_eq!(i.update_state(&mut handle), Status::Ok);
    let after = snapshot_bits(&mut i);
    run(&mut i, 70.0 * H, H, 5, signal);
    assert_eq!(i.set_state(&handle), Status::Ok);
    assert_eq!(snapshot_bits(&mut i), after);
    assert_eq!(i.free_state(handle), Status::Ok);
}

#[test]
fn a_serialized_state_continues_in_a_fresh_instance_bit_for_bit() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "origin");
    run(&mut i, 0.0, H, 25, signal);
    let s = i.get_state().unwrap();
    let bytes = i.serialize_state(&s).unwrap();
    let expected = run(&mut i, 25.0 * H, H, 50, |k| signal(k + 25));

    let mut fresh = common::instance(&fmu, "fresh");
    let restored = fresh.deserialize_state(&bytes).unwrap();
    assert_eq!(
        fresh.set_state(&restored),
        Status::Ok,
        "{:?}",
        fresh.messages()
    );
    assert_eq!(
        run(&mut fresh, 25.0 * H, H, 50, |k| signal(k + 25)),
        expected
    );

    let snapshot = decode_state::<FirstOrder>(&bytes).unwrap();
    assert_eq!(snapshot.state(), State::StepComplete);
    // `run` advances the host's time as t += H; the FMU's clock is exactly that.
    let host_time = (0..25).fold(0.0, |t, _| t + H);
    assert_eq!(snapshot.time().to_bits(), host_time.to_bits());
}

#[test]
fn the_serialized_form_round_trips_unchanged() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "bytes");
    run(&mut i, 0.0, H, 10, signal);
    let s = i.get_state().unwrap();
    let bytes = i.serialize_state(&s).unwrap();
    let back = i.deserialize_state(&bytes).unwrap();
    assert_eq!(i.serialize_state(&back).unwrap(), bytes);
}

fn refused(bytes: &[u8]) -> String {
    let fmu = fmu();
    let mut i = stepping(&fmu, "refuse");
    assert_eq!(i.deserialize_state(bytes).map(|_| ()), Err(Status::Error));
    last_error(&i)
}

fn good_bytes() -> Vec<u8> {
    let fmu = fmu();
    let mut i = stepping(&fmu, "good");
    run(&mut i, 0.0, H, 3, signal);
    let s = i.get_state().unwrap();
    i.serialize_state(&s).unwrap()
}

#[test]
fn damaged_states_are_refused_with_a_reason() {
    let good = good_bytes();
    let mut corrupt = good.clone();
    let last = corrupt.len() - 1;
    corrupt[last] ^= 0x10;
    assert!(
        refused(&corrupt).contains("state is corrupted: CRC-32"),
        "{}",
        refused(&corrupt)
    );
    assert!(refused(&good[..good.len() - 3]).contains("payload length"));
    assert!(refused(&good[..9]).contains("truncated"));
    assert!(refused(&[]).contains("truncated"));
    let mut version = good.clone();
    version[8] = 9;
    assert!(refused(&version).contains("format version 9 is not supported"));
    let mut magic = good.clone();
    magic[0] = b'X';
    assert!(refused(&magic).contains("bad magic"));
    assert!(refused(b"hello, world, this is no state").contains("bad magic"));
}

#[test]
fn a_state_of_another_fmu_is_refused() {
    let mut other = good_bytes();
    // Same length GUID with one character changed: another FMU's state.
    let at = 12 + 1;
    other[at] = if other[at] == b'f' { b'e' } else { b'f' };
    let message = refused(&other);
    assert!(
        message.contains("state belongs to another FMU"),
        "{message}"
    );
    assert!(matches!(
        decode_state::<FirstOrder>(&other),
        Err(StateError::WrongGuid { .. })
    ));
}

#[test]
fn a_rejected_input_is_undone_by_restoring_the_saved_state() {
    let fmu = fmu();
    let mut reference = stepping(&fmu, "reference");
    run(&mut reference, 0.0, H, 20, signal);
    let expected = run(&mut reference, 20.0 * H, H, 20, |k| signal(k + 20));

    let mut i = stepping(&fmu, "nan");
    run(&mut i, 0.0, H, 20, signal);
    let saved = i.get_state().unwrap();
    assert_eq!(i.set_real(&[vr::U.0], &[f64::NAN]), Status::Error);
    assert_eq!(
        last_error(&i),
        "fmi2SetReal: u (vr 0) = NaN is not a finite number"
    );
    assert_eq!(
        i.do_step(20.0 * H, H),
        Status::Error,
        "instance is in Error"
    );
    assert_eq!(
        i.set_state(&saved),
        Status::Ok,
        "fmi2SetFMUstate is allowed in Error"
    );
    assert_eq!(run(&mut i, 20.0 * H, H, 20, |k| signal(k + 20)), expected);
}

#[test]
fn free_state_clears_the_handle_and_ignores_null() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "free");
    let s = i.get_state().unwrap();
    assert_eq!(i.free_state(s), Status::Ok); // fmi_host asserts the handle became NULL
    let mut null: fmi_host::sys::fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live component, pointer to a NULL handle.
    let s = unsafe { i.api().fmi2FreeFMUstate.unwrap()(i.raw(), &mut null) };
    assert_eq!(Status::from_raw(s), Status::Ok);
}

#[test]
fn serializing_into_a_small_buffer_is_refused_and_a_large_one_padded() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "buffers");
    let s = i.get_state().unwrap();
    let exact = i.serialize_state(&s).unwrap();
    let serialize = i.api().fmi2SerializeFMUstate.unwrap();
    let mut small = vec![0u8; exact.len() - 1];
    let mut large = vec![0xAAu8; exact.len() + 16];
    // SAFETY: live component and handle; buffers of the given sizes.
    let (a, b) = unsafe {
        (
            serialize(i.raw(), s.raw(), large.as_mut_ptr().cast(), large.len()),
            serialize(i.raw(), s.raw(), small.as_mut_ptr().cast(), small.len()),
        )
    };
    assert_eq!(Status::from_raw(a), Status::Ok);
    assert_eq!(&large[..exact.len()], &exact[..]);
    assert!(large[exact.len()..].iter().all(|&b| b == 0));
    assert_eq!(Status::from_raw(b), Status::Error);
    assert!(last_error(&i).contains("smaller than the state's"));
    let mut j = stepping(&fmu, "padded");
    let restored = j.deserialize_state(&large).unwrap();
    assert_eq!(j.set_state(&restored), Status::Ok);
}
