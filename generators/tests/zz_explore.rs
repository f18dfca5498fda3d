use epsvis_generators::*;
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;
use std::collections::BTreeMap;

#[test]
fn explore() {
    let mut runner = TestRunner::deterministic();
    let mut fams: BTreeMap<&str, usize> = BTreeMap::new();
    let mut far = 0; let mut n = 0;
    let (mut rmin, mut rmax) = (1.0f64, 0.0f64);
    let (mut smin, mut smax) = (1e300f64, 0.0f64);
    for _ in 0..3000 {
        let c = scene_line_case().new_tree(&mut runner).unwrap().current();
        *fams.entry(c.family.split('/').next().unwrap()).or_default() += 1;
        *fams.entry(c.family.split('/').nth(1).unwrap()).or_default() += 1;
        let m = c.scene.vertices.iter().flat_map(|p| p.iter()).fold(0.0f64, |a, x| a.max(x.abs()));
        if m > 5000.0 { far += 1; }
        n += 1;
        rmin = rmin.min(c.eps / c.scale); rmax = rmax.max(c.eps / c.scale);
        smin = smin.min(c.scale); smax = smax.max(c.scale);
    }
    println!("{fams:?}\nfar {far}/{n} ratio [{rmin:e},{rmax:e}] scale [{smin:e},{smax:e}]");
    let mut far = 0;
    for _ in 0..1000 {
        let c = face_line_case().new_tree(&mut runner).unwrap().current();
        let m = c.face.iter().flat_map(|p| p.iter()).fold(0.0f64, |a, x| a.max(x.abs()));
        if m > 5000.0 { far += 1; }
    }
    println!("face far {far}/1000");
    for _ in 0..5 {
        println!("{:?}", t_junction().new_tree(&mut runner).unwrap().current());
    }
}
