//! Best fitness over generations, mean ± std over runs (the paper's Fig. 2).

use super::chart::{LEGEND_LINE, draw_axes, draw_legend, legend_line, panel_chart};
use super::output::{self, DrawResult, Panel, PanelRow};
use super::{FigureError, palette};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Best fitness per generation of one behaviour and team size, as mean and
/// standard deviation over the independent runs.
#[derive(Debug, Clone, PartialEq)]
pub struct FitnessSeries {
    /// The behaviour's name ("generalist", "dropper", "collector"); one panel
    /// per distinct name, in order of first appearance.
    pub behaviour: String,
    /// The team size S* the behaviour was evolved with; one line per S*.
    pub team_size: u32,
    /// Generation numbers (from 1), increasing.
    pub generations: Vec<u32>,
    /// Mean over runs of the generation's best fitness.
    pub mean: Vec<f64>,
    /// Standard deviation over runs of the generation's best fitness.
    pub std: Vec<f64>,
    /// The best genomes re-evaluated on fresh episodes, (generation, mean over runs),
    /// drawn dashed in the line's colour; empty when not re-evaluated.
    pub reevaluated: Vec<(u32, f64)>,
}

/// Draws one panel per behaviour with one line per team size (mean, the band
/// mean ± std, cut at fitness 0; dashed, the re-evaluated best where given) and writes `<path_stem>.svg` and `.png`.
pub fn fitness_curves(path_stem: &Path, series: &[FitnessSeries]) -> Result<(), FigureError> {
    for s in series {
        validate(s)?;
    }
    if series.is_empty() {
        return Err(FigureError::Data("no fitness series".into()));
    }
    let mut panels: Vec<BehaviourPanel> = Vec::new();
    for s in series {
        match panels.iter_mut().find(|p| p.behaviour == s.behaviour) {
            Some(panel) => panel.members.push(s),
            None => panels.push(BehaviourPanel {
                behaviour: &s.behaviour,
                members: vec![s],
            }),
        }
    }
    output::write(
        path_stem,
        &PanelRow {
            panels: &panels,
            panel_size: (PANEL_WIDTH, HEIGHT),
        },
    )
}

fn validate(s: &FitnessSeries) -> Result<(), FigureError> {
    let n = s.generations.len();
    let what = format!("{} S*={}", s.behaviour, s.team_size);
    if n == 0 || s.mean.len() != n || s.std.len() != n {
        return Err(FigureError::Data(format!(
            "{what}: {n} generations, {} means, {} stds",
            s.mean.len(),
            s.std.len()
        )));
    }
    if s.generations.windows(2).any(|g| g[0] >= g[1]) {
        return Err(FigureError::Data(format!(
            "{what}: generations not increasing"
        )));
    }
    if s.reevaluated
        .iter()
        .any(|(g, v)| !v.is_finite() || !s.generations.contains(g))
    {
        return Err(FigureError::Data(format!(
            "{what}: a re-evaluated point outside the generations or not finite"
        )));
    }
    if s.mean.iter().chain(&s.std).any(|v| !v.is_finite()) {
        return Err(FigureError::Data(format!("{what}: non-finite fitness")));
    }
    Ok(())
}

/// The panel of one behaviour: a line per team size.
struct BehaviourPanel<'a> {
    behaviour: &'a str,
    members: Vec<&'a FitnessSeries>,
}

const PANEL_WIDTH: u32 = 520;
const HEIGHT: u32 = 420;

impl Panel for BehaviourPanel<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        draw_panel(area, self.behaviour, &self.members)
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    behaviour: &str,
    members: &[&FitnessSeries],
) -> DrawResult<DB> {
    let first = members.iter().map(|s| s.generations[0]).min().unwrap_or(1);
    let last = members
        .iter()
        .filter_map(|s| s.generations.last().copied())
        .max()
        .unwrap_or(1);
    let top = members
        .iter()
        .flat_map(|s| {
            let reevaluated = s.reevaluated.iter().map(|&(_, m)| m);
            s.mean
                .iter()
                .zip(&s.std)
                .map(|(m, d)| m + d)
                .chain(reevaluated)
        })
        .fold(1.0_f64, f64::max);
    let mut chart = panel_chart(area, behaviour, 52).build_cartesian_2d(
        f64::from(first)..f64::from(last.max(first + 1)),
        0.0..top * 1.05,
    )?;
    draw_axes(&mut chart, "generation", "best fitness")?;
    for (i, s) in members.iter().enumerate() {
        let colour = palette::SERIES[i % palette::SERIES.len()];
        let generations = s.generations.iter().map(|&g| f64::from(g));
        let upper = generations
            .clone()
            .zip(&s.mean)
            .zip(&s.std)
            .map(|((g, m), d)| (g, m + d));
        let lower = generations
            .clone()
            .zip(&s.mean)
            .zip(&s.std)
            .map(|((g, m), d)| (g, (m - d).max(0.0)));
        let band: Vec<(f64, f64)> = upper.chain(lower.rev()).collect();
        chart.draw_series(std::iter::once(Polygon::new(
            band,
            colour.mix(0.2).filled(),
        )))?;
        chart
            .draw_series(LineSeries::new(
                generations.zip(s.mean.iter().copied()),
                colour.stroke_width(2),
            ))?
            .label(format!("S* = {}", s.team_size))
            .legend(legend_line(colour, LEGEND_LINE));
        if !s.reevaluated.is_empty() {
            chart
                .draw_series(DashedLineSeries::new(
                    s.reevaluated.iter().map(|&(g, m)| (f64::from(g), m)),
                    6,
                    4,
                    colour.stroke_width(2),
                ))?
                .label(format!("S* = {}, re-evaluated", s.team_size))
                .legend(legend_line(colour, 8));
        }
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}
