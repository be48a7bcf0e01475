//! `launcher-mdo sweep-merge DIR... [--out OUT]`: collates the finished cases of the
//! shard folders of one study into OUT (default: the first DIR) and writes its study
//! report there, the same as one unsharded sweep. Like `sweep`, it says `feasible` only
//! when every case of the study is finished and feasible, and exits 3 otherwise.

use super::CliError;
use launcher_mdo::study::{collect, merge, study_infeasible_reasons};
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `sweep-merge`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Study folders written by `sweep` (the shards of one study).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Folder of the merged study (default: the first DIR).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
}

/// Merges the folders.
pub fn run(args: &Args) -> Result<Value, CliError> {
    let out = args.out.clone().unwrap_or_else(|| args.dirs[0].clone());
    let files = merge(&args.dirs, &out).map_err(|e| CliError::new("DIR", e))?;
    let merged = collect(std::slice::from_ref(&out)).map_err(|e| CliError::new("--out", e))?;
    let reasons = study_infeasible_reasons(
        merged.cases.iter().map(|(_, f)| &f.record),
        merged.plan.study.cases.iter().map(|c| c.name.as_str()),
    );
    Ok(json!({
        "out_dir": out.display().to_string(),
        "study": merged.plan.study.name,
        "cases_total": merged.plan.study.cases.len(),
        "cases_finished": merged.cases.len(),
        "feasible": reasons.is_empty(),
        "infeasible_reasons": reasons,
        "files": files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
    }))
}
