//! One build for the CLI, the examples and the tests (issue 21, item 7): every dependency
//! of launcher-mdo has the same features whether the dev-dependencies are built (an example,
//! a test) or not (`cargo run -p launcher-mdo`), so cargo compiles the dependency tree once.
//! A dev-dependency that turns on a new feature of a shared crate breaks this test; name the
//! feature in launcher-mdo's `[dependencies]` (see the comment there).

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// `package version -> features` of launcher-mdo's dependency tree over the `edges` kinds,
/// from `cargo tree` (offline: the lock file and the sources the build already fetched).
fn features(edges: &str) -> BTreeMap<String, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = Command::new(env!("CARGO"))
        .current_dir(&root)
        .args([
            "tree",
            "--offline",
            "--locked",
            "-p",
            "launcher-mdo",
            "-e",
            edges,
            "--prefix",
            "none",
            "--format",
            "{p}|{f}",
        ])
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .expect("utf-8")
        .lines()
        .filter_map(|l| {
            let (p, f) = l.trim_end_matches(" (*)").split_once('|')?;
            Some((p.to_string(), f.to_string()))
        })
        .collect()
}

#[test]
fn dev_dependencies_change_no_feature_of_a_shared_dependency() {
    let normal = features("normal,build");
    let with_dev = features("normal,build,dev");
    assert!(normal.len() > 50, "{} packages", normal.len());
    let differ: Vec<String> = normal
        .iter()
        .filter_map(|(p, f)| {
            let g = &with_dev[p];
            (g != f).then(|| format!("{p}: [{f}] without dev-dependencies, [{g}] with"))
        })
        .collect();
    assert!(differ.is_empty(), "{}", differ.join("\n"));
}
