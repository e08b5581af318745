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
    cli::main()
}
