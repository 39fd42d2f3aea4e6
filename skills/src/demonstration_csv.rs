//! CSV import for demonstrations recorded elsewhere.
//!
//! One row per sample. The header names the columns, in this order:
//!
//! ```text
//! t,ee_x,ee_y,ee_z,openness,<object>_x,<object>_y,<object>_z,...,state:<name>,...
//! ```
//!
//! e.g. `t,ee_x,ee_y,ee_z,openness,croissant_x,croissant_y,croissant_z,state:grasped`. Times in
//! seconds, positions in metres in the robot base frame, openness 0 (closed) to 100 (open); state
//! columns hold the discrete value as text (`true`, `hot`, ...). Blank lines are skipped; lines
//! starting with `#` are comments, except `# effect: <label>` which gives the effect label when
//! the caller does not.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Vector3;

use crate::{Demonstration, Error, demonstration::Sample};

const FIXED: [&str; 5] = ["t", "ee_x", "ee_y", "ee_z", "openness"];

impl Demonstration {
    /// Reads a CSV demonstration (format in the module docs and the README). `effect` is the
    /// effect label; when `None` the file must carry a `# effect: <label>` line.
    pub fn read_csv(path: impl AsRef<Path>, effect: Option<&str>) -> Result<Self, Error> {
        let path = path.as_ref();
        let text = located_text::read(path).map_err(|e| match e {
            located_text::ReadError::Io(source) => Error::Io { path: path.to_owned(), source },
            located_text::ReadError::NotUtf8(source) => {
                Error::NotUtf8 { path: path.to_owned(), at: source }
            }
        })?;
        Self::from_csv_str(&text, path, effect)
    }

    /// Parses CSV text; `path` names the source in errors.
    pub fn from_csv_str(text: &str, path: &Path, effect: Option<&str>) -> Result<Self, Error> {
        let err = |line: usize, reason: String| Error::Csv { path: path.to_owned(), line, reason };
        let mut effect = effect.map(str::to_owned);
        let mut header: Option<(Vec<String>, Vec<String>)> = None;
        let mut samples = Vec::new();
        for (number, raw) in text.lines().enumerate() {
            let line = number + 1;
            let row = raw.trim();
            if row.is_empty() {
                continue;
            }
            if let Some(comment) = row.strip_prefix('#') {
                if let Some(label) = comment.trim().strip_prefix("effect:") {
                    effect.get_or_insert_with(|| label.trim().to_owned());
                }
                continue;
            }
            let cells: Vec<&str> = row.split(',').map(str::trim).collect();
            let Some((objects, states)) = &header else {
                header = Some(parse_header(&cells).map_err(|reason| err(line, reason))?);
                continue;
            };
            let expected = FIXED.len() + 3 * objects.len() + states.len();
            if cells.len() != expected {
                return Err(err(
                    line,
                    format!("{} cells, the header has {expected} columns", cells.len()),
                ));
            }
            let number = |column: usize| -> Result<f64, Error> {
                let cell = cells[column];
                let value: f64 = cell.parse().map_err(|_| {
                    err(line, format!("column {} (`{cell}`) is not a number", column + 1))
                })?;
                if value.is_finite() {
                    Ok(value)
                } else {
                    Err(err(
                        line,
                        format!("column {} is {value}, expected a finite number", column + 1),
                    ))
                }
            };
            let vector = |first: usize| -> Result<Vector3<f64>, Error> {
                Ok(Vector3::new(number(first)?, number(first + 1)?, number(first + 2)?))
            };
            let mut object_positions = BTreeMap::new();
            for (k, name) in objects.iter().enumerate() {
                object_positions.insert(name.clone(), vector(FIXED.len() + 3 * k)?);
            }
            let state_start = FIXED.len() + 3 * objects.len();
            let mut state_values = BTreeMap::new();
            for (k, name) in states.iter().enumerate() {
                let value = cells[state_start + k];
                if value.is_empty() {
                    return Err(err(line, format!("state `{name}` is empty")));
                }
                state_values.insert(name.clone(), value.to_owned());
            }
            samples.push(Sample {
                t: number(0)?,
                end_effector: vector(1)?,
                openness: number(4)?,
                objects: object_positions,
                states: state_values,
            });
        }
        if header.is_none() {
            return Err(err(1, format!("no header; expected `{}`", FIXED.join(","))));
        }
        let Some(effect) = effect.filter(|e| !e.is_empty()) else {
            return Err(err(
                1,
                "no effect label: pass one or add a `# effect: <label>` line".to_owned(),
            ));
        };
        Demonstration::new(effect, samples, path.display().to_string())
    }
}

/// The object and state names of a header row.
fn parse_header(cells: &[&str]) -> Result<(Vec<String>, Vec<String>), String> {
    if cells.len() < FIXED.len() || cells[..FIXED.len()] != FIXED {
        return Err(format!("header must start with `{}`", FIXED.join(",")));
    }
    let rest = &cells[FIXED.len()..];
    let object_cells = rest.iter().take_while(|c| !c.starts_with("state:")).count();
    if object_cells % 3 != 0 {
        return Err(format!(
            "{object_cells} object columns; each object needs three: <name>_x,<name>_y,<name>_z"
        ));
    }
    let mut objects = Vec::new();
    for (k, triple) in rest[..object_cells].chunks(3).enumerate() {
        let column = FIXED.len() + 3 * k + 1;
        let name = triple[0]
            .strip_suffix("_x")
            .ok_or_else(|| format!("column {column} is `{}`, expected `<object>_x`", triple[0]))?;
        if name.is_empty() || triple[1] != format!("{name}_y") || triple[2] != format!("{name}_z") {
            return Err(format!(
                "columns {column}-{} are `{}`, expected `{name}_x,{name}_y,{name}_z`",
                column + 2,
                triple.join(",")
            ));
        }
        if objects.iter().any(|o| o == name) {
            return Err(format!("object `{name}` appears twice"));
        }
        objects.push(name.to_owned());
    }
    let mut states = Vec::new();
    for cell in &rest[object_cells..] {
        let Some(name) = cell.strip_prefix("state:").filter(|n| !n.is_empty()) else {
            return Err(format!(
                "column `{cell}` after the state columns; expected `state:<name>`"
            ));
        };
        if states.iter().any(|s| s == name) {
            return Err(format!("state `{name}` appears twice"));
        }
        states.push(name.to_owned());
    }
    Ok((objects, states))
}
