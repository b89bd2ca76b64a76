//! The survey as a mission the runner can fly ([`uavflow_mission::Mission`]): every interval is
//! a fixed-position problem (the paths are fixed by the guidance, not by the optimiser), and the
//! trace gains each UAV's lane.

use uavflow_mission::{Column, Mission, MissionError, Record, Step};
use uavflow_model::{Decision, Interval};
use uavflow_protocols::{Ruled, Strategy};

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
    /// empty once it has finished its lanes; `fallback`: why a protocol's plan was replaced by
    /// the direct one, empty when it was not.
    fn columns(&self) -> Vec<Column> {
        (0..self.config().uavs)
            .map(|i| {
                Column::new(
                    format!("uav{i}_lane"),
                    "lane kappa (1-based) flown at the start of the interval; empty when done",
                )
            })
            .chain(std::iter::once(Column::new(
                "fallback",
                "why the protocol's plan was replaced by the direct one; empty when it was not",
            )))
            .collect()
    }

    fn start(&mut self, seed: u64) -> Result<(), MissionError> {
        let c = self.config();
        self.protocol = match c.strategy {
            Strategy::Optimal | Strategy::OptimalLifetime => None,
            s => Some(Ruled::with_head_probability(s, seed, c.head_probability)?),
        };
        Ok(())
    }

    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        Ok(self.problem(batteries_j)?.map(Interval::Fixed))
    }

    /// With a protocol: its plan of this round (the interval index), or the direct plan when
    /// it breaks a constraint.
    fn decide(&mut self, interval: &Interval) -> Result<Option<Decision>, MissionError> {
        self.fallback = None;
        let round = Survey::interval(self);
        let Some(protocol) = self.protocol.as_mut() else {
            return Ok(None);
        };
        let Interval::Fixed(problem) = interval else {
            return Err("the mapping mission states fixed-position intervals only".into());
        };
        let ruled = protocol.plan(round, problem);
        self.fallback = ruled.fallback;
        Ok(Some(Decision {
            plan: ruled.plan,
            motion: None,
        }))
    }

    /// The paths are fixed in mapping: the plan does not change the flight.
    fn advance(&mut self, _step: &Step<'_>) -> Result<Record, MissionError> {
        let mut record = Record::new();
        for i in 0..self.config().uavs {
            record.push(format!("uav{i}_lane"), self.lane_of(i));
        }
        record.push("fallback", self.fallback.take().unwrap_or_default());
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
        record.push("strategy", c.strategy.name());
        record
    }
}
