use epsvis_oracle::*;
use std::time::Instant;
include!("esl_enumeration_mesh.in");
#[test]
fn scratch() {
    let m = icosahedron();
    let edges = mesh_edges(&m).unwrap();
    let segs: Vec<Segment> = edges.iter().map(|&(a,b)| [m.vertices[a as usize], m.vertices[b as usize]]).collect();
    let n = segs.len();
    let t = Instant::now();
    let mut cnt = 0;
    for i in 0..n { for j in i+1..n { for k in j+1..n { for l in k+1..n {
        if let Ok(Transversals::Lines(v)) = transversals4([segs[i],segs[j],segs[k],segs[l]]) { cnt += v.len(); }
    }}}}
    println!("transversals {cnt} {:?}", t.elapsed());
    let t = Instant::now();
    let en = enumerate_candidates(&m, Some(LightKind::Point([5.0,6.0,7.0]))).unwrap();
    println!("light {} {:?}", en.candidates.len(), t.elapsed());
}
