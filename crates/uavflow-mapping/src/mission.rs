//! The survey as a mission the runner can fly ([`uavflow_mission::Mission`]): every interval is
//! a fixed-position problem (the paths are fixed by the guidance, not by the optimiser), and the
//! trace gains each UAV's lane.

use uavflow_mission::{Column, Mission, MissionError, Record, Step};
use uavflow_model::Interval;

use crate::survey::Survey;

impl Mission for Survey {
    fn name(&self) -> &str {
        "mapping"
    }

    fn fleet_size(&self) -> usize {
        self.config().uavs
    }

    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![self.config().battery_j; self.config().uavs]
    }

    fn planned_intervals(&self) -> Option<usize> {
        Some(Survey::planned_intervals(self))
    }

    /// `uav{i}_lane`: the lane number kappa (1-based) UAV i flies at the start of the interval,
    /// empty once it has finished its lanes.
    fn columns(&self) -> Vec<Column> {
        (0..self.config().uavs)
            .map(|i| {
                Column::new(
                    format!("uav{i}_lane"),
                    "lane kappa (1-based) flown at the start of the interval; empty when done",
                )
            })
            .collect()
    }

    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        Ok(self.problem(batteries_j)?.map(Interval::Fixed))
    }

    /// The paths are fixed in mapping: the plan does not change the flight.
    fn advance(&mut self, _step: &Step<'_>) -> Result<Record, MissionError> {
        let mut record = Record::new();
        for i in 0..self.config().uavs {
            record.push(format!("uav{i}_lane"), self.lane_of(i));
        }
        Survey::advance(self);
        Ok(record)
    }

    /// The lane layout: N_l lanes, 2 zeta r_s apart, and the aggregation ratio gamma used.
    fn summary(&self) -> Record {
        let c = self.config();
        let mut record = Record::new();
        record.push("lanes", self.lanes().lanes().len());
        record.push("lane_spacing_m", c.lane_spacing_m());
        record.push("overlap_factor", c.overlap_factor);
        record.push("gamma", c.gamma_value());
        record
    }
}
