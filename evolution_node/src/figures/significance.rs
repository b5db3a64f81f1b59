//! The significance grid over team sizes and budgets (appendix B).

use super::output::{self, DrawResult, Figure};
use super::{FigureError, palette};
use crate::statistics::SIGNIFICANCE_LEVEL;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Draws a grid of cells, one row per team size S and one column per budget
/// Ẽ, violet where the Holm-adjusted p-value `p_values_adjusted[row][column]`
/// is below [`SIGNIFICANCE_LEVEL`] and grey otherwise; writes
/// `<path_stem>.svg` and `.png`.
pub fn significance_grid(
    path_stem: &Path,
    team_sizes: &[u32],
    budgets: &[u32],
    p_values_adjusted: &[Vec<f64>],
) -> Result<(), FigureError> {
    if team_sizes.is_empty() || budgets.is_empty() {
        return Err(FigureError::Data("no team sizes or no budgets".into()));
    }
    if p_values_adjusted.len() != team_sizes.len() {
        return Err(FigureError::Data(format!(
            "{} rows of p-values for {} team sizes",
            p_values_adjusted.len(),
            team_sizes.len()
        )));
    }
    for (row, s) in p_values_adjusted.iter().zip(team_sizes) {
        if row.len() != budgets.len() || row.iter().any(|p| !(0.0..=1.0).contains(p)) {
            return Err(FigureError::Data(format!(
                "S={s}: need {} p-values in [0, 1], got {:?}",
                budgets.len(),
                row
            )));
        }
    }
    output::write(
        path_stem,
        &SignificanceFigure {
            team_sizes,
            budgets,
            p_values_adjusted,
        },
    )
}

struct SignificanceFigure<'a> {
    team_sizes: &'a [u32],
    budgets: &'a [u32],
    p_values_adjusted: &'a [Vec<f64>],
}

const CELL: u32 = 38;
/// Half the white gap between neighbouring cells, pixels.
const CELL_GAP: i32 = 2;
const LEGEND_HEIGHT: u32 = 44;
const SIDE_MARGIN: u32 = 20 + 60;
const BOTTOM: u32 = 50;

impl Figure for SignificanceFigure<'_> {
    fn size(&self) -> (u32, u32) {
        let width = SIDE_MARGIN + 20 + CELL * self.budgets.len() as u32;
        let height = LEGEND_HEIGHT + BOTTOM + 12 + CELL * self.team_sizes.len() as u32;
        (width, height)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (legend, grid) = root.split_vertically(LEGEND_HEIGHT);
        draw_legend(&legend)?;
        let columns = self.budgets.len();
        let rows = self.team_sizes.len();
        let mut chart = ChartBuilder::on(&grid)
            .margin_left(20)
            .margin_right(20)
            .margin_top(6)
            .margin_bottom(6)
            .x_label_area_size(BOTTOM)
            .y_label_area_size(60)
            // plotters counts an integer range's end as a value: 0..n − 1 has n.
            .build_cartesian_2d(
                (0..columns - 1).into_segmented(),
                (0..rows - 1).into_segmented(),
            )?;
        let budget_label = |v: &SegmentValue<usize>| label(self.budgets, v);
        let size_label = |v: &SegmentValue<usize>| label(self.team_sizes, v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("evaluation budget Ẽ")
            .y_desc("S")
            .label_style(palette::text(12.0))
            .axis_desc_style(palette::text(15.0))
            .axis_style(WHITE)
            .x_labels(columns)
            .y_labels(rows)
            .x_label_formatter(&budget_label)
            .y_label_formatter(&size_label)
            .draw()?;
        // Cells in pixels, inset so that white gaps separate them.
        let (base_x, base_y) = grid.get_base_pixel();
        let pixel = |column: usize, row: usize| {
            let (x, y) =
                chart.backend_coord(&(SegmentValue::Exact(column), SegmentValue::Exact(row)));
            (x - base_x, y - base_y)
        };
        for (row, ps) in self.p_values_adjusted.iter().enumerate() {
            for (column, &p) in ps.iter().enumerate() {
                let colour = if p < SIGNIFICANCE_LEVEL {
                    palette::SIGNIFICANT
                } else {
                    palette::NOT_SIGNIFICANT
                };
                let (left, bottom) = pixel(column, row);
                let (right, top) = pixel(column + 1, row + 1);
                let inset = [
                    (left + CELL_GAP, top + CELL_GAP),
                    (right - CELL_GAP, bottom - CELL_GAP),
                ];
                grid.draw(&Rectangle::new(inset, colour.filled()))?;
            }
        }
        Ok(())
    }
}

/// The axis label of a cell's centre: the budget or team size it stands for.
fn label(values: &[u32], position: &SegmentValue<usize>) -> String {
    match position {
        SegmentValue::CenterOf(i) => values.get(*i).map_or(String::new(), u32::to_string),
        SegmentValue::Exact(_) | SegmentValue::Last => String::new(),
    }
}

fn draw_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
    let style = TextStyle::from(palette::text(14.0));
    let entries = [
        (palette::NOT_SIGNIFICANT, "not significant (p ≥ 0.05)"),
        (
            palette::SIGNIFICANT,
            "significant (p < 0.05), Holm-adjusted",
        ),
    ];
    let mut x = SIDE_MARGIN as i32;
    for (colour, label) in entries {
        area.draw(&Rectangle::new([(x, 14), (x + 18, 32)], colour.filled()))?;
        area.draw(&Text::new(label, (x + 26, 16), style.clone()))?;
        let (width, _) = area.estimate_text_size(label, &style)?;
        x += 26 + width as i32 + 30;
    }
    Ok(())
}
