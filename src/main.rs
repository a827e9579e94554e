//! The `stereoflight` binary: the app in a window by default, headless subcommands for the rest.

fn main() -> std::process::ExitCode {
    stereoflight::cli::main_with_args(std::env::args_os())
}
