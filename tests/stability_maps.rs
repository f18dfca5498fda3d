//! Stability maps (issue 6, item 5; casting §5.1): on a small grid of perturbations of
//! every degenerate ray, the production ε method (filtered signs) never disagrees with
//! the oracle's exact ε-casting, while the naive method (ε = 0, plain f64, no
//! multiface, no BlockerFan) leaks light somewhere; the pictures are deterministic
//! PNGs; the CLI rejects a bad size.
#![cfg(feature = "harness")]

use epsvis::{
    PerturbationUnit, RayOutcome, StabilityConfig, StabilityMap, StabilityMethod, stability_configs, stability_csv,
    stability_map, stability_png,
};
use epsvis_oracle as oracle;
use std::process::Command;
use std::sync::OnceLock;

mod common;

/// The side of the test grids: small, so the exact panel stays fast.
const SIZE: usize = 24;

/// The PNG file signature.
const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];

fn configs() -> Vec<StabilityConfig> {
    stability_configs().expect("the stability scenes are well formed")
}

/// Every map at [`SIZE`], computed once for all tests.
fn maps() -> &'static [StabilityMap] {
    static MAPS: OnceLock<Vec<StabilityMap>> = OnceLock::new();
    MAPS.get_or_init(|| {
        let mut out = Vec::new();
        for cfg in configs() {
            for unit in PerturbationUnit::ALL {
                out.push(stability_map(&cfg, unit, SIZE));
            }
        }
        out
    })
}

fn counts(map: &StabilityMap, method: StabilityMethod) -> epsvis::PanelCounts {
    map.panel(method).expect("every map has a panel per method").counts
}

#[test]
fn five_configurations_two_units() {
    let names: Vec<&str> = configs().iter().map(|c| c.name).collect();
    assert_eq!(names, ["vertex", "edge", "sliver", "t-junction", "gap"]);
    assert_eq!(maps().len(), 10);
    for m in maps() {
        assert_eq!(m.size, SIZE);
        assert!(m.judged, "the exact panel judges the others");
        assert_eq!(m.panels.len(), StabilityMethod::ALL.len());
        for p in &m.panels {
            let c = p.counts;
            assert_eq!(c.passes + c.blocked + c.generator + c.undecided, SIZE * SIZE);
            assert_eq!(
                c.undecided,
                0,
                "{} {:?} {}: undecided rays",
                m.config,
                m.unit,
                p.method.name()
            );
        }
    }
}

#[test]
fn eps_filtered_agrees_with_the_exact_oracle_everywhere() {
    print!("{}", epsvis::stability_table(maps()));
    for m in maps() {
        let c = counts(m, StabilityMethod::EpsFiltered);
        assert_eq!(
            c.disagreements(),
            0,
            "{} in {}: eps-filtered leaks {} and falsely blocks {} of {} rays",
            m.config,
            m.unit.name(),
            c.leaks,
            c.false_blocks,
            SIZE * SIZE
        );
    }
}

#[test]
fn naive_f64_leaks_light() {
    let leaks: usize = maps().iter().map(|m| counts(m, StabilityMethod::Naive).leaks).sum();
    assert!(
        leaks > 0,
        "the naive method never leaked: the configurations are not hard"
    );
    let exact_blocked: usize = maps().iter().map(|m| counts(m, StabilityMethod::Exact).blocked).sum();
    assert!(exact_blocked > 0, "the oracle blocks the degenerate rays");
}

/// Every how many pixels the exact panel is checked against the oracle on the whole
/// scene (the panel casts on the faces near the ray only).
const WHOLE_SCENE_STRIDE: usize = 7;

/// The oracle's outcome on the whole scene, up to the configuration's target.
fn whole_scene_outcome(cfg: &StabilityConfig, mesh: &oracle::Mesh, line: epsvis::Line) -> RayOutcome {
    let ol = oracle::Line::new(line.origin.to_array(), line.through.to_array());
    let cast = oracle::cast(mesh, ol, &[], cfg.eps).expect("valid input");
    if cast.blocker.is_some_and(|b| b.contact.to_f64() <= cfg.t_end) {
        return RayOutcome::Blocked;
    }
    let before_target = |e: oracle::Elem| cast.walked.iter().any(|(w, lo)| *w == e && lo.to_f64() <= cfg.t_end);
    let generator = cast.generators.iter().any(|g| match *g {
        oracle::Gen::Vertex(v) => before_target(oracle::Elem::Vertex(v)),
        oracle::Gen::Edge(a, b) => before_target(oracle::Elem::Edge(a, b)),
    });
    if generator {
        RayOutcome::Generator
    } else {
        RayOutcome::Passes
    }
}

#[test]
fn exact_panel_is_the_oracle_on_the_whole_scene() {
    for (cfg, m) in configs().iter().flat_map(|c| std::iter::repeat_n(c, 2)).zip(maps()) {
        let mesh = common::mesh_of(&cfg.scene);
        let panel = m.panel(StabilityMethod::Exact).expect("exact panel");
        for idx in (0..SIZE * SIZE).step_by(WHOLE_SCENE_STRIDE) {
            let line = cfg.perturbed(m.unit, SIZE, idx % SIZE, idx / SIZE);
            let want = whole_scene_outcome(cfg, &mesh, line);
            assert_eq!(panel.outcomes[idx], want, "{} {} pixel {idx}", m.config, m.unit.name());
        }
    }
}

#[test]
fn csv_has_a_line_per_panel() {
    let csv = stability_csv(maps());
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("config,unit,size,method,"));
    assert_eq!(lines.len(), 1 + maps().len() * StabilityMethod::ALL.len());
    assert!(lines.iter().any(|l| l.starts_with("gap,eps,24,eps-filtered,")));
}

/// The width and height of a PNG's IHDR chunk.
fn ihdr_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(bytes[..8], PNG_SIGNATURE, "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "the first chunk is IHDR");
    let be = |at: usize| u32::from_be_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
    (be(16), be(20))
}

#[test]
fn pictures_are_deterministic_pngs() {
    let cfg = &configs()[3];
    for unit in PerturbationUnit::ALL {
        let a = stability_png(&stability_map(cfg, unit, SIZE)).expect("encodes");
        let b = stability_png(&stability_map(cfg, unit, SIZE)).expect("encodes");
        assert_eq!(a, b, "two runs give the same bytes");
        let (w, h) = ihdr_size(&a);
        let panels = StabilityMethod::ALL.len() as u32;
        assert!(w >= panels * SIZE as u32 && h >= SIZE as u32, "{w}x{h}");
    }
}

#[test]
fn cli_rejects_a_tiny_size_with_exit_code_2() {
    let dir = std::env::temp_dir().join(format!("epsvis-stability-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(["stability", "--size", "3", "--out"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.contains("size"), "{err}");
    assert!(!dir.exists(), "nothing written on a bad option");
}
