//! The gait walks, and the physics holds while it does: tests over a gait evolved here.

mod common;

use kernel::eval::{simulate, Settings, Style, REPLAY_MIN_STEPS};
use kernel::ga::Operators;
use kernel::genome::Genome;
use kernel::rng::SplitMix64;
use kernel::run;
use kernel::sim::{Exclusion, Landing, STEP_MIN};
use kernel::trial::{self, Trial};
use std::sync::OnceLock;

/// A run at 0.5 m with the small budget the README's table uses (pop 300, 60 generations,
/// seed 1).
fn evolved() -> &'static run::Evolved {
    static EVOLVED: OnceLock<run::Evolved> = OnceLock::new();
    EVOLVED.get_or_init(|| {
        let config = run::Config {
            seed: 1,
            size: 300,
            generations: 60,
            trial: Trial::new(0.5, 10.0, Style::default()).unwrap(),
            ops: Operators::default(),
            from: None,
            body: kernel::BodyKind::Paper,
        };
        run::evolve(&config, |trial, pop| pop.iter().map(|g| trial.evaluate(g)).collect(), |_, _| {})
    })
}

/// Its walker, picked as `sanwalk paper` picks.
fn walker() -> &'static Genome {
    static WALKER: OnceLock<Genome> = OnceLock::new();
    WALKER.get_or_init(|| {
        let e = evolved();
        e.population[e.best].clone()
    })
}

/// The paper's figure 4: different walks for one step length. The run's gallery holds at least
/// four walks whose movement patterns differ pairwise (knee curves 8° RMS apart over the stride,
/// or hip curves 6°), each walking honestly (20 s replay) and for 120 s.
#[test]
fn the_gallery_holds_walks_that_move_differently() {
    let mut archive = evolved().archive.clone();
    let gallery = archive.gallery(8, &Settings::new(0.5, 10.0));
    assert!(gallery.len() >= 4, "{} gallery walks", gallery.len());
    for (i, a) in gallery.iter().enumerate() {
        assert!(trial::walks(&a.genome, 0.5) && trial::stable(&a.genome, 0.5), "walk {i}");
        for b in &gallery[..i] {
            let (hip, knee) = kernel::gait::pattern_distance(&a.outcome.gait, &b.outcome.gait);
            assert!(knee >= 8.0 || hip >= 6.0, "walk {i}: hip {hip:.1}° knee {knee:.1}° apart");
        }
    }
}

/// Genomes to check the physics on: the walker and a spread of random ones.
fn genomes() -> Vec<Genome> {
    let mut v = vec![walker().clone()];
    v.extend((0..200).map(|i| Genome::random(&mut SplitMix64::stream(77, 0, i))));
    v
}

#[test]
fn the_evolved_gait_walks_at_the_step_length_asked_for() {
    let r = trial::replay(walker(), 0.5);
    assert_eq!(r.excluded, Exclusion::None, "{r:?}");
    assert!(r.steps >= REPLAY_MIN_STEPS, "{r:?}");
    assert!((r.step_length - 0.5).abs() <= 0.05, "{r:?}");
    assert!(r.distance > 5.0, "it goes somewhere: {r:?}");
}

#[test]
fn the_stance_foot_never_moves_while_it_is_the_stance_foot() {
    for g in genomes() {
        let settings = Settings::new(0.5, 20.0);
        let mut last: Option<(kernel::dynamics::Side, [f64; 2])> = None;
        simulate(&g, &settings, |sim, _| {
            let pose = sim.pose();
            let stance = sim.stance();
            let foot = pose.foot[stance as usize];
            if let Some((side, at)) = last {
                if side == stance {
                    assert_eq!(
                        foot,
                        at,
                        "stance foot moved at t={} step {} genome {}",
                        sim.time(),
                        sim.step_index(),
                        g.to_code()
                    );
                }
            }
            last = Some((stance, foot));
        });
    }
}

/// No foot goes more than 1 mm below the ground in any state of a walk. A walk whose feet
/// both sink (double support, which the model lacks; random nets do it as they crumple) is
/// stopped at that step and excluded; the evolved walker never does.
#[test]
fn no_foot_goes_more_than_a_millimetre_below_the_ground() {
    let mut lowest = f64::INFINITY;
    let mut sank = 0;
    let all = genomes();
    for g in &all {
        let settings = Settings::new(0.5, 20.0);
        let o = simulate(g, &settings, |sim, _| {
            if sim.excluded() == Exclusion::None {
                for foot in sim.pose().foot {
                    lowest = lowest.min(foot[1]);
                }
            }
        });
        sank += (o.excluded == Exclusion::Sank) as usize;
    }
    assert!(lowest >= -0.001, "a foot reached {lowest} m");
    assert!(sank > 0 && sank < all.len(), "the sweep exercises sinking: {sank} of {}", all.len());
    assert_ne!(trial::replay(walker(), 0.5).excluded, Exclusion::Sank);
}

