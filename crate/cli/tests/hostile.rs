//! Hostile input end to end: every case must end in exit 2 with one line on standard error that
//! names the input and the cause (no panic, no hang, no NaN or infinity printed), or succeed.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn olley() -> Command {
    Command::new(env!("CARGO_BIN_EXE_olley"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("olley-hostile-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str], stdin: &[u8]) -> Output {
    let mut child =
        olley().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// Exit 2, one line naming `names`, within `budget`.
fn rejects(args: &[&str], stdin: &[u8], names: &str) {
    let t = Instant::now();
    let out = run(args, stdin);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(names), "{args:?}: '{names}' not in {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed {}", String::from_utf8_lossy(&out.stdout));
    assert!(t.elapsed() < Duration::from_secs(20), "{args:?} took {:?}", t.elapsed());
}

fn default_vehicle() -> serde_json::Value {
    serde_json::from_slice(&run(&["vehicle", "default"], b"").stdout).unwrap()
}

fn write_json(dir: &Path, name: &str, v: &serde_json::Value) -> String {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn unreadable_files_are_exit_2_naming_the_file_and_cause() {
    let d = tmp("files");
    let bad = [
        ("bom.json", b"\xef\xbb\xbf{}".to_vec(), "byte-order mark"),
        ("utf16.json", b"\xff\xfe{\x00}\x00".to_vec(), "UTF-16"),
        ("latin1.json", b"{\"name\": \"caf\xe9\"}".to_vec(), "UTF-8"),
    ];
    for (name, bytes, cause) in &bad {
        let p = d.join(name);
        std::fs::write(&p, bytes).unwrap();
        let p = p.to_string_lossy().into_owned();
        for cmd in [
            vec!["evaluate", "--vehicle", &p],
            vec!["modes", "--vehicle", &p],
            vec!["kinematics", "--axle", "front", "--vehicle", &p],
            vec!["compliance", "--axle", "rear", "--vehicle", &p],
            vec!["maneuver", "road", "--vehicle", &p],
            vec!["study", "run", &p, "--out", "/nonexistent/olley"],
        ] {
            rejects(&cmd, b"", cause);
            rejects(&cmd, b"", name);
        }
    }
    let dir = d.to_string_lossy().into_owned();
    rejects(&["evaluate", "--vehicle", &dir], b"", "is a directory");
    rejects(&["evaluate", "--vehicle", "/nonexistent/v.json"], b"", "/nonexistent/v.json: no such file");
    rejects(&["study", "run", "/nonexistent/s.json", "--out", &dir], b"", "/nonexistent/s.json");
    rejects(&["study", "resume", "/nonexistent"], b"", "/nonexistent/checkpoint.json");
    rejects(&["hv", "--ref", "1,1"], b"\xef\xbb\xbf0.5,0.5\n", "standard input");
    // Unwritable outputs.
    rejects(
        &["moo", "--problem", "zdt1", "--generations", "1", "--out", "/nonexistent/f.csv"],
        b"",
        "/nonexistent/f.csv",
    );
    rejects(&["maneuver", "pulse-steer", "--out", "/nonexistent/m.csv"], b"", "/nonexistent/m.csv");
    let file = d.join("file");
    std::fs::write(&file, "x").unwrap();
    let quick = run(&["study", "init", "--quick"], b"").stdout;
    std::fs::write(d.join("quick.json"), &quick).unwrap();
    let q = d.join("quick.json").to_string_lossy().into_owned();
    rejects(&["study", "run", &q, "--out", &file.to_string_lossy()], b"", "not a directory");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn malformed_vehicle_files_are_exit_2_in_every_command() {
    let d = tmp("vehicles");
    let mut cases: Vec<(&str, serde_json::Value, &str)> = Vec::new();
    let mut v = default_vehicle();
    v["version"] = 2.into();
    cases.push(("v2.json", v, "version"));
    let mut v = default_vehicle();
    v["body"]["mass"] = (-1200.0).into();
    cases.push(("negative-mass.json", v, "body.mass"));
    let mut v = default_vehicle();
    v["body"]["mass"] = 1e308.into();
    cases.push(("huge-mass.json", v, "body.mass"));
    let mut v = default_vehicle();
    v["front"]["hardpoints"]["lca_outer"][1] = 1e300.into();
    cases.push(("hardpoint.json", v, "front.hardpoints.lca_outer[1]"));
    let mut v = default_vehicle();
    v["rear"]["wheel"]["tyre"]["model"]["tir"] = "builtin:no_such_tyre".into();
    cases.push(("tyre.json", v, "rear.wheel.tyre.model.tir"));
    let tir = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../core/data/tyres/mf61_205_55r16.tir"))
        .unwrap()
        .replacen("FITTYP                   = 61", "FITTYP = 99", 1);
    let mut v = default_vehicle();
    v["front"]["wheel"]["tyre"]["model"]["tir"] = tir.into();
    cases.push(("fittyp.json", v, "front.wheel.tyre"));
    let mut v = default_vehicle();
    v["front"]["spring"]["rate"] = "stiff".into();
    cases.push(("type.json", v, "front.spring.rate"));
    for (name, v, field) in &cases {
        let p = write_json(&d, name, v);
        for cmd in [
            vec!["evaluate", "--vehicle", &p],
            vec!["modes", "--vehicle", &p],
            vec!["kinematics", "--axle", "front", "--vehicle", &p],
            vec!["compliance", "--axle", "front", "--vehicle", &p],
            vec!["maneuver", "step-steer", "--vehicle", &p],
        ] {
            rejects(&cmd, b"", field);
        }
    }
    // The same vehicle inside a study: named before any evaluation.
    let mut s: serde_json::Value = serde_json::from_slice(&run(&["study", "init", "--quick"], b"").stdout).unwrap();
    s["vehicle"] = cases[1].1.clone();
    let p = write_json(&d, "study.json", &s);
    rejects(&["study", "run", &p, "--out", &d.join("o").to_string_lossy()], b"", "vehicle.body.mass");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn study_files_that_would_pass_silently_are_refused() {
    let d = tmp("studies");
    let text = String::from_utf8(run(&["study", "init", "--quick"], b"").stdout).unwrap();
    let out = d.join("o").to_string_lossy().into_owned();
    // A duplicate key: the second seed would win without a word.
    let dup = text.replacen("\"seed\": 1", "\"seed\": 1, \"seed\": 2", 1);
    assert_ne!(dup, text);
    std::fs::write(d.join("dup.json"), &dup).unwrap();
    rejects(&["study", "run", &d.join("dup.json").to_string_lossy(), "--out", &out], b"", "algorithm.seed");
    let s: serde_json::Value = serde_json::from_str(&text).unwrap();
    type Edit = fn(&mut serde_json::Value);
    let edits: [(&str, Edit, &str); 4] = [
        ("target.json", |s| s["constraints"][0]["target"] = 1e-320.into(), "constraints[0].target"),
        ("weight.json", |s| s["penalty"]["handling"] = 1e308.into(), "penalty.handling"),
        ("version.json", |s| s["version"] = 2.into(), "version"),
        ("generations.json", |s| s["algorithm"]["generations"] = 1_000_000_000u64.into(), "algorithm.generations"),
    ];
    for (name, edit, field) in edits {
        let mut t = s.clone();
        edit(&mut t);
        let p = write_json(&d, name, &t);
        rejects(&["study", "run", &p, "--out", &out], b"", field);
    }
    assert!(!Path::new(&out).exists(), "a refused study must not create --out");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn numeric_flags_have_bounds_checked_before_work() {
    for (args, flag) in [
        (vec!["sobol", "--dims", "2", "--points", "4294967296"], "--points"),
        (vec!["sobol", "--dims", "1111", "--points", "1048576"], "--points × --dims"),
        (vec!["sobol", "--dims", "0", "--points", "4"], "--dims"),
        (vec!["moo", "--problem", "zdt1", "--population", "9223372036854775808"], "--population"),
        (vec!["moo", "--problem", "dtlz2", "--variables", "1099511627776"], "--variables"),
        (vec!["moo", "--problem", "dtlz2", "--objectives", "1099511627776"], "--objectives"),
        (vec!["moo", "--problem", "zdt1", "--generations", "1000000000"], "--generations"),
        (
            vec!["moo", "--problem", "zdt1", "--population", "10000", "--generations", "100000"],
            "--population × (--generations + 1)",
        ),
        (vec!["hv", "--ref", "1,1", "--samples", "1000000000000"], "--samples"),
        (vec!["iso2631", "--weighting", "wk", "--freq", "1e77"], "--freq"),
        (vec!["iso2631", "--weighting", "wd", "--freq", "1,-2"], "--freq"),
        (vec!["kinematics", "--axle", "front", "--step", "1e-12"], "sweep points"),
        (vec!["road", "--length", "1e12", "--spacing", "0.05"], "--length / --spacing"),
        (vec!["road", "--length", "nan", "--spacing", "0.05"], "road.length"),
        (vec!["sobol", "--dims", "nan", "--points", "4"], "--dims"),
    ] {
        rejects(&args, b"0.5,0.5\n", flag);
    }
}

#[test]
fn hv_input_is_refused_rather_than_misread_or_printed_as_inf() {
    rejects(&["hv", "--ref", "1.1,1.1"], b"0.1;0.9\n", "line 1");
    rejects(&["hv", "--ref", "1e200,1e200"], b"0,0\n", "overflows");
    rejects(&["hv", "--ref", "1,1"], b"0.5,nan\n", "line 1");
    rejects(&["hv", "--ref", "1,1"], b"0.5,0.5,0.5\n", "line 1");
    // A header is still skipped.
    let out = run(&["hv", "--ref", "1,1"], b"f1,f2\n0.5,0.5\n");
    assert_eq!(String::from_utf8_lossy(&out.stdout), "0.25\n");
}

/// Points on the positive unit sphere (every one non-dominated: the exact algorithm's worst
/// case), deterministic.
fn sphere_front(n: usize, m: usize) -> Vec<u8> {
    let mut s = String::new();
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..n {
        let v: Vec<f64> = (0..m)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 + 1e-3
            })
            .collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        s.push_str(&v.iter().map(|x| format!("{}", x / norm)).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    s.into_bytes()
}

#[test]
fn hv_refuses_work_beyond_its_budget_up_front() {
    rejects(&["hv", "--ref", "1.1,1.1,1.1,1.1,1.1"], &sphere_front(100_000, 5), "budget");
    rejects(&["hv", "--ref", "1.1,1.1,1.1,1.1,1.1"], &sphere_front(2_000, 5), "--samples");
    rejects(&["hv", "--ref", "1.1,1.1,1.1"], &sphere_front(10_000, 3), "--samples");
    let r20 = vec!["1.1"; 20].join(",");
    rejects(&["hv", "--ref", &r20, "--samples", "1000"], &sphere_front(100_000, 20), "budget");
    rejects(&["hv", "--ref", "2,2"], &sphere_front(100_001, 2), "100000 points");
}

/// A wheel too light for the time step blows the integration up; the design is refused before
/// it starts, naming the field and the lightest mass that integrates (not a travel-range symptom).
#[test]
fn a_wheel_too_light_for_the_time_step_names_the_unsprung_mass() {
    let d = tmp("light-wheel");
    let mut v = default_vehicle();
    v["front"]["wheel"]["unsprung_mass"] = 0.05.into();
    let p = write_json(&d, "light.json", &v);
    let out = run(&["evaluate", "--vehicle", &p, "--mode", "time"], b"");
    assert_eq!(out.status.code(), Some(0));
    let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let reason = e["reason"].as_str().unwrap_or_default();
    assert_eq!(e["valid"], false);
    assert!(reason.contains("front.wheel.unsprung_mass: 0.05 kg") && reason.contains("use at least"), "{reason}");
    assert!(!reason.contains("travel range"), "{reason}");
    let out = run(&["maneuver", "road", "--vehicle", &p], b"");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(0), "{err}");
    assert!(err.contains("front.wheel.unsprung_mass"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}
