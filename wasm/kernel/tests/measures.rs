//! The gait measures on the paper's body, where their answers are known: point feet, one foot
//! down at a time [3.2], so stance is half the stride, nothing is down twice, no heel lands
//! before its toe and the ankle never turns; and the human-likeness figures are the distances of
//! the gait cycle the page draws from people's curves on the walk's own clock. Over walks of
//! `sanwalk paper` on the paper's body, each in its 20 s replay.

mod common;

use kernel::cycle::Cycle;
use kernel::eval::{gait_cycle, simulate, Outcome, Settings, REPLAY_MIN_STEPS, REPLAY_SECONDS};
use kernel::gait::SETTLE_SECONDS;
use kernel::genome::Genome;
use kernel::reference::{People, CYCLE_POINTS};
use kernel::sim::Landing;
use kernel::{Body, BodyKind, Sim};

/// Walks of the paper's body evolved before the body with feet (`sanwalk paper --pop 300 --gens
/// 60 --seed 1` of that build, 0.3-0.7 m): their links replay as they did.
const PAPER_WALKS: [(f64, &str); 5] = [
    (0.3, "AzXLlEXv5f__KPwni6ezF4FVXLeHL9xveEZ3AADBD9eaGawZYEE7UI6nJQGCYeSAiADCRRFAioAibgOYMGTEkMgERqOAaAJHbgEQLgxCRCIIKhNACGIgkS51"),
    (0.4, "AwsojanV8Iv-XsmtS2p01FF8IahvJkj1e1BzSYBNCBSeS7F6XLljWjFbVsgWSiOkhRI0RRSXkECSTOOIYVsyMcmEIaGmEGMiREwmDESojQtEkCMVQRwYkC6I"),
    (0.5, "A1rCNOSt90B0Lt91PM_alHjL1YF86Zk8xGhDVDGIE163kqyBchti6aHuVeMgaqMQjCMFZYKoRVoCRYO4iCMRbsqEJCG3MYMGSBlJacgYahKVSdnECaGIiTWm"),
    (0.6, "A_nZaCmRpiuIbhvl2wAACh1HsBctEHrBE5FI1kqSIuDCYbQzfaZcHtO2VcsyAgBBUQCoBRiJSQKZUeAAEtsmjCMEhdI0ESMmigIibdi0bOLIiOHGMRInjY3Z"),
    (0.7, "A7vEYAbegeV2BZlFsWv7GZCWMv___M7IJtsivTcEKhCqZ8bLppR7rxR5LJpEYGNECGNCJgskKZG0LFE2IqQ0bgBFBQQoAhEGKWQiJuM4UCLESNG4MFI2jBbU"),
];

/// Those walks, and the committed runs' walks and their galleries' (docs/runs) on the paper's
/// body: step length asked, genome.
fn paper_walks() -> Vec<(f64, Genome)> {
    let mut out: Vec<(f64, Genome)> =
        PAPER_WALKS.iter().map(|&(target, code)| (target, Genome::from_code(code).unwrap())).collect();
    let on_paper_body = |target: f64, g: &Genome| {
        let settings = Settings::new(target, REPLAY_SECONDS);
        Sim::new(&settings.body, g, settings.rate_hz).body_kind() == BodyKind::Paper
    };
    out.extend(committed_walks().into_iter().filter(|(target, g)| on_paper_body(*target, g)));
    out
}

/// The committed runs' walks and their galleries' (docs/runs): step length asked, genome.
fn committed_walks() -> Vec<(f64, Genome)> {
    common::committed_runs(|name| name.starts_with("paper"))
}

/// RMS over both legs' cycle points of a leg curve's difference from a reference.
fn rms(cycle: &Cycle, curve: impl Fn(&kernel::gait::LegCurve) -> [f64; CYCLE_POINTS], reference: &[f64]) -> f64 {
    let (mut sq, mut n) = (0.0, 0);
    for leg in cycle.legs.iter().flatten() {
        let c = curve(leg);
        for i in 0..CYCLE_POINTS {
            sq += (c[i] - reference[i]) * (c[i] - reference[i]);
            n += 1;
        }
    }
    (sq / n as f64).sqrt()
}

/// What a viewer reads of the strides from the steps: per leg, over the strides that start
/// after 1 s and end after 2 s, the mean share of the stride from the leg's step to the other
/// foot's (where the paper's body lifts the old stance foot [3.2]), and the mean knee of the
/// leg as the other foot steps.
struct ByHand {
    stance: f64,
    knee_at_toe_off: f64,
    strides: u32,
}

