//! The `driveline` command line: argument parsing and printing only (one file per command
//! in `cli/`); everything it computes comes from the library.

mod cli;

fn main() -> std::process::ExitCode {
    // A closed stdout (`driveline compare | head`) ends the program quietly, as it does for
    // other Unix tools, instead of a panic in `println!` (Rust ignores SIGPIPE by default).
    #[cfg(unix)]
    // SAFETY: called first thing on the main thread, before any other thread exists;
    // SIG_DFL is a valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // glibc serves blocks above 128 KiB (a reduction basis, an LU workspace) with their own
    // mmap and returns them at once, so every such temporary faults its pages in again: a
    // quarter of `steady resilient`'s CPU time went to page faults. Keep them in the heap.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: plain parameter setting on the main thread before any allocation of note;
    // mallopt has no memory-safety preconditions.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 256 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
        libc::mallopt(libc::M_TOP_PAD, 16 << 20);
    }
    cli::main()
}
