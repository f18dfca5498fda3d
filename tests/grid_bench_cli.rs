//! `epsvis bench cast` as a user runs it, on the Cornell box (quick settings).

use std::process::Command;

#[test]
fn bench_cast_reports_every_method_and_ratio() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
    let out = Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args([
            "bench",
            "cast",
            scene,
            "--rays",
            "200",
            "--seed",
            "3",
            "--min-seconds",
            "0",
        ])
        .output()
        .expect("epsvis runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    for method in ["grid", "grid[report]", "bvh", "brute"] {
        for set in ["light-to-vertex", "random"] {
            let prefix = format!("{method} {set}: ");
            assert!(
                text.lines().any(|l| l.starts_with(&prefix) && l.contains("rays/s")),
                "no `{prefix}` line:\n{text}"
            );
        }
    }
    assert!(text.contains("ratios light-to-vertex: grid/bvh"));
    assert!(text.contains("ratios random: grid/bvh"));
    assert!(!text.contains("DISAGREE"), "{text}");
    assert_eq!(text.matches(" agree with brute").count(), 2, "{text}");
    let bad = Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(["bench", "cast", scene, "--eps", "-1"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}
