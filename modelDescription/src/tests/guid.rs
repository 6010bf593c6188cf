//! The GUID is a deterministic fingerprint of everything the XML says.
use super::model::{MINIMAL, TEST, with_info, with_variable};
use crate::{Initial, ModelDescription, Start};

fn is_guid(g: &str) -> bool {
    let inner = g.strip_prefix('{').and_then(|s| s.strip_suffix('}'));
    let Some(inner) = inner else { return false };
    let groups: Vec<&str> = inner.split('-').collect();
    groups.iter().map(|g| g.len()).eq([8, 4, 4, 4, 12])
        && groups.iter().all(|g| {
            g.bytes()
                .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
        })
}

#[test]
fn guid_has_the_fmi_format_and_uuid_version_8() {
    let g = TEST.guid();
    assert!(is_guid(&g), "{g}");
    assert_eq!(&g[15..16], "8", "version nibble: {g}");
    assert!("89ab".contains(&g[20..21]), "variant: {g}");
}

#[test]
fn guid_is_deterministic_and_distinguishes_models() {
    assert_eq!(TEST.guid(), TEST.guid());
    // A copy of the same tables at another address: same content, same GUID (this goes
    // through the hash, not the cache).
    let copy = ModelDescription {
        info: Box::leak(Box::new(*TEST.info)),
        variables: Vec::leak(TEST.variables.to_vec()),
    };
    assert_eq!(copy.guid(), TEST.guid());
    assert_ne!(MINIMAL.guid(), TEST.guid());
}

#[test]
fn guid_is_the_hash_of_the_xml_without_it() {
    use sha2::{Digest, Sha256};
    let without = TEST.render(None);
    assert!(!without.contains("guid="));
    let digest = Sha256::digest(without.as_bytes());
    let hex: String = digest[..4].iter().map(|b| format!("{b:02x}")).collect();
    assert_eq!(&TEST.guid()[1..9], hex);
    // And to_xml is that XML with the GUID added, nothing else.
    let with = TEST.to_xml();
    assert_eq!(
        with.replace(&format!(" guid=\"{}\"", TEST.guid()), ""),
        without
    );
}

#[test]
fn changing_any_attribute_changes_the_guid() {
    let base = TEST.guid();
    let variants: Vec<(&str, ModelDescription)> = vec![
        ("name", with_variable(0, |v| v.name = "mass2")),
        ("value reference", with_variable(0, |v| v.vr = 12)),
        ("description", with_variable(0, |v| v.description = "mass")),
        ("unit", with_variable(0, |v| v.unit = Some("N"))),
        ("min", with_variable(0, |v| v.min = Some(0.5))),
        ("max", with_variable(0, |v| v.max = None)),
        (
            "start",
            with_variable(0, |v| v.start = Start::Real(1.5000000000000002)),
        ),
        (
            "variability",
            with_variable(0, |v| v.variability = crate::Variability::Tunable),
        ),
        (
            "initial",
            with_variable(12, |v| v.initial = Some(Initial::Calculated)),
        ),
        (
            "boolean start",
            with_variable(4, |v| v.start = Start::Boolean(false)),
        ),
        (
            "dependencies",
            with_variable(8, |v| v.depends_on = &["force"]),
        ),
        (
            "initial dependencies",
            with_variable(7, |v| v.initial_depends_on = Some(&[&["mass"]])),
        ),
        ("model name", with_info(|i| i.model_name = "Other")),
        ("identifier", with_info(|i| i.model_identifier = "Other")),
        ("version", with_info(|i| i.version = "1.2.4")),
        ("stop time", with_info(|i| i.default_stop_time = 11.0)),
        ("step size", with_info(|i| i.default_step_size = 2e-3)),
        ("log categories", with_info(|i| i.log_categories = &[])),
    ];
    let mut seen = vec![base.clone()];
    for (what, md) in variants {
        let g = md.guid();
        assert!(
            !seen.contains(&g),
            "changing the {what} left the GUID unchanged"
        );
        seen.push(g);
    }
}

#[test]
fn repeated_guid_calls_are_cheap() {
    let _ = TEST.guid();
    let n = 10_000;
    let start = std::time::Instant::now();
    for _ in 0..n {
        std::hint::black_box(TEST.guid());
    }
    let per_call = start.elapsed() / n;
    // A cached call is a lock and a 38-byte copy (well under a microsecond); 20 µs leaves
    // room for an unoptimized build on a busy machine and still catches a re-hash per call.
    assert!(per_call.as_micros() < 20, "{per_call:?} per call");
}
