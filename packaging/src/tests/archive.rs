//! The archive is a reproducible zip with the FMI layout.
use std::io::{Cursor, Read};

use zip::ZipArchive;

use crate::archive::{Entry, platform, write_atomically, zip_bytes};

fn entries() -> Vec<Entry> {
    vec![
        Entry {
            name: "modelDescription.xml".into(),
            data: b"<xml/>".to_vec(),
            executable: false,
        },
        Entry {
            name: "binaries/linux64/M.so".into(),
            data: (0..=255u8).cycle().take(100_000).collect(),
            executable: true,
        },
        Entry {
            name: "documentation/index.html".into(),
            data: b"<html/>".to_vec(),
            executable: false,
        },
    ]
}

#[test]
fn same_inputs_give_the_same_bytes_whatever_the_order() {
    // No timestamp comes from the clock: the next test pins every entry's time to the zip
    // epoch, so waiting here for the clock to move would prove nothing more.
    let a = zip_bytes(entries()).unwrap();
    let mut reversed = entries();
    reversed.reverse();
    let b = zip_bytes(reversed).unwrap();
    assert_eq!(a, b);
}

#[test]
fn entries_are_sorted_with_directories_fixed_times_and_modes() {
    let bytes = zip_bytes(entries()).unwrap();
    let mut zip = ZipArchive::new(Cursor::new(bytes)).unwrap();
    let names: Vec<String> = (0..zip.len())
        .map(|i| zip.by_index(i).unwrap().name().unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        [
            "binaries/",
            "binaries/linux64/",
            "binaries/linux64/M.so",
            "documentation/",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    for i in 0..zip.len() {
        let file = zip.by_index(i).unwrap();
        let t = file.last_modified().unwrap();
        assert_eq!(
            (t.year(), t.month(), t.day(), t.hour(), t.minute()),
            (1980, 1, 1, 0, 0)
        );
        assert!(
            file.extra_data().is_none_or(|d| d.is_empty()),
            "{}",
            file.name().unwrap()
        );
        let mode = file.unix_mode().unwrap() & 0o777;
        let expected = if file.is_dir() || file.name().unwrap().ends_with(".so") {
            0o755
        } else {
            0o644
        };
        assert_eq!(mode, expected, "{}", file.name().unwrap());
    }
}

#[test]
fn contents_read_back_exactly_and_are_compressed() {
    let bytes = zip_bytes(entries()).unwrap();
    let mut zip = ZipArchive::new(Cursor::new(bytes.clone())).unwrap();
    for e in entries() {
        let mut data = Vec::new();
        zip.by_name(&e.name)
            .unwrap()
            .read_to_end(&mut data)
            .unwrap();
        assert_eq!(data, e.data, "{}", e.name);
    }
    // The periodic 100 kB library compresses to a small fraction.
    assert!(bytes.len() < 20_000, "{} bytes", bytes.len());
}

#[test]
fn duplicate_entries_are_refused() {
    let mut e = entries();
    e.push(Entry {
        name: "modelDescription.xml".into(),
        data: vec![],
        executable: false,
    });
    assert!(zip_bytes(e).unwrap_err().contains("duplicate"));
}

#[test]
fn archives_are_replaced_atomically() {
    let dir = super::model::scratch_dir("atomic");
    let path = dir.join("M.fmu");
    write_atomically(&path, b"first").unwrap();
    write_atomically(&path, b"second").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"second");
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(left.len(), 1, "no partial file left behind");
}

#[test]
fn this_machine_is_linux64() {
    assert_eq!(platform(), Ok(("linux64", "so")));
}
