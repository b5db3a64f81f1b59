//! Figures of the paper, drawn with plotters, each written as `<stem>.svg`
//! and `<stem>.png` from plain data:
//! - [`fitness_curves`]: best fitness over generations (the paper's Fig. 2);
//! - [`budget_panels`]: C_target against the evaluation budget (Fig. 3);
//! - [`trajectories`]: robots' y over time in single trials (appendix A);
//! - [`significance_grid`]: Holm-adjusted significance per S and budget
//!   (appendix B).
//!
//! plotters draws the SVG; resvg rasterises that SVG to the PNG, so both
//! show the same figure. Both need a TrueType font (plotters to measure text
//! for the layout, resvg to draw it): DejaVu Sans, embedded in the crate, or
//! the file named by [`FONT_ENV`]. No system library or font is needed. The SVG names the family `sans-serif` and lets its
//! viewer pick the face.

mod budget;
mod chart;
mod error;
mod fitness;
pub mod font;
mod output;
mod palette;
mod significance;
mod trajectory;

pub use budget::{BudgetPanel, budget_panels};
pub use error::FigureError;
pub use fitness::{FitnessSeries, fitness_curves};
pub use font::FONT_ENV;
pub use significance::significance_grid;
pub use trajectory::{RobotTrack, TrajectoryPanel, trajectories};

#[cfg(test)]
mod tests;
