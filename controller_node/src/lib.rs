//! The foot-bot controller: the paper's 60-8-2 neural network and genome files.
#![deny(missing_docs)]
