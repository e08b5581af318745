//! The `driveline` command line; commands live in `driveline::io::cli`.

fn main() -> std::process::ExitCode {
    // A closed stdout (`driveline compare | head`) ends the program quietly, as it does for
    // other Unix tools, instead of a panic in `println!` (Rust ignores SIGPIPE by default).
    #[cfg(unix)]
    // SAFETY: called first thing on the main thread, before any other thread exists;
    // SIG_DFL is a valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    driveline::io::cli::main()
}
