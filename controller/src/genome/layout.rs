//! The layout of a genome (MODEL.md §6): the shape of the 60-8-2 network its genes
//! weigh, which sensor each input is, which genes are which weights and biases, and so
//! [`GENOME_LENGTH`]. The [`network`](crate::network) reads its weights in this layout,
//! and the genome file writes it down beside the genes.

use std::ops::Range;

/// Number of network inputs: 24 light, 24 proximity, 4 ground, 8 LiDAR (MODEL.md §6).
pub const INPUTS: usize = 60;
/// Number of hidden units (MODEL.md §6).
pub const HIDDEN: usize = 8;
/// Number of outputs: v_r then v_l (MODEL.md §6).
pub const OUTPUTS: usize = 2;

/// Number of genes in a genome: 8·60 + 8 + 2·8 + 2 = 506 (MODEL.md §6).
pub const GENOME_LENGTH: usize = HIDDEN * INPUTS + HIDDEN + OUTPUTS * HIDDEN + OUTPUTS;

const _: () = assert!(
    GENOME_LENGTH == 506,
    "MODEL.md §6 fixes the genome at 506 genes"
);

/// Inputs 0..24: the 24 light sensors, ring order (MODEL.md §4, §6).
pub const LIGHT: Range<usize> = 0..24;
/// Inputs 24..48: the 24 proximity sensors, ring order (MODEL.md §4, §6).
pub const PROXIMITY: Range<usize> = 24..48;
/// Inputs 48..52: the 4 motor-ground sensors (MODEL.md §4, §6).
pub const GROUND: Range<usize> = 48..52;
/// Inputs 52..60: the 8 LiDAR sectors, sector 0 ahead (MODEL.md §4, §6).
pub const LIDAR: Range<usize> = 52..60;

const _: () = assert!(
    LIGHT.start == 0
        && LIGHT.end == PROXIMITY.start
        && PROXIMITY.end == GROUND.start
        && GROUND.end == LIDAR.start
        && LIDAR.end == INPUTS,
    "the input groups must tile 0..INPUTS"
);

/// Genes of the hidden weights: 8 rows of 60, row-major; gene
/// `HIDDEN_WEIGHTS.start + j·60 + i` weighs input `i` into hidden unit `j` (MODEL.md §6).
pub const HIDDEN_WEIGHTS: Range<usize> = 0..HIDDEN * INPUTS;
/// Genes of the hidden biases, one per hidden unit (MODEL.md §6).
pub const HIDDEN_BIASES: Range<usize> = HIDDEN_WEIGHTS.end..HIDDEN_WEIGHTS.end + HIDDEN;
/// Genes of the output weights: 2 rows of 8, row-major; gene
/// `OUTPUT_WEIGHTS.start + k·8 + j` weighs hidden unit `j` into output `k` (MODEL.md §6).
pub const OUTPUT_WEIGHTS: Range<usize> = HIDDEN_BIASES.end..HIDDEN_BIASES.end + OUTPUTS * HIDDEN;
/// Genes of the output biases, one per output (MODEL.md §6).
pub const OUTPUT_BIASES: Range<usize> = OUTPUT_WEIGHTS.end..OUTPUT_WEIGHTS.end + OUTPUTS;

const _: () = assert!(OUTPUT_BIASES.end == GENOME_LENGTH);
