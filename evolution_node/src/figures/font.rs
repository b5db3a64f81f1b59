//! The font of the figures' text: plotters measures text with it (for
//! layout) and resvg draws the PNG's text with it.

use super::FigureError;
use plotters::style::FontStyle;
use resvg::usvg::fontdb;
use std::path::PathBuf;
use std::sync::OnceLock;

/// Font files tried in order for the figures' text; the first is Debian's
/// and Ubuntu's `fonts-dejavu-core`, the others common elsewhere.
pub const FONT_CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
];

/// Environment variable naming a TrueType/OpenType file to use instead.
pub const FONT_ENV: &str = "EVOLUTION_FIGURE_FONT";

/// The generic family the figures ask for; the SVG names it, and the PNG
/// renderer maps it to the loaded font.
pub(super) const FAMILY: &str = "sans-serif";

/// A font file loaded for the whole process.
pub(super) struct Font {
    /// The file's bytes.
    pub bytes: &'static [u8],
    /// The family name inside the file, e.g. "DejaVu Sans".
    pub family: String,
}

/// Loads the font and registers it with plotters, once per process; later
/// calls return the first call's outcome.
pub(super) fn load() -> Result<&'static Font, FigureError> {
    static FONT: OnceLock<Result<Font, String>> = OnceLock::new();
    FONT.get_or_init(read_and_register)
        .as_ref()
        .map_err(|e| FigureError::Font(e.clone()))
}

fn read_and_register() -> Result<Font, String> {
    let path: PathBuf = match std::env::var_os(FONT_ENV) {
        Some(path) => path.into(),
        None => FONT_CANDIDATES
            .iter()
            .map(PathBuf::from)
            .find(|path| path.is_file())
            .ok_or_else(|| format!("none of {FONT_CANDIDATES:?} exists"))?,
    };
    let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    // plotters keeps fonts for the whole process, by 'static reference.
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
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
