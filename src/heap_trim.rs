//! Keeping freed heap memory in the process rather than returning it to the kernel at every free (glibc).
//!
//! A `run` has two threads (the simulation and its recording). In a process with two threads on two CPUs, every
//! return of memory to the kernel — glibc trims the top of a heap whenever more than 128 KiB of it is free — is a
//! TLB shootdown: the kernel interrupts the other CPU and waits for it, and the memory is faulted in again at the
//! next allocation. On the 2-vCPU CI machine that made the recording cost 0.11–0.18 ms more of the 5 ms deck-frame
//! run (the same binary with and without `GLIBC_TUNABLES=glibc.malloc.trim_threshold=…`, interleaved, four sets of
//! 50–80 runs; a run without a recording, one thread, was unchanged).
//!
//! Two side effects, both accepted:
//! - Setting the trim threshold also fixes glibc's mmap threshold at 128 KiB (glibc no longer raises it after a
//!   large block is freed): every block of 128 KiB or more is its own mapping, and freeing it is a `munmap`. Raising
//!   the mmap threshold as well was measured and not kept: it sped runs with and without a recording alike, and made
//!   heave_sway's run 5 % slower (its 57 MB of samples, then one block, grew by copying in the heap instead of by
//!   `mremap`; measured in session 5).
//! - A heap keeps up to 256 MiB of freed memory, so a process's resident memory stays near its peak; the memory is
//!   the kernel's again when the process exits.

/// Raises glibc's trim threshold so that a heap gives memory back only when 256 MiB of it are free; nothing on
/// other platforms. Meant for the start of a process (threads already running keep the memory they had freed).
pub fn keep_freed_heap() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        const TRIM_THRESHOLD_BYTES: libc::c_int = 256 << 20;
        // SAFETY: `mallopt` only sets an allocator parameter, under glibc's own arena lock (safe from any thread).
        let set = unsafe { libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) };
        debug_assert_eq!(set, 1, "mallopt(M_TRIM_THRESHOLD) refused");
    }
}
