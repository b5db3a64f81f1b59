//! Every figure drawn from synthetic but realistic data: the files exist, are
//! valid SVG and PNG of the promised size, and the same data gives the same
//! bytes. Set `FIGURES_PREVIEW_DIR` to also keep copies there for looking at.

use super::*;
use evolution::statistics::{Summary, break_even};
use std::path::{Path, PathBuf};

/// MODEL.md §9's 27 evaluation budgets.
fn budgets() -> Vec<u32> {
    let mut budgets: Vec<u32> = (1..=9).map(|i| 10 * i).collect();
    budgets.extend((1..=9).map(|i| 100 * i));
    budgets.extend((0..=8).map(|i| 1000 + 500 * i));
    budgets
}

/// Saturating curves ending at the paper's last-generation means (MODEL.md §10),
/// with a spread that narrows as the runs converge.
fn fitness_series() -> Vec<FitnessSeries> {
    let finals = [
        (
            "generalist",
            5000,
            [(2, 8.4), (4, 14.0), (6, 20.0), (8, 26.0)],
        ),
        (
            "dropper",
            2500,
            [(1, 23.4), (2, 35.6), (3, 44.8), (4, 52.8)],
        ),
        (
            "collector",
            2500,
            [(1, 29.2), (2, 50.2), (3, 63.2), (4, 78.0)],
        ),
    ];
    let mut series = Vec::new();
    for (behaviour, generations, sizes) in finals {
        for (team_size, last) in sizes {
            let gens: Vec<u32> = (1..=generations).collect();
            let tau = f64::from(generations) / 8.0;
            let progress = |g: u32| 1.0 - (-f64::from(g) / tau).exp();
            series.push(FitnessSeries {
                behaviour: behaviour.to_string(),
                team_size,
                mean: gens.iter().map(|&g| last * progress(g)).collect(),
                std: gens
                    .iter()
                    .map(|&g| last * (0.04 + 0.12 * (1.0 - progress(g))))
                    .collect(),
                generations: gens,
                reevaluated: Vec::new(),
            });
        }
    }
    series
}

fn budget_panels_data() -> Vec<BudgetPanel> {
    let budgets = budgets();
    [(2, 8.0), (4, 14.0), (6, 20.0), (8, 26.0)]
        .into_iter()
        .map(|(team_size, plateau): (u32, f64)| {
            // Generalists rise fast to their plateau; specialists need twice
            // the budget per subtask but reach a higher one, more so for large S.
            let generalist_at = |b: f64| plateau * (1.0 - (-b / 150.0).exp());
            let specialist_at =
                |b: f64| plateau * (1.1 + 0.1 * f64::from(team_size)) * (1.0 - (-b / 700.0).exp());
            let summary = |median: f64| Summary {
                median,
                q1: 0.8 * median,
                q3: 1.15 * median,
            };
            let generalist: Vec<Summary> = budgets
                .iter()
                .map(|&b| summary(generalist_at(f64::from(b))))
                .collect();
            let specialist: Vec<Summary> = budgets
                .iter()
                .map(|&b| summary(specialist_at(f64::from(b))))
                .collect();
            let medians = |s: &[Summary]| s.iter().map(|s| s.median).collect::<Vec<_>>();
            let break_even =
                break_even(&budgets, &medians(&generalist), &medians(&specialist)).unwrap();
            BudgetPanel {
                team_size,
                budgets: budgets.clone(),
                generalist,
                specialist,
                break_even,
            }
        })
        .collect()
}

/// A triangle wave between `low` and `high` with the given period and phase.
fn shuttle(t: f64, low: f64, high: f64, period: f64, phase: f64) -> f64 {
    let u = ((t / period + phase) % 1.0) * 2.0;
    let w = if u < 1.0 { u } else { 2.0 - u };
    low + (high - low) * w
}

fn trajectory_panels() -> Vec<TrajectoryPanel> {
    let times: Vec<f64> = (0..=600).map(|tick| f64::from(tick) / 10.0).collect();
    let track = |role: &str, low: f64, high: f64, period: f64, phase: f64| RobotTrack {
        role_label: role.to_string(),
        times: times.clone(),
        ys: times
            .iter()
            .map(|&t| shuttle(t, low, high, period, phase))
            .collect(),
    };
    vec![
        TrajectoryPanel {
            title: "generalist (S = 4)".into(),
            robots: (0..4)
                .map(|i| {
                    track(
                        "generalist",
                        0.4,
                        5.6,
                        24.0 + 2.0 * f64::from(i),
                        0.25 * f64::from(i),
                    )
                })
                .collect(),
        },
        TrajectoryPanel {
            title: "specialist (S = 4)".into(),
            robots: vec![
                track("dropper", 2.2, 5.8, 16.0, 0.1),
                track("dropper", 2.5, 5.7, 18.0, 0.6),
                track("collector", 0.3, 1.8, 7.0, 0.3),
                track("collector", 0.2, 1.9, 8.0, 0.8),
            ],
        },
    ]
}

fn significance_data() -> (Vec<u32>, Vec<u32>, Vec<Vec<f64>>) {
    let budgets = budgets();
    let sizes = vec![2, 4, 6, 8];
    // Significant from a threshold budget on that falls with S, plus one
    // isolated significant cell as the paper's S = 6 shows.
    let p = [(2, 2500), (4, 800), (6, 100_000), (8, 60)]
        .iter()
        .map(|&(s, from)| {
            budgets
                .iter()
                .map(|&b| {
                    if b >= from || (s == 6 && b == 100) {
                        0.004
                    } else {
                        0.6
                    }
                })
                .collect()
        })
        .collect();
    (sizes, budgets, p)
}

