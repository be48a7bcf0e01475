//! Study files (docs/study-file.md): a base mission, keys set for every case, and axes of
//! values for mission keys, combined full-factorially or zipped into the cases of a study
//! (thesis chapter 9: 23 launchers over altitude, payload, launch site and propellant).

use super::StudyError;
use crate::mission::Mission;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// How the axes of a study combine into cases.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Combine {
    /// Every combination of one value per axis (the first axis varies slowest).
    #[default]
    Factorial,
    /// The k-th case takes the k-th value of every axis (all axes of equal length).
    Zipped,
}

/// One axis: mission keys and the values they take, case by case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// One dotted mission key (`orbit.altitude_km`); each value is that key's value.
    #[serde(default)]
    pub key: Option<String>,
    /// Several keys that move together (`site.name` with `orbit.inclination_deg`); each
    /// value is an array with one entry per key.
    #[serde(default)]
    pub keys: Vec<String>,
    /// The values of the axis.
    pub values: Vec<toml::Value>,
    /// Names of the values in case names and tables (default: the values themselves).
    #[serde(default)]
    pub labels: Vec<String>,
}

/// The study file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Name of the study (titles and the study report).
    pub name: String,
    /// Base mission file, relative to the study file.
    pub base: PathBuf,
    /// How the axes combine.
    #[serde(default)]
    pub combine: Combine,
    /// The study of `data/thesis_chapter9.csv` whose cases (by label) sit beside ours.
    #[serde(default)]
    pub thesis: Option<String>,
    /// The case (by name) that is the thesis's nominal mission, the reference of the ratios.
    #[serde(default)]
    pub nominal: Option<String>,
    /// Dotted mission keys set for every case (for example widened bounds).
    #[serde(default)]
    pub set: toml::Table,
    /// Start each case but the first from the optimum of the case before it (the
    /// neighbour on the axis): the first CMA-ES run's mean; restarts draw theirs at random.
    #[serde(default)]
    pub warm_start: bool,
    /// The axes.
    pub axes: Vec<Axis>,
}

/// One case of a study: its name, the axis values by mission key and the mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Position in the study's case list, from 0.
    pub index: usize,
    /// Name, also the case's sub-folder: the labels of its axis values joined by `_`.
    pub name: String,
    /// The axis values by dotted mission key, in axis order.
    pub values: Vec<(String, serde_json::Value)>,
    /// The mission of the case (base, `set` and axis values applied, validated).
    pub mission: Mission,
}

/// A study: its file's settings and its expanded cases.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Study {
    /// Name of the study.
    pub name: String,
    /// The thesis study to compare with.
    pub thesis: Option<String>,
    /// The nominal case's name (the reference of the ratios).
    pub nominal: Option<String>,
    /// The axis keys, in order (multi-key axes contribute every key).
    pub axis_keys: Vec<String>,
    /// Each case but the first starts from the optimum of the case before it
    /// ([`StudyFile::warm_start`]).
    #[serde(default)]
    pub warm_start: bool,
    /// The cases.
    pub cases: Vec<Case>,
}

impl StudyFile {
    /// Parses a study file's text.
    ///
    /// # Errors
    /// [`StudyError::Parse`] naming the line.
    pub fn from_toml_str(text: &str) -> Result<Self, StudyError> {
        toml::from_str(text).map_err(|e| StudyError::Parse {
            message: crate::mission::parse_message(text, &e),
        })
    }
}

/// Sets `value` at the dotted `key` of `table`, creating the tables on the way.
fn set_dotted(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), StudyError> {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts
        .pop()
        .filter(|s| !s.is_empty())
        .ok_or_else(|| StudyError::Invalid {
            key: key.to_string(),
            message: "empty key".into(),
        })?;
    let mut t = table;
    for p in parts {
        let entry = t
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = entry.as_table_mut().ok_or_else(|| StudyError::Invalid {
            key: key.to_string(),
            message: format!("`{p}` is not a table in the base mission"),
        })?;
    }
    t.insert(last.to_string(), value);
    Ok(())
}

/// A value as a short label: strings bare, numbers without a trailing `.0`, arrays joined by `-`.
fn label_of(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) if f.fract() == 0.0 && f.abs() < 1e15 => format!("{}", *f as i64),
        toml::Value::Array(a) => a.iter().map(label_of).collect::<Vec<_>>().join("-"),
        other => other.to_string(),
    }
}

/// The JSON of a TOML value (numbers, strings, booleans, arrays and tables).
fn to_json(v: &toml::Value) -> serde_json::Value {
    serde_json::to_value(v).unwrap_or(serde_json::Value::Null)
}

impl Axis {
    /// The keys of the axis (`key` or `keys`), checked.
    fn key_list(&self, k: usize) -> Result<Vec<String>, StudyError> {
        let where_ = format!("axes[{k}]");
        match (&self.key, self.keys.is_empty()) {
            (Some(key), true) => Ok(vec![key.clone()]),
            (None, false) => Ok(self.keys.clone()),
            _ => Err(StudyError::Invalid {
                key: where_,
                message: "give either `key` or `keys`".into(),
            }),
        }
    }

