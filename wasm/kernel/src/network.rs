//! The sensor-actuator network [paper 2.1, 3.3.1]: an 8-8-4 net of binary nodes with integer
//! weights in -2..=2, mirror-symmetric between the left and right leg.
//!
//! Every node is numbered per leg: 0 touch sensor, 1 hip-front, 2 hip-back and 3 knee-back
//! angle sensors, 4..8 hidden nodes, 8 hip actuator, 9 knee actuator; the right leg's node k
//! is `10 + k`. Hidden and actuator nodes ("targets") receive from all 20 nodes, self-loops
//! included: 12 x 20 = 240 connections. Mirror symmetry makes the weight of a connection
//! depend only on the target's kind, the source's kind and whether the two are on the same
//! leg, so the 120 free weights of a genome are indexed `target_kind * 20 + other_leg * 10 +
//! source_kind` (target_kind 0..6 is hidden 0..4, hip actuator, knee actuator).

use crate::genome::{Genome, FREE_WEIGHTS};

pub const SENSORS_PER_LEG: usize = 4;
pub const NODES_PER_LEG: usize = 10;
pub const TARGETS_PER_LEG: usize = 6;
pub const SOURCES: usize = 2 * NODES_PER_LEG;
pub const TARGETS: usize = 2 * TARGETS_PER_LEG;
const _: () = assert!(TARGETS_PER_LEG * SOURCES == FREE_WEIGHTS);

/// Sensor kinds within a leg.
pub const TOUCH: usize = 0;
pub const HIP_FRONT: usize = 1;
pub const HIP_BACK: usize = 2;
pub const KNEE_BACK: usize = 3;
/// Actuator kinds within a leg's targets.
pub const HIP_ACTUATOR: usize = 4;
pub const KNEE_ACTUATOR: usize = 5;

/// Bits of the sensor nodes in the network's 20-bit output word.
pub const SENSOR_MASK: u32 = 0b1111 | (0b1111 << NODES_PER_LEG);

/// Index of a target in the 20-node numbering.
#[inline]
const fn target_node(t: usize) -> usize {
    (t / TARGETS_PER_LEG) * NODES_PER_LEG + SENSORS_PER_LEG + t % TARGETS_PER_LEG
}

/// The full 240-connection weight matrix, expanded from the 120 free weights by the mirror.
/// `column[s][t]` is the weight from source node `s` to target `t`.
pub fn expand_weights(genome: &Genome) -> [[i32; TARGETS]; SOURCES] {
    let mut column = [[0i32; TARGETS]; SOURCES];
    for (s, col) in column.iter_mut().enumerate() {
        let (source_leg, source_kind) = (s / NODES_PER_LEG, s % NODES_PER_LEG);
        for (t, w) in col.iter_mut().enumerate() {
            let (target_leg, target_kind) = (t / TARGETS_PER_LEG, t % TARGETS_PER_LEG);
            let other = (source_leg != target_leg) as usize;
            *w = genome.weights[target_kind * SOURCES + other * NODES_PER_LEG + source_kind] as i32;
        }
    }
    column
}

/// The running network: node values and the inputs they follow.
#[derive(Clone, Debug)]
pub struct Network {
    column: [[f64; TARGETS]; SOURCES],
    /// Node input `x_j = sum_i w_ij o_i`, kept up to date incrementally: outputs are binary,
    /// so an input changes only when some output flips, by that output's column.
    input: [f64; TARGETS],
    /// Node value `v_j`, following its input with rate k1 rising and k2 falling.
    value: [f64; TARGETS],
    /// The 20 node outputs as bits (bit `s` for node `s`), as last added into `input`.
    applied: u32,
    /// Hidden and actuator outputs from the last update (sensor bits are zero here).
    node_outputs: u32,
    k1: f64,
    k2: f64,
}

impl Network {
    pub fn new(genome: &Genome, k1: f64, k2: f64) -> Network {
        let mut column = [[0.0; TARGETS]; SOURCES];
        for (c, w) in column.iter_mut().zip(expand_weights(genome).iter()) {
            for (x, &wi) in c.iter_mut().zip(w.iter()) {
                *x = wi as f64;
            }
        }
        Network { column, input: [0.0; TARGETS], value: [0.0; TARGETS], applied: 0, node_outputs: 0, k1, k2 }
    }

    /// One update with the sensors' bits (only `SENSOR_MASK` bits may be set): inputs take
    /// the current sensors and the previous node outputs, values lag towards the inputs, and
    /// node outputs are 1 where the value is positive.
    #[inline]
    pub fn update(&mut self, sensors: u32, dt: f64) {
        debug_assert_eq!(sensors & !SENSOR_MASK, 0);
        let outputs = sensors | self.node_outputs;
        let mut changed = outputs ^ self.applied;
        while changed != 0 {
            let s = changed.trailing_zeros() as usize;
            changed &= changed - 1;
            let sign = if outputs & (1 << s) != 0 { 1.0 } else { -1.0 };
            for (x, w) in self.input.iter_mut().zip(self.column[s].iter()) {
                *x += sign * w;
            }
        }
        self.applied = outputs;
        let mut node_outputs = 0;
        for t in 0..TARGETS {
            let (x, v) = (self.input[t], self.value[t]);
            let rate = if x > v { self.k1 } else { self.k2 };
            let v = v + dt * rate * (x - v);
            self.value[t] = v;
            if v > 0.0 {
                node_outputs |= 1 << target_node(t);
            }
        }
        self.node_outputs = node_outputs;
    }

