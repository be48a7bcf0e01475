//! End-to-end tests of `sweep`, `sweep-merge` and `ground-track` on a tiny study (three
//! payload cases of the nominal mission, 120 evaluations each and 60 of SQP polish): two shards merged give
//! the same study report as one unsharded run, a resumed sweep skips finished cases, and
//! a track's largest geocentric latitude is the inclination (180 deg - i when retrograde).

mod common;

use common::{assert_one_line_error, json, num, run, run_json};
use std::path::{Path, PathBuf};

fn tiny_study(dir: &Path) -> PathBuf {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/missions/nominal.toml");
    let text = format!(
        r#"
name = "tiny"
base = "{}"
thesis = "payload"
nominal = "m130"
[set]
"optimizer.method" = "cmaes"
"optimizer.population" = 8
"optimizer.max_evaluations" = 120
"optimizer.polish_evaluations" = 60
"optimizer.max_restarts" = 0
"optimizer.stall_generations" = 5
[[axes]]
key = "payload.mass_kg"
values = [100.0, 130.0, 160.0]
labels = ["m100", "m130", "m160"]
"#,
        base.display()
    );
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("tiny.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn shards_merged_equal_one_unsharded_run() {
    let root = std::env::temp_dir().join(format!("launcher-mdo-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let study = tiny_study(&root);
    let s = study.to_str().unwrap();
    let dir = |n: &str| root.join(n).to_str().unwrap().to_string();
    let whole = run_json(&["sweep", s, "--out", &dir("whole"), "--quiet", "--json"]);
    assert_eq!(whole["finished"].as_array().unwrap().len(), 3);
    let a = run_json(&[
        "sweep",
        s,
        "--out",
        &dir("a"),
        "--shard",
        "1/2",
        "--quiet",
        "--json",
    ]);
    let b = run_json(&[
        "sweep",
        s,
        "--out",
        &dir("b"),
        "--shard",
        "2/2",
        "--quiet",
        "--json",
    ]);
    assert_eq!(a["finished"].as_array().unwrap().len(), 2);
    assert_eq!(b["finished"][0]["name"], "m130");
    let merged = run_json(&[
        "sweep-merge",
        &dir("a"),
        &dir("b"),
        "--out",
        &dir("merged"),
        "--json",
    ]);
    assert_eq!(num(&merged, "cases_finished"), 3.0);
    for file in ["study.json", "study.md"] {
        assert_eq!(
            read(&root.join("whole").join(file)),
            read(&root.join("merged").join(file)),
            "{file}"
        );
    }
    // study.json: every case with its axis value under the mission's key and the keys of
    // the issue; the thesis's table beside ours in study.md.
    let doc: serde_json::Value =
        serde_json::from_str(&read(&root.join("whole/study.json"))).unwrap();
    let cases = doc["cases"].as_array().unwrap();
    assert_eq!(cases[2]["payload.mass_kg"], 160.0);
    for key in [
        "lift_off_mass_kg",
        "payload_performance_index_pct",
        "total_length_m",
        "max_diameter_m",
    ] {
        assert!(
            cases
                .iter()
                .all(|c| c[key].as_f64().is_some_and(f64::is_finite)),
            "{key}"
        );
    }
    for c in cases {
        assert!(c["feasible"].is_boolean());
        assert!(
            root.join("whole")
                .join(c["folder"].as_str().unwrap())
                .join("report.json")
                .exists()
        );
    }
    assert!(read(&root.join("whole/study.md")).contains("/ 11.56 ("));
    // A shard resumed as the whole study skips its finished cases and then equals it too.
    let resumed = run_json(&[
        "sweep",
        s,
        "--out",
        &dir("a"),
        "--resume",
        "--quiet",
        "--json",
    ]);
    assert_eq!(resumed["finished"].as_array().unwrap().len(), 3);
    assert_eq!(
        read(&root.join("whole/study.json")),
        read(&root.join("a/study.json"))
    );
    // Without --resume a folder holding cases is refused, naming the argument.
    assert_one_line_error(
        &run(&["sweep", s, "--out", &dir("whole"), "--quiet"]),
        "--out",
    );
    assert_one_line_error(
        &run(&["sweep", s, "--out", &dir("c"), "--shard", "3/2"]),
        "--shard",
    );
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn ground_track_reaches_the_inclination() {
    for (i, expected) in [(5.3, 5.3), (51.6, 51.6), (90.0, 90.0), (97.03, 82.97)] {
        let el = format!("6778.137,0.001,{i},30,0,0");
        let out = run_json(&["ground-track", "--elements", &el, "--hours", "24", "--json"]);
        let max = num(&out, "max_geocentric_latitude_deg");
        assert!((max - expected).abs() < 0.1, "i = {i}: {max}");
        let pts = out["points"].as_array().unwrap();
        assert_eq!(pts.len(), 2881);
        assert_eq!(num(&pts[2880], "t_s"), 86_400.0);
        assert!(pts.iter().all(|p| num(p, "lon_deg").abs() <= 180.0));
        let cov = num(&out, "coverage_fraction");
        assert!(cov > 0.0 && cov < 1.0);
    }
    let out = run(&["ground-track", "--elements", "6778,0,91", "--json"]);
    assert_one_line_error(&out, "--elements");
    let out = run(&[
        "ground-track",
        "--elements",
        "6778,0,91,0,0,0",
        "--hours",
        "-1",
    ]);
    assert_one_line_error(&out, "--hours");
    let out = run(&["ground-track", "--design", "/nonexistent/design.json"]);
    assert_one_line_error(&out, "design.json");
    assert!(
        json(&run(&[
            "ground-track",
            "--elements",
            "7000,0,45,0,0,0",
            "--hours",
            "1",
            "--json"
        ]))["points"]
            .is_array()
    );
}