    /// The `(key, value)` assignments of value `j`.
    fn assignments(&self, k: usize, j: usize) -> Result<Vec<(String, toml::Value)>, StudyError> {
        let keys = self.key_list(k)?;
        let v = &self.values[j];
        if self.key.is_some() {
            return Ok(vec![(keys[0].clone(), v.clone())]);
        }
        match v.as_array() {
            Some(a) if a.len() == keys.len() => {
                Ok(keys.iter().cloned().zip(a.iter().cloned()).collect())
            }
            _ => Err(StudyError::Invalid {
                key: format!("axes[{k}].values[{j}]"),
                message: format!("give an array of {} values, one per key", keys.len()),
            }),
        }
    }

    fn label(&self, j: usize) -> String {
        self.labels
            .get(j)
            .cloned()
            .unwrap_or_else(|| label_of(&self.values[j]))
    }
}

/// The value indices of every case: factorial (first axis slowest) or zipped.
fn combinations(axes: &[Axis], combine: Combine) -> Result<Vec<Vec<usize>>, StudyError> {
    match combine {
        Combine::Zipped => {
            let n = axes[0].values.len();
            if let Some(k) = axes.iter().position(|a| a.values.len() != n) {
                return Err(StudyError::Invalid {
                    key: format!("axes[{k}].values"),
                    message: format!("zipped axes need equal lengths ({n})"),
                });
            }
            Ok((0..n).map(|j| vec![j; axes.len()]).collect())
        }
        Combine::Factorial => Ok(axes.iter().fold(vec![vec![]], |acc, a| {
            acc.iter()
                .flat_map(|prefix| {
                    (0..a.values.len()).map(move |j| {
                        let mut p = prefix.clone();
                        p.push(j);
                        p
                    })
                })
                .collect()
        })),
    }
}

/// A warm start hands one case's design vector to the next: every case must be optimized
/// by CMA-ES (whose first run takes a mean) over design vectors of one length.
fn check_warm_start(cases: &[Case]) -> Result<(), StudyError> {
    let dim = |c: &Case| crate::design::Layout::of(&c.mission).names().len();
    for c in cases {
        if c.mission.optimizer.method != crate::mission::OptimizerMethod::Cmaes {
            return Err(StudyError::Invalid {
                key: "warm_start".into(),
                message: format!(
                    "case {} is optimized by '{}': a warm start needs optimizer.method = \"cmaes\"",
                    c.name, c.mission.optimizer.method
                ),
            });
        }
        if dim(c) != dim(&cases[0]) {
            return Err(StudyError::Invalid {
                key: "warm_start".into(),
                message: format!(
                    "case {} has {} design variables and case {} has {}: a warm start needs one design layout",
                    c.name,
                    dim(c),
                    cases[0].name,
                    dim(&cases[0])
                ),
            });
        }
    }
    Ok(())
}

