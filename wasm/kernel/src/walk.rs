//! One simulated walk on either body: the paper's (`Sim`, point feet, one foot down at a time)
//! or the one with feet (`FeetSim`). Evaluation, measures and exports read a walk through this
//! one face, so they hold for both bodies.

use crate::body::{Body, BodyKind};
use crate::dynamics::{Pose, Side};
#[cfg(feature = "feet")]
use crate::feet_sim::FeetSim;
use crate::genome::Genome;
use crate::network::Network;
use crate::sim::{Exclusion, FootContact, Sim, Strike};

/// A walk on the body its genome names.
#[derive(Clone, Debug)]
pub enum Walk {
    Paper(Sim),
    #[cfg(feature = "feet")]
    Feet(FeetSim),
}

macro_rules! both {
    ($self:ident, $s:ident => $e:expr) => {
        match $self {
            Walk::Paper($s) => $e,
            #[cfg(feature = "feet")]
            Walk::Feet($s) => $e,
        }
    };
}

impl Walk {
    /// The walk of `genome` on its body, from the starting pose.
    pub fn new(body: &Body, genome: &Genome, rate_hz: u32) -> Walk {
        match genome.body {
            BodyKind::Paper => Walk::Paper(Sim::new(body, genome, rate_hz)),
            #[cfg(feature = "feet")]
            BodyKind::Feet => Walk::Feet(FeetSim::new(body, genome, rate_hz)),
            // Built without the body with feet (the page's replay kernel), whose bindings refuse
            // such a genome before it gets here.
            #[cfg(not(feature = "feet"))]
            BodyKind::Feet => panic!("this kernel was built without the body with feet"),
        }
    }

    /// Advance one fixed time step; the step's landing, if any.
    #[inline]
    pub fn step(&mut self) -> Option<Strike> {
        both!(self, s => s.step())
    }

    pub fn body_kind(&self) -> BodyKind {
        both!(self, s => s.body_kind())
    }

    #[inline]
    pub fn step_index(&self) -> u64 {
        both!(self, s => s.step_index)
    }

    #[inline]
    pub fn time(&self) -> f64 {
        both!(self, s => s.time())
    }

    #[inline]
    pub fn dt(&self) -> f64 {
        both!(self, s => s.dt)
    }

    #[inline]
    pub fn excluded(&self) -> Exclusion {
        both!(self, s => s.excluded)
    }

    /// The hip's forward position as of the last finite state.
    #[inline]
    pub fn hip_x(&self) -> f64 {
        both!(self, s => s.hip_x)
    }

    /// The swing foot's lowest point as of the last step.
    #[inline]
    pub fn swing_foot_y(&self) -> f64 {
        both!(self, s => s.swing_foot_y)
    }

    /// The torque holding the pelvis upright over the last step (N m).
    #[inline]
    pub fn pelvis_torque(&self) -> f64 {
        both!(self, s => s.pelvis_torque)
    }

    /// Landings so far, by `Landing` kind.
    #[inline]
    pub fn landings(&self) -> [u32; 5] {
        both!(self, s => s.landings)
    }

    #[inline]
    pub fn stance(&self) -> Side {
        both!(self, s => s.stance())
    }

    #[inline]
    pub fn pose(&self) -> Pose {
        both!(self, s => s.pose())
    }

    #[inline]
    pub fn joint_angles(&self, side: Side) -> ([f64; 2], [f64; 2]) {
        both!(self, s => s.joint_angles(side))
    }

    #[inline]
    pub fn ankle_angles(&self) -> [f64; 2] {
        both!(self, s => s.ankle_angles())
    }

    #[inline]
    pub fn contacts(&self) -> [FootContact; 2] {
        both!(self, s => s.contacts())
    }

    #[inline]
    pub fn foot_forces(&self) -> [[f64; 2]; 2] {
        both!(self, s => s.foot_forces())
    }

    #[inline]
    pub fn leg_length(&self) -> f64 {
        both!(self, s => s.leg_length())
    }

    /// Slips so far (the body with feet's; the paper's pinned feet never slip).
    #[inline]
    pub fn slips(&self) -> u32 {
        match self {
            Walk::Paper(_) => 0,
            #[cfg(feature = "feet")]
            Walk::Feet(s) => s.slips,
        }
    }

    pub fn network(&self) -> &Network {
        both!(self, s => s.network())
    }

    pub fn actuator_targets(&self) -> [f64; 4] {
        both!(self, s => s.actuator_targets())
    }

    /// The paper's body's walk, for its own tests and studies.
    pub fn paper(&self) -> Option<&Sim> {
        match self {
            Walk::Paper(s) => Some(s),
            #[cfg(feature = "feet")]
            Walk::Feet(_) => None,
        }
    }

    /// The body with feet's walk, for its own tests and studies.
    #[cfg(feature = "feet")]
    pub fn feet(&self) -> Option<&FeetSim> {
        match self {
            Walk::Feet(s) => Some(s),
            Walk::Paper(_) => None,
        }
    }
}