/// Writes the figure twice under different stems and returns the SVG and
/// PNG bytes, asserting both renderings are identical.
fn render_twice(name: &str, draw: impl Fn(&Path) -> Result<(), FigureError>) -> (String, Vec<u8>) {
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join(format!("{name}_a"));
    let second = dir.path().join(format!("{name}_b"));
    draw(&first).unwrap();
    draw(&second).unwrap();
    let read = |stem: &Path, ext: &str| {
        std::fs::read(PathBuf::from(format!("{}.{ext}", stem.display()))).unwrap()
    };
    let (svg, png) = (read(&first, "svg"), read(&first, "png"));
    assert_eq!(
        svg,
        read(&second, "svg"),
        "{name}: SVG bytes differ between runs"
    );
    assert_eq!(
        png,
        read(&second, "png"),
        "{name}: PNG bytes differ between runs"
    );
    if let Some(preview) = std::env::var_os("FIGURES_PREVIEW_DIR") {
        let preview = PathBuf::from(preview);
        std::fs::create_dir_all(&preview).unwrap();
        std::fs::write(preview.join(format!("{name}.svg")), &svg).unwrap();
        std::fs::write(preview.join(format!("{name}.png")), &png).unwrap();
    }
    (String::from_utf8(svg).expect("SVG is UTF-8"), png)
}

/// The PNG signature and the width and height from its IHDR chunk.
fn png_size(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&png[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

fn assert_svg(svg: &str, size: (u32, u32), texts: &[&str]) {
    assert!(
        svg.contains(&format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1)),
        "{}",
        &svg[..200]
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    for text in texts {
        // plotters writes each text element's content on a line of its own.
        assert!(
            svg.contains(&format!("\n{text}\n")),
            "SVG lacks the text {text:?}"
        );
    }
}

#[test]
fn fitness_curves_draw_one_panel_per_behaviour() {
    let series = fitness_series();
    let (svg, png) = render_twice("fitness_curves", |stem| fitness_curves(stem, &series));
    // Three behaviours side by side, 520 × 420 each.
    assert_eq!(png_size(&png), (1560, 420));
    assert_svg(
        &svg,
        (1560, 420),
        &[
            "generalist",
            "dropper",
            "collector",
            "S* = 8",
            "best fitness",
        ],
    );
}

#[test]
fn budget_panels_mark_the_break_even() {
    let panels = budget_panels_data();
    // By hand for S = 2: at Ẽ = 1000 generalists 8·(1 − e^(−1000/150)) = 7.990
    // lead specialists 10.4·(1 − e^(−1000/700)) = 7.908; at 1500 specialists
    // have 9.180 against 8.000 and keep growing.
    assert_eq!(panels[0].break_even, Some(1500));
    let (svg, png) = render_twice("budget_panels", |stem| budget_panels(stem, &panels));
    assert_eq!(png_size(&png), (4 * 440, 400));
    let expected_texts = [
        "S = 2",
        "S = 8",
        "generalist",
        "specialist",
        "break-even Ẽ = 1500",
        "5000",
        "10",
    ];
    assert_svg(&svg, (1760, 400), &expected_texts);
    assert!(
        svg.contains("#1F77B4") || svg.contains("#1f77b4"),
        "generalist blue"
    );
    assert!(
        svg.contains("#FF7F0E") || svg.contains("#ff7f0e"),
        "specialist orange"
    );
}

#[test]
fn trajectories_colour_robots_by_role() {
    let panels = trajectory_panels();
    let (svg, png) = render_twice("trajectories", |stem| trajectories(stem, &panels));
    assert_eq!(png_size(&png), (2 * 620, 440));
    assert_svg(
        &svg,
        (1240, 440),
        &[
            "generalist",
            "dropper",
            "collector",
            "source",
            "slope",
            "cache",
            "target",
        ],
    );
}

#[test]
fn significance_grid_has_a_cell_per_size_and_budget() {
    let (sizes, budgets, p) = significance_data();
    let (svg, png) = render_twice("significance_grid", |stem| {
        significance_grid(stem, &sizes, &budgets, &p)
    });
    let size = png_size(&png);
    assert_eq!(size, (80 + 20 + 38 * 27, 44 + 50 + 12 + 38 * 4));
    assert_svg(&svg, size, &["5000", "1500", "8", "S"]);
    assert!(
        svg.contains("significant (p &lt; 0.05)"),
        "legend, XML-escaped"
    );
    let significant = p.iter().flatten().filter(|&&p| p < 0.05).count();
    // Every cell is one filled rectangle in its colour, plus one in the legend.
    assert_eq!(svg.matches("fill=\"#7B3FA0\"").count(), significant + 1);
    assert_eq!(
        svg.matches("fill=\"#BDBDBD\"").count(),
        4 * 27 - significant + 1
    );
}

#[test]
fn bad_data_is_refused_before_drawing() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("bad");
    let mut series = fitness_series();
    series[0].std.pop();
    assert!(matches!(
        fitness_curves(&stem, &series),
        Err(FigureError::Data(_))
    ));
    let (sizes, budgets, mut p) = significance_data();
    p[1][3] = f64::NAN;
    assert!(matches!(
        significance_grid(&stem, &sizes, &budgets, &p),
        Err(FigureError::Data(_))
    ));
    assert!(matches!(
        budget_panels(&stem, &[]),
        Err(FigureError::Data(_))
    ));
    assert!(!dir.path().join("bad.svg").exists());
}

#[test]
fn a_single_cell_grid_and_a_single_panel_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("one");
    significance_grid(&stem, &[4], &[300], &[vec![0.01]]).unwrap();
    let svg = std::fs::read_to_string(dir.path().join("one.svg")).unwrap();
    assert_eq!(
        svg.matches("fill=\"#7B3FA0\"").count(),
        2,
        "the cell and the legend's swatch"
    );
}
