//! The evolution ROS 2 node: the DDS worker pool that evaluates a generation's
//! episodes on `sim_node` workers ([`pool`]), and `bag play` and `bag record`
//! ([`bags`]). Its binary, `evolution_node`, is the experiment's command line.
//!
//! The work itself is in the libraries, which have no DDS: [`evolution`] (the EA,
//! experiments, runs on disk), [`postevaluation`], [`report`] (statistics, figures,
//! report), [`cluster`] (Slurm) and [`bag_tools`].
pub mod bags;
pub mod pool;
