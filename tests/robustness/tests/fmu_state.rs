//! FMU states of every FMU: get/set round trips, restoring into other instances and from
//! every state of the run, serialization continued in this process and in a fresh one bit
//! for bit, and every truncation and every single-bit flip of a real serialized state
//! refused with `fmi2Error`.

use fmi_host::{Instance, Status};
use robustness::host::{
    configured, instance, restored, run, sample_state, saved_bytes, snapshot, stepping,
};
use robustness::oracle::Mode;
use robustness::reach::reach;
use robustness::{TARGETS, Target, record};

fn at_step_3(t: &Target, name: &str) -> Instance<'static> {
    let mut i = stepping(t, name);
    run(&mut i, t, 0, 3);
    i
}

#[test]
fn get_and_set_round_trips_continue_bit_for_bit() {
    for t in TARGETS {
        record::case(ROUND_TRIPS, t, || round_trips(t));
    }
}

const ROUND_TRIPS: &str =
    "FMU state: round trips (set twice, other instance, updated handle, serialized copy)";

fn round_trips(t: &'static Target) {
    let mut i = at_step_3(t, "roundtrip");
    let s = i.get_state().unwrap();
    let first = run(&mut i, t, 3, 5);
    for _ in 0..2 {
        assert_eq!(i.set_state(&s), Status::Ok);
        assert_eq!(run(&mut i, t, 3, 5), first, "{}: set again", t.name);
    }
    // Into another, fresh instance (a state does not belong to its maker).
    let mut other = instance(t, "other");
    assert_eq!(other.set_state(&s), Status::Ok);
    assert_eq!(
        run(&mut other, t, 3, 5),
        first,
        "{}: other instance",
        t.name
    );
    // Overwriting a handle in place: it now holds the later point.
    let mut s = s;
    assert_eq!(i.update_state(&mut s), Status::Ok);
    let later = snapshot(&mut i, t);
    assert_eq!(other.set_state(&s), Status::Ok);
    assert_eq!(snapshot(&mut other, t), later, "{}: updated handle", t.name);
    // A serialized copy restores the same way, in this process.
    let bytes = i.serialize_state(&s).unwrap();
    let copy = other.deserialize_state(&bytes).unwrap();
    assert_eq!(other.set_state(&copy), Status::Ok);
    assert_eq!(snapshot(&mut other, t), later);
    assert_eq!(other.free_state(copy), Status::Ok);
    assert_eq!(i.free_state(s), Status::Ok);
}

#[test]
fn a_state_of_every_phase_restores_that_phase() {
    for t in TARGETS {
        for mode in [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::Terminated,
            Mode::Error,
        ] {
            record::case("FMU state: a state of each phase restores it", t, || {
                restores_its_phase(t, mode)
            });
        }
    }
}

fn restores_its_phase(t: &'static Target, mode: Mode) {
    let (mut i, _) = reach(t, mode, "phase");
    let bytes = saved_bytes(&mut i).unwrap();
    let mut j = restored(t, "restored", &bytes);
    let state = robustness::host::state_of(&mut j).unwrap().state;
    assert_eq!(Mode::from_layer(state), mode, "{}", t.name);
    if mode == Mode::Instantiated {
        // The restored instance starts the run exactly as a configured one does.
        robustness::host::initialize(&mut j, t);
        let mut fresh = configured(t, "fresh");
        robustness::host::initialize(&mut fresh, t);
        assert_eq!(run(&mut j, t, 0, 3), run(&mut fresh, t, 0, 3), "{}", t.name);
    }
}

