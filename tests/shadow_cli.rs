//! `epsvis shadow`: the outputs of a good run, and a clear message with a non-zero
//! exit for bad options and bad scenes.

use std::path::PathBuf;
use std::process::{Command, Output};

fn epsvis(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("epsvis-shadow-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn scene(name: &str) -> String {
    format!("{}/corpus/shadow/{name}.obj", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn writes_graph_mesh_and_picture() {
    let out = scratch("good");
    let o = epsvis(&[
        "shadow",
        &scene("two-boxes"),
        "--light",
        "point:-1.3,6,0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = String::from_utf8_lossy(&o.stdout);
    assert!(summary.contains("0 invariant violation(s)"), "{summary}");
    assert!(
        summary.contains("shadows.svg"),
        "the summary says what to open: {summary}"
    );
    let graph: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("graph.json")).unwrap()).expect("graph.json is JSON");
    assert!(!graph["nodes"].as_array().unwrap().is_empty());
    assert!(!graph["arcs"].as_array().unwrap().is_empty());
    // The box standing on the floor: its four bottom edges are contact i-edges (D0).
    let contacts = graph["i_edges"].as_array().unwrap();
    assert_eq!(
        contacts.iter().filter(|e| e["kind"] == "Contact").count(),
        4,
        "{contacts:?}"
    );
    let mesh = std::fs::read_to_string(out.join("mesh.obj")).unwrap();
    assert!(mesh.contains("usemtl lit") && mesh.contains("usemtl umbra"));
    assert!(mesh.starts_with("mtllib mesh.mtl"));
    assert!(out.join("mesh.mtl").exists());
    let svg = std::fs::read_to_string(out.join("shadows.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn directional_light_and_explicit_eps() {
    let out = scratch("dir");
    let o = epsvis(&[
        "shadow",
        &scene("two-boxes"),
        "--light",
        "dir:0.35,-1,0.2",
        "--eps",
        "1e-4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("(--eps)"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn audit_reports_the_triangles_shaded_against_their_own_cast() {
    let out = scratch("audit");
    // A point light's regions are audited with their casts, an area light's with their
    // soft shades.
    for light in ["point:-1.3,6,0.2", "area:-0.1,6,-0.1;0.1,6,-0.1;0.1,6,0.1"] {
        let o = epsvis(&[
            "shadow",
            &scene("two-boxes"),
            "--light",
            light,
            "--audit",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{light}: {}", String::from_utf8_lossy(&o.stderr));
        let summary = String::from_utf8_lossy(&o.stdout);
        assert!(summary.contains("Audit: "), "{summary}");
        assert!(
            summary.contains("; 0 of those (0.0000% of their area), in 0 region(s)"),
            "{summary}"
        );
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_input_gets_a_message_and_exit_code_2() {
    let out = scratch("bad");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 6] = [
        (
            &["shadow", &scene("two-boxes"), "--light", "spot:1,2,3", "--out", o],
            "unknown light kind",
        ),
        (
            &["shadow", &scene("two-boxes"), "--light", "point:1,2", "--out", o],
            "three finite numbers",
        ),
        (
            &["shadow", &scene("two-boxes"), "--light", "dir:0,0,0", "--out", o],
            "non-zero direction",
        ),
        (
            &["shadow", &scene("two-boxes"), "--light", "point:1,nan,3", "--out", o],
            "three finite numbers",
        ),
        (
            &[
                "shadow",
                &scene("two-boxes"),
                "--light",
                "point:0,5,0",
                "--eps",
                "-1",
                "--out",
                o,
            ],
            "eps",
        ),
        (
            &["shadow", "/nonexistent/scene.obj", "--light", "point:0,5,0", "--out", o],
            "nonexistent",
        ),
    ];
    for (args, needle) in cases {
        let r = epsvis(args);
        let err = String::from_utf8_lossy(&r.stderr).to_lowercase();
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: '{err}' lacks '{needle}'");
        assert!(!err.contains("panicked"), "{args:?}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
