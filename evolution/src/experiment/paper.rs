//! The paper's post-evaluation grid (MODEL.md §9): the defaults of an experiment
//! file's `[post_evaluation]` table.

/// The post-evaluation budgets Ẽ of MODEL.md §9: 10 … 90, 100 … 900, 1000 … 5000 by 500.
pub const PAPER_BUDGETS: [u32; 27] = [
    10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000, 1500,
    2000, 2500, 3000, 3500, 4000, 4500, 5000,
];
/// Trials of 60 s per controller or team in the post-evaluation (MODEL.md §9).
pub const PAPER_TRIALS: u32 = 20;
/// Team sizes S of the post-evaluation (MODEL.md §9, §10).
pub const PAPER_POST_EVALUATION_TEAM_SIZES: [u32; 4] = [2, 4, 6, 8];