#[test]
fn every_truncation_and_every_bit_flip_is_refused() {
    let mut failures = Vec::new();
    for t in TARGETS {
        let bytes = sample_state(t);
        // A figure of the build, printed rather than kept anywhere.
        println!("{}: a serialized state is {} bytes", t.name, bytes.len());
        let mut i = instance(t, "corrupt");
        let mut refused = |what: String, corrupt: &[u8], failures: &mut Vec<String>| {
            let status = i.deserialize_state(corrupt).err();
            if status != Some(Status::Error) {
                failures.push(format!("{} {what}: {status:?}", t.name));
                return 1;
            }
            0
        };
        let mut failed = 0;
        for len in 0..bytes.len() {
            failed += refused(format!("len {len}"), &bytes[..len], &mut failures);
        }
        let mut copy = bytes.to_vec();
        for bit in 0..bytes.len() * 8 {
            copy[bit / 8] ^= 1 << (bit % 8);
            failed += refused(format!("bit {bit}"), &copy, &mut failures);
            copy[bit / 8] ^= 1 << (bit % 8);
        }
        record::ran_many(
            "FMU state: every truncation and bit flip refused",
            t,
            9 * bytes.len(),
            failed,
        );
        // Still usable: the intact bytes restore and run.
        let s = i.deserialize_state(bytes).unwrap();
        assert_eq!(i.set_state(&s), Status::Ok);
        assert_eq!(i.free_state(s), Status::Ok);
        run(&mut i, t, 1, 2);
    }
    assert!(failures.is_empty(), "accepted:\n{}", failures.join("\n"));
}

const STATE_FILE: &str = "ROBUSTNESS_STATE_FILE";

/// File layout: for each target, u64 length + state bytes + u64 count + expected bits.
fn write_u64s(out: &mut Vec<u8>, xs: &[u64]) {
    out.extend((xs.len() as u64).to_le_bytes());
    out.extend(xs.iter().flat_map(|x| x.to_le_bytes()));
}

fn read_u64s(bytes: &mut &[u8]) -> Vec<u64> {
    let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let xs = bytes[8..8 + 8 * n]
        .chunks(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    *bytes = &bytes[8 + 8 * n..];
    xs
}

#[test]
fn a_serialized_state_continues_in_a_fresh_process_bit_for_bit() {
    let mut content = Vec::new();
    for t in TARGETS {
        let mut i = at_step_3(t, "parent");
        let bytes = saved_bytes(&mut i).unwrap();
        let expected: Vec<u64> = run(&mut i, t, 3, 5).concat();
        content.extend((bytes.len() as u64).to_le_bytes());
        content.extend(&bytes);
        write_u64s(&mut content, &expected);
    }
    let file = std::env::temp_dir().join(format!("robustness_state_{}.bin", std::process::id()));
    std::fs::write(&file, content).unwrap();
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "child_continues_a_serialized_state",
            "--exact",
            "--ignored",
            "--nocapture",
        ])
        .env(STATE_FILE, &file)
        .output()
        .unwrap();
    std::fs::remove_file(&file).ok();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the child failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut missing = Vec::new();
    for t in TARGETS {
        let continued = stdout.contains(&format!("{}: continued bit for bit", t.name));
        record::ran("FMU state: continued in a fresh process", t, continued);
        if !continued {
            missing.push(t.name);
        }
    }
    assert!(
        missing.is_empty(),
        "{missing:?} did not continue:\n{stdout}"
    );
}

#[test]
#[ignore = "run by a_serialized_state_continues_in_a_fresh_process_bit_for_bit"]
fn child_continues_a_serialized_state() {
    let Some(file) = std::env::var_os(STATE_FILE) else {
        return; // started by hand: nothing to continue
    };
    let content = std::fs::read(file).unwrap();
    let mut rest = &content[..];
    for t in TARGETS {
        let len = u64::from_le_bytes(rest[..8].try_into().unwrap()) as usize;
        let bytes = rest[8..8 + len].to_vec();
        rest = &rest[8 + len..];
        let expected = read_u64s(&mut rest);
        let mut i = restored(t, "child", &bytes);
        assert_eq!(run(&mut i, t, 3, 5).concat(), expected, "{}", t.name);
        println!("{}: continued bit for bit", t.name);
    }
}
