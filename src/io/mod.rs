//! Input and output helpers shared by every command: reading a TOML file, checking its values, and writing an
//! output so that it is complete whenever it exists under its name.

mod check;
mod exact;
mod json_array;
mod read;
mod write;

pub(crate) use check::Check;
pub(crate) use exact::{exact, exact_option};
pub(crate) use json_array::{position_in_file, split_array, SplitError};
pub(crate) use read::{read_text, read_toml};
pub(crate) use write::{create_folder, write_atomic, write_atomic_with, write_error, AtomicFile};
