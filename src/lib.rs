#![doc = include_str!("../README.md")]

pub use uavflow_mapping as mapping;
pub use uavflow_mission as mission;
pub use uavflow_model as model;
pub use uavflow_sim as sim;
pub use uavflow_solvers as solvers;
