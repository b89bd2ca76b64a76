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
    /// processing all entering data when `aggregates` (see [`PacketEnergy::type_energy`]).
    pub fn add_type(
        &mut self,
        radio: &Radio,
        own: f64,
        inflow: f64,
        outflow: f64,
        tx_j_per_bit: f64,
        aggregates: bool,
    ) {
        let per_packet = PacketEnergy::new(radio);
        let tx_j_per_packet = tx_j_per_bit * per_packet.packet_bits;
        let e = per_packet.type_energy(own, inflow, outflow, tx_j_per_packet, aggregates);
        self.sense_j += e.sense_j;
        self.process_j += e.process_j;
        self.receive_j += e.receive_j;
        self.transmit_j += e.transmit_j;
        self.energy_j += e.energy_j;
        self.load_bits += e.load_bits;
    }
}

/// The radio's energies per packet (eps L, J per packet) and its packet length L (bit): the
/// constants of [`PacketEnergy::type_energy`], multiplied once per problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PacketEnergy {
    /// Packet length L, bit per packet.
    pub packet_bits: f64,
    /// Sensing eps_s L, J per sensed packet.
    pub sense_j: f64,
    /// Processing eps_p L, J per processed packet.
    pub process_j: f64,
    /// Receiving eps_r L, J per received packet.
    pub receive_j: f64,
}

impl PacketEnergy {
    /// The per-packet energies of `radio`: each per-bit constant times L, J per packet.
    pub fn new(radio: &Radio) -> PacketEnergy {
        let l = radio.packet_bits;
        PacketEnergy {
            packet_bits: l,
            sense_j: radio.sense_j_per_bit * l,
            process_j: radio.process_j_per_bit * l,
            receive_j: radio.receive_j_per_bit * l,
        }
    }

    /// The energy (J) and radio load (bit) of one UAV i for one data type z in one interval,
    /// the single definition the checker and every search use:
    ///
    /// E_iz = eps_s L own                        (sensing)
    ///      + a_iz eps_p L (own + inflow)        (processing, (o3))
    ///      + eps_r L inflow                     (receiving, (o4))
    ///      + (eps_t + eps_rf d^beta) L outflow  (transmitting, (o5)), J,
    ///
    /// added in this order, and load = L (inflow + outflow) bit ([`PacketEnergy::load_bits`]), the
    /// UAV's part of the left side of (bw). `own` =
    /// lambda_bar_z c_0iz (0 for a non-sensor), `inflow` = sum_j lambda_jiz (from UAVs),
    /// `outflow` the packets on its outgoing link, all packets per interval; `tx_j_per_packet` =
    /// (eps_t + eps_rf d^beta) L of that link, J per packet; `aggregates` is a_iz. Summing it over
    /// the types in index order gives the checker's [`UavEnergy`] bit for bit.
    #[inline]
    pub fn type_energy(
        &self,
        own: f64,
        inflow: f64,
        outflow: f64,
        tx_j_per_packet: f64,
        aggregates: bool,
    ) -> UavEnergy {
        let sense_j = self.sense_j * own;
        let process_j = if aggregates {
            self.process_j * (own + inflow)
        } else {
            0.0
        };
        let receive_j = self.receive_j * inflow;
        let transmit_j = tx_j_per_packet * outflow;
        UavEnergy {
            energy_j: sense_j + process_j + receive_j + transmit_j,
            sense_j,
            process_j,
            receive_j,
            transmit_j,
            load_bits: self.load_bits(inflow, outflow),
        }
    }

    /// The radio load of a UAV that receives `inflow` packets from UAVs and sends `outflow`
    /// packets, L (inflow + outflow), bit: its contribution to the left side of (bw).
    #[inline]
    pub fn load_bits(&self, inflow: f64, outflow: f64) -> f64 {
        self.packet_bits * (inflow + outflow)
    }

