//! The significance grid over team sizes and budgets (appendix B).

use super::output::{self, DrawResult, Figure};
use super::{FigureError, palette};
use evolution::statistics::SIGNIFICANCE_LEVEL;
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

/// Narrowest figure: room for the legend whatever the number of budgets.
const MIN_WIDTH: u32 = 560;

impl Figure for SignificanceFigure<'_> {
    fn size(&self) -> (u32, u32) {
        let width = SIDE_MARGIN + 20 + CELL * self.budgets.len() as u32;
        let height = LEGEND_HEIGHT + BOTTOM + 12 + CELL * self.team_sizes.len() as u32;
        (width.max(MIN_WIDTH), height)
    }

    // Cells and labels are placed in pixels: a grid needs no axis arithmetic, and
    // plotters' segmented ranges degenerate for a single row or column.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (legend, grid) = root.split_vertically(LEGEND_HEIGHT);
        draw_legend(&legend)?;
        let label_style = TextStyle::from(palette::text(12.0));
        let desc_style = TextStyle::from(palette::text(15.0));
        let (cell, top, left) = (CELL as i32, 6, SIDE_MARGIN as i32);
        let rows = self.team_sizes.len() as i32;
        let centred = |text: &str, style: &TextStyle, (x, y): (i32, i32)| -> DrawResult<DB> {
            let (w, h) = grid.estimate_text_size(text, style)?;
            grid.draw(&Text::new(
                text.to_string(),
                (x - w as i32 / 2, y - h as i32 / 2),
                style.clone(),
            ))
        };
        // The smallest S at the bottom, as on a y axis.
        for (row, (s, ps)) in self
            .team_sizes
            .iter()
            .zip(self.p_values_adjusted)
            .enumerate()
        {
            let y = top + cell * (rows - 1 - row as i32);
            centred(&s.to_string(), &label_style, (left - 16, y + cell / 2))?;
            for (column, &p) in ps.iter().enumerate() {
                let colour = if p < SIGNIFICANCE_LEVEL {
                    palette::SIGNIFICANT
                } else {
                    palette::NOT_SIGNIFICANT
                };
                let x = left + cell * column as i32;
                let inset = [
                    (x + CELL_GAP, y + CELL_GAP),
                    (x + cell - CELL_GAP, y + cell - CELL_GAP),
                ];
                grid.draw(&Rectangle::new(inset, colour.filled()))?;
            }
        }
        let bottom = top + cell * rows;
        for (column, budget) in self.budgets.iter().enumerate() {
            let x = left + cell * column as i32 + cell / 2;
            centred(&budget.to_string(), &label_style, (x, bottom + 12))?;
        }
        let grid_centre = left + cell * self.budgets.len() as i32 / 2;
        centred(
            "evaluation budget Ẽ",
            &desc_style,
            (grid_centre, bottom + 36),
        )?;
        centred("S", &desc_style, (left - 50, top + cell * rows / 2))?;
        Ok(())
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
