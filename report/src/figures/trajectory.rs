//! The y coordinate over time of every robot of single trials (appendix A).

use super::chart::{LEGEND_LINE, draw_legend, legend_line, panel_chart};
use super::output::{self, DrawResult, Panel, PanelRow};
use super::{FigureError, palette};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use simulation::arena::{ARENA_LENGTH, Area};
use std::path::Path;

/// One robot's y coordinate over one trial.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotTrack {
    /// The robot's role: "generalist", "dropper" or "collector" get the
    /// paper's blue, pink and orange; any other label a colour of its own.
    pub role_label: String,
    /// Simulation times, seconds, increasing.
    pub times: Vec<f64>,
    /// The robot's centre's y coordinate at each time, metres.
    pub ys: Vec<f64>,
}

/// One trial: a title and the tracks of all its robots.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPanel {
    /// The panel's title, e.g. "generalist (S = 4)".
    pub title: String,
    /// Every robot of the trial.
    pub robots: Vec<RobotTrack>,
}

/// Draws one panel per trial, y against time over the arena's areas (shaded
/// by their floor grey level and named), each robot in a shade of its role's
/// colour; writes `<path_stem>.svg` and `.png`.
pub fn trajectories(path_stem: &Path, panels: &[TrajectoryPanel]) -> Result<(), FigureError> {
    if panels.is_empty() {
        return Err(FigureError::Data("no trajectory panels".into()));
    }
    for panel in panels {
        for (i, robot) in panel.robots.iter().enumerate() {
            let what = format!("{}, robot {i}", panel.title);
            if robot.times.len() != robot.ys.len() || robot.times.len() < 2 {
                return Err(FigureError::Data(format!(
                    "{what}: {} times and {} ys (need 2 or more)",
                    robot.times.len(),
                    robot.ys.len()
                )));
            }
            if robot.times.iter().chain(&robot.ys).any(|v| !v.is_finite())
                || robot.times.windows(2).any(|t| t[0] >= t[1])
            {
                return Err(FigureError::Data(format!(
                    "{what}: non-finite or unordered samples"
                )));
            }
        }
    }
    output::write(
        path_stem,
        &PanelRow {
            panels,
            panel_size: (PANEL_WIDTH, HEIGHT),
        },
    )
}

const PANEL_WIDTH: u32 = 620;
const HEIGHT: u32 = 440;
/// Room right of each panel for the area names.
const AREA_NAME_WIDTH: u32 = 56;

impl Panel for TrajectoryPanel {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        draw_panel(area, self)
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &TrajectoryPanel,
) -> DrawResult<DB> {
    let t_end = panel
        .robots
        .iter()
        .filter_map(|r| r.times.last().copied())
        .fold(1.0_f64, f64::max);
    let t_start = panel
        .robots
        .iter()
        .map(|r| r.times[0])
        .fold(0.0_f64, f64::min);
    let mut chart = panel_chart(area, &panel.title, 48)
        .margin_right(AREA_NAME_WIDTH)
        .build_cartesian_2d(t_start..t_end, 0.0..ARENA_LENGTH)?;
    chart.draw_series(Area::ALL.map(|a| {
        let (low, high) = a.y_range();
        let level = (255.0 - 40.0 * a.floor_grey()).round() as u8;
        Rectangle::new(
            [(t_start, low), (t_end, high)],
            RGBColor(level, level, level).filled(),
        )
    }))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("y (m)")
        .label_style(palette::text(13.0))
        .axis_desc_style(palette::text(15.0))
        .x_label_formatter(&|t| format!("{t:.0}"))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .disable_mesh()
        .draw()?;
    let roles = RoleColours::new(&panel.robots);
    for (i, robot) in panel.robots.iter().enumerate() {
        let colour = roles.colour(i);
        let points = robot.times.iter().copied().zip(robot.ys.iter().copied());
        let series = chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
        if roles.first_of_role(i) {
            series
                .label(robot.role_label.as_str())
                .legend(legend_line(colour, LEGEND_LINE));
        }
    }
    // Area names right of the plot, level with each area's middle.
    let name_style = TextStyle::from(palette::text(13.0)).pos(Pos::new(HPos::Left, VPos::Center));
    let (base_x, base_y) = area.get_base_pixel();
    for a in Area::ALL {
        let (low, high) = a.y_range();
        let (x, y) = chart.backend_coord(&(t_end, (low + high) / 2.0));
        area.draw(&Text::new(
            a.name(),
            (x - base_x + 8, y - base_y),
            name_style.clone(),
        ))?;
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperRight)
}

/// Each robot's colour: its role's base colour, varied in lightness between
/// the robots of the same role so that their tracks can be told apart.
struct RoleColours {
    roles: Vec<String>,
    labels: Vec<String>,
}

impl RoleColours {
    fn new(robots: &[RobotTrack]) -> Self {
        let labels: Vec<String> = robots.iter().map(|r| r.role_label.clone()).collect();
        let mut roles: Vec<String> = Vec::new();
        for label in &labels {
            if !roles.contains(label) {
                roles.push(label.clone());
            }
        }
        Self { roles, labels }
    }

    fn first_of_role(&self, robot: usize) -> bool {
        !self.labels[..robot].contains(&self.labels[robot])
    }

    fn colour(&self, robot: usize) -> RGBColor {
        let label = &self.labels[robot];
        let base = match label.as_str() {
            "generalist" => palette::GENERALIST,
            "dropper" => palette::DROPPER,
            "collector" => palette::COLLECTOR,
            _ => {
                let role = self.roles.iter().position(|r| r == label).unwrap_or(0);
                palette::SERIES[role % palette::SERIES.len()]
            }
        };
        let same_role = self.labels.iter().filter(|l| *l == label).count();
        let rank = self.labels[..robot].iter().filter(|l| *l == label).count();
        // From 30 % darker to 30 % lighter across the role's robots.
        let t = if same_role > 1 {
            -0.3 + 0.6 * rank as f64 / (same_role - 1) as f64
        } else {
            0.0
        };
        shade(base, t)
    }
}

/// Mixes `colour` towards black (t < 0) or white (t > 0) by |t|.
fn shade(colour: RGBColor, t: f64) -> RGBColor {
    let target = if t < 0.0 { 0.0 } else { 255.0 };
    let mix = |c: u8| (f64::from(c) + (target - f64::from(c)) * t.abs()).round() as u8;
    RGBColor(mix(colour.0), mix(colour.1), mix(colour.2))
}
