//! The frame the figures' panels share: caption and label areas, axes, legend.

use super::output::DrawResult;
use super::palette;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;

/// Margin around a panel's chart, in pixels.
const MARGIN: u32 = 12;
/// Height of the x axis's label area, in pixels.
const X_LABEL_AREA: u32 = 42;
/// Length of a legend's line sample, in pixels.
pub(super) const LEGEND_LINE: i32 = 22;

/// A chart builder on `area` with the panel's `caption` as its bold title, the
/// panel margin and label areas (`y_label_area` pixels wide for the y axis).
pub(super) fn panel_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    y_label_area: u32,
) -> ChartBuilder<'a, 'static, DB> {
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(caption, palette::title(20.0))
        .margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(y_label_area);
    builder
}

/// Draws the axes of a chart of numbers with the grid's major lines only: the
/// axes' descriptions, x ticks as whole numbers, y ticks by
/// [`palette::axis_number`].
pub(super) fn draw_axes<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    x_desc: &str,
    y_desc: &str,
) -> DrawResult<DB>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(palette::text(13.0))
        .axis_desc_style(palette::text(15.0))
        .y_label_formatter(&|v| palette::axis_number(*v))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .light_line_style(WHITE)
        .draw()
}

/// A legend's sample of a line in `colour`, `length` pixels long.
pub(super) fn legend_line(
    colour: RGBColor,
    length: i32,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new([(x, y), (x + length, y)], colour.stroke_width(2))
}

/// Draws the legend of the labelled series at `position`, in a light box.
pub(super) fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .position(position)
        .label_font(palette::text(14.0))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
}
