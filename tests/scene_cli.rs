//! `epsvis inspect` as a user runs it.

use std::process::{Command, Output};

const CORNELL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");

fn epsvis(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn inspect_prints_the_cornell_box() {
    let o = epsvis(&["inspect", CORNELL]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for needle in [
        "vertices      28",
        "faces         17",
        "light (1)",
        "left_wall (2)",
        "non-planar face fanned",
        "line 41",
        "DEFAULT_EPS_FRACTION 1e-5",
        "boundary edges",
        "T-junctions",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn inspect_json_is_one_object() {
    let o = epsvis(&["inspect", CORNELL, "--json", "--eps", "0.5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["eps"], 0.5);
    assert_eq!(v["eps_source"], "--eps");
    assert_eq!(v["counts"]["vertices"], 28);
    assert_eq!(v["counts"]["faces_by_arity"]["4"], 15);
    assert_eq!(v["counts"]["objects"][0]["name"], "light");
    assert_eq!(v["counts"]["objects"][5]["faces"], 2);
    assert_eq!(v["load"]["repairs"][0]["kind"], "non_planar");
    assert_eq!(v["load"]["repairs"][0]["line"], 41);
    assert_eq!(v["connectivity"]["boundary_edges"]["count"], 16);
    assert_eq!(v["connectivity"]["components"], 4);
    assert!(v["degeneracies"]["t_junctions"]["count"].is_u64());
    let default = epsvis(&["inspect", CORNELL, "--json"]);
    let d: serde_json::Value = serde_json::from_str(&stdout(&default)).unwrap();
    let expected = d["default_eps_fraction"].as_f64().unwrap() * d["diagonal"].as_f64().unwrap();
    assert_eq!(d["eps"].as_f64().unwrap(), expected);
}

#[test]
fn bad_input_exits_with_2_and_one_line() {
    let dir = std::env::temp_dir().join(format!("epsvis-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n").unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["inspect".into(), bad.display().to_string()],
            "bad.obj:4: vertex index 99",
        ),
        (
            vec!["inspect".into(), "/nonexistent/x.obj".into()],
            "cannot read /nonexistent/x.obj",
        ),
        (
            vec!["inspect".into(), CORNELL.into(), "--eps".into(), "-1".into()],
            "--eps",
        ),
        (
            vec!["inspect".into(), CORNELL.into(), "--eps".into(), "abc".into()],
            "not a number",
        ),
        (
            vec!["inspect".into(), CORNELL.into(), "--frobnicate".into()],
            "--frobnicate",
        ),
        (vec!["frobnicate".into()], "frobnicate"),
        (vec![], "subcommand"),
    ];
    for (args, needle) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = epsvis(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("epsvis: ") && err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(epsvis(&["--help"]).status.success());
}
