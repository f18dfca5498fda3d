//! The OBJ loader never panics: random bytes, random statements from the OBJ
//! vocabulary with hostile numbers, and mutations of the Cornell box all give `Ok` or a
//! typed `Err`. Accepted scenes are well formed and survive the degeneracy census.

use epsvis::{LoadOptions, Scene};
use proptest::prelude::*;
use std::panic::catch_unwind;

const CORNELL: &str = include_str!("../corpus/real/cornell-box.obj");
const CASES: u32 = 700;

/// Parses, then exercises everything built on an accepted scene.
fn exercise(text: &str) {
    if let Ok((scene, _report)) = Scene::parse_obj(text, "fuzz.obj", &LoadOptions::default()) {
        scene.build_layers();
        scene.assert_well_formed();
        let _ = (scene.boundary_edges().count(), scene.components().count);
        let eps = scene.default_eps();
        let _ = scene.degeneracies(if eps > 0.0 { eps } else { 1.0 });
    }
}

fn assert_no_panic(text: &str) -> Result<(), TestCaseError> {
    prop_assert!(catch_unwind(|| exercise(text)).is_ok(), "panic on input:\n{}", text);
    Ok(())
}

fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        (-12i64..12).prop_map(|i| i.to_string()),
        any::<f64>().prop_map(|x| x.to_string()),
        (-1e3f64..1e3).prop_map(|x| format!("{x}")),
        any::<i64>().prop_map(|i| i.to_string()),
        prop::sample::select(vec![
            "nan",
            "NaN",
            "inf",
            "-inf",
            "infinity",
            "1e309",
            "-1e400",
            "1e-320",
            "1e151",
            "0",
            "-0",
            "+3",
            "99999999999999999999999",
            "1/2/3",
            "1//1",
            "//",
            "/",
            "-1/-1/-1",
            "2/",
            "1/x",
            "1/2/3/4",
            "#",
            "",
            "é",
            "\t",
        ])
        .prop_map(str::to_owned),
    ]
}

fn statement() -> impl Strategy<Value = String> {
    let keyword = prop::sample::select(vec![
        "v", "v", "v", "f", "f", "f", "vt", "vn", "o", "g", "l", "p", "s", "usemtl", "mtllib", "#", "vp", "x", "  v",
        "f\t",
    ]);
    (keyword, prop::collection::vec(token(), 0..7)).prop_map(|(k, t)| format!("{k} {}", t.join(" ")))
}

/// A coordinate: mostly ordinary, sometimes hostile.
fn coordinate() -> impl Strategy<Value = String> {
    prop_oneof![
        20 => (-4i32..5).prop_map(|i| i.to_string()),
        20 => (-10f64..10.0).prop_map(|x| x.to_string()),
        1 => token(),
    ]
}

/// A face corner: mostly a valid absolute or relative index, sometimes hostile.
fn corner() -> impl Strategy<Value = String> {
    prop_oneof![
        20 => (1i64..6).prop_map(|i| i.to_string()),
        10 => (-3i64..0).prop_map(|i| i.to_string()),
        3 => (1i64..4).prop_map(|i| format!("{i}/{i}/{i}")),
        1 => token(),
    ]
}

fn vertex_statement() -> impl Strategy<Value = String> {
    prop::collection::vec(coordinate(), 3..5).prop_map(|c| format!("v {}", c.join(" ")))
}

/// A statement that is well formed more often than not.
fn plausible_statement() -> impl Strategy<Value = String> {
    prop_oneof![
        10 => vertex_statement(),
        20 => prop::collection::vec(corner(), 3..7).prop_map(|c| format!("f {}", c.join(" "))),
        1 => prop::collection::vec(corner(), 0..3).prop_map(|c| format!("f {}", c.join(" "))),
        4 => prop::sample::select(vec!["o a", "g b", "o", "usemtl m", "vt 0 0", "vn 0 0 1", "s 1", "l 1 2 3"]).prop_map(str::to_owned),
        1 => statement(),
    ]
}

/// Some vertices, then a mix of statements.
fn plausible_text() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(vertex_statement(), 3..9),
        prop::collection::vec(plausible_statement(), 0..14),
    )
        .prop_map(|(v, rest)| v.into_iter().chain(rest).collect::<Vec<_>>().join("\n"))
}

#[derive(Clone, Debug)]
enum Mutation {
    Delete(usize),
    Duplicate(usize),
    Truncate(usize, usize),
    Flip(usize, usize, char),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let c = prop_oneof![
        Just('-'),
        Just('/'),
        Just(' '),
        Just('.'),
        Just('e'),
        Just('9'),
        Just('0'),
        any::<char>()
    ];
    prop_oneof![
        any::<usize>().prop_map(Mutation::Delete),
        any::<usize>().prop_map(Mutation::Duplicate),
        (any::<usize>(), 0usize..20).prop_map(|(l, k)| Mutation::Truncate(l, k)),
        (any::<usize>(), 0usize..30, c).prop_map(|(l, k, c)| Mutation::Flip(l, k, c)),
    ]
}

fn mutate(mutations: &[Mutation]) -> String {
    let mut lines: Vec<String> = CORNELL.lines().map(str::to_owned).collect();
    for m in mutations {
        if lines.is_empty() {
            break;
        }
        let n = lines.len();
        match *m {
            Mutation::Delete(l) => drop(lines.remove(l % n)),
            Mutation::Duplicate(l) => lines.insert(l % n, lines[l % n].clone()),
            Mutation::Truncate(l, k) => lines[l % n] = lines[l % n].chars().take(k).collect(),
            Mutation::Flip(l, k, c) => {
                let mut chars: Vec<char> = lines[l % n].chars().collect();
                if !chars.is_empty() {
                    let k = k % chars.len();
                    chars[k] = c;
                }
                lines[l % n] = chars.into_iter().collect();
            }
        }
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        assert_no_panic(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn random_statements_never_panic(lines in prop::collection::vec(statement(), 0..40)) {
        assert_no_panic(&lines.join("\n"))?;
    }

    #[test]
    fn plausible_statements_never_panic(text in plausible_text()) {
        assert_no_panic(&text)?;
    }

    #[test]
    fn cornell_mutations_never_panic(mutations in prop::collection::vec(mutation(), 1..8)) {
        assert_no_panic(&mutate(&mutations))?;
    }
}

#[test]
fn the_unmutated_cornell_box_is_accepted() {
    assert!(Scene::parse_obj(&mutate(&[]), "cornell", &LoadOptions::default()).is_ok());
}
