//! Tests of the run: the breeding record is what the GA did, a resumed run and one that evaluates
//! only what it does not know are the same run, picks breed and reach where they say, and a
//! generation of another trial is refused.

use super::*;
use crate::eval::Style;
use crate::ga::initial_population;

fn config() -> Config {
    Config {
        seed: 3,
        size: 24,
        generations: 5,
        trial: Trial::new(0.5, 2.0, Style::default()).unwrap(),
        ops: Operators { archive_share: 0.1, ..Operators::default() },
        from: None,
        body: BodyKind::Paper,
    }
}

fn evaluate_all(population: &[Genome]) -> Vec<Outcome> {
    let t = config().trial;
    population.iter().map(|g| t.evaluate(g)).collect()
}

/// Advances a run with its generation evaluated at the run's own trial.
fn step(run: &mut Evolution) -> Result<Generation, String> {
    let outcomes = evaluate_all(run.population());
    run.advance(&config().trial, outcomes)
}

/// A gene of a genome in genome order (reals, weights, ankle), as a number.
fn gene(g: &Genome, i: usize) -> i64 {
    use crate::genome::{FREE_WEIGHTS, REAL_COUNT};
    if i < REAL_COUNT {
        g.reals[i] as i64
    } else if i < REAL_COUNT + FREE_WEIGHTS {
        g.weights[i - REAL_COUNT] as i64
    } else {
        g.ankle[i - REAL_COUNT - FREE_WEIGHTS] as i64
    }
}

/// The breeding's record is what the GA did: each child is its parents' genes where it says
/// so, changed exactly where it says mutation changed them; the tournaments' winners are their
/// fittest entrants; elites are the fittest, unchanged; the last slots the archive's walks;
/// and a generation bred from picks has them as parents. On both bodies.
#[test]
fn the_breeding_record_is_what_the_ga_did() {
    use crate::ga::{gene_count, Origin};
    for body in [BodyKind::Paper, BodyKind::Feet] {
        let config = Config { body, ..config() };
        let mut run = Evolution::new(config.clone());
        assert!(run.breeding().is_none());
        let (mut bred, mut crossed, mut mutated) = (0, 0, 0);
        let mut favourites = Vec::new();
        while !run.is_done() {
            if run.generation() == 3 {
                favourites = vec![run.population()[2].clone(), run.population()[5].clone()];
                run.pick(favourites.clone()).unwrap();
            }
            let outcomes = evaluate_all(run.population());
            run.advance(&config.trial, outcomes).unwrap();
            let Some(breeding) = run.breeding() else { break };
            assert_eq!(breeding.parents + 1, run.generation());
            assert_eq!(breeding.from_picks, breeding.parents == 3);
            let fitness: Vec<f64> = run.outcomes().iter().map(|o| o.fitness).collect();
            let parents: Vec<Genome> = if breeding.from_picks { favourites.clone() } else { run.evaluated().to_vec() };
            assert_eq!(breeding.children.len(), run.population().len());
            let order = ranking(&fitness);
            for (i, (l, child)) in breeding.children.iter().zip(run.population()).enumerate() {
                assert_eq!(l.from_b.len(), gene_count(body));
                match l.origin {
                    Origin::Elite => assert_eq!((l.a, child), (Some(order[i]), &parents[order[i]])),
                    Origin::Pick => assert_eq!(child, &parents[l.a.unwrap()]),
                    Origin::Immigrant => assert!(run.archive().ranked().iter().any(|e| e.genome == *child)),
                    Origin::Bred => {
                        bred += 1;
                        let a = &parents[l.a.unwrap()];
                        if !breeding.from_picks {
                            // The winner of each tournament is its fittest entrant.
                            let best = |c: &[usize]| {
                                *c.iter().max_by(|&&x, &&y| fitness[x].total_cmp(&fitness[y]).then(y.cmp(&x))).unwrap()
                            };
                            assert_eq!(l.a, Some(best(&l.contest_a)));
                            assert_eq!(l.b, (!l.contest_b.is_empty()).then(|| best(&l.contest_b)));
                        }
                        crossed += usize::from(l.b.is_some());
                        for k in 0..gene_count(body) {
                            let from = if l.from_b[k] { &parents[l.b.expect("a gene from b has a b")] } else { a };
                            if l.mutated[k] {
                                mutated += 1;
                                assert_ne!(gene(child, k), gene(from, k), "child {i} gene {k}");
                            } else {
                                assert_eq!(gene(child, k), gene(from, k), "child {i} gene {k}");
                            }
                        }
                    }
                }
            }
        }
        // The record saw every operator at work.
        assert!(bred > 50 && crossed > 0 && mutated > 0, "{bred} {crossed} {mutated}");
    }
}

