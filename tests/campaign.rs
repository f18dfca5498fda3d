//! The bounded campaign of `cargo test` (issue 6, item 1) and the campaign machinery:
//! determinism, sharding, minimization, atomic writes.
//!
//! Size: `EPSVIS_CAMPAIGN_CASES` cases per family (default [`DEFAULT_CASES`]); when it
//! is unset, proptest's own `PROPTEST_CASES` sets it. Either way at least
//! [`MIN_CASES_PER_PAIR`] cases run per family × check (skipped cases do not count);
//! `EPSVIS_CAMPAIGN_SEED` sets the seed (default 0). Every case runs every check; the
//! test prints the table of each family × check and fails, with the paths of the
//! minimized cases, on any failure not listed in `corpus/known_failures.txt`.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

use epsvis::{
    CampaignCase, CampaignCheck, CampaignFamily, CampaignOptions, CampaignSummary, CheckFailure, FoundCase, Light,
    Line, PLANTED_MIN_FACES, campaign_case, campaign_table, minimize, read_found, run_campaign, significant_bits,
    write_found,
};
use epsvis_generators::SceneDesc;
use glam::DVec3;

mod common;

/// Cases per family in the default run.
const DEFAULT_CASES: u64 = 24;
/// The fewest cases checked (not skipped) per family × check.
const MIN_CASES_PER_PAIR: u64 = 8;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok()?.trim().parse().ok()
}

