//! Why a figure could not be written.

use std::path::PathBuf;
use thiserror::Error;

/// Why a figure could not be written.
#[derive(Debug, Error)]
pub enum FigureError {
    /// No font file for the PNG text was found or it could not be read.
    #[error("no usable font: {0} (install fonts-dejavu-core or set EVOLUTION_FIGURE_FONT)")]
    Font(String),
    /// The data cannot be drawn (empty, mismatched lengths, not finite).
    #[error("invalid figure data: {0}")]
    Data(String),
    /// A figure file could not be written.
    #[error("cannot write {path}")]
    Io {
        /// The file being written.
        path: PathBuf,
        /// Why it failed.
        source: std::io::Error,
    },
    /// Drawing the SVG or rasterising it to PNG failed.
    #[error("drawing {path}: {message}")]
    Drawing {
        /// The file being written.
        path: PathBuf,
        /// The backend's description of the failure.
        message: String,
    },
}
