//! The report's figures, drawn from the analyses by [`crate::figures`].

use std::path::Path;

use super::ReportError;
use super::analysis::TeamSizeAnalysis;
use super::evolved::EvolvedFitness;
use crate::figures::{
    BudgetPanel, RobotTrack, TrajectoryPanel, budget_panels, fitness_curves, significance_grid,
    trajectories,
};
use evolution::experiment::Experiment;
use postevaluation::{
    RunArchive, Strategy, Team, TeamKey, Trial, TrialRecord, full_task_scenario, trace_trial,
    trial_seed,
};

/// Team size of the trajectory figure (the paper's appendix A), when post-evaluated.
pub const TRAJECTORY_TEAM_SIZE: u32 = 4;

/// Best fitness over generations, per behaviour and S* (Fig. 2).
pub fn draw_fitness(stem: &Path, evolved: &[EvolvedFitness]) -> Result<(), ReportError> {
    let series: Vec<_> = evolved.iter().map(EvolvedFitness::series).collect();
    Ok(fitness_curves(stem, &series)?)
}

/// C_target against the budget, one panel per S, with the break-even (Fig. 3).
pub fn draw_budgets(stem: &Path, analyses: &[TeamSizeAnalysis]) -> Result<(), ReportError> {
    let panels: Vec<BudgetPanel> = analyses
        .iter()
        .map(|a| BudgetPanel {
            team_size: a.team_size,
            budgets: a.budgets(),
            generalist: a.comparisons.iter().map(|c| c.generalist).collect(),
            specialist: a.comparisons.iter().map(|c| c.specialist).collect(),
            break_even: a.break_even,
        })
        .collect();
    Ok(budget_panels(stem, &panels)?)
}

/// Holm-adjusted significance per S and budget (appendix B).
pub fn draw_significance(stem: &Path, analyses: &[TeamSizeAnalysis]) -> Result<(), ReportError> {
    let team_sizes: Vec<u32> = analyses.iter().map(|a| a.team_size).collect();
    let budgets = analyses
        .first()
        .map(TeamSizeAnalysis::budgets)
        .unwrap_or_default();
    let p: Vec<Vec<f64>> = analyses
        .iter()
        .map(|a| a.comparisons.iter().map(|c| c.p_holm).collect())
        .collect();
    Ok(significance_grid(stem, &team_sizes, &budgets, &p)?)
}

/// The y coordinate over time of every robot, coloured by role (appendix A): one
/// generalist and one specialist trial (the same seed) of run 0 at the largest
/// budget, trial 0, with S = [`TRAJECTORY_TEAM_SIZE`] if post-evaluated, else the
/// smallest S. Returns the two trials drawn, with what each delivered.
pub fn draw_trajectories(
    stem: &Path,
    experiment: &Experiment,
    archive: &dyn RunArchive,
) -> Result<Vec<TrialRecord>, ReportError> {
    let Some(post) = experiment.post_evaluation() else {
        return Ok(Vec::new());
    };
    let team_size = if post.team_sizes().contains(&TRAJECTORY_TEAM_SIZE) {
        TRAJECTORY_TEAM_SIZE
    } else {
        post.team_sizes()
            .iter()
            .copied()
            .min()
            .unwrap_or(TRAJECTORY_TEAM_SIZE)
    };
    let budget = post.budgets().last().copied().unwrap_or(1);
    let (run, trial_number) = (0, 0);
    let mut panels = Vec::new();
    let mut traced = Vec::new();
    for strategy in Strategy::ALL {
        let trial = Trial {
            team_size,
            strategy,
            budget,
            run,
            trial: trial_number,
            seed: trial_seed(experiment.seed(), team_size, run, trial_number),
        };
        let team = Team::load(
            archive,
            TeamKey {
                team_size,
                strategy,
                budget,
                run,
            },
            post.best_genome(),
        )?;
        let (c_target, trace) = trace_trial(experiment, &team, &trial)?;
        let tick_seconds = full_task_scenario(experiment, team_size).tick_seconds();
        let times: Vec<f64> = trace
            .ticks
            .iter()
            .map(|t| f64::from(t.tick) * tick_seconds)
            .collect();
        let robots = team
            .roles()
            .enumerate()
            .map(|(i, role)| RobotTrack {
                role_label: role.name().to_owned(),
                times: times.clone(),
                ys: trace.ticks.iter().map(|t| t.robots[i].pose.y).collect(),
            })
            .collect();
        panels.push(TrajectoryPanel {
            title: format!("{strategy}s, S = {team_size}, Ẽ = {budget}: C_target = {c_target}"),
            robots,
        });
        traced.push(TrialRecord::new(&trial, c_target));
    }
    trajectories(stem, &panels)?;
    Ok(traced)
}
