//! Keeping freed heap memory in the process rather than returning it to the kernel at every free (glibc).
//!
//! A `run` has two threads (the simulation and its recording). In a process with two threads on two CPUs, every
//! return of memory to the kernel — glibc trims the top of a heap whenever more than 128 KiB of it is free — is a
//! TLB shootdown: the kernel interrupts the other CPU and waits for it, and the memory is faulted in again at the
//! next allocation. On the 2-vCPU CI machine that made the recording cost 0.13–0.18 ms more of the 5 ms deck-frame
//! run (interleaved runs with and without `GLIBC_TUNABLES=glibc.malloc.trim_threshold=…`, four sets of 50–80 runs;
//! a run without a recording, one thread, was unchanged). The memory is the kernel's again when the process exits.

/// Raises glibc's trim threshold so that a heap gives memory back only when 256 MiB of it are free; nothing on
/// other platforms. Call once, before any other thread starts.
pub fn keep_freed_heap() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        const TRIM_THRESHOLD_BYTES: libc::c_int = 256 << 20;
        // SAFETY: `mallopt` only sets an allocator parameter; it is called before any other thread exists.
        unsafe {
            libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES);
        }
    }
}
