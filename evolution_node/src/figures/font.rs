//! The font that plotters' pure-Rust text renderer (`ab_glyph`) draws with.

use super::FigureError;
use plotters::style::FontStyle;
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

/// The family name the figures ask for.
pub(super) const FAMILY: &str = "sans-serif";

/// Registers the font with plotters once per process; later calls return the
/// first call's outcome.
pub(super) fn ensure_registered() -> Result<(), FigureError> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(register)
        .clone()
        .map_err(FigureError::Font)
}

fn register() -> Result<(), String> {
    let path = match std::env::var_os(FONT_ENV) {
        Some(path) => path.into(),
        None => FONT_CANDIDATES
            .iter()
            .map(std::path::PathBuf::from)
            .find(|path| path.is_file())
            .ok_or_else(|| format!("none of {FONT_CANDIDATES:?} exists"))?,
    };
    let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    // plotters keeps fonts for the whole process, by 'static reference.
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    for style in [FontStyle::Normal, FontStyle::Bold] {
        plotters::style::register_font(FAMILY, style, bytes)
            .map_err(|_| format!("{}: not a TrueType/OpenType font", path.display()))?;
    }
    Ok(())
}