    /// The part of [`PacketEnergy::type_energy`] that does not depend on the outgoing link:
    /// sensing + processing (o3) + receiving (o4), J. Adding the transmit energy
    /// `tx_j_per_packet * outflow` to it gives `type_energy(..).energy_j` bit for bit (the same
    /// additions in the same order).
    #[inline]
    pub fn local_j(&self, own: f64, inflow: f64, aggregates: bool) -> f64 {
        let e = self.type_energy(own, inflow, 0.0, 0.0, aggregates);
        e.sense_j + e.process_j + e.receive_j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Per packet of 1024 bit with the paper's constants: sensing 50 nJ/bit = 51.2 uJ,
    /// processing 10 nJ/bit = 10.24 uJ, receiving 135 nJ/bit = 138.24 uJ.
    #[test]
    fn per_packet_constants_by_hand() {
        let p = PacketEnergy::new(&Radio::PAPER_TRACKING);
        assert_eq!(p.packet_bits, 1024.0);
        assert!((p.sense_j - 51.2e-6).abs() < 1e-18);
        assert!((p.process_j - 10.24e-6).abs() < 1e-18);
        assert!((p.receive_j - 138.24e-6).abs() < 1e-18);
    }

    /// An aggregating sensor with 5 own packets and 5 received sends 0.7 * 10 = 7 packets over
    /// 100 m (45 + 0.1 * 100^2 = 1045 nJ/bit = 1070.08 uJ per packet): 5 * 51.2 + 10 * 10.24 +
    /// 5 * 138.24 + 7 * 1070.08 = 256 + 102.4 + 691.2 + 7490.56 = 8540.16 uJ; it sends and
    /// receives 5 + 7 = 12 packets = 12288 bit.
    #[test]
    fn an_aggregator_by_hand() {
        let p = PacketEnergy::new(&Radio::PAPER_TRACKING);
        let tx = 1045e-9 * 1024.0;
        let e = p.type_energy(5.0, 5.0, 7.0, tx, true);
        assert!((e.sense_j - 256e-6).abs() < 1e-15);
        assert!((e.process_j - 102.4e-6).abs() < 1e-15);
        assert!((e.receive_j - 691.2e-6).abs() < 1e-15);
        assert!((e.transmit_j - 7490.56e-6).abs() < 1e-15);
        assert!((e.energy_j - 8540.16e-6).abs() < 1e-15);
        assert_eq!(e.load_bits, 12288.0);
        // A relay of the same 5 packets processes nothing: 691.2 + 5 * 1070.08 = 6041.6 uJ.
        let r = p.type_energy(0.0, 5.0, 5.0, tx, false);
        assert_eq!(r.process_j, 0.0);
        assert!((r.energy_j - 6041.6e-6).abs() < 1e-15);
        // Without its link, the aggregator spends 256 + 102.4 + 691.2 = 1049.6 uJ.
        assert!((p.local_j(5.0, 5.0, true) - 1049.6e-6).abs() < 1e-15);
    }

    /// `local_j` plus the transmit energy is `type_energy` to the last bit, and `add_type` on a
    /// default value yields `type_energy` (0 + x = x), for every combination of arguments.
    #[test]
    fn the_parts_add_up_bit_for_bit() {
        let radio = Radio::PAPER_TRACKING;
        let p = PacketEnergy::new(&radio);
        for own in [0.0, 1.0, 3.0, 5.5] {
            for inflow in [0.0, 0.35, 2.0, 7.7] {
                for aggregates in [false, true] {
                    for tx_per_bit in [45e-9, 1.2345e-6, 9.87e-5] {
                        let out = if aggregates { 0.3 } else { 1.0 } * (own + inflow);
                        let tx = tx_per_bit * radio.packet_bits;
                        let e = p.type_energy(own, inflow, out, tx, aggregates);
                        assert_eq!(p.local_j(own, inflow, aggregates) + tx * out, e.energy_j);
                        let mut u = UavEnergy::default();
                        u.add_type(&radio, own, inflow, out, tx_per_bit, aggregates);
                        assert_eq!(u, e);
                    }
                }
            }
        }
    }
}
