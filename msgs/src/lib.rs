//! The wire contract of the foraging stack: message types, CDR, schemas and bags.
#![deny(missing_docs)]
