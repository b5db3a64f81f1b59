//! The foot-bot's controller: a 60-8-2 feed-forward network (MODEL.md §6).
//!
//! Every unit computes `a = b + Σ_i w_i · x_i` (bias first, then the weighted
//! inputs in index order) and outputs `σ(a) = 1 / (1 + e^(−a))`, on the hidden and
//! the output layer alike. The weights come from a genome laid out as MODEL.md §6
//! prescribes ([`genome::layout`](crate::genome::layout)): see [`HIDDEN_WEIGHTS`],
//! [`HIDDEN_BIASES`], [`OUTPUT_WEIGHTS`] and [`OUTPUT_BIASES`].

pub use crate::genome::layout::{
    GENOME_LENGTH, GROUND, HIDDEN, HIDDEN_BIASES, HIDDEN_WEIGHTS, INPUTS, LIDAR, LIGHT,
    OUTPUT_BIASES, OUTPUT_WEIGHTS, OUTPUTS, PROXIMITY,
};
use crate::genome::{Genome, GenomeError};

/// The network's input vector from the four sensor kinds, in the order of
/// MODEL.md §6 ([`LIGHT`], [`PROXIMITY`], [`GROUND`], [`LIDAR`]): the one layout
/// of the inputs, which the simulator's readings and a reading received over DDS
/// both go through.
#[inline]
pub fn input_vector(
    light: &[f64; 24],
    proximity: &[f64; 24],
    ground: &[f64; 4],
    lidar: &[f64; 8],
) -> [f64; INPUTS] {
    let mut inputs = [0.0; INPUTS];
    inputs[LIGHT].copy_from_slice(light);
    inputs[PROXIMITY].copy_from_slice(proximity);
    inputs[GROUND].copy_from_slice(ground);
    inputs[LIDAR].copy_from_slice(lidar);
    inputs
}

/// Wheel speed, in m/s, that an output of 1 commands (MODEL.md §6: "each times 1 m/s").
pub const MAX_WHEEL_SPEED: f64 = 1.0;

/// The logistic sigmoid `1 / (1 + e^(−x))`, with the `libm` crate's `exp`: the same
/// bits on every platform, where std's `f64::exp` calls the platform's libm (glibc
/// 2.36's `exp` differs from `libm::exp` in the last bit for ≈ 10 % of arguments in
/// [−60, 60]; BENCHMARKS.md, "Determinism across builds").
///
/// Mathematically in (0, 1); in `f64` it rounds to exactly 0 below x ≈ −745 and to
/// exactly 1 above x ≈ 36.7. It never returns NaN for a non-NaN `x`.
#[inline]
pub fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + libm::exp(-x))
}

/// The wheel speeds a controller commands, in m/s, each in [0, [`MAX_WHEEL_SPEED`]].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelSpeeds {
    /// Right wheel speed v_r (network output 0), m/s.
    pub right: f64,
    /// Left wheel speed v_l (network output 1), m/s.
    pub left: f64,
}

impl WheelSpeeds {
    /// Converts the network's outputs `[o_0, o_1]` to speeds: v_r = o_0, v_l = o_1,
    /// each times [`MAX_WHEEL_SPEED`] (MODEL.md §6).
    #[inline]
    pub fn from_outputs(outputs: [f64; OUTPUTS]) -> Self {
        Self {
            right: outputs[0] * MAX_WHEEL_SPEED,
            left: outputs[1] * MAX_WHEEL_SPEED,
        }
    }
}

/// A 60-8-2 network whose weights are one genome's genes (MODEL.md §6).
///
/// Building it copies the genes once, and each layer's weights once more, input by
/// input; [`Network::activate`] then allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    genes: [f64; GENOME_LENGTH],
    hidden: Layer<INPUTS, HIDDEN>,
    output: Layer<HIDDEN, OUTPUTS>,
}

impl Network {
    /// Builds the network of a validated genome.
    pub fn new(genome: &Genome) -> Self {
        let genes = *genome.genes();
        Self {
            hidden: Layer::new(&genes[HIDDEN_WEIGHTS], &genes[HIDDEN_BIASES]),
            output: Layer::new(&genes[OUTPUT_WEIGHTS], &genes[OUTPUT_BIASES]),
            genes,
        }
    }

    /// Builds the network of raw genes, which must be [`GENOME_LENGTH`] finite numbers.
    ///
    /// # Errors
    /// [`GenomeError::WrongLength`] or [`GenomeError::NonFinite`].
    pub fn from_genes(genes: &[f64]) -> Result<Self, GenomeError> {
        Genome::from_genes(genes).map(|genome| Self::new(&genome))
    }

    /// The genes the network was built from, in the genome's layout.
    pub fn genes(&self) -> &[f64; GENOME_LENGTH] {
        &self.genes
    }

    /// The raw outputs `[o_0, o_1]`, each in [0, 1], for one tick's sensor readings.
    ///
    /// Inputs are expected in [0, 1] (MODEL.md §4). With finite genes and finite inputs
    /// no output is NaN; an output is exactly 0 or 1 only when its weighted sum
    /// saturates the sigmoid in `f64` (see [`sigmoid`]).
    pub fn outputs(&self, inputs: &[f64; INPUTS]) -> [f64; OUTPUTS] {
        self.output.outputs(&self.hidden.outputs(inputs))
    }

