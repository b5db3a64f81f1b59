//! The font of the figures' text: plotters measures text with it (for
//! layout) and resvg draws the PNG's text with it.

use super::FigureError;
use plotters::style::FontStyle;
use resvg::usvg::fontdb;
use std::path::PathBuf;
use std::sync::OnceLock;

/// DejaVu Sans 2.37, shipped with the crate (licence in `assets/`), so figures need no
/// system font and come out the same bytes on every machine.
const EMBEDDED_FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Environment variable naming a TrueType/OpenType file to use instead of the
/// embedded DejaVu Sans.
pub const FONT_ENV: &str = "EVOLUTION_FIGURE_FONT";

/// The generic family the figures ask for; the SVG names it, and the PNG
/// renderer maps it to the loaded font.
pub(super) const FAMILY: &str = "sans-serif";

/// A font file loaded for the whole process.
pub struct Font {
    /// The file's bytes.
    pub bytes: &'static [u8],
    /// The family name inside the file, e.g. "DejaVu Sans".
    pub family: String,
}

/// Loads the font and registers it with plotters, once per process; later
/// calls return the first call's outcome.
pub fn load() -> Result<&'static Font, FigureError> {
    static FONT: OnceLock<Result<Font, String>> = OnceLock::new();
    FONT.get_or_init(read_and_register)
        .as_ref()
        .map_err(|e| FigureError::Font(e.clone()))
}

fn read_and_register() -> Result<Font, String> {
    let (path, bytes): (PathBuf, &'static [u8]) = match std::env::var_os(FONT_ENV) {
        Some(path) => {
            let path = PathBuf::from(path);
            let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            // plotters keeps fonts for the whole process, by 'static reference.
            (path, Box::leak(bytes.into_boxed_slice()))
        }
        None => (PathBuf::from("embedded DejaVuSans.ttf"), EMBEDDED_FONT),
    };
    let not_a_font = || format!("{}: not a TrueType/OpenType font", path.display());
    for style in [FontStyle::Normal, FontStyle::Bold] {
        plotters::style::register_font(FAMILY, style, bytes).map_err(|_| not_a_font())?;
    }
    let mut db = fontdb::Database::new();
    db.load_font_data(bytes.to_vec());
    let family = db
        .faces()
        .next()
        .and_then(|face| face.families.first())
        .map(|(name, _)| name.clone())
        .ok_or_else(not_a_font)?;
    Ok(Font { bytes, family })
}
