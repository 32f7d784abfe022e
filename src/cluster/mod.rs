//! The cluster: a sweep handed to Slurm as one job array.

pub mod slurm;