    /// The wheel speeds commanded for one tick's sensor readings (MODEL.md §6).
    #[inline]
    pub fn activate(&self, inputs: &[f64; INPUTS]) -> WheelSpeeds {
        WheelSpeeds::from_outputs(self.outputs(inputs))
    }
}

impl From<&Genome> for Network {
    fn from(genome: &Genome) -> Self {
        Self::new(genome)
    }
}

/// One layer of `N` sigmoid units over `M` values: unit `u` outputs
/// `σ(b_u + Σ_i w_ui · x_i)`. The genome holds the weights unit by unit (`N` rows of
/// `M`); the layer keeps them input by input (`M` columns of `N`), so that the
/// inner loop runs over the units through contiguous weights and the compiler
/// computes neighbouring units' sums in SIMD lanes. Each unit's sum still runs from
/// its bias in input order, with no fused multiply-add, so every platform gives the
/// same bits as the plain unit-by-unit sum.
#[derive(Debug, Clone, PartialEq)]
struct Layer<const M: usize, const N: usize> {
    /// `columns[i][u]` = w_ui.
    columns: [[f64; N]; M],
    biases: [f64; N],
}

impl<const M: usize, const N: usize> Layer<M, N> {
    /// The layer of `weights` (`N` rows of `M`, the genome's order) and `biases`.
    fn new(weights: &[f64], biases: &[f64]) -> Self {
        let (rows, _) = weights.as_chunks::<M>();
        let rows: &[[f64; M]; N] = rows.try_into().expect("N rows of M weights");
        Self {
            columns: std::array::from_fn(|i| std::array::from_fn(|u| rows[u][i])),
            biases: biases.try_into().expect("N biases"),
        }
    }

