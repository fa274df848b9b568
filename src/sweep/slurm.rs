//! `sweep slurm`: the batch scripts that run a sweep as a Slurm job array, one shard per task, and merge the shards
//! when every task has succeeded (`docs/slurm.md`).

use crate::error::HarnessError;
use std::path::{Path, PathBuf};

/// What the scripts ask of the cluster.
#[derive(Debug, Clone)]
pub struct SlurmOptions {
    /// The binary every node runs (this one, by default).
    pub helistab: PathBuf,
    pub sweep_file: PathBuf,
    /// The sweep's output folder, on a file system every node sees.
    pub out: PathBuf,
    pub tasks: usize,
    pub partition: Option<String>,
    /// Time limit per task, `HH:MM:SS`.
    pub time: Option<String>,
    pub cpus_per_task: usize,
    pub job_name: String,
}

/// A path for a shell script: single-quoted, so spaces and `$` stay as they are.
fn quoted(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', r"'\''"))
}

fn header(o: &SlurmOptions, name: &str, log: &str) -> String {
    let mut h = format!(
        "#!/bin/bash\n#SBATCH --job-name={}-{name}\n#SBATCH --output={}\n",
        o.job_name,
        o.out.join("slurm").join(log).display()
    );
    if let Some(p) = &o.partition {
        h.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &o.time {
        h.push_str(&format!("#SBATCH --time={t}\n"));
    }
    h
}

/// `array.sbatch`, `merge.sbatch` and `submit.sh` as (file name, content).
pub fn scripts(o: &SlurmOptions) -> Vec<(&'static str, String)> {
    let bin = quoted(&o.helistab);
    let sweep = quoted(&o.sweep_file);
    let out = quoted(&o.out);
    let mut array = header(o, "points", "points-%A_%a.log");
    array.push_str(&format!(
        "#SBATCH --array=0-{}\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task={}\n\
         # One shard of the sweep per task; --resume lets a requeued or re-submitted task continue where it stopped.\n\
         set -euo pipefail\n\
         exec {bin} sweep {sweep} --shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\" --out {out} \\\n    \
         --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --resume\n",
        o.tasks - 1,
        o.cpus_per_task
    ));
    let mut merge = header(o, "merge", "merge-%j.log");
    merge.push_str(&format!(
        "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n\
         # Runs when every array task has succeeded (submit.sh: --dependency=afterok).\n\
         set -euo pipefail\n\
         exec {bin} sweep merge {out}\n"
    ));
    let slurm = quoted(&o.out.join("slurm"));
    let submit = format!(
        "#!/bin/bash\n\
         # Submits the sweep's job array, then the merge, which waits for every task to succeed.\n\
         set -euo pipefail\n\
         array=$(sbatch --parsable {slurm}/array.sbatch)\n\
         array=${{array%%;*}}\n\
         merge=$(sbatch --parsable --dependency=afterok:\"$array\" {slurm}/merge.sbatch)\n\
         merge=${{merge%%;*}}\n\
         echo \"array job $array, merge job $merge\"\n"
    );
    vec![
        ("array.sbatch", array),
        ("merge.sbatch", merge),
        ("submit.sh", submit),
    ]
}

/// Writes the scripts into `<out>/slurm/` (each atomically, the shell scripts executable).
pub fn write(o: &SlurmOptions) -> Result<PathBuf, HarnessError> {
    let dir = o.out.join("slurm");
    for (name, text) in scripts(o) {
        let path = dir.join(name);
        crate::io::write_atomic(&path, text.as_bytes())?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).map_err(
                |e| HarnessError::Write {
                    file: path.clone(),
                    message: e.to_string(),
                },
            )?;
        }
    }
    Ok(dir)
}
