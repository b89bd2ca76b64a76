//! The energy model of the paper: sensing, processing (o3), receiving (o4), transmitting (o5).

use serde::Serialize;

use crate::radio::Radio;

/// Energy one UAV spends in one interval, by component, J; and its radio load, bit.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct UavEnergy {
    /// Total E_i = E^s + E^p + E^r + E^t (tenergy), J.
    pub energy_j: f64,
    /// Sensing E^s_i = eps_s L sum_z lambda_bar_z c_0iz, J.
    pub sense_j: f64,
    /// Processing E^p_i = eps_p L sum_z a_iz (lambda_bar_z c_0iz + sum_j lambda_jiz) (o3), J.
    pub process_j: f64,
    /// Receiving E^r_i = eps_r L sum_z sum_j lambda_jiz (o4), J.
    pub receive_j: f64,
    /// Transmitting E^t_i = sum_z (eps_t + eps_rf d^beta) lambda L (o5), J.
    pub transmit_j: f64,
    /// Bits sent plus bits received from UAVs, the left side of (bw), bit.
    pub load_bits: f64,
}

impl UavEnergy {
    /// Adds the contribution of one data type: `own` sensed packets (0 if not a sensor),
    /// `inflow` packets received from UAVs, `outflow` packets sent at `tx_j_per_bit` J/bit,
    /// processing all entering data when `aggregates`.
    pub fn add_type(
        &mut self,
        radio: &Radio,
        own: f64,
        inflow: f64,
        outflow: f64,
        tx_j_per_bit: f64,
        aggregates: bool,
    ) {
        let l = radio.packet_bits;
        let sense = radio.sense_j_per_bit * l * own;
        let process = if aggregates {
            radio.process_j_per_bit * l * (own + inflow)
        } else {
            0.0
        };
        let receive = radio.receive_j_per_bit * l * inflow;
        let transmit = tx_j_per_bit * l * outflow;
        self.sense_j += sense;
        self.process_j += process;
        self.receive_j += receive;
        self.transmit_j += transmit;
        self.energy_j += sense + process + receive + transmit;
        self.load_bits += l * (inflow + outflow);
    }
}