    /// The value of actuator `kind` (HIP_ACTUATOR or KNEE_ACTUATOR) of leg 0 (left) or 1.
    #[inline]
    pub fn actuator(&self, leg: usize, kind: usize) -> f64 {
        self.value[leg * TARGETS_PER_LEG + kind]
    }

    /// All 20 node outputs as bits, as of the last update.
    pub fn outputs(&self) -> u32 {
        self.applied & SENSOR_MASK | self.node_outputs
    }

    pub fn values(&self) -> &[f64; TARGETS] {
        &self.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn mirror(node: usize) -> usize {
        (node + NODES_PER_LEG) % SOURCES
    }

    #[test]
    fn mirror_maps_the_net_onto_itself() {
        let g = Genome::random(&mut SplitMix64::new(4));
        let column = expand_weights(&g);
        for (s, col) in column.iter().enumerate() {
            for (t, &w) in col.iter().enumerate() {
                let mt = (t + TARGETS_PER_LEG) % TARGETS;
                assert_eq!(w, column[mirror(s)][mt], "source {s} target {t}");
            }
        }
        // 240 connections, every free weight used exactly twice.
        let mut uses = [0; FREE_WEIGHTS];
        for s in 0..SOURCES {
            for t in 0..TARGETS {
                let other = (s / NODES_PER_LEG != t / TARGETS_PER_LEG) as usize;
                uses[(t % TARGETS_PER_LEG) * SOURCES + other * NODES_PER_LEG + s % NODES_PER_LEG] += 1;
            }
        }
        assert!(uses.iter().all(|&u| u == 2));
    }

    #[test]
    fn mirrored_sensors_give_mirrored_actuators() {
        let g = Genome::random(&mut SplitMix64::new(8));
        let (k1, k2) = (20.0, 7.0);
        let mut a = Network::new(&g, k1, k2);
        let mut b = Network::new(&g, k1, k2);
        let mut rng = SplitMix64::new(1);
        for _ in 0..2000 {
            let left = rng.below(16);
            let right = rng.below(16);
            a.update(left | (right << NODES_PER_LEG), 0.002);
            b.update(right | (left << NODES_PER_LEG), 0.002);
            for kind in [HIP_ACTUATOR, KNEE_ACTUATOR] {
                assert_eq!(a.actuator(0, kind), b.actuator(1, kind));
                assert_eq!(a.actuator(1, kind), b.actuator(0, kind));
            }
        }
    }

    #[test]
    fn incremental_inputs_equal_the_full_sum() {
        let g = Genome::random(&mut SplitMix64::new(12));
        let w = expand_weights(&g);
        let mut net = Network::new(&g, 30.0, 5.0);
        let mut rng = SplitMix64::new(2);
        for _ in 0..1000 {
            let sensors = (rng.below(16)) | (rng.below(16) << NODES_PER_LEG);
            net.update(sensors, 0.002);
            let o = net.applied;
            for t in 0..TARGETS {
                let full: i32 = (0..SOURCES).filter(|s| o & (1 << s) != 0).map(|s| w[s][t]).sum();
                assert_eq!(net.input[t], full as f64);
            }
        }
    }

    #[test]
    fn node_values_lag_at_k1_rising_and_k2_falling() {
        // A net whose only weight is touch -> hip actuator (same leg) = 2.
        let mut g = Genome::zero();
        g.weights[HIP_ACTUATOR * SOURCES + TOUCH] = 2;
        let (k1, k2, dt) = (10.0, 2.0, 0.001);
        let mut net = Network::new(&g, k1, k2);
        for _ in 0..100 {
            net.update(1 << TOUCH, dt);
        }
        // After 0.1 s rising at k1 = 10/s: 2 (1 - e^-1) within the Euler error.
        let v = net.actuator(0, HIP_ACTUATOR);
        let want = 2.0 * (1.0 - (-1.0f64).exp());
        assert!((v - want).abs() < 0.01, "{v} vs {want}");
        assert_eq!(net.actuator(1, HIP_ACTUATOR), 0.0, "the other leg's touch sensor is off");
        for _ in 0..100 {
            net.update(0, dt);
        }
        // Falling at k2 = 2/s for 0.1 s: v e^-0.2.
        let fallen = net.actuator(0, HIP_ACTUATOR);
        assert!((fallen - v * (-0.2f64).exp()).abs() < 0.01, "{fallen}");
        assert!(net.outputs() & (1 << (SENSORS_PER_LEG + 4)) != 0, "hip actuator output is 1");
    }
}
