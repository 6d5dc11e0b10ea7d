//! Body parameters of the planar lower-body model [paper 3.1]: data, not constants in code.
//! Defaults follow Winter's anthropometric table for a 70 kg, 1.75 m adult.

/// Which body a genome drives: the paper's, or the one with feet and ankles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BodyKind {
    /// As in the paper [3.1, 3.2]: point feet, one foot on the ground at a time.
    #[default]
    Paper = 0,
    /// Shins ending in an ankle and a foot with a heel and a toe: double support, a push-off.
    Feet = 1,
}

impl BodyKind {
    pub const ALL: [BodyKind; 2] = [BodyKind::Paper, BodyKind::Feet];

    /// The name `sanwalk --body` and links use.
    pub fn name(self) -> &'static str {
        match self {
            BodyKind::Paper => "paper",
            BodyKind::Feet => "feet",
        }
    }

    pub fn from_name(name: &str) -> Option<BodyKind> {
        BodyKind::ALL.into_iter().find(|b| b.name() == name)
    }

    pub fn from_code(code: u32) -> Option<BodyKind> {
        BodyKind::ALL.get(code as usize).copied()
    }
}

/// One leg segment: thigh or shin (the shin carries the foot's mass).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Length in metres.
    pub length: f64,
    /// Mass in kilograms.
    pub mass: f64,
    /// Centre of mass as a fraction of the length from the proximal joint.
    pub com: f64,
    /// Radius of gyration about the centre of mass, as a fraction of the length.
    pub gyration: f64,
}

impl Segment {
    /// Moment of inertia about the segment's own centre of mass (kg m²).
    pub fn inertia(&self) -> f64 {
        let r = self.gyration * self.length;
        self.mass * r * r
    }
}

/// The whole body: pelvis (with the virtual upper body) as a point mass at the hip joint,
/// two thighs, two shins, point feet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    pub thigh: Segment,
    pub shin: Segment,
    /// Pelvis plus the upper body it carries, lumped at the hip joint.
    pub pelvis_mass: f64,
    /// Gravitational acceleration (m/s²).
    pub gravity: f64,
    /// Peak actuator torques (N m): human-plausible limits [model 4].
    pub hip_torque_max: f64,
    pub knee_torque_max: f64,
    /// Knee hyper-extension stop: a stiff spring-damper below zero flexion.
    pub knee_stop_stiffness: f64,
    pub knee_stop_damping: f64,
    /// Weak straight knee [3.3.3]: eq. 1's knee torque is scaled from `knee_weak_floor`
    /// at a straight knee up to 1 at `knee_weak_angle` of flexion and beyond.
    pub knee_weak_floor: f64,
    pub knee_weak_angle: f64,
    /// The swing knee's eq. 1 gains as a share of the leg's ks and kd. A person's knee swings
    /// mostly passively (its muscles are quiet in mid-swing): flexed by the thigh's forward
    /// swing, extended again as the thigh slows. Held at the hip's stiffness it swings as a
    /// rigid bent pendulum instead (measured: docs/model.md, "Torques").
    pub swing_knee_compliance: f64,
    /// Terminal-swing knee extension [3.3.3, an assist]: once the swing thigh is forward of
    /// `terminal_swing_thigh` (rad) and retracting, the swing knee is driven towards
    /// `terminal_swing_knee` (rad) by its own PD gains (N m/rad, N m s/rad), in place of eq. 1.
    /// Walking controllers that land on a straight knee command it so in the last part of swing
    /// (SIMBICON's second swing state, Yin, Loken & van de Panne 2007); a person's hamstrings
    /// and quadriceps do the same (docs/model.md, "Torques").
    pub terminal_swing_thigh: f64,
    pub terminal_swing_knee: f64,
    pub terminal_swing_stiffness: f64,
    pub terminal_swing_damping: f64,
    /// The share of the swing hip's torque the stance hip balances [3.1 reading]: the pelvis is
    /// held upright from outside, so its hips could push against it freely; a person's stance
    /// hip also balances the trunk against the swing hip (SIMBICON: stance hip = - torso -
    /// swing). The stance hip's eq. 1 torque T becomes (1 - b) T - b x (swing hip torque), and
    /// the holding torque left is measured (`Measures::pelvis_torque`).
    pub pelvis_balance: f64,
    /// The body with feet's own parts (`BodyKind::Feet`); the paper's body ignores them.
    pub feet: Feet,
}