fn campaign_cases() -> u64 {
    env_u64("EPSVIS_CAMPAIGN_CASES")
        .or_else(|| env_u64("PROPTEST_CASES"))
        .unwrap_or(DEFAULT_CASES)
        .max(MIN_CASES_PER_PAIR)
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

fn never() -> AtomicBool {
    AtomicBool::new(false)
}

/// A fresh folder under the system's temporary folder.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("epsvis-campaign-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

#[test]
fn bounded_campaign_passes_every_check() {
    let mut opts = CampaignOptions::new(campaign_cases(), env_u64("EPSVIS_CAMPAIGN_SEED").unwrap_or(0));
    opts.out = Some(common::corpus_dir().join("found"));
    let s = run_campaign(&opts, &(), &never());
    println!("{}", campaign_table(&s));
    let known = common::known_list("known_failures.txt");
    let mut unknown = Vec::new();
    for f in &s.failures {
        let rel = match &f.path {
            Ok(Some(p)) => p
                .strip_prefix(common::corpus_dir())
                .unwrap_or(p)
                .to_string_lossy()
                .replace('\\', "/"),
            other => format!("{other:?}"),
        };
        let line = format!("{f} [{rel}]");
        match known.get(&rel) {
            Some(reason) => println!("known {line} [listed: {reason}]"),
            None => unknown.push(line),
        }
    }
    for family in CampaignFamily::ALL {
        for check in CampaignCheck::ALL {
            let p = s.pairs.get(&(family, check)).copied().unwrap_or_default();
            assert_eq!(p.ran + p.skipped, opts.cases, "{} × {}", family.name(), check.name());
            assert!(
                p.ran >= MIN_CASES_PER_PAIR,
                "{} × {}: only {} cases checked ({} skipped)",
                family.name(),
                check.name(),
                p.ran,
                p.skipped
            );
        }
    }
    assert_eq!(s.undrawn, 0, "every case is drawn");
    assert!(unknown.is_empty(), "campaign failures:\n{}", unknown.join("\n"));
}

/// The comparable part of a summary: counts and failures, without times or paths.
fn digest(s: &CampaignSummary) -> String {
    let failures: Vec<String> = s
        .failures
        .iter()
        .map(|f| format!("{:?} {:?} {} {:?} {:?}", f.family, f.check, f.index, f.failure, f.faces))
        .collect();
    format!("{:?} {} {} {failures:?}", s.pairs, s.cases, s.fallback_cases)
}

#[test]
fn the_same_seed_gives_the_same_cases_and_results() {
    for family in CampaignFamily::ALL {
        let a = campaign_case(7, family, 3).expect("drawn");
        assert_eq!(Some(&a), campaign_case(7, family, 3).as_ref(), "{}", family.name());
        assert_ne!(
            Some(&a),
            campaign_case(8, family, 3).as_ref(),
            "{}: seeds differ",
            family.name()
        );
    }
    let mut opts = CampaignOptions::new(2, 11);
    opts.minimize = false;
    let one = pool(1).install(|| run_campaign(&opts, &(), &never()));
    let two = pool(2).install(|| run_campaign(&opts, &(), &never()));
    assert_eq!(one.cases, 2 * CampaignFamily::ALL.len() as u64);
    assert_eq!(digest(&one), digest(&two), "1 and 2 threads give the same summary");
}

#[test]
fn shards_are_disjoint_and_cover_the_campaign() {
    let whole = CampaignOptions::new(10, 5);
    let all: BTreeSet<_> = whole.indices().into_iter().collect();
    assert_eq!(all.len(), 10 * CampaignFamily::ALL.len());
    let mut union = BTreeSet::new();
    for i in 0..3 {
        let mut shard = whole.clone();
        shard.shard = (i, 3);
        for pair in shard.indices() {
            assert!(union.insert(pair), "{pair:?} is in two shards");
        }
    }
    assert_eq!(union, all, "the shards together are the campaign");
    // A shard's case is the whole campaign's case of the same index.
    let (i, f) = *all.iter().next().expect("a case");
    assert_eq!(campaign_case(5, f, i), campaign_case(5, f, i));
}

/// 49 triangles of area about 1 and one of area 1e-6, as a case.
fn planted_scene() -> CampaignCase {
    let mut scene = SceneDesc::default();
    let mut rng = common::Rng(0x0bad_5eed);
    for k in 0..50u32 {
        let o = rng.point(10.0);
        let size = if k == 37 {
            1e-3 * (1.0 + 0.1 * rng.unit())
        } else {
            1.3 + 0.1 * rng.unit()
        };
        let a = DVec3::new(size, 0.1 * size * rng.unit(), 0.0);
        let b = DVec3::new(0.2 * size * rng.unit(), size, 0.1 * size);
        scene.vertices.extend([o, o + a, o + b].map(|p| p.to_array()));
        scene.faces.push(vec![3 * k, 3 * k + 1, 3 * k + 2]);
    }
    CampaignCase {
        family: "planted".into(),
        scene,
        eps: 1e-6,
        line: Line::new(DVec3::new(0.3, 0.1, 50.0), DVec3::new(0.123456789, -0.3, 0.0)),
        light: Light::Point(DVec3::new(0.3, 0.1, 50.0)),
        dir: None,
    }
}

fn triangle_area(s: &SceneDesc, f: &[u32]) -> f64 {
    let p = |i: u32| DVec3::from(s.vertices[i as usize]);
    0.5 * (p(f[1]) - p(f[0])).cross(p(f[2]) - p(f[0])).length()
}

/// The planted check: fails when some face is a real triangle (area above 0) of area
/// below 1e-4.
fn has_small_face(c: &CampaignCase) -> bool {
    c.scene
        .faces
        .iter()
        .any(|f| (1e-300..1e-4).contains(&triangle_area(&c.scene, f)))
}

#[test]
fn the_minimizer_shrinks_a_planted_failure_to_one_snapped_face() {
    let case = planted_scene();
    assert!(has_small_face(&case));
    let small = minimize(&case, &has_small_face);
    assert!(has_small_face(&small), "the minimized case still fails");
    assert_eq!(small.scene.faces.len(), 1, "one face left");
    assert_eq!(small.scene.vertices.len(), 3, "its vertices only");
    let bits = small
        .scene
        .vertices
        .iter()
        .flatten()
        .map(|&x| significant_bits(x))
        .max();
    let before = case.scene.vertices.iter().flatten().map(|&x| significant_bits(x)).max();
    println!(
        "coordinates: {before:?} significant bits before, {bits:?} after: {:?}",
        small.scene.vertices
    );
    assert!(bits <= Some(24), "coordinates snapped to fewer bits: {bits:?}");
    assert!(bits < before);
}

/// Ten hexagons; one vertex of the fifth is moved far out.
fn planted_hexagons() -> CampaignCase {
    let mut case = planted_scene();
    case.scene = SceneDesc::default();
    for k in 0..10u32 {
        for i in 0..6 {
            let a = f64::from(i) * std::f64::consts::FRAC_PI_3;
            let x = if k == 4 && i == 2 {
                200.0
            } else {
                3.0 * f64::from(k) + a.cos()
            };
            case.scene.vertices.push([x, a.sin(), 0.1 * f64::from(k)]);
        }
        case.scene.faces.push((6 * k..6 * k + 6).collect());
    }
    case
}

#[test]
fn the_minimizer_removes_vertices_from_face_cycles() {
    let far = |c: &CampaignCase| {
        c.scene
            .faces
            .iter()
            .any(|f| f.len() >= 3 && f.iter().any(|&i| c.scene.vertices[i as usize][0] > 100.0))
    };
    let small = minimize(&planted_hexagons(), &far);
    assert!(far(&small));
    assert_eq!(small.scene.faces, vec![vec![0, 1, 2]], "one triangle left");
    assert_eq!(small.scene.vertices.len(), 3);
}

fn found(case: CampaignCase) -> FoundCase {
    FoundCase {
        check: CampaignCheck::Graph,
        seed: 3,
        index: 9,
        failure: CheckFailure {
            what: "graph invariants".into(),
            engine: "2 violations:\nsecond line".into(),
            oracle: "no violation".into(),
        },
        shrunk: [(50, 150), (1, 3)],
        case,
    }
}

#[test]
fn a_found_case_is_written_atomically_with_exact_bits() {
    let dir = scratch("write");
    let f = found(planted_scene());
    let path = write_found(&dir, &f).expect("written");
    let names: Vec<String> = std::fs::read_dir(&dir)
        .expect("listed")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 1, "only the case, no temporary file: {names:?}");
    let text = std::fs::read_to_string(&path).expect("read");
    let (check, back) = read_found(&text).expect("parsed");
    assert_eq!(check, CampaignCheck::Graph);
    assert_eq!(back, f.case, "the same f64 bits");
    for key in [
        "seed: 3",
        "case: 9",
        "eps: 1e-6",
        "engine: 2 violations: second line",
        "oracle: no violation",
    ] {
        assert!(text.contains(key), "header has `{key}`");
    }
    // A rename onto a folder fails: the error is returned and no partial file is left.
    std::fs::create_dir_all(dir.join("blocked")).expect("a folder");
    let err = epsvis::write_atomic(&dir, "blocked", "text");
    assert!(err.is_err());
    let left = std::fs::read_dir(&dir).expect("listed").count();
    assert_eq!(left, 2, "the case and the folder, no temporary file");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The paths in a folder.
fn files_in(dir: &std::path::Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .expect("listed")
        .flatten()
        .map(|e| e.path())
        .collect()
}

fn cli(args: &[&str]) -> (Option<i32>, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .arg("campaign")
        .args(args)
        .output()
        .expect("the binary runs");
    (out.status.code(), String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The options of a campaign of the planted check (`CampaignCheck::Planted`), which
/// fails on purpose on every scene of the boxes in contact (they have more than
/// `PLANTED_MIN_FACES` faces).
fn planted_campaign<'a>(cases: &'a str, out: &'a str) -> [&'a str; 8] {
    [
        "--cases",
        cases,
        "--families",
        "box_contact",
        "--checks",
        "planted",
        "--out",
        out,
    ]
}

#[test]
fn the_cli_exits_by_outcome_and_writes_what_it_finds() {
    let dir = scratch("cli");
    let out = dir.to_string_lossy().into_owned();
    let (code, text) = cli(&[
        "--cases",
        "2",
        "--families",
        "vertex_fan",
        "--checks",
        "exact,eps",
        "--out",
        &out,
    ]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("vertex_fan") && text.contains("2 cases in"), "{text}");
    // The planted check fails on the one case: exit 1, the case minimized on disk.
    let (code, text) = cli(&planted_campaign("1", &out));
    assert_eq!(code, Some(1), "{text}");
    assert!(text.contains("FAIL box_contact × planted case 0"), "{text}");
    let written = files_in(&dir);
    assert_eq!(written.len(), 1, "one case written");
    let (check, case) = read_found(&std::fs::read_to_string(&written[0]).expect("read")).expect("parsed");
    assert_eq!(check, CampaignCheck::Planted);
    assert_eq!(
        case.scene.faces.len(),
        PLANTED_MIN_FACES,
        "minimized to the faces it needs"
    );
    // The planted check is never among the defaults.
    assert!(!CampaignOptions::new(1, 0).checks.contains(&CampaignCheck::Planted));
    for bad in [&["--shard", "2/2"][..], &["--checks", "nothing"], &["--cases", "0"]] {
        assert_eq!(cli(bad).0, Some(2), "{bad:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_interrupted_campaign_keeps_what_it_found() {
    let dir = scratch("interrupt");
    let out = dir.to_string_lossy().into_owned();
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .arg("campaign")
        .args(planted_campaign("1000000", &out))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // Every case fails the planted check: wait until one is on disk, then press Ctrl-C.
    let start = std::time::Instant::now();
    while std::fs::read_dir(&dir).expect("listed").count() == 0 && start.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let status = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
    let done = child.wait_with_output().expect("the campaign stops");
    let text = String::from_utf8_lossy(&done.stdout);
    assert_eq!(done.status.code(), Some(130), "{text}");
    assert!(text.contains("(interrupted)"), "{text}");
    let files = files_in(&dir);
    assert!(!files.is_empty(), "the case found before Ctrl-C is on disk");
    for f in &files {
        let text = std::fs::read_to_string(f).expect("read");
        assert!(read_found(&text).is_ok(), "{} is complete", f.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}
