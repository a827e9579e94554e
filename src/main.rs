//! The `stereoflight` binary: headless subcommands (convert, integrate).

fn main() -> std::process::ExitCode {
    stereoflight::cli::main_with_args(std::env::args_os())
}