/// What the body with feet has that the paper's does not: shins that end in an ankle and a
/// rigid foot with a heel and a toe point [beyond the paper; model 2 readings]. Sizes from
/// Winter's anthropometric table (Biomechanics and Motor Control of Human Movement, table 4.1),
/// as fractions of stature scaled to this body's 0.86 m leg (hip to sole: Winter's 0.530 of
/// stature, so a stature of 1.62 m): ankle height 0.039, foot length 0.152 of stature; foot
/// mass 0.0145 of the body's, taken from the paper's shin, which carries the foot lumped. The
/// hip-to-sole length stays the paper's, so both bodies stand equally tall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Feet {
    /// Knee to ankle: the paper's shin less the ankle's height above the sole.
    pub shin: Segment,
    pub foot_mass: f64,
    /// Ankle above the sole (m).
    pub ankle_height: f64,
    /// Heel behind and toe ahead of the ankle, along the sole (m): 0.23 and 0.77 of the foot's
    /// length (the ankle over the back of the arch).
    pub heel: f64,
    pub toe: f64,
    /// The foot's centre of mass from the ankle, in the foot's frame (forward, up; m): Winter's
    /// 0.5 of the heel-to-toe line, at half the ankle's height.
    pub foot_com: [f64; 2],
    /// The foot's radius of gyration about its centre of mass (m): Winter's 0.475 of its length.
    pub foot_gyration: f64,
    /// Peak ankle torque (N m): people's plantarflexors reach about 1.5-2 N m/kg in walking.
    pub ankle_torque_max: f64,
    /// The ankle's range (rad, dorsiflexion positive; people: about 20° up, 30-50° down): a
    /// one-sided spring-damper past either end (N m/rad, N m s/rad), as the knee's stop, but
    /// soft enough for the foot's small inertia at the physics step (about 0.02 kg m² about the
    /// ankle: the knee's 3000 and 30 would ring at 390 rad/s and damp at 1500/s, past what RK4
    /// at 240 Hz holds).
    pub ankle_range: [f64; 2],
    pub ankle_stop: [f64; 2],
    /// The ankle's eq. 1 damping as a share of its stiffness (s): the foot's own motion damped
    /// in about a step, not slowed for a whole stance.
    pub ankle_damping_time: f64,
    /// Friction coefficient between sole and ground (a reading: rubber on a dry floor, 0.8);
    /// a stance needing more is a slip, counted as a fault.
    pub friction: f64,
    /// Baumgarte stabilisation of the contacts (1/s): drift is pulled back at this rate.
    pub contact_stabilisation: f64,
}

impl Default for Feet {
    fn default() -> Self {
        let stature = 0.86 / 0.530;
        let ankle_height = 0.039 * stature;
        let length = 0.152 * stature;
        let mass = 0.0145 * 70.0;
        Feet {
            shin: Segment { length: 0.43 - ankle_height, mass: 4.3 - mass, com: 0.433, gyration: 0.302 },
            foot_mass: mass,
            ankle_height,
            heel: 0.23 * length,
            toe: 0.77 * length,
            foot_com: [0.27 * length, -0.5 * ankle_height],
            foot_gyration: 0.475 * length,
            ankle_torque_max: 150.0,
            ankle_range: [-0.7, 0.35],
            ankle_stop: [300.0, 3.0],
            ankle_damping_time: 0.02,
            friction: 0.8,
            contact_stabilisation: 30.0,
        }
    }
}

impl Default for Body {
    fn default() -> Self {
        Body {
            thigh: Segment { length: 0.43, mass: 7.0, com: 0.433, gyration: 0.323 },
            shin: Segment { length: 0.43, mass: 4.3, com: 0.433, gyration: 0.302 },
            pelvis_mass: 47.4,
            gravity: 9.81,
            hip_torque_max: 200.0,
            knee_torque_max: 200.0,
            knee_stop_stiffness: 3000.0,
            knee_stop_damping: 30.0,
            knee_weak_floor: 0.3,
            knee_weak_angle: 0.35,
            swing_knee_compliance: 0.15,
            terminal_swing_thigh: 0.1,
            terminal_swing_knee: 0.05,
            terminal_swing_stiffness: 80.0,
            terminal_swing_damping: 8.0,
            pelvis_balance: 0.5,
            feet: Feet::default(),
        }
    }
}

impl Body {
    /// Leg length, hip to foot with the knee straight.
    pub fn leg_length(&self) -> f64 {
        self.thigh.length + self.shin.length
    }

    pub fn total_mass(&self) -> f64 {
        self.pelvis_mass + 2.0 * (self.thigh.mass + self.shin.mass)
    }
}
