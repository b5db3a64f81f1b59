//! C_target against the evaluation budget, one panel per team size (Fig. 3).

use super::chart::{LEGEND_LINE, draw_axes, draw_legend, legend_line, panel_chart};
use super::output::{self, DrawResult, Panel, PanelRow};
use super::{FigureError, palette};
use evolution::statistics::Summary;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// The post-evaluation of one team size S: C_target per budget and strategy.
#[derive(Debug, Clone, PartialEq)]
pub struct BudgetPanel {
    /// The team size S.
    pub team_size: u32,
    /// The evaluation budgets Ẽ, increasing (MODEL.md §9: 10 … 5000).
    pub budgets: Vec<u32>,
    /// The generalists' C_target summary per budget.
    pub generalist: Vec<Summary>,
    /// The specialists' C_target summary per budget.
    pub specialist: Vec<Summary>,
    /// The break-even budget, drawn as a dashed line when there is one.
    pub break_even: Option<u32>,
}

/// Ticks of the log budget axis, where they fall inside the data's range.
const BUDGET_TICKS: [f64; 9] = [
    10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0,
];

/// Draws one panel per team size: median line and interquartile band of each
/// strategy (generalist blue, specialist orange) over a log budget axis, and
/// the break-even budget as a black dashed line; writes `<path_stem>.svg` and
/// `.png`.
pub fn budget_panels(path_stem: &Path, panels: &[BudgetPanel]) -> Result<(), FigureError> {
    if panels.is_empty() {
        return Err(FigureError::Data("no budget panels".into()));
    }
    panels.iter().try_for_each(validate)?;
    output::write(
        path_stem,
        &PanelRow {
            panels,
            panel_size: (PANEL_WIDTH, HEIGHT),
        },
    )
}

fn validate(panel: &BudgetPanel) -> Result<(), FigureError> {
    let n = panel.budgets.len();
    let what = format!("S={}", panel.team_size);
    if n < 2 || panel.generalist.len() != n || panel.specialist.len() != n {
        return Err(FigureError::Data(format!(
            "{what}: {n} budgets (need 2 or more), {} generalist and {} specialist summaries",
            panel.generalist.len(),
            panel.specialist.len()
        )));
    }
    if panel.budgets[0] == 0 || panel.budgets.windows(2).any(|b| b[0] >= b[1]) {
        return Err(FigureError::Data(format!(
            "{what}: budgets must be positive and increasing"
        )));
    }
    let values = panel.generalist.iter().chain(&panel.specialist);
    if values
        .flat_map(|s| [s.q1, s.median, s.q3])
        .any(|v| !v.is_finite())
    {
        return Err(FigureError::Data(format!("{what}: non-finite C_target")));
    }
    Ok(())
}

const PANEL_WIDTH: u32 = 440;
const HEIGHT: u32 = 400;

impl Panel for BudgetPanel {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        draw_panel(area, self)
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &BudgetPanel,
) -> DrawResult<DB> {
    let first = f64::from(panel.budgets[0]);
    let last = f64::from(*panel.budgets.last().unwrap_or(&panel.budgets[0]));
    let top = panel
        .generalist
        .iter()
        .chain(&panel.specialist)
        .map(|s| s.q3)
        .fold(1.0_f64, f64::max)
        * 1.1;
    let ticks: Vec<f64> = BUDGET_TICKS
        .into_iter()
        .filter(|t| (first..=last).contains(t))
        .collect();
    let mut chart = panel_chart(area, &format!("S = {}", panel.team_size), 48)
        .build_cartesian_2d((first..last).log_scale().with_key_points(ticks), 0.0..top)?;
    draw_axes(&mut chart, "evaluation budget Ẽ", "C_target")?;
    let budgets: Vec<f64> = panel.budgets.iter().map(|&b| f64::from(b)).collect();
    for (name, colour, summaries) in [
        ("generalist", palette::GENERALIST, &panel.generalist),
        ("specialist", palette::SPECIALIST, &panel.specialist),
    ] {
        let upper = budgets.iter().zip(summaries).map(|(&b, s)| (b, s.q3));
        let lower = budgets.iter().zip(summaries).map(|(&b, s)| (b, s.q1));
        let band: Vec<(f64, f64)> = upper.chain(lower.rev()).collect();
        chart.draw_series(std::iter::once(Polygon::new(
            band,
            colour.mix(0.25).filled(),
        )))?;
        let medians = budgets.iter().zip(summaries).map(|(&b, s)| (b, s.median));
        chart
            .draw_series(LineSeries::new(medians, colour.stroke_width(2)))?
            .label(name)
            .legend(legend_line(colour, LEGEND_LINE));
    }
    if let Some(budget) = panel.break_even {
        let x = f64::from(budget);
        chart
            .draw_series(DashedLineSeries::new(
                [(x, 0.0), (x, top)],
                7,
                5,
                BLACK.stroke_width(2),
            ))?
            .label(format!("break-even Ẽ = {budget}"))
            .legend(legend_line(BLACK, LEGEND_LINE));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}
