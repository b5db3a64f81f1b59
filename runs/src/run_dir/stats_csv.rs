//! `stats.csv`: the statistics of every generation, for humans and spreadsheets.

use std::fmt::Write;

use evolution::ea::GenerationRecord;

/// The header line of `stats.csv`.
pub const STATS_HEADER: &str = "generation,best,mean,median,std,best_index";

/// The CSV text: a header [`STATS_HEADER`], then one row per generation; numbers in
/// Rust's shortest form that reads back to the same value.
pub fn stats_csv(generations: &[GenerationRecord]) -> String {
    let mut text = format!("{STATS_HEADER}\n");
    for g in generations {
        writeln!(
            text,
            "{},{},{},{},{},{}",
            g.generation, g.best, g.mean, g.median, g.std, g.best_index
        )
        .expect("writing to a String cannot fail");
    }
    text
}
