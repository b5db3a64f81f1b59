//! The integration tests of `msgs`, one binary (one link): a module per file of
//! `tests/`, named after it, so `cargo test -p msgs --test integration bag::` runs
//! one file's tests.

mod common;

mod bag;
mod bag_integrity;
mod golden;
mod ros2_client_encoding;
mod roundtrip;
mod schemas;