impl Study {
    /// Reads a study file and its base mission and expands the cases.
    ///
    /// # Errors
    /// [`StudyError`] naming the file, key or case at fault.
    pub fn read(path: &Path) -> Result<Self, StudyError> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let file = StudyFile::from_toml_str(&text)?;
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&file.base);
        let base = std::fs::read_to_string(&base_path).map_err(|e| StudyError::Io {
            path: base_path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::expand(&file, &base)
    }

    /// Expands `file` on the base mission text `base` into its cases.
    ///
    /// # Errors
    /// [`StudyError`] naming the key or case at fault.
    pub fn expand(file: &StudyFile, base: &str) -> Result<Self, StudyError> {
        let base: toml::Table = toml::from_str(base).map_err(|e| StudyError::Invalid {
            key: "base".into(),
            message: crate::mission::parse_message(base, &e),
        })?;
        if file.axes.is_empty() {
            return Err(StudyError::Invalid {
                key: "axes".into(),
                message: "give at least one axis".into(),
            });
        }
        let mut axis_keys = Vec::new();
        for (k, a) in file.axes.iter().enumerate() {
            if a.values.is_empty() {
                return Err(StudyError::Invalid {
                    key: format!("axes[{k}].values"),
                    message: "give at least one value".into(),
                });
            }
            if !a.labels.is_empty() && a.labels.len() != a.values.len() {
                return Err(StudyError::Invalid {
                    key: format!("axes[{k}].labels"),
                    message: format!("give {} labels, one per value", a.values.len()),
                });
            }
            axis_keys.extend(a.key_list(k)?);
        }
        let mut cases = Vec::new();
        for (index, pick) in combinations(&file.axes, file.combine)?
            .into_iter()
            .enumerate()
        {
            let mut table = base.clone();
            for (key, value) in &file.set {
                set_dotted(&mut table, key, value.clone())?;
            }
            let mut values = Vec::new();
            let mut labels = Vec::new();
            for (k, (axis, &j)) in file.axes.iter().zip(&pick).enumerate() {
                for (key, v) in axis.assignments(k, j)? {
                    values.push((key.clone(), to_json(&v)));
                    set_dotted(&mut table, &key, v)?;
                }
                labels.push(axis.label(j));
            }
            let name = labels.join("_");
            if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
                return Err(StudyError::Invalid {
                    key: "axes.labels".into(),
                    message: format!("'{name}' cannot name a case folder"),
                });
            }
            let text = toml::to_string(&table).map_err(|e| StudyError::Invalid {
                key: name.clone(),
                message: e.to_string(),
            })?;
            let mission = Mission::from_toml_str(&text).map_err(|e| StudyError::Case {
                case: name.clone(),
                message: e.to_string(),
            })?;
            cases.push(Case {
                index,
                name,
                values,
                mission,
            });
        }
        if let Some(n) = &file.nominal
            && !cases.iter().any(|c| &c.name == n)
        {
            return Err(StudyError::Invalid {
                key: "nominal".into(),
                message: format!("no case is named '{n}'"),
            });
        }
        if let Some(dup) = cases
            .iter()
            .enumerate()
            .find(|(i, c)| cases[..*i].iter().any(|d| d.name == c.name))
        {
            return Err(StudyError::Invalid {
                key: "axes.labels".into(),
                message: format!("two cases are named '{}'", dup.1.name),
            });
        }
        if file.warm_start {
            check_warm_start(&cases)?;
        }
        Ok(Self {
            name: file.name.clone(),
            thesis: file.thesis.clone(),
            nominal: file.nominal.clone(),
            axis_keys,
            warm_start: file.warm_start,
            cases,
        })
    }

    /// A digest of the expanded study (case names, values and missions), FNV-1a 64 of their
    /// JSON: shards of one study carry the same digest, so that merging refuses strangers.
    /// A warm-started study has another digest than the same study started cold.
    pub fn digest(&self) -> String {
        let mut text = serde_json::to_string(&self.cases).unwrap_or_default();
        if self.warm_start {
            text.push_str("warm_start");
        }
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in text.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        format!("{h:016x}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = include_str!("../../../../examples/missions/nominal.toml");

    fn study(text: &str) -> Result<Study, StudyError> {
        Study::expand(&StudyFile::from_toml_str(text)?, BASE)
    }

    #[test]
    fn factorial_and_zipped_cases() {
        let s = study(
            r#"
name = "grid"
base = "nominal.toml"
[set]
"optimizer.max_evaluations" = 100
[[axes]]
key = "orbit.altitude_km"
values = [300.0, 500.0]
[[axes]]
key = "payload.mass_kg"
values = [40.0, 70.0, 100.0]
labels = ["m40", "m70", "m100"]
"#,
        )
        .unwrap();
        assert_eq!(s.cases.len(), 6);
        assert_eq!(s.cases[1].name, "300_m70");
        assert_eq!(s.cases[5].mission.orbit.altitude_km, 500.0);
        assert_eq!(s.cases[5].mission.payload.mass_kg, 100.0);
        assert_eq!(s.cases[0].mission.optimizer.max_evaluations, Some(100));
        assert_eq!(s.axis_keys, ["orbit.altitude_km", "payload.mass_kg"]);
        let z = study(
            r#"
name = "sites"
base = "nominal.toml"
combine = "zipped"
[[axes]]
keys = ["site.name", "orbit.inclination_deg"]
values = [["kourou", 5.3], ["andoya", 97.03]]
[[axes]]
key = "launcher.propellants"
values = [["lox-lh2"], ["lox-rp1"]]
"#,
        )
        .unwrap();
        assert_eq!(z.cases.len(), 2);
        assert_eq!(z.cases[0].name, "kourou-5.3_lox-lh2");
        assert_eq!(z.cases[1].mission.orbit.inclination_deg, 97.03);
        assert_eq!(z.cases[1].mission.launcher.propellants, ["lox-rp1"]);
        assert_eq!(z.cases[0].values[1].1, serde_json::json!(5.3));
        assert_ne!(z.digest(), s.digest());
    }

    #[test]
    fn bad_studies_name_the_fault() {
        let head = "name = \"x\"\nbase = \"b\"\n";
        let err = |body: &str| study(&format!("{head}{body}")).unwrap_err().to_string();
        assert!(
            err("[[axes]]\nkey = \"orbit.altitude_km\"\nvalues = [50.0]\n")
                .contains("orbit.altitude_km")
        );
        assert!(err("[[axes]]\nkeys = [\"a.b\", \"c.d\"]\nvalues = [1.0]\n").contains("axes[0]"));
        assert!(err("axes = []\n").contains("axes"));
        assert!(
            err("[[axes]]\nkey = \"payload.mass_kg\"\nvalues = [1.0, 1.0]\n").contains("two cases")
        );
        assert!(err("combine = \"zipped\"\n[[axes]]\nkey = \"payload.mass_kg\"\nvalues = [1.0]\n[[axes]]\nkey = \"orbit.altitude_km\"\nvalues = [300.0, 400.0]\n").contains("equal"));
        assert!(err("bogus = 1\n").contains("bogus"));
    }
}