#[test]
fn a_resumed_run_ends_where_the_whole_run_ends() {
    let whole = evolve(&config(), |_, population| evaluate_all(population), |_, _| {});
    let mut first = Evolution::new(config());
    for _ in 0..2 {
        let outcomes = evaluate_all(first.population());
        first.advance(&config().trial, outcomes).unwrap();
    }
    let (bytes, metrics) = first.archive().to_parts();
    let archive = Archive::from_parts(&bytes, &metrics).unwrap();
    let mut resumed =
        Evolution::resume(config(), config().generations, first.generation(), first.population().to_vec(), archive)
            .unwrap();
    assert_eq!(resumed.generation(), 2);
    while !resumed.is_done() {
        let outcomes = evaluate_all(resumed.population());
        resumed.advance(&config().trial, outcomes).unwrap();
    }
    let end = resumed.finish();
    assert_eq!(end.population, whole.population);
    assert_eq!(end.best, whole.best);
    assert_eq!(
        end.outcomes.iter().map(|o| o.fitness.to_bits()).collect::<Vec<_>>(),
        whole.outcomes.iter().map(|o| o.fitness.to_bits()).collect::<Vec<_>>()
    );
}

/// Outcomes as bits, to compare runs exactly.
fn bits(outcomes: &[Outcome]) -> Vec<Vec<u64>> {
    outcomes.iter().map(|o| o.to_array().iter().map(|x| x.to_bits()).collect()).collect()
}

/// Only the genomes the run does not know are evaluated, and the run is the same, outcome
/// for outcome and generation for generation, as the run that evaluates every genome: with
/// archive walks brought back into each generation, with picks, and resumed half-way.
#[test]
fn a_run_that_evaluates_only_what_it_does_not_know_is_the_same_run() {
    let config = Config { ops: Operators { archive_share: 0.2, ..Operators::default() }, ..config() };
    let mut whole = Evolution::new(config.clone());
    let mut known = Evolution::new(config.clone());
    let mut evaluations = 0;
    while !whole.is_done() {
        if whole.generation() == 3 {
            let favourites = vec![whole.population()[4].clone(), whole.population()[9].clone()];
            whole.pick(favourites.clone()).unwrap();
            known.pick(favourites).unwrap();
        }
        let pending = known.pending();
        evaluations += pending.len();
        let outcomes = pending.iter().map(|&i| config.trial.evaluate(&known.population()[i])).collect();
        let a = known.advance_pending(&config.trial, outcomes).unwrap();
        let b = step(&mut whole).unwrap();
        assert_eq!((a.best, a.archived), (b.best, b.archived), "generation {}", b.index);
        assert_eq!(a.mean_fitness.to_bits(), b.mean_fitness.to_bits());
        assert_eq!(known.evaluated(), whole.evaluated());
        assert_eq!(bits(&known.outcomes), bits(&whole.outcomes), "generation {}", b.index);
        assert_eq!(known.population(), whole.population());
    }
    let saved = known.saved() as usize;
    assert_eq!(evaluations + saved, config.size * config.generations as usize);
    // Each generation after the first carries at least its elite over, and brings back
    // archive walks (a fifth of 24), evaluated before.
    let elites = crate::population::elite_count(config.size, &config.ops);
    assert!(saved >= elites * (config.generations as usize - 1), "saved {saved}");
    assert_eq!(whole.saved(), 0, "a run handed every outcome saves nothing");

    // Resumed from generation 2, the run evaluates the whole of that generation again (the
    // saved archive's outcomes are not taken on trust) and ends where the whole run ends.
    let mut first = Evolution::new(config.clone());
    for _ in 0..2 {
        let outcomes = first.pending().iter().map(|&i| config.trial.evaluate(&first.population()[i])).collect();
        first.advance_pending(&config.trial, outcomes).unwrap();
    }
    let (genomes, metrics) = first.archive().to_parts();
    let archive = Archive::from_parts(&genomes, &metrics).unwrap();
    let mut resumed = Evolution::resume(config.clone(), 5, 2, first.population().to_vec(), archive).unwrap();
    let distinct = {
        let mut d: Vec<_> = resumed.population().iter().map(Genome::to_bytes).collect();
        d.sort();
        d.dedup();
        d.len()
    };
    assert_eq!(resumed.pending().len(), distinct, "nothing is known on resuming");
    while !resumed.is_done() {
        let outcomes = resumed.pending().iter().map(|&i| config.trial.evaluate(&resumed.population()[i])).collect();
        resumed.advance_pending(&config.trial, outcomes).unwrap();
    }
    let plain = evolve(&config, |t, population| population.iter().map(|g| t.evaluate(g)).collect(), |_, _| {});
    let end = resumed.finish();
    assert_eq!(end.population, plain.population);
    assert_eq!(bits(&end.outcomes), bits(&plain.outcomes));
}

