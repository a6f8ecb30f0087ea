//! The default study's CPU time against the sum of its evaluations measured alone.
//! Run: `cargo run --release -p olley-core --example study_overhead [-- ROUNDS]` (default 3).
//!
//! A: the study as `olley study run` drives it, up to its verification: every step on a rayon
//! pool, the checkpoint sealed after every step; the process's CPU time (user + system of all
//! threads, getrusage) over the run. Once on a pool of one thread (A1), once on one thread per
//! core (A2).
//! B: every design A evaluated (recorded once, in a run of its own), evaluated again one after
//! another on one thread; that thread's CPU time.
//! A1, A2 and B alternate ROUNDS times; the medians and the ratios are printed as one JSON line.
//! A1/B is the cost of everything the study does besides evaluating (DOE, optimizer, screening,
//! the improvements archive, the hypervolume, the checkpoints); A2/B adds what running two
//! evaluations at once costs each of them (threads sharing a core's caches and, on a VM, often
//! one physical core) and the thread hand-overs.

use olley_core::study::model::model_evaluator;
use olley_core::study::run::{integrity::seal, Phase};
use olley_core::study::{validate, Evaluator, StudyFile, StudyRun};
use olley_core::vehicle::VehicleSpec;
use std::sync::{Arc, Mutex};
use std::time::Instant;

#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::thread_cpu;

/// CPU time (s) of the whole process, all threads: getrusage(RUSAGE_SELF) user + system.
#[cfg(unix)]
fn process_cpu() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    #[allow(unsafe_code)]
    let ru = unsafe {
        let mut ru: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_SELF, &mut ru);
        ru
    };
    let t = |tv: libc::timeval| tv.tv_sec as f64 + tv.tv_usec as f64 * 1e-6;
    t(ru.ru_utime) + t(ru.ru_stime)
}

#[cfg(not(unix))]
fn process_cpu() -> f64 {
    f64::NAN
}

/// Steps `run` until its verification; seals the checkpoint after every step, as the CLI does.
fn optimise(mut run: StudyRun) -> usize {
    let mut sealed = 0;
    loop {
        let p = run.step().expect("study step");
        sealed += seal(&run.checkpoint()).expect("seal").len();
        if matches!(p.phase, Phase::Verify | Phase::Done) {
            return sealed;
        }
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(3).max(1);
    let file = StudyFile::default_study();
    let study = validate(&file).expect("default study");
    let model = model_evaluator(&study);

    // The designs the study evaluates: the same in every run (the study is deterministic).
    let seen: Arc<Mutex<Vec<VehicleSpec>>> = Arc::default();
    let recorder: Evaluator = {
        let (seen, model) = (seen.clone(), model.clone());
        Arc::new(move |spec: &VehicleSpec| {
            seen.lock().unwrap().push(spec.clone());
            model(spec)
        })
    };
    optimise(StudyRun::new(file.clone(), recorder).expect("study"));
    let designs = std::mem::take(&mut *seen.lock().unwrap());

    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("thread pool");
    let (mut serial_cpu, mut study_cpu, mut study_wall, mut alone_cpu) = (vec![], vec![], vec![], vec![]);
    for _ in 0..rounds {
        let run = StudyRun::new(file.clone(), model.clone()).expect("study");
        let c = process_cpu();
        std::hint::black_box(one.install(|| optimise(run)));
        serial_cpu.push(process_cpu() - c);

        let run = StudyRun::new(file.clone(), model.clone()).expect("study");
        let (c, w) = (process_cpu(), Instant::now());
        std::hint::black_box(optimise(run));
        study_cpu.push(process_cpu() - c);
        study_wall.push(w.elapsed().as_secs_f64());

        let c = thread_cpu();
        for spec in &designs {
            std::hint::black_box(model(spec).is_ok());
        }
        alone_cpu.push(thread_cpu() - c);
    }
    let (a1, a2, b) = (median(serial_cpu), median(study_cpu), median(alone_cpu));
    println!(
        "{{\"figure\":\"study_cpu_over_lone_evaluations\",\"evaluations\":{},\"rounds\":{rounds},\
         \"threads\":{},\"study_1_thread_cpu_s\":{a1:.3},\"study_cpu_s\":{a2:.3},\"study_wall_s\":{:.3},\
         \"lone_evaluations_cpu_s\":{b:.3},\"ratio_1_thread\":{:.3},\"ratio\":{:.3}}}",
        designs.len(),
        rayon::current_num_threads(),
        median(study_wall),
        a1 / b,
        a2 / b
    );
}