fn read_by_hand(g: &Genome, settings: &Settings) -> ByHand {
    let (mut start, mut other_step) = ([None::<f64>; 2], [None::<(f64, f64)>; 2]);
    let (mut stance, mut knee, mut strides) = (0.0, 0.0, 0);
    simulate(g, settings, |sim, strike| {
        let Some(s) = strike.filter(|s| s.kind == Landing::Step) else { return };
        let (me, other) = (s.side as usize, 1 - s.side as usize);
        if let (Some(t0), Some((t1, k))) = (start[me].filter(|&t| t > 1.0), other_step[me]) {
            if s.time > SETTLE_SECONDS {
                stance += (t1 - t0) / (s.time - t0);
                knee += k;
                strides += 1;
            }
        }
        start[me] = Some(s.time);
        other_step[me] = None;
        other_step[other] = Some((s.time, sim.joint_angles(s.side.other()).0[1].to_degrees()));
    });
    ByHand { stance: stance / strides as f64, knee_at_toe_off: knee / strides as f64, strides }
}

#[test]
fn on_the_paper_s_body_stance_is_half_the_stride_with_no_double_support() {
    let leg = Body::default().leg_length();
    eprintln!("target  stance  people  knee@toe-off  loading  timed  shape  ankle");
    let mut honest = 0;
    for (target, g) in paper_walks() {
        let settings = Settings::new(target, REPLAY_SECONDS);
        let (cycle, o): (Cycle, Outcome) = gait_cycle(&g, &settings);
        if !o.walks(target, REPLAY_MIN_STEPS) {
            continue;
        }
        honest += 1;
        let m = &o.gait;
        assert!(m.strides >= 10, "{target}: {} strides", m.strides);
        // Stance: the foot down from its strike until the other foot's step, about half.
        let hand = read_by_hand(&g, &settings);
        assert!((0.47..0.53).contains(&m.stance_share), "{target}: stance {}", m.stance_share);
        // Within a physics step of the steps' own times (1/240 s of a stride of 0.8-1.4 s).
        assert!((m.stance_share - hand.stance).abs() < 0.005, "{target}: {} against {}", m.stance_share, hand.stance);
        assert_eq!(hand.strides, m.strides, "{target}");
        assert!(
            (m.knee_at_toe_off - hand.knee_at_toe_off).abs() < 1e-4,
            "{target}: {} against {}",
            m.knee_at_toe_off,
            hand.knee_at_toe_off
        );
        // One foot down at a time, a point that lands and leaves at once, no ankle, no force.
        assert_eq!((m.double_support_share, m.double_support_stride_share), (0.0, 0.0), "{target}");
        assert_eq!((m.heel_first_share, m.toe_last_share, m.heel_toe_share), (0.0, 0.0, 0.0), "{target}");
        assert_eq!((m.required_friction_max, m.required_friction_median, m.push_off_plantarflexion), (0.0, 0.0, 0.0));
        // People at this walk's step, on its own clock: the cycle the page draws.
        let people = People::at(o.step_length / leg);
        let timed = people.timed();
        assert_eq!(
            (cycle.reference_hip, cycle.reference_knee, cycle.reference_ankle),
            (timed.thigh, timed.knee, timed.ankle)
        );
        assert_eq!((cycle.people_toe_off, m.people_toe_off), (people.toe_off, people.toe_off));
        let hip = rms(&cycle, |l| l.hip, &timed.thigh);
        let knee = rms(&cycle, |l| l.knee, &timed.knee);
        assert!((m.hip_rms - hip).abs() < 1e-9 && (m.knee_rms - knee).abs() < 1e-9, "{target}");
        assert!((m.human_rms - ((hip * hip + knee * knee) / 2.0).sqrt()).abs() < 1e-9);
        // The ankle that never turns is as far from people's as their ankle curve is from 0.
        let ankle = (timed.ankle.iter().map(|a| a * a).sum::<f64>() / CYCLE_POINTS as f64).sqrt();
        assert!((m.ankle_rms - ankle).abs() < 1e-9, "{target}: {} against {ankle}", m.ankle_rms);
        // The shape-only distance: people's stance stretched over each leg's.
        let (mut sq, mut n) = (0.0, 0.0);
        for l in cycle.legs.iter().flatten() {
            let aligned = people.aligned(l.stance);
            for i in 0..CYCLE_POINTS {
                sq += (l.hip[i] - aligned.thigh[i]).powi(2) + (l.knee[i] - aligned.knee[i]).powi(2);
                n += 2.0;
            }
        }
        assert!((m.human_shape_rms - (sq / n).sqrt()).abs() < 1e-9, "{target}");
        eprintln!(
            "{target:.1}  {:.3}  {:.3}  {:.1}°  {:.1}°  {:.1}°  {:.1}°  {:.1}°",
            m.stance_share,
            m.people_toe_off,
            m.knee_at_toe_off,
            m.loading_response_flexion,
            m.human_rms,
            m.human_shape_rms,
            m.ankle_rms
        );
    }
    assert!(honest >= 5, "{honest} honest walks of the paper's body");
}
