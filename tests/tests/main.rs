//! The cross-process tests, one binary (one link of the DDS stack): a module per file
//! of `tests/tests/`, named after it, so `cargo test --workspace --test integration
//! lockstep::` runs one file's tests (but wheel_commands.rs, which runs alone). Their helpers are the library of this crate
//! (`integration_tests`); every DDS test's domain is its table `domains`, since the
//! tests of one binary run side by side.

mod bag_play;
mod bags;
mod cmd_vel;
mod colcon;
mod distributed;
mod docs;
mod endpoints;
mod foreign_dds;
mod golden_bytes;
mod lockstep;
mod malformed_cdr;
mod rclpy_peers;
mod research_software;
mod security;
mod trial_script;
mod type_hashes;
// wheel_commands.rs is a binary of its own (Cargo.toml says why).
mod worker_batches;
mod worker_faults;
