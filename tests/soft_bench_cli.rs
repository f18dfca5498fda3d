//! `epsvis bench soft` as a user runs it, on the Cornell box under its lamp.

use std::process::Command;

fn bench_soft(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(["bench", "soft"])
        .args(args)
        .output()
        .expect("epsvis runs")
}

/// The number after `word ` in `line`.
fn count_after(line: &str, word: &str) -> usize {
    let rest = &line[line.find(word).unwrap_or_else(|| panic!("no `{word}` in {line}")) + word.len()..];
    rest.split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no count after `{word}`: {line}"))
}

#[test]
fn bench_soft_times_both_thread_counts_and_audits_the_shading() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
    let out = bench_soft(&[scene, "--audit"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("lit by its own light object"), "{text}");
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("soft shadows  threads"))
        .collect();
    assert_eq!(rows.len(), 2, "{text}");
    for (row, threads) in rows.iter().zip(["1", "2"]) {
        assert_eq!(count_after(row, "threads").to_string(), threads);
        assert_eq!(count_after(row, "invariant violations"), 0, "{row}");
        assert_eq!(count_after(row, "leaking regions"), 0, "{row}");
    }
    assert_eq!(count_after(rows[0], "arcs"), count_after(rows[1], "arcs"));
    let audit = text
        .lines()
        .find(|l| l.starts_with("Audit: "))
        .unwrap_or_else(|| panic!("no audit:\n{text}"));
    assert!(count_after(audit, "Audit:") > 0, "{audit}");
    assert_eq!(count_after(audit, "of their own;"), 0, "{audit}");
    let bad = bench_soft(&[scene, "--eps", "-1"]);
    assert_eq!(bad.status.code(), Some(2));
}
