//! Colours and text styles shared by the figures.

use super::font::FAMILY;
use plotters::style::{FontDesc, FontFamily, FontStyle, IntoFont, RGBColor};

/// The generalist strategy (matplotlib's `tab:blue`, as in the paper).
pub(super) const GENERALIST: RGBColor = RGBColor(0x1f, 0x77, 0xb4);
/// The specialist strategy (`tab:orange`).
pub(super) const SPECIALIST: RGBColor = RGBColor(0xff, 0x7f, 0x0e);
/// Droppers in trajectory plots (pink, as the paper's appendix A).
pub(super) const DROPPER: RGBColor = RGBColor(0xe3, 0x77, 0xc2);
/// Collectors in trajectory plots (orange).
pub(super) const COLLECTOR: RGBColor = SPECIALIST;
/// Not significant (p ≥ 0.05).
pub(super) const NOT_SIGNIFICANT: RGBColor = RGBColor(0xbd, 0xbd, 0xbd);
/// Significant (p < 0.05): violet.
pub(super) const SIGNIFICANT: RGBColor = RGBColor(0x7b, 0x3f, 0xa0);

/// One colour per team size, in order (matplotlib's tab10 without the
/// strategy colours blue and orange).
pub(super) const SERIES: [RGBColor; 6] = [
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0x17, 0xbe, 0xcf),
    RGBColor(0x7f, 0x7f, 0x7f),
];

/// The text style of the given size.
pub(super) fn text(size: f64) -> FontDesc<'static> {
    (FontFamily::Name(FAMILY), size).into_font()
}

/// The bold text style of the given size, for panel titles.
pub(super) fn title(size: f64) -> FontDesc<'static> {
    (FontFamily::Name(FAMILY), size, FontStyle::Bold).into_font()
}

/// An axis tick label: whole numbers without decimals, others with one, so that a
/// small range (fitness 0..2) does not read "0 0 1 1 2".
pub(super) fn axis_number(value: f64) -> String {
    if value.fract() == 0.0 {
        format!("{value:.0}")
    } else {
        format!("{value:.1}")
    }
}
