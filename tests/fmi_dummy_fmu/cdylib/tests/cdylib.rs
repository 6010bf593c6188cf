//! The test FMU as a host sees it: its shared library, loaded with dlopen through fmi_host.

use fmi_dummy_fmu::first_order::{self, FirstOrder, vr};
use fmi_export::FmuModel;
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Instance, Status, cdylib_path, exported_symbols};
use std::collections::BTreeSet;

fn library() -> Fmu {
    let path = cdylib_path("fmi_dummy_fmu_cdylib").expect("the cdylib is built before its tests");
    Fmu::load(path).unwrap()
}

fn guid() -> String {
    FirstOrder::description().guid()
}

fn stepping<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    let mut i = fmu.instantiate(name, &guid()).unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    i
}

/// `n` steps of `h` from `t0` with a varying input; the output bits after each.
fn run(i: &mut Instance<'_>, t0: f64, n: usize) -> Vec<u64> {
    let h = 0.01;
    let mut t = t0;
    (0..n)
        .map(|k| {
            let u = (0.3 * (k as f64 + t0 * 100.0)).sin() * 4.0;
            assert_eq!(i.set_real(&[vr::U.0], &[u]), Status::Ok);
            assert_eq!(i.do_step(t, h), Status::Ok);
            t += h;
            i.reals(&[vr::Y.0, vr::Y_DIRECT.0])[0].to_bits()
        })
        .collect()
}

#[test]
fn exports_exactly_the_fmi_functions() {
    let path = cdylib_path("fmi_dummy_fmu_cdylib").unwrap();
    let exported = exported_symbols(&path).unwrap();
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported, expected, "{}", path.display());
}

#[test]
fn a_run_through_the_library_matches_the_analytic_solution() {
    // u = 1 from x0 = 0: y(t) = k(1 − e^(−t/tau)), k = 2, tau = 0.5; exact discretization,
    // so only rounding (≪ 1e-12) separates them.
    let fmu = library();
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
    let mut i = stepping(&fmu, "analytic");
    assert_eq!(i.set_real(&[vr::U.0], &[1.0]), Status::Ok);
    let mut t = 0.0;
    for _ in 0..100 {
        assert_eq!(i.do_step(t, 0.01), Status::Ok);
        t += 0.01;
    }
    let y = i.reals(&[vr::Y.0])[0];
    assert!((y - 2.0 * (1.0 - (-t / 0.5f64).exp())).abs() < 1e-12, "{y}");
    assert_eq!(i.terminate(), Status::Ok);
}

#[test]
fn misuse_is_an_error_not_a_crash() {
    let fmu = library();
    let api = fmu.api();
    // SAFETY: NULL component, NULL arrays with zero counts.
    unsafe {
        assert_eq!(
            api.fmi2DoStep.unwrap()(std::ptr::null_mut(), 0.0, 0.1, 0),
            fmi_host::sys::fmi2Status_fmi2Error
        );
        assert_eq!(
            api.fmi2GetReal.unwrap()(
                std::ptr::null_mut(),
                std::ptr::null(),
                0,
                std::ptr::null_mut()
            ),
            fmi_host::sys::fmi2Status_fmi2Error
        );
    }
    let mut i = fmu.instantiate("misuse", &guid()).unwrap();
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert!(i.logged("fmi2DoStep is not allowed in state Instantiated"));
    let mut i = stepping(&fmu, "nan");
    assert_eq!(i.set_real(&[vr::U.0], &[f64::NAN]), Status::Error);
    assert!(i.logged("u (vr 0) = NaN"));
    let mut i = stepping(&fmu, "panic");
    assert_eq!(
        i.set_real(&[vr::U.0], &[first_order::PANIC_INPUT]),
        Status::Ok
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert!(i.logged("panic: test model: magic input"));
    assert!(fmu.instantiate("wrong", "{guid}").is_err());
}

#[test]
fn many_instances_in_parallel_threads() {
    let fmu = library();
    let reference = run(&mut stepping(&fmu, "reference"), 0.0, 300);
    std::thread::scope(|s| {
        let runs: Vec<_> = (0..6)
            .map(|n| {
                let fmu = &fmu;
                s.spawn(move || run(&mut stepping(fmu, &format!("thread{n}")), 0.0, 300))
            })
            .collect();
        for r in runs {
            assert_eq!(r.join().unwrap(), reference);
        }
    });
}

const STATE_FILE: &str = "FMI_DUMMY_STATE_FILE";

/// Serializes a state, continues the run, and checks that a new process restoring the
/// bytes continues it identically: `child_restores_a_serialized_state` is this same test
/// binary, started again.
#[test]
fn a_serialized_state_continues_in_another_process_bit_for_bit() {
    let fmu = library();
    let mut i = stepping(&fmu, "parent");
    run(&mut i, 0.0, 40);
    let state = i.get_state().unwrap();
    let bytes = i.serialize_state(&state).unwrap();
    let t = (0..40).fold(0.0, |t, _| t + 0.01);
    let expected = run(&mut i, t, 60);

    let dir = std::env::temp_dir().join(format!("fmi_dummy_state_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("state.bin");
    let mut content = bytes.clone();
    content.extend(expected.iter().flat_map(|b| b.to_le_bytes()));
    content.extend((bytes.len() as u64).to_le_bytes());
    std::fs::write(&file, content).unwrap();

    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "child_restores_a_serialized_state",
            "--exact",
            "--ignored",
            "--nocapture",
        ])
        .env(STATE_FILE, &file)
        .status()
        .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(status.success(), "the child process failed");
}

#[test]
#[ignore = "run by a_serialized_state_continues_in_another_process_bit_for_bit"]
fn child_restores_a_serialized_state() {
    let Some(file) = std::env::var_os(STATE_FILE) else {
        return; // run by hand without a parent: nothing to check
    };
    let content = std::fs::read(file).unwrap();
    let (rest, len) = content.split_at(content.len() - 8);
    let len = u64::from_le_bytes(len.try_into().unwrap()) as usize;
    let (bytes, expected) = rest.split_at(len);
    let expected: Vec<u64> = expected
        .chunks(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let fmu = library();
    let mut i = fmu.instantiate("child", &guid()).unwrap();
    let state = i.deserialize_state(bytes).unwrap();
    assert_eq!(i.set_state(&state), Status::Ok);
    let t = (0..40).fold(0.0, |t, _| t + 0.01);
    assert_eq!(run(&mut i, t, 60), expected);
    println!("child process continued the run bit for bit");
}
