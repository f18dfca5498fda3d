use epsvis::*;
use std::time::Instant;
use std::ops::ControlFlow;

struct NoProbe<'a>(&'a SceneElements<'a>);
impl Bounder for NoProbe<'_> {
    fn count(&self) -> usize { self.0.count() }
    fn bbox(&self, i: usize) -> (glam::DVec3, glam::DVec3) { self.0.bbox(i) }
    fn intersects_box(&self, i: usize, lo: glam::DVec3, hi: glam::DVec3) -> bool { self.0.intersects_box(i, lo, hi) }
    fn bounds(&self) -> (glam::DVec3, glam::DVec3) { self.0.bounds() }
}
impl FatElements for NoProbe<'_> {
    type Element = u32;
    fn element(&self, i: usize) -> u32 { i as u32 }
    fn probe(&self, _i: usize, _r: &ProbeRay) -> Option<f64> { None }
}

#[test]
fn micro() {
    let (scene, _) = Scene::load_obj(concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/stanford-bunny.obj"), &LoadOptions::default()).unwrap();
    let el = SceneElements::new(&scene, 1e-4 * scene.diagonal());
    let grid = Grid::build(&el, GridSizing::default());
    let (lo, hi) = scene.bbox();
    let rays = random_lines(lo, hi, 20000, 1);
    let np = NoProbe(&el);
    for _ in 0..3 {
        let mut s = CastScratch::new();
        let t = Instant::now();
        for r in &rays { grid.cast_with(&mut s, &np, r, |_| ControlFlow::Continue(())); }
        let dt = t.elapsed().as_secs_f64();
        println!("noprobe: {:.0} ns/ray, {:.1} cells/ray, {:.2} ns/cell, refs {:.1}", dt * 1e9 / rays.len() as f64, s.stats.cells as f64 / rays.len() as f64, dt * 1e9 / s.stats.cells as f64, s.stats.references as f64 / rays.len() as f64);
        let mut s = CastScratch::new();
        let t = Instant::now();
        for r in &rays { grid.cast_with(&mut s, &el, r, |_| ControlFlow::Continue(())); }
        let dt = t.elapsed().as_secs_f64();
        println!("full: {:.0} ns/ray, probes {:.1}", dt * 1e9 / rays.len() as f64, s.stats.probes as f64 / rays.len() as f64);
        // probes alone: brute on 20 rays
        let t = Instant::now();
        let mut n = 0;
        for r in rays.iter().take(20) {
            let pr = ProbeRay::new(HalfLine { t_max: clip_to_box(r, el.bounds().0, el.bounds().1).map_or(0.0, |x| x.1), ..*r });
            for i in 0..el.count() { if el.probe(i, &pr).is_some() { n += 1; } }
        }
        let dt = t.elapsed().as_secs_f64();
        println!("probe: {:.2} ns/probe (sequential) {n}", dt * 1e9 / (20 * el.count()) as f64);
    }
}
