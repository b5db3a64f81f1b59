//! Writing one figure as SVG, and as PNG rasterised from that SVG, each atomically (a
//! kill or a full disk leaves the old file whole).

use msgs::atomic_file::write_atomically;

use super::FigureError;
use super::font::{self, Font};
use plotters::coord::Shift;
use plotters::prelude::*;
use resvg::{tiny_skia, usvg};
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

/// One panel of a figure whose panels stand side by side.
pub(super) trait Panel {
    /// Draws the panel on `area`.
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// A figure made of equal panels in one row, left to right.
pub(super) struct PanelRow<'a, P> {
    /// The panels, in order.
    pub panels: &'a [P],
    /// Width and height of each panel, pixels.
    pub panel_size: (u32, u32),
}

impl<P: Panel> Figure for PanelRow<'_, P> {
    fn size(&self) -> (u32, u32) {
        (
            self.panel_size.0 * self.panels.len() as u32,
            self.panel_size.1,
        )
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let areas = root.split_evenly((1, self.panels.len()));
        for (area, panel) in areas.iter().zip(self.panels) {
            panel.draw(area)?;
        }
        Ok(())
    }
}

/// Writes `<stem>.svg` and `<stem>.png`, the PNG drawn from the SVG by resvg
/// (anti-aliased, with the loaded font), so that both show the same figure.
pub(super) fn write(stem: &Path, figure: &impl Figure) -> Result<(), FigureError> {
    let font = font::load()?;
    let svg_path = with_extension(stem, "svg");
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, figure.size()).into_drawing_area();
        root.fill(&WHITE)
            .and_then(|()| figure.draw(&root))
            .and_then(|()| root.present())
            .map_err(|e| FigureError::Drawing {
                path: svg_path.clone(),
                message: e.to_string(),
            })?;
    }
    write_atomically(&svg_path, svg.as_bytes()).map_err(|source| FigureError::Io {
        path: svg_path,
        source,
    })?;
    let png_path = with_extension(stem, "png");
    let png = rasterise(&svg, font).map_err(|message| FigureError::Drawing {
        path: png_path.clone(),
        message,
    })?;
    write_atomically(&png_path, &png).map_err(|source| FigureError::Io {
        path: png_path,
        source,
    })
}

fn rasterise(svg: &str, font: &Font) -> Result<Vec<u8>, String> {
    let mut options = usvg::Options::default();
    let fonts = options.fontdb_mut();
    fonts.load_font_data(font.bytes.to_vec());
    fonts.set_sans_serif_family(font.family.clone());
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| format!("cannot allocate a {size:?} image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| e.to_string())
}

fn with_extension(stem: &Path, extension: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(extension);
    PathBuf::from(name)
}
