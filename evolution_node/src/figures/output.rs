//! Writing one figure to both SVG and PNG.

use super::{FigureError, font};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Result of drawing on a backend `DB`.
pub(super) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// A figure that can draw itself on any plotters backend.
pub(super) trait Figure {
    /// Width and height in pixels (SVG user units).
    fn size(&self) -> (u32, u32);
    /// Draws the whole figure on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Writes `<stem>.svg` and `<stem>.png`.
pub(super) fn write(stem: &Path, figure: &impl Figure) -> Result<(), FigureError> {
    font::ensure_registered()?;
    let svg = with_extension(stem, "svg");
    render(
        &svg,
        SVGBackend::new(&svg, figure.size()).into_drawing_area(),
        figure,
    )?;
    let png = with_extension(stem, "png");
    render(
        &png,
        BitMapBackend::new(&png, figure.size()).into_drawing_area(),
        figure,
    )
}

fn render<DB: DrawingBackend>(
    path: &Path,
    root: DrawingArea<DB, Shift>,
    figure: &impl Figure,
) -> Result<(), FigureError> {
    let drawn = root
        .fill(&WHITE)
        .and_then(|()| figure.draw(&root))
        .and_then(|()| root.present());
    drawn.map_err(|e| FigureError::Drawing {
        path: path.to_owned(),
        message: e.to_string(),
    })
}

fn with_extension(stem: &Path, extension: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(extension);
    PathBuf::from(name)
}