/// The same genome twice in a generation is evaluated once; the count of outcomes handed
/// back is checked against what is pending.
#[test]
fn a_genome_twice_in_a_generation_is_evaluated_once() {
    let g = initial_population(7, 1).remove(0);
    let h = initial_population(8, 1).remove(0);
    let population = vec![g.clone(), h.clone(), g.clone(), g, h];
    let config = Config { size: 5, ..config() };
    let mut run = Evolution::resume(config.clone(), 5, 0, population.clone(), Archive::new()).unwrap();
    assert_eq!(run.pending(), vec![0, 1]);
    assert!(run.advance_pending(&config.trial, Vec::new()).unwrap_err().contains("0 outcomes for the 2"));
    let two = vec![config.trial.evaluate(&population[0]), config.trial.evaluate(&population[1])];
    run.advance_pending(&config.trial, two.clone()).unwrap();
    assert_eq!(bits(&run.outcomes), bits(&[two[0], two[1], two[0], two[0], two[1]]));
    assert_eq!(run.saved(), 3);
}

#[test]
fn picks_breed_the_next_generation_and_are_part_of_the_run() {
    let run_with = |picks: bool| {
        let mut run = Evolution::new(config());
        while !run.is_done() {
            let outcomes = evaluate_all(run.population());
            run.advance(&config().trial, outcomes).unwrap();
            if picks && run.generation() == 2 {
                let favourites = vec![run.evaluated()[3].clone(), run.evaluated()[7].clone()];
                run.pick(favourites.clone()).unwrap();
                let outcomes = evaluate_all(run.population());
                run.advance(&config().trial, outcomes).unwrap();
                // The favourites lead the bred generation unchanged; the rest descend from them.
                assert_eq!(run.population()[..2].to_vec(), favourites);
            }
        }
        run.finish()
    };
    let (plain, picked, again) = (run_with(false), run_with(true), run_with(true));
    assert_ne!(plain.population, picked.population, "picks change the run");
    assert_eq!(picked.population, again.population, "the same picks give the same run");
    let mut run = Evolution::new(config());
    assert!(run.pick(Vec::new()).is_err());
    assert!(run.pick(vec![run.population()[0].clone(); 5]).is_err());
}

/// "Breed from these" at the end: the run goes on for `MORE_GENERATIONS` more, bred from the
/// picks, and picking at the last generation before evaluating it gives the same run.
#[test]
fn picks_at_the_end_go_on_past_it() {
    let ended = |picks_before: bool| {
        let mut run = Evolution::new(config());
        let mut favourites = Vec::new();
        // Up to the asked end: generation 4 evaluated (the end, or picked at before it).
        let mut end_best = 0;
        while !run.is_done() && run.generation() < 5 {
            if picks_before && run.generation() == 4 {
                favourites = vec![run.population()[5].clone()];
                run.pick(favourites.clone()).unwrap();
            }
            let outcomes = evaluate_all(run.population());
            end_best = run.advance(&config().trial, outcomes).unwrap().best;
        }
        if !picks_before {
            favourites = vec![run.evaluated()[5].clone()];
            run.pick(favourites.clone()).unwrap();
        }
        assert!(!run.is_done(), "the run goes on");
        assert_eq!((run.generation(), run.config().generations), (5, 5 + MORE_GENERATIONS));
        assert_eq!(run.population()[0], favourites[0], "the pick leads the bred generation");
        (run, end_best)
    };
    let ((after, after_best), (before, before_best)) = (ended(false), ended(true));
    assert_eq!(after.population(), before.population());
    assert_eq!(after_best, before_best, "the end reports the same best either way");
    let mut run = after;
    while !run.is_done() {
        let outcomes = evaluate_all(run.population());
        run.advance(&config().trial, outcomes).unwrap();
    }
    assert_eq!(run.generation() + 1, 5 + MORE_GENERATIONS);
    assert!(run.advance(&config().trial, evaluate_all(run.population())).is_err(), "an end again");
}

