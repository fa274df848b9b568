//! Writing a plot (plotters' SVG backend) atomically, shared by every command that draws.

use crate::error::HarnessError;
use crate::io::write_atomic;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// The area a plot draws on.
pub(crate) type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;

/// Draws a white `size` canvas with `draw` and writes it to `path`; a drawing error names the file.
pub(crate) fn write_svg(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Area<'_>) -> Result<(), String>,
) -> Result<(), HarnessError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE)
            .map_err(|e| e.to_string())
            .and_then(|_| draw(&root))
            .and_then(|_| root.present().map_err(|e| e.to_string()))
            .map_err(|message| HarnessError::Write {
                file: path.to_path_buf(),
                message,
            })?;
    }
    write_atomic(path, svg.as_bytes())
}

/// A plotters error as the message of a failed write.
pub(crate) fn s<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}
