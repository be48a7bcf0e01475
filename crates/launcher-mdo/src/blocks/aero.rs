//! The Aerodynamics block of Fig. 2.1: one (Mach, alpha) table per flying configuration
//! (the launcher from the nose to the aft end of stage `k`, during stage `k`'s burn).
//!
//! Implementations: [`AnalyticAero`], the analytic model of `axisym-aero` on the sized
//! outer mould line ([`crate::aero_adapter`]), the default; and [`CsvAero`], user tables
//! (CFD or wind tunnel) read from CSV, one per configuration.

use crate::aero_adapter::{AeroBuildError, stage_geometry, stage_table};
use axisym_aero::AeroTable;
use launcher_sizing::Breakdown;
use std::fmt::Debug;
use std::path::Path;

/// What the cascade asks of the aerodynamics: the table of stage `k`'s flying configuration.
pub trait AeroBlock: Debug + Send + Sync {
    /// The table of the configuration that flies stage `stage`'s burn (0-based), with the
    /// reference area the trajectory multiplies its coefficients by.
    ///
    /// # Errors
    /// [`AeroBuildError`] when the configuration or its table cannot be made.
    fn stage_table(&self, breakdown: &Breakdown, stage: usize)
    -> Result<AeroTable, AeroBuildError>;
}

/// The default block: the analytic model of `axisym-aero` (thesis chapter 5) on the sized
/// outer profile ([`stage_table`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AnalyticAero;

impl AeroBlock for AnalyticAero {
    fn stage_table(
        &self,
        breakdown: &Breakdown,
        stage: usize,
    ) -> Result<AeroTable, AeroBuildError> {
        stage_table(breakdown, stage)
    }
}

/// User tables, one CSV a flying configuration (bottom first), with the header
/// `mach,alpha_deg,ca,cn,xcp_m` of [`AeroTable::from_csv_reader`].
///
/// The coefficients are taken as those of the sized configuration (geometric similarity of
/// the optimised launcher to the tabulated one): they are referred to the sized
/// configuration's largest cross-section and length, which change with the design, and
/// `x_cp` is used as tabulated. A table holds its edge values outside its grid.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvAero {
    /// The CSV text of each configuration (kept: a table is re-referred to each design).
    tables_csv: Vec<String>,
}

impl CsvAero {
    /// The tables of the CSV texts `tables_csv` (bottom configuration first).
    ///
    /// # Errors
    /// [`AeroBuildError::Table`] naming the first table that does not parse into a grid.
    pub fn try_new(tables_csv: Vec<String>) -> Result<Self, AeroBuildError> {
        for text in &tables_csv {
            AeroTable::from_csv_reader(text.as_bytes(), 1.0, 1.0)?;
        }
        Ok(Self { tables_csv })
    }

    /// The tables of the CSV files at `paths`.
    ///
    /// # Errors
    /// [`AeroBuildError::Table`] for an unreadable file or a table that does not parse.
    pub fn from_paths(paths: &[impl AsRef<Path>]) -> Result<Self, AeroBuildError> {
        let texts = paths
            .iter()
            .map(|p| {
                let p = p.as_ref();
                std::fs::read_to_string(p).map_err(|e| {
                    AeroBuildError::Table(axisym_aero::TableError::Csv(format!(
                        "{}: {e}",
                        p.display()
                    )))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::try_new(texts)
    }

    /// Number of configurations tabulated.
    pub fn len(&self) -> usize {
        self.tables_csv.len()
    }

    /// Whether no configuration is tabulated.
    pub fn is_empty(&self) -> bool {
        self.tables_csv.is_empty()
    }
}

impl AeroBlock for CsvAero {
    fn stage_table(
        &self,
        breakdown: &Breakdown,
        stage: usize,
    ) -> Result<AeroTable, AeroBuildError> {
        let text = self.tables_csv.get(stage).ok_or(AeroBuildError::Empty)?;
        let geometry = stage_geometry(breakdown, stage)?;
        Ok(AeroTable::from_csv_reader(
            text.as_bytes(),
            geometry.reference_area_m2(),
            geometry.length_m(),
        )?)
    }
}
