//! A test-only model: the first-order lag of [`first_order`]. fmi_export's integration tests
//! export it into their own binaries; the thin crate `cdylib/` exports it as a shared
//! library, which its tests load through `fmi_host` like a real host would.

pub mod first_order;
