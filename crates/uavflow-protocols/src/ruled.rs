//! A protocol with the fallback every strategy shares: a plan that breaks a constraint is
//! replaced by the direct plan, and why is kept for the trace.

use uavflow_model::{evaluate, Plan, Problem};

use crate::error::ProtocolError;
use crate::leach::{Leach, LeachC};
use crate::mte::Mte;
use crate::pegasis::Pegasis;
use crate::strategy::Strategy;
use crate::topology::live_direct_plan;
use crate::Protocol;

/// The direct protocol: every sensor with energy left straight to the base.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Direct;

impl Protocol for Direct {
    fn name(&self) -> &'static str {
        "direct"
    }

    fn plan(&mut self, _round: usize, problem: &Problem) -> Plan {
        live_direct_plan(problem)
    }
}

/// One round's plan of a [`Ruled`] protocol.
#[derive(Debug, Clone, PartialEq)]
pub struct RuledPlan {
    /// The plan to fly: the protocol's, or the direct plan when the protocol's broke a
    /// constraint (which the direct plan may break too: the caller's checker says).
    pub plan: Plan,
    /// Why the protocol's plan was replaced, naming the constraint; `None` when it was not.
    pub fallback: Option<String>,
}

/// The protocol of a strategy, with its state.
#[derive(Debug, Clone, PartialEq)]
enum Engine {
    Direct(Direct),
    Mte(Mte),
    Leach(Leach),
    LeachC(LeachC),
    Pegasis(Pegasis),
}

impl Engine {
    fn name(&self) -> &'static str {
        match self {
            Engine::Direct(p) => p.name(),
            Engine::Mte(p) => p.name(),
            Engine::Leach(p) => p.name(),
            Engine::LeachC(p) => p.name(),
            Engine::Pegasis(p) => p.name(),
        }
    }

    fn protocol(&mut self) -> &mut dyn Protocol {
        match self {
            Engine::Direct(p) => p,
            Engine::Mte(p) => p,
            Engine::Leach(p) => p,
            Engine::LeachC(p) => p,
            Engine::Pegasis(p) => p,
        }
    }
}

/// A protocol of a [`Strategy`] with the direct plan as its fallback.
#[derive(Debug, Clone, PartialEq)]
pub struct Ruled {
    engine: Engine,
}

impl Ruled {
    /// The protocol of `strategy` with LEACH's default head probability 1/n; `seed` drives
    /// LEACH's draws. [`Strategy::Optimal`] and [`Strategy::OptimalLifetime`] are not protocols.
    pub fn new(strategy: Strategy, seed: u64) -> Result<Ruled, ProtocolError> {
        Ruled::with_head_probability(strategy, seed, None)
    }

    /// As [`Ruled::new`], with the cluster-head probability p of LEACH and LEACH-C (`None`:
    /// 1/n).
    pub fn with_head_probability(
        strategy: Strategy,
        seed: u64,
        p: Option<f64>,
    ) -> Result<Ruled, ProtocolError> {
        let engine = match strategy {
            Strategy::Optimal | Strategy::OptimalLifetime => {
                return Err(ProtocolError::NotAProtocol(strategy.name()))
            }
            Strategy::Direct => Engine::Direct(Direct),
            Strategy::Mte => Engine::Mte(Mte),
            Strategy::Leach => Engine::Leach(Leach::new(p, seed)?),
            Strategy::LeachC => Engine::LeachC(LeachC::new(p)?),
            Strategy::Pegasis => Engine::Pegasis(Pegasis),
        };
        Ok(Ruled { engine })
    }

    /// The protocol's name.
    pub fn name(&self) -> &'static str {
        self.engine.name()
    }

    /// Round `round`'s plan for `problem`, checked by the model: the protocol's when it keeps
    /// every constraint, otherwise the direct plan with the reason.
    pub fn plan(&mut self, round: usize, problem: &Problem) -> RuledPlan {
        let protocol = self.engine.protocol();
        let plan = protocol.plan(round, problem);
        let evaluation = evaluate(problem, &plan);
        let Some(broken) = evaluation.violations.first() else {
            return RuledPlan {
                plan,
                fallback: None,
            };
        };
        RuledPlan {
            fallback: Some(format!(
                "{}'s plan breaks {broken}; every sensor sends straight to the base instead",
                protocol.name()
            )),
            plan: live_direct_plan(problem),
        }
    }
}
