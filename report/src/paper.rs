//! The paper's results, the reproduction's reference (MODEL.md §10).

use controller::Behaviour;

/// Mean best fitness in the last generation (MODEL.md §10): per behaviour, (S*, F).
pub const PAPER_FINAL_FITNESS: [(Behaviour, [(u32, f64); 4]); 3] = [
    (
        Behaviour::Generalist,
        [(2, 8.4), (4, 14.0), (6, 20.0), (8, 26.0)],
    ),
    (
        Behaviour::Dropper,
        [(1, 23.4), (2, 35.6), (3, 44.8), (4, 52.8)],
    ),
    (
        Behaviour::Collector,
        [(1, 29.2), (2, 50.2), (3, 63.2), (4, 78.0)],
    ),
];

/// Break-even budget per team size S (MODEL.md §10): (S, Ẽ).
pub const PAPER_BREAK_EVEN: [(u32, u32); 4] = [(2, 1000), (4, 300), (6, 100), (8, 30)];

/// The paper's final best fitness of `behaviour` evolved with `team_size` robots.
pub fn paper_final_fitness(behaviour: Behaviour, team_size: u32) -> Option<f64> {
    PAPER_FINAL_FITNESS
        .iter()
        .find(|(b, _)| *b == behaviour)
        .and_then(|(_, values)| values.iter().find(|(s, _)| *s == team_size))
        .map(|&(_, f)| f)
}

/// The paper's break-even budget of team size `team_size`.
pub fn paper_break_even(team_size: u32) -> Option<u32> {
    PAPER_BREAK_EVEN
        .iter()
        .find(|(s, _)| *s == team_size)
        .map(|&(_, b)| b)
}
