//! What the cli tests share: the repository's root, the built binary run with `--quiet`
//! (asserting success), whether a Python module imports (skipping, saying so, or failing
//! where an environment variable says the module is required), and a raw HTTP request.
#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::Path;
use std::process::Command;

/// The repository's root.
pub fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Runs the built `liquidsim --quiet ARGS` and asserts that it succeeds.
pub fn liquidsim(args: &[&str]) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "liquidsim {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Whether `python3 -c "import MODULES"` works; where not, says so (`pip` names what to
/// install), and fails instead where the environment variable `require` is set.
pub fn have_python(modules: &str, pip: &str, require: &str) -> bool {
    let ok = Command::new("python3")
        .args(["-c", &format!("import {modules}")])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os(require).is_none(),
            "{pip} is required here ({require}) but `import {modules}` fails"
        );
        eprintln!("SKIPPED: {pip} is not installed (pip install {pip}; .ci/run does)");
    }
    ok
}

/// Sends `HEAD` (request line and headers, without the final blank line) and `body` to the
/// server on loopback `port`; returns the response's status and its whole text.
pub fn http(port: u16, head: &str, body: &str) -> (u16, String) {
    let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
    write!(
        s,
        "{head}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    let mut out = Vec::new();
    s.read_to_end(&mut out).unwrap();
    let text = String::from_utf8_lossy(&out).into_owned();
    let status = text
        .split(' ')
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    (status, text)
}