    /// The units' outputs for `values`.
    #[inline]
    fn outputs(&self, values: &[f64; M]) -> [f64; N] {
        let mut sums = self.biases;
        for (column, &value) in self.columns.iter().zip(values) {
            for (sum, &weight) in sums.iter_mut().zip(column) {
                *sum += weight * value;
            }
        }
        sums.map(sigmoid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn network_with(set: &[(usize, f64)]) -> Network {
        let mut genes = [0.0; GENOME_LENGTH];
        for &(index, value) in set {
            genes[index] = value;
        }
        Network::from_genes(&genes).expect("finite genes of the right length")
    }

    #[test]
    fn layout_offsets_follow_spec_section_6() {
        // 8·60 = 480 hidden weights, then 8 biases (480..488), then 2·8 = 16 output
        // weights (488..504), then 2 output biases (504..506).
        assert_eq!(HIDDEN_WEIGHTS, 0..480);
        assert_eq!(HIDDEN_BIASES, 480..488);
        assert_eq!(OUTPUT_WEIGHTS, 488..504);
        assert_eq!(OUTPUT_BIASES, 504..506);
    }

    #[test]
    fn sigmoid_of_zero_is_one_half_and_of_ln3_is_three_quarters() {
        // σ(0) = 1/(1+1) = 0.5; σ(ln 3) = 1/(1+1/3) = 3/4.
        assert_eq!(sigmoid(0.0), 0.5);
        assert!((sigmoid(3f64.ln()) - 0.75).abs() < 1e-15);
        assert_eq!(sigmoid(f64::INFINITY), 1.0);
        assert_eq!(sigmoid(f64::NEG_INFINITY), 0.0);
    }

    #[test]
    fn all_zero_genome_drives_both_wheels_at_half_speed() {
        // Every sum is 0, so every unit outputs σ(0) = 0.5, whatever the inputs.
        let network = network_with(&[]);
        let speeds = network.activate(&[0.7; INPUTS]);
        assert_eq!(
            speeds,
            WheelSpeeds {
                right: 0.5,
                left: 0.5
            }
        );
    }

    #[test]
    fn output_matches_hand_computation() {
        // Genes (all others 0):
        //   hidden 0: weight 2 on input 0 (light 0, gene 0), weight −1 on input 59
        //             (LiDAR sector 7, gene 59), bias ln 3 (gene 480);
        //   hidden 1: weight ln 3 on input 24 (proximity 0, gene 1·60 + 24 = 84);
        //   output 0 (v_r): weight 4 on hidden 0 (gene 488), bias −2 (gene 504);
        //   output 1 (v_l): weight −ln 3 on hidden 1 (gene 488 + 8 + 1 = 497),
        //                   bias −2·ln 3 (gene 505).
        // Inputs: x0 = 0.5, x24 = 1, x59 = 1, all others 0.3 (weighted by 0).
        //   h0 = σ(ln 3 + 2·0.5 − 1·1) = σ(ln 3) = 1/(1 + 1/3) = 3/4
        //   h1 = σ(ln 3·1) = 3/4;  h2..h7 = σ(0) = 1/2, weighted by 0 below.
        //   o0 = σ(−2 + 4·3/4) = σ(1) = 1/(1 + e^−1) = 0.7310585786300049
        //   o1 = σ(−2·ln 3 − ln 3·3/4) = σ(−2.75·ln 3) = 1/(1 + 3^2.75)
        //      = 1/(1 + 9·3^0.75) = 1/(1 + 20.515563...) = 0.0464779832...
        let ln3 = 3f64.ln();
        let network = network_with(&[
            (0, 2.0),
            (59, -1.0),
            (480, ln3),
            (INPUTS + 24, ln3),
            (488, 4.0),
            (504, -2.0),
            (488 + HIDDEN + 1, -ln3),
            (505, -2.0 * ln3),
        ]);
        let mut inputs = [0.3; INPUTS];
        inputs[0] = 0.5;
        inputs[59] = 1.0;
        inputs[24] = 1.0;

        let [right, left] = network.outputs(&inputs);
        let expected_right = 1.0 / (1.0 + (-1f64).exp());
        let expected_left = 1.0 / (1.0 + 3f64.powf(2.75));
        assert!((right - expected_right).abs() < 1e-12, "v_r = {right}");
        assert!((right - 0.731_058_578_630_004_9).abs() < 1e-12);
        assert!((left - expected_left).abs() < 1e-12, "v_l = {left}");
        assert!((left - 0.046_477_983).abs() < 1e-9);
        assert_eq!(network.activate(&inputs), WheelSpeeds { right, left });
    }

    #[test]
    fn output_zero_is_the_right_wheel() {
        // Only output bias 0 is large: σ(10) ≈ 0.99995 on the right, σ(0) = 0.5 left.
        let speeds = network_with(&[(OUTPUT_BIASES.start, 10.0)]).activate(&[0.0; INPUTS]);
        assert!(speeds.right > 0.999);
        assert_eq!(speeds.left, 0.5);
    }

    #[test]
    fn from_genes_rejects_a_wrong_length_and_a_non_finite_gene() {
        assert_eq!(
            Network::from_genes(&[0.0; 505]),
            Err(GenomeError::WrongLength {
                expected: 506,
                got: 505
            })
        );
        let mut genes = [0.0; GENOME_LENGTH];
        genes[7] = f64::NEG_INFINITY;
        assert!(matches!(
            Network::from_genes(&genes),
            Err(GenomeError::NonFinite { index: 7, .. })
        ));
    }

    /// The network of MODEL.md §6 written plainly, one unit after another, for comparison.
    fn reference_outputs(genes: &[f64], inputs: &[f64; INPUTS]) -> [f64; OUTPUTS] {
        let unit = |bias: f64, weights: &[f64], values: &[f64]| {
            sigmoid(
                weights
                    .iter()
                    .zip(values)
                    .fold(bias, |sum, (weight, value)| sum + weight * value),
            )
        };
        let hidden: Vec<f64> = (0..HIDDEN)
            .map(|j| {
                let row = &genes[j * INPUTS..(j + 1) * INPUTS];
                unit(genes[HIDDEN_BIASES.start + j], row, inputs)
            })
            .collect();
        std::array::from_fn(|k| {
            let start = OUTPUT_WEIGHTS.start + k * HIDDEN;
            unit(
                genes[OUTPUT_BIASES.start + k],
                &genes[start..start + HIDDEN],
                &hidden,
            )
        })
    }

    fn inputs() -> impl Strategy<Value = [f64; INPUTS]> {
        prop::array::uniform::<_, INPUTS>(0.0..=1.0f64)
    }

    proptest! {
        #[test]
        fn outputs_lie_strictly_inside_0_1_for_moderate_genes(
            genes in prop::collection::vec(-3.0..=3.0f64, GENOME_LENGTH),
            inputs in inputs(),
        ) {
            // Hidden units lie in [0, 1], so each output's sum is at most
            // 8·3 + 3 = 27 in magnitude, and σ(±27) is 1.9e−12 away from 0 or 1.
            let network = Network::from_genes(&genes).unwrap();
            for output in network.outputs(&inputs) {
                prop_assert!(output > 0.0 && output < 1.0, "output {output}");
            }
        }

        #[test]
        fn outputs_equal_the_plain_unit_by_unit_computation_bit_for_bit(
            genes in prop::collection::vec(-5.0..=5.0f64, GENOME_LENGTH),
            inputs in inputs(),
        ) {
            let network = Network::from_genes(&genes).unwrap();
            let outputs = network.outputs(&inputs).map(f64::to_bits);
            prop_assert_eq!(outputs, reference_outputs(&genes, &inputs).map(f64::to_bits));
        }

        #[test]
        fn outputs_stay_in_closed_0_1_for_any_finite_genes(
            genes in prop::collection::vec(
                prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO,
                GENOME_LENGTH,
            ),
            inputs in inputs(),
        ) {
            // Each product of a finite gene and an input in [0, 1] is finite, so a sum
            // can overflow to ±∞ but never meet the opposite infinity: no NaN.
            let network = Network::from_genes(&genes).unwrap();
            for output in network.outputs(&inputs) {
                prop_assert!((0.0..=1.0).contains(&output), "output {output}");
            }
        }
    }
}
