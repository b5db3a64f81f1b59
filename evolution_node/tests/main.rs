//! The integration tests of `evolution_node`, one binary (one link): a module per
//! file of `tests/`, named after it, so `cargo test -p evolution_node --test
//! integration faults::` runs one file's tests.

mod support;

mod archive;
mod archive_in_process;
mod command_line;
mod disk_full;
mod faults;
mod integrity;
mod reevaluation;
mod resume_after_kill;
mod slurm;
