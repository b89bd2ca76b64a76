#![doc = include_str!("../README.md")]

pub use uavflow_model as model;
pub use uavflow_solvers as solvers;