/// `picks_reach` foresees what `Evolution::pick` does: a run of 2 with picks before the end
/// (0), at it (1: on to 22), at the end that pick made (21: on to 42) and past the last end
/// (42) ends where it said, having met exactly the picks it kept, whether the picks at an end
/// come before it is evaluated (as `--picks` gives them) or after (as the page's end does).
#[test]
fn picks_reach_where_the_run_goes() {
    let asked = 2;
    let at = [0, 1, 1 + MORE_GENERATIONS, 2 + 2 * MORE_GENERATIONS];
    let reach = picks_reach(asked, &at);
    assert_eq!(reach, Reach { generations: 2 + 2 * MORE_GENERATIONS, kept: vec![true, true, true, false] });
    let config = Config { size: 8, generations: asked, ..config() };
    for after_end in [false, true] {
        let mut run = Evolution::new(config.clone());
        let mut met = vec![false; at.len()];
        let mut meet = |run: &mut Evolution, favourite: Genome| {
            if let Some(i) = at.iter().position(|&k| k == run.generation()) {
                met[i] = true;
                run.pick(vec![favourite]).unwrap();
            }
        };
        loop {
            let last = run.generation() + 1 == run.config().generations;
            if !(after_end && last) {
                let favourite = run.population()[1].clone();
                meet(&mut run, favourite);
            }
            let outcomes = evaluate_all(run.population());
            run.advance(&config.trial, outcomes).unwrap();
            if run.is_done() && after_end {
                let favourite = run.evaluated()[1].clone();
                meet(&mut run, favourite);
            }
            if run.is_done() {
                break;
            }
        }
        assert_eq!(run.config().generations, reach.generations, "after the end: {after_end}");
        assert_eq!(run.generation() + 1, reach.generations);
        assert_eq!(met, reach.kept, "after the end: {after_end}");
    }
    // Past the asked end at once: nothing kept, nothing added; no picks, the asked run.
    assert_eq!(picks_reach(5, &[5, 30]), Reach { generations: 5, kept: vec![false, false] });
    assert_eq!(picks_reach(5, &[]), Reach { generations: 5, kept: Vec::new() });
    assert_eq!(picks_reach(5, &[2]), Reach { generations: 5, kept: vec![true] });
}

/// The run's trial is handed out with its generation and handed back with the outcomes: a
/// generation evaluated at another step length (or other seconds, or other style targets) is
/// refused, and the run is as it was, so the same generation evaluated at its own trial goes on.
#[test]
fn a_generation_evaluated_at_another_trial_is_refused() {
    let mut run = Evolution::new(config());
    step(&mut run).unwrap();
    let ours = run.trial().clone();
    for other in [
        Trial::new(0.6, ours.seconds(), ours.style()).unwrap(),
        Trial::new(ours.target(), 10.0, ours.style()).unwrap(),
        Trial::new(ours.target(), ours.seconds(), Style { cadence: Some(100.0), knee_lift: None }).unwrap(),
    ] {
        let outcomes: Vec<Outcome> = run.population().iter().map(|g| other.evaluate(g)).collect();
        let refused = run.advance(&other, outcomes).unwrap_err();
        assert!(refused.contains("generation 1 was evaluated at") && refused.contains(&other.to_string()), "{refused}");
        assert_eq!(run.generation(), 1, "a refused generation changes nothing");
    }
    assert_eq!(step(&mut run).unwrap().index, 1);
}

#[test]
fn advance_checks_what_it_is_given() {
    let mut run = Evolution::new(config());
    assert!(run.advance(&config().trial, Vec::new()).is_err(), "no outcomes for 24 genomes");
    for _ in 0..5 {
        let outcomes = evaluate_all(run.population());
        run.advance(&config().trial, outcomes).unwrap();
    }
    assert!(run.is_done());
    assert!(run.advance(&config().trial, evaluate_all(run.population())).is_err(), "a finished run takes no more");
    assert!(Evolution::resume(config(), config().generations, 5, initial_population(3, 24), Archive::new()).is_err());
    assert!(Evolution::resume(config(), config().generations, 0, initial_population(3, 23), Archive::new()).is_err());
    // The asked generations must be the run's, less whole extensions past an end.
    let extended = Config { generations: 5 + MORE_GENERATIONS, ..config() };
    assert!(Evolution::resume(extended.clone(), 5, 7, initial_population(3, 24), Archive::new()).is_ok());
    for asked in [0, 4, 6, 5 + 2 * MORE_GENERATIONS] {
        let resumed = Evolution::resume(extended.clone(), asked, 7, initial_population(3, 24), Archive::new());
        assert!(resumed.is_err(), "asked {asked}");
    }
}
