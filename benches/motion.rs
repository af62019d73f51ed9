//! The integrators' accuracy against their speed, side by side in one run: semi-implicit Euler
//! and RK4 on the spring of `lab::motion_accuracy` (k = 4π², m = 1, 2.2 s), each at a coarse and a
//! fine step, the errors printed beside them. Before measuring, the error
//! table of `accuracy::error_table()` (error against the closed form versus the step, with the
//! fitted order) and each configuration's error are printed, so the figures in BENCHMARKS.md
//! come from this one command:
//!
//! `cargo bench --bench motion -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use chiaro::lab::motion_accuracy::{self as accuracy, error_table};
use chiaro::motion::physical::Simulation;
use chiaro::motion::{Integrator, Physical};
use chiaro::trace::NoTrace;
use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec3;

/// The spring problem with this integrator and step.
fn spring(integrator: Integrator, step: f64) -> (Physical, f64) {
    let problem = accuracy::spring();
    (Physical { integrator, step, ..problem.physical }, problem.until)
}

fn run(p: &Physical, until: f64) -> DVec3 {
    Simulation::new(p, DVec3::ZERO).at("", until, &mut NoTrace).position
}

/// (name, integrator, step).
const CONFIGS: [(&str, Integrator, f64); 4] = [
    ("euler_h1e-4", Integrator::SemiImplicitEuler, 1e-4),
    ("rk4_h5e-2", Integrator::Rk4, 0.05),
    ("euler_h1e-3", Integrator::SemiImplicitEuler, 1e-3),
    ("rk4_h1e-3", Integrator::Rk4, 1e-3),
];

fn print_tables() {
    println!("\n| problem | integrator | h | steps | force evaluations | error | energy drift |");
    println!("|---|---|---|---|---|---|---|");
    for s in error_table() {
        for p in &s.points {
            println!(
                "| {} | {} | {} | {} | {} | {:.3e} | {:.3e} |",
                s.problem,
                s.integrator.name(),
                p.h,
                p.steps,
                p.evaluations,
                p.error,
                p.drift
            );
        }
        match s.order {
            Some(o) => println!("| {} | {} | fitted order | | | {o:.2} | |", s.problem, s.integrator.name()),
            None => println!(
                "| {} | {} | fitted order | | | exact to round-off | |",
                s.problem,
                s.integrator.name()
            ),
        }
    }
    let problem = accuracy::spring();
    let exact = problem.physical.closed_form(DVec3::ZERO, problem.until).unwrap().0;
    println!("\n| spring, {} s | error |", problem.until);
    println!("|---|---|");
    for (name, integrator, h) in CONFIGS {
        let (p, until) = spring(integrator, h);
        println!("| {name} | {:.3e} |", (run(&p, until) - exact).length());
    }
}

fn integrators(c: &mut Criterion) {
    print_tables();
    let mut g = c.benchmark_group("spring_2_2s");
    for (name, integrator, h) in CONFIGS {
        let (p, until) = spring(integrator, h);
        g.bench_function(name, |b| b.iter(|| run(black_box(&p), until)));
    }
    g.finish();
}

criterion_group!(benches, integrators);
criterion_main!(benches);
