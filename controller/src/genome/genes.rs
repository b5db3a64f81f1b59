//! [`Genome`]: the checked genes of one controller, and why a list of numbers is not
//! one ([`GenomeError`]).

use thiserror::Error;

use super::layout::GENOME_LENGTH;

/// Why a list of numbers is not a genome.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GenomeError {
    /// The list does not hold exactly [`GENOME_LENGTH`] genes.
    #[error("wrong number of genes: expected {expected}, got {got}")]
    WrongLength {
        /// Genes a genome has ([`GENOME_LENGTH`]).
        expected: usize,
        /// Genes the list has.
        got: usize,
    },
    /// A gene is NaN or infinite.
    #[error("gene {index} is {value}; every gene must be a finite number")]
    NonFinite {
        /// Position of the first non-finite gene.
        index: usize,
        /// Its value (NaN, inf or -inf).
        value: f64,
    },
}

/// The genes of one 60-8-2 controller: [`GENOME_LENGTH`] finite numbers in the
/// layout of MODEL.md §6 (see [`layout`](super::layout) and [`crate::network`]). All
/// robots of one behaviour share one.
#[derive(Debug, Clone, PartialEq)]
pub struct Genome {
    genes: Box<[f64; GENOME_LENGTH]>,
}

impl Genome {
    /// Checks and copies raw genes.
    ///
    /// # Errors
    /// [`GenomeError::WrongLength`] unless there are [`GENOME_LENGTH`] genes, else
    /// [`GenomeError::NonFinite`] naming the first NaN or infinite one.
    pub fn from_genes(genes: &[f64]) -> Result<Self, GenomeError> {
        let genes: &[f64; GENOME_LENGTH] =
            genes.try_into().map_err(|_| GenomeError::WrongLength {
                expected: GENOME_LENGTH,
                got: genes.len(),
            })?;
        if let Some((index, &value)) = genes.iter().enumerate().find(|(_, g)| !g.is_finite()) {
            return Err(GenomeError::NonFinite { index, value });
        }
        Ok(Self {
            genes: Box::new(*genes),
        })
    }

    /// The genes, in the layout of MODEL.md §6.
    pub fn genes(&self) -> &[f64; GENOME_LENGTH] {
        &self.genes
    }
}

impl TryFrom<&[f64]> for Genome {
    type Error = GenomeError;

    fn try_from(genes: &[f64]) -> Result<Self, GenomeError> {
        Self::from_genes(genes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_506_finite_genes_and_keeps_them_in_order() {
        let genes: Vec<f64> = (0..GENOME_LENGTH).map(|i| i as f64 - 250.5).collect();
        let genome = Genome::from_genes(&genes).unwrap();
        assert_eq!(genome.genes().as_slice(), genes.as_slice());
    }

    #[test]
    fn wrong_length_says_expected_and_got() {
        let error = Genome::from_genes(&[0.5; 507]).unwrap_err();
        assert_eq!(
            error,
            GenomeError::WrongLength {
                expected: 506,
                got: 507
            }
        );
        assert_eq!(
            error.to_string(),
            "wrong number of genes: expected 506, got 507"
        );
        assert!(Genome::from_genes(&[]).is_err());
    }

    #[test]
    fn first_non_finite_gene_is_named() {
        let mut genes = [0.0; GENOME_LENGTH];
        genes[300] = f64::NAN;
        genes[400] = f64::INFINITY;
        let error = Genome::try_from(genes.as_slice()).unwrap_err();
        assert!(matches!(error, GenomeError::NonFinite { index: 300, value } if value.is_nan()));
        assert_eq!(
            error.to_string(),
            "gene 300 is NaN; every gene must be a finite number"
        );
    }
}