#[test]
fn at_heel_strike_no_point_jumps() {
    // Over each physics step, no point may move further than its speed allows. The largest
    // step-to-step displacement at strikes must stay within that of ordinary steps (times a
    // margin for the strike's own velocity change), so a swap that teleports a point fails.
    let g = walker();
    let settings = Settings::new(0.5, 20.0);
    let mut prev: Option<kernel::dynamics::Pose> = None;
    let (mut worst_strike, mut worst_plain): (f64, f64) = (0.0, 0.0);
    let mut strikes = 0;
    simulate(g, &settings, |sim, strike| {
        let pose = sim.pose();
        if let Some(p) = prev {
            let mut moved: f64 = dist(p.hip, pose.hip);
            for s in 0..2 {
                moved = moved.max(dist(p.knee[s], pose.knee[s])).max(dist(p.foot[s], pose.foot[s]));
            }
            if strike.is_some() {
                worst_strike = worst_strike.max(moved);
                strikes += 1;
            } else {
                worst_plain = worst_plain.max(moved);
            }
        }
        prev = Some(pose);
    });
    assert!(strikes >= 10);
    assert!(worst_strike <= 2.0 * worst_plain, "{worst_strike} vs {worst_plain}");
    assert!(worst_plain < 0.05, "no point moves 5 cm in 1/240 s: {worst_plain}");
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

#[test]
fn steps_land_on_the_ground_ahead_and_alternate_feet() {
    let g = walker();
    let settings = Settings::new(0.5, 20.0);
    let mut landings = Vec::new();
    let outcome = simulate(g, &settings, |_, strike| {
        if let Some(s) = strike {
            assert!(s.at[1].abs() < 1e-3, "landed at height {}", s.at[1]);
            if s.kind != Landing::Replant {
                landings.push(s);
            }
        }
    });
    let steps: Vec<_> = landings.iter().filter(|s| s.kind == Landing::Step).collect();
    assert!(steps.len() >= REPLAY_MIN_STEPS as usize);
    for w in steps.windows(2) {
        assert_ne!(w[0].side, w[1].side, "steps alternate feet: {w:?}");
        assert!(w[1].length >= STEP_MIN, "a step lands ahead: {w:?}");
    }
    // Each step is measured from the other foot's last footprint (a fault leaves one of its
    // own; replants leave none), exactly as a viewer measures the drawn footprints.
    let mut footprint = [0.0, f64::NAN]; // the start's stance foot (left) at 0
    for s in &landings {
        if s.kind == Landing::Step {
            let from = footprint[s.side.other() as usize];
            assert!((s.at[0] - s.length - from).abs() < 1e-12, "{s:?} from {from}");
        }
        footprint[s.side as usize] = s.at[0];
    }
    // The step length and cadence are what a viewer measures on the footprints of the walk
    // after the start: the mean step, and the steps from the first to the last.
    let steady: Vec<_> = steps.iter().filter(|s| s.time >= kernel::gait::SETTLE_SECONDS).collect();
    let (first, last) = (steady[0], steady[steady.len() - 1]);
    let timed = 60.0 * (steady.len() - 1) as f64 / (last.time - first.time);
    assert!((outcome.cadence - timed).abs() < 1e-9, "cadence {} but footprints {timed}", outcome.cadence);
    let mean = steady.iter().map(|s| s.length).sum::<f64>() / steady.len() as f64;
    assert!((outcome.step_length - mean).abs() < 1e-12, "step length {} but footprints {mean}", outcome.step_length);
}

/// Every landing is classified by what a viewer sees, and only forward, cleared, alternating
/// landings are steps: over random and extreme genomes, no step lands behind, level or on the
/// same foot twice, and each kind of landing is met.
#[test]
fn landings_are_what_they_look_like() {
    let settings = Settings::new(0.5, 10.0);
    let mut kinds = [0u32; 5];
    for i in 0..2000u64 {
        let mut rng = SplitMix64::stream(5, 0, i);
        let g = if i % 2 == 0 { Genome::random(&mut rng) } else { Genome::extreme(&mut rng) };
        let mut last_step: Option<kernel::dynamics::Side> = None;
        let mut seen_steps = 0;
        let o = simulate(&g, &settings, |_, strike| {
            if let Some(s) = strike {
                kinds[s.kind as usize] += 1;
                if s.kind == Landing::Step {
                    seen_steps += 1;
                    assert!(s.length >= STEP_MIN, "{s:?}");
                    assert_ne!(Some(s.side), last_step, "{s:?}");
                    last_step = Some(s.side);
                }
                if s.kind == Landing::Stumble {
                    assert!(s.length < STEP_MIN, "{s:?}");
                }
            }
        });
        // The landings a watcher sees are the outcome's: one step per step counted.
        assert_eq!(seen_steps, o.steps, "genome {i}");
    }
    for kind in Landing::ALL {
        if kind != Landing::Step {
            assert!(kinds[kind as usize] > 0, "no {} met over the sweep: {kinds:?}", kind.name());
        }
    }
}

#[test]
fn same_genome_same_walk_bit_for_bit() {
    let g = walker();
    let settings = Settings::new(0.5, 20.0);
    let a = kernel::evaluate(g, &settings);
    let b = kernel::evaluate(&Genome::from_code(&g.to_code()).unwrap(), &settings);
    assert_eq!(a.to_array().map(f64::to_bits), b.to_array().map(f64::to_bits));
}

/// Wild genomes: random ones and extremes (every weight at -2 or 2, every real at a bound),
/// 100,000 in all. No panic, every fitness and metric finite, and every exclusion counted.
#[test]
fn a_hundred_thousand_wild_genomes_give_finite_results() {
    let settings = Settings::new(0.5, 10.0);
    let mut counts = [0u32; 5];
    let n = 100_000u64;
    for i in 0..n {
        let mut rng = SplitMix64::stream(2024, 0, i);
        let g = if i % 2 == 0 { Genome::random(&mut rng) } else { Genome::extreme(&mut rng) };
        let o = kernel::evaluate(&g, &settings);
        for (k, v) in o.to_array().iter().enumerate() {
            assert!(v.is_finite(), "genome {i}: metric {k} is {v}");
        }
        counts[o.excluded as usize] += 1;
    }
    // Most random nets fall: the exclusions are doing their job.
    assert!(
        counts[Exclusion::HipTooLow as usize] + counts[Exclusion::KneeTooLow as usize] > (n / 2) as u32,
        "{counts:?}"
    );
    eprintln!("exclusions over {n} wild genomes (none, hip, knee, unstable, sank): {counts:?}");
}

/// The committed runs' genome codes (docs/runs), evolved by `sanwalk paper`. The body with
/// feet's runs are measurements of a body whose walks do not yet all walk honestly (README, "Two
/// bodies"): the walks committed as walks are the paper's body's.
fn committed_codes() -> Vec<(f64, Genome)> {
    common::committed_runs(|name| !name.starts_with("feet-"))
}

/// A step is what a viewer counts [model 6]: over any 20 s replay the reported step length
/// (the mean forward distance from the other foot's footprint to the landing foot, over the
/// steps after the start's 2 s) agrees within 3% with the hip's travel between the first and
/// the last of those steps divided by the steps between them, over committed, gallery and
/// evolved gaits, a run's whole last generation, and random and extreme genomes: every one
/// that takes 15 steps with no faulty landing after the start. The start (the fixed starting
/// pose, and the short or faulty steps some walks take to get going) is not the walk a viewer
/// measures, so it does not count.
#[test]
fn the_step_length_is_hip_travel_per_step() {
    let mut gaits: Vec<(f64, Genome)> = committed_codes();
    gaits.push((0.5, walker().clone()));
    gaits.extend(
        evolved().archive.clone().gallery(8, &Settings::new(0.5, 10.0)).iter().map(|e| (0.5, e.genome.clone())),
    );
    let evolved_count = gaits.len();
    // The whole last generation of the run: walks, near-walks and stumblers.
    gaits.extend(evolved().population.iter().map(|g| (0.5, g.clone())));
    for i in 0..4000u64 {
        let mut rng = SplitMix64::stream(99, 0, i);
        gaits.push((0.5, if i % 2 == 0 { Genome::random(&mut rng) } else { Genome::extreme(&mut rng) }));
    }
    let (mut checked, mut faulty, mut worst) = (0, 0, 0.0f64);
    for (k, (target, g)) in gaits.iter().enumerate() {
        let settings = Settings::new(*target, kernel::eval::REPLAY_SECONDS);
        // Over the steps after the start, as the step length is measured.
        let (mut first, mut last, mut counted) = (None, 0.0, 0u32);
        let o = simulate(g, &settings, |sim, strike| {
            if strike.is_some_and(|s| s.kind == Landing::Step && s.time >= kernel::gait::SETTLE_SECONDS) {
                first.get_or_insert(sim.hip_x());
                last = sim.hip_x();
                counted += 1;
            }
        });
        if o.steps < REPLAY_MIN_STEPS || o.excluded != Exclusion::None || o.distance <= 0.0 {
            assert!(k >= evolved_count, "evolved gait {k} does not walk: {o:?}");
            continue;
        }
        if o.gait.late_faults > 0 {
            // A walk that also stumbles and shuffles moves its feet between steps; those
            // landings are counted apart (and shown), not folded into the step length.
            assert!(k >= evolved_count, "committed or gallery gait {k} has faults: {o:?}");
            faulty += 1;
            continue;
        }
        assert!(counted >= 2, "gait {k}: steps after the start");
        let per_step = (last - first.unwrap()) / (counted - 1) as f64;
        let gap = (per_step - o.step_length).abs() / o.step_length;
        worst = worst.max(gap);
        assert!(
            gap <= 0.03,
            "gait {k} ({}): hip travel / steps {per_step:.4} m, step length {:.4} m",
            g.to_code(),
            o.step_length
        );
        checked += 1;
    }
    assert!(checked > evolved_count + 20, "a run's whole generation is checked too: {checked}");
    eprintln!("{checked} walks checked, largest gap {:.2}%; {faulty} faulty walks left out", 100.0 * worst);
}

/// An end's report names the run's pick (an honest walk), not the fittest, also when the person
/// picks at the last generation before it is evaluated and the run goes on past it: the page's
/// history is the same whether the pick came before or after the end, and when a run saved with
/// that pick in flight resumes (the page makes its picks again) and reaches the old end.
#[test]
fn an_end_picked_before_it_is_evaluated_reports_the_runs_pick() {
    let trial = Trial::new(0.5, 10.0, Style::default()).unwrap();
    let config = run::Config {
        seed: 3,
        size: 24,
        generations: 2,
        trial: trial.clone(),
        ops: Operators::default(),
        from: Some(walker().clone()),
        body: kernel::BodyKind::Paper,
    };
    #[derive(PartialEq)]
    enum Pick {
        After,
        Before,
        Resumed,
    }
    let end_report = |how: Pick| {
        let mut run = run::Evolution::new(config.clone());
        let outcomes = run.population().iter().map(|g| trial.evaluate(g)).collect();
        run.advance(&trial, outcomes).unwrap();
        if how == Pick::Resumed {
            // Saved before evaluating generation 1 with a pick there in flight: the run's
            // generations then are 2 + MORE_GENERATIONS; it was asked for 2.
            let saved = run::Config { generations: 2 + run::MORE_GENERATIONS, ..config.clone() };
            run = run::Evolution::resume(saved, 2, run.generation(), run.population().to_vec(), run.archive().clone())
                .unwrap();
        }
        let at = run.population().iter().position(|g| g == walker()).expect("the walker is kept as an elite");
        if how != Pick::After {
            run.pick(vec![walker().clone()]).unwrap();
        }
        // A random genome made the fittest: the fittest is not the walk the run picks.
        let mut outcomes: Vec<_> = run.population().iter().map(|g| trial.evaluate(g)).collect();
        let decoy = (at + 1) % outcomes.len();
        outcomes[decoy].fitness = outcomes[at].fitness + 1.0;
        let report = run.advance(&trial, outcomes).unwrap();
        assert_eq!(run.config().generations, if how == Pick::After { 2 } else { 2 + run::MORE_GENERATIONS });
        (report.best, at, decoy)
    };
    let (after, at, decoy) = end_report(Pick::After);
    assert_ne!(at, decoy);
    assert_eq!(after, at, "the natural end reports the pick");
    assert_eq!(end_report(Pick::Before).0, at, "an end picked at before it is evaluated reports the pick too");
    assert_eq!(end_report(Pick::Resumed).0, at, "and so does that end when the run resumes with the pick");
}
