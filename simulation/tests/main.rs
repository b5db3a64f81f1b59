//! The integration tests of `sim_node`, one binary (one link): a module per file of
//! `tests/`, named after it, so `cargo test -p simulation --test integration rules::`
//! runs one file's tests.

/// What the tests share with the benches (which include these files by path).
mod support {
    pub mod argos;
    pub mod genomes;
}

mod argos_scenes;
mod argos_sensors;
mod cli;
mod determinism;
mod properties;
mod rules;
