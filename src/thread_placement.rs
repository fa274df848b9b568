//! Keeping the recording thread off the CPU of the thread that runs the simulation.
//!
//! Linux sometimes places a new thread on its parent's CPU and moves it only at a later load balance. On the
//! 2-vCPU CI machine the recording thread began 0.1–4.5 ms after it was spawned, and at times only when the run
//! had ended, so a 5 ms run waited for its whole recording (measured by timestamping both threads). The spawner
//! yields once after spawning (a recorder queued on its CPU runs at once), and the recorder's first act is to leave
//! that CPU: [`avoid_cpu`].

/// The CPU the calling thread is running on, where the platform says.
pub fn current_cpu() -> Option<usize> {
    #[cfg(target_os = "linux")]
    {
        Some(rustix::thread::sched_getcpu())
    }
    #[cfg(not(target_os = "linux"))]
    {
        None
    }
}

/// Restricts the calling thread to the CPUs it may use other than `cpu`; nothing when that would leave none (one
/// CPU), or where the platform has no affinity. A placement hint only: failing to set it changes nothing else.
pub fn avoid_cpu(cpu: usize) {
    #[cfg(target_os = "linux")]
    {
        use rustix::thread::{sched_getaffinity, sched_setaffinity};
        let Ok(mut allowed) = sched_getaffinity(None) else {
            return;
        };
        if cpu >= rustix::thread::CpuSet::MAX_CPU || !allowed.is_set(cpu) || allowed.count() < 2 {
            return;
        }
        allowed.unset(cpu);
        let _ = sched_setaffinity(None, &allowed);
    }
    #[cfg(not(target_os = "linux"))]
    let _ = cpu;
}
