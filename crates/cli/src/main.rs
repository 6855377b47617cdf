//! The `liquidsim` binary: parses the command line and maps the result to an exit code.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(liquidsim::main_with_args(std::env::args_os()))
}
