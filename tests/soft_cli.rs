//! `epsvis shadow --light area…` (§6.4): the Cornell box under its own lamp writes the
//! graph with the visible fractions, the mesh with vertex colours and the three
//! materials, and the picture; bad area lights get a one-line message and exit code 2.

use std::path::PathBuf;
use std::process::{Command, Output};

const CORNELL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
const TWO_BOXES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/shadow/two-boxes.obj");

fn epsvis(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("epsvis-soft-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn the_cornell_box_under_its_lamp() {
    let out = scratch("cornell");
    let o = epsvis(&["shadow", CORNELL, "--light", "area", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = String::from_utf8_lossy(&o.stdout);
    assert!(summary.contains("1 light face(s) taken out"), "{summary}");
    assert!(summary.contains("0 invariant violation(s)"), "{summary}");
    let obj = std::fs::read_to_string(out.join("mesh.obj")).expect("mesh.obj");
    for m in ["lit", "penumbra", "umbra"] {
        assert!(obj.contains(&format!("usemtl {m}")), "the mesh has {m} triangles");
    }
    let colours: Vec<f64> = obj
        .lines()
        .filter(|l| l.starts_with("v "))
        .map(|l| {
            let t: Vec<f64> = l
                .split_whitespace()
                .skip(1)
                .map(|x| x.parse().expect("a number"))
                .collect();
            assert_eq!(t.len(), 6, "x y z r g b: {l}");
            t[3]
        })
        .collect();
    assert!(colours.iter().any(|&c| c < 0.5) && colours.iter().any(|&c| c > 0.99));
    assert!(
        colours.iter().any(|&c| c > 0.2 && c < 0.95),
        "some vertices are in the penumbra"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("graph.json")).expect("graph.json")).expect("JSON");
    let fractions = json["vertex_fractions"].as_array().expect("vertex fractions");
    let count: usize = fractions
        .iter()
        .map(|f| f["fractions"].as_array().map_or(0, Vec::len))
        .sum();
    assert_eq!(count, colours.len(), "one fraction per vertex of mesh.obj");
    assert!(json["arcs"].as_array().is_some_and(|a| !a.is_empty()));
    // The two blocks stand on the floor (f0): their four bottom edges each are contact
    // arcs (D0), under the blocks no light at all, so each bounds the umbra or lies in
    // it; on each block's lit side the floor next to it sees part of the lamp.
    let contacts = json["contacts"].as_array().expect("contact arcs");
    assert_eq!(contacts.len(), 8, "{contacts:?}");
    for c in contacts {
        assert_eq!(
            (c["discontinuity"].as_str(), c["receiver"].as_str()),
            (Some("D0"), Some("f0")),
            "{c}"
        );
        assert!(matches!(c["boundary"].as_str(), Some("Umbra" | "InUmbra")), "{c}");
    }
    let umbra = contacts.iter().filter(|c| c["boundary"] == "Umbra").count();
    assert!(umbra >= 2, "{contacts:?}");
    assert!(
        std::fs::read_to_string(out.join("shadows.svg"))
            .expect("svg")
            .contains("<svg")
    );
}

#[test]
fn an_area_light_given_by_its_vertices() {
    let out = scratch("given");
    let o = epsvis(&[
        "shadow",
        TWO_BOXES,
        "--light",
        "area:-1.6,6,0.5;-1.0,6,0.5;-1.0,6,-0.1;-1.6,6,-0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    // Increasing x then decreasing z: the right-hand normal is +y, the light emits
    // upwards, away from the scene.
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let up = std::fs::read_to_string(out.join("mesh.obj")).expect("mesh.obj");
    assert!(!up.contains("usemtl lit"), "a light emitting away lights nothing");
    let o = epsvis(&[
        "shadow",
        TWO_BOXES,
        "--light",
        "area:-1.6,6,-0.1;-1.0,6,-0.1;-1.0,6,0.5;-1.6,6,0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let down = std::fs::read_to_string(out.join("mesh.obj")).expect("mesh.obj");
    assert!(down.contains("usemtl lit") && down.contains("usemtl penumbra"));
}

#[test]
fn bad_area_lights_exit_with_2_and_one_line() {
    let out = scratch("bad");
    let dir = out.to_str().unwrap();
    let cases: [(&str, &[&str]); 5] = [
        ("two vertices", &["--light", "area:0,1,0;1,1,0"]),
        ("not numbers", &["--light", "area:0,1,0;1,x,0;1,1,1"]),
        ("collinear", &["--light", "area:0,6,0;1,6,0;2,6,0"]),
        ("not convex", &["--light", "area:0,6,0;2,6,0;1,6,0.2;1,6,2"]),
        ("not planar", &["--light", "area:0,6,0;1,6,0;1,7,1;0,6,1"]),
    ];
    for (what, light) in cases {
        let mut args = vec!["shadow", TWO_BOXES];
        args.extend_from_slice(light);
        args.extend_from_slice(&["--out", dir]);
        let o = epsvis(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{what}: one line: {err}");
    }
    let o = epsvis(&["shadow", TWO_BOXES, "--light", "area", "--out", dir]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("light"), "it says the scene has no light object: {err}");
}
