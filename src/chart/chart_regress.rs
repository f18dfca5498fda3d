//! A regression case of the speed–accuracy chart, cut from
//! `corpus/real/stanford-bunny.obj`: ray query 80 of the bunny (an edge query) at
//! ε = 1e-2 of the bunny's diagonal, with the multiface of its blocker (§4.3,
//! definition 13) and every face sharing a vertex with it.
//!
//! The blocker is a face met before the target whose multiface grows along the line
//! through faces met only past the target; the multiface blocks by itself. An oracle
//! run on the faces near the segment alone (the chart's former neighbourhood) cut
//! the multiface short and let the ray through, and the chart counted the engine's
//! answer as a false block.

use glam::DVec3;

use super::chart_inputs::{Query, QueryKind};
use super::chart_run::{Answer, engine_answer, oracle_answer};
use crate::casting::{CastMode, GridHits, cast_esl};
use crate::kernel::FilteredKernel;
use crate::lines::Line;
use crate::scene::{Element, FaceId, Scene};
use crate::stability::face_spheres;
use epsvis_oracle as oracle;

const EPS: f64 = 0.0025024663121209047;
const ORIGIN: [f64; 3] = [-0.3448146397410441, 0.08295583227731027, -0.37861355597457996];
const THROUGH: [f64; 3] = [-0.0922005446111931, 0.13235045308790366, 0.01737701135799046];
const T_END: f64 = 1.000529852772505;
const BLOCKER: usize = 31;
const VERTICES: [[f64; 3]; 96] = [
    [-0.092314, 0.132364, 0.018222],
    [-0.09218, 0.132348, 0.017224],
    [-0.092767, 0.130992, 0.017231],
    [-0.092026, 0.132307, 0.013232],
    [-0.091163, 0.133688, 0.01322],
    [-0.091752, 0.132325, 0.012224],
    [-0.091503, 0.133721, 0.018216],
    [-0.090875, 0.135104, 0.018207],
    [-0.090869, 0.135097, 0.017207],
    [-0.092525, 0.130961, 0.013235],
    [-0.092383, 0.130942, 0.012239],
    [-0.092649, 0.129588, 0.012238],
    [-0.092856, 0.129591, 0.013242],
    [-0.093078, 0.128223, 0.013249],
    [-0.09295, 0.128215, 0.012252],
    [-0.093786, 0.128264, 0.018244],
    [-0.093447, 0.129632, 0.018237],
    [-0.09366, 0.128255, 0.017245],
    [-0.092997, 0.130998, 0.01823],
    [-0.093321, 0.129622, 0.01724],
    [-0.093382, 0.129671, 0.022243],
    [-0.092803, 0.131035, 0.022236],
    [-0.092985, 0.13101, 0.021232],
    [-0.093479, 0.129659, 0.021241],
    [-0.092101, 0.132392, 0.022226],
    [-0.0923, 0.132372, 0.021223],
    [-0.091525, 0.133725, 0.017215],
    [-0.090831, 0.136473, 0.018203],
    [-0.090719, 0.136468, 0.017205],
    [-0.091189, 0.13375, 0.022217],
    [-0.091312, 0.133748, 0.021217],
    [-0.090326, 0.135124, 0.022217],
    [-0.090533, 0.135117, 0.021211],
    [-0.090196, 0.136492, 0.022206],
    [-0.090434, 0.136488, 0.021207],
    [-0.090374, 0.13787, 0.022184],
    [-0.090627, 0.137865, 0.021193],
    [-0.091058, 0.133686, 0.012217],
    [-0.090752, 0.136478, 0.0192],
    [-0.090846, 0.137855, 0.019194],
    [-0.090471, 0.135055, 0.013217],
    [-0.091438, 0.133727, 0.016211],
    [-0.09074, 0.135093, 0.016211],
    [-0.090515, 0.136459, 0.016202],
    [-0.091491, 0.1337, 0.01522],
    [-0.091283, 0.133698, 0.014216],
    [-0.092154, 0.132321, 0.014229],
    [-0.092182, 0.132336, 0.015224],
    [-0.090604, 0.135075, 0.015212],
    [-0.090468, 0.135081, 0.014229],
    [-0.090291, 0.136455, 0.0152],
    [-0.093887, 0.12827, 0.019244],
    [-0.09355, 0.129634, 0.01924],
    [-0.093108, 0.131006, 0.019231],
    [-0.092399, 0.132355, 0.019223],
    [-0.093246, 0.129666, 0.023246],
    [-0.092677, 0.131034, 0.023238],
    [-0.091979, 0.13239, 0.023225],
    [-0.091003, 0.133774, 0.023223],
    [-0.090214, 0.13513, 0.023219],
    [-0.089879, 0.136494, 0.023211],
    [-0.090021, 0.137875, 0.023182],
    [-0.092194, 0.132347, 0.016226],
    [-0.092643, 0.13098, 0.01623],
    [-0.092406, 0.129578, 0.011238],
    [-0.092156, 0.130934, 0.011242],
    [-0.092633, 0.130971, 0.015234],
    [-0.092998, 0.129612, 0.015236],
    [-0.093099, 0.129616, 0.016236],
    [-0.093414, 0.128236, 0.015248],
    [-0.092722, 0.128206, 0.011253],
    [-0.093525, 0.128245, 0.016248],
    [-0.093296, 0.12823, 0.014251],
    [-0.092633, 0.130966, 0.014233],
    [-0.092552, 0.131032, 0.024236],
    [-0.091774, 0.132406, 0.02423],
    [-0.090962, 0.13376, 0.024217],
    [-0.090089, 0.135135, 0.024215],
    [-0.089602, 0.136498, 0.0242],
    [-0.091614, 0.132311, 0.011226],
    [-0.092876, 0.129604, 0.014238],
    [-0.09142, 0.133738, 0.019215],
    [-0.090862, 0.135106, 0.019209],
    [-0.090752, 0.137857, 0.020196],
    [-0.090675, 0.1365, 0.020195],
    [-0.092396, 0.132359, 0.020224],
    [-0.09143, 0.133749, 0.020217],
    [-0.090744, 0.135107, 0.02021],
    [-0.09301, 0.131018, 0.02023],
    [-0.09234, 0.131039, 0.025237],
    [-0.091635, 0.132395, 0.025226],
    [-0.090845, 0.133761, 0.025216],
    [-0.089877, 0.135147, 0.025217],
    [-0.093922, 0.128285, 0.020248],
    [-0.09392, 0.128289, 0.021248],
    [-0.093539, 0.129637, 0.020238],
];
const FACES: [[u32; 3]; 153] = [
    [0, 1, 2],
    [3, 4, 5],
    [6, 7, 8],
    [9, 10, 11],
    [12, 9, 11],
    [0, 6, 1],
    [13, 12, 14],
    [12, 11, 14],
    [15, 16, 17],
    [3, 5, 10],
    [18, 2, 19],
    [16, 18, 19],
    [20, 21, 22],
    [23, 20, 22],
    [16, 19, 17],
    [21, 24, 25],
    [6, 26, 1],
    [22, 21, 25],
    [7, 27, 8],
    [27, 28, 8],
    [24, 29, 30],
    [25, 24, 30],
    [29, 31, 32],
    [30, 29, 32],
    [31, 33, 34],
    [32, 31, 34],
    [35, 36, 34],
    [18, 0, 2],
    [4, 37, 5],
    [33, 35, 34],
    [26, 6, 8],
    [9, 3, 10],
    [38, 39, 27],
    [4, 40, 37],
    [26, 8, 41],
    [8, 42, 41],
    [28, 43, 42],
    [44, 45, 46],
    [47, 44, 46],
    [48, 49, 45],
    [48, 50, 49],
    [44, 48, 45],
    [51, 52, 15],
    [52, 53, 16],
    [54, 0, 18],
    [55, 56, 21],
    [20, 55, 21],
    [56, 57, 24],
    [21, 56, 24],
    [57, 58, 29],
    [24, 57, 29],
    [58, 59, 31],
    [29, 58, 31],
    [59, 60, 33],
    [31, 59, 33],
    [61, 35, 33],
    [60, 61, 33],
    [1, 62, 63],
    [11, 10, 64],
    [10, 65, 64],
    [63, 66, 67],
    [42, 43, 48],
    [2, 1, 63],
    [68, 67, 69],
    [63, 62, 47],
    [11, 64, 70],
    [71, 68, 69],
    [14, 11, 70],
    [69, 67, 72],
    [73, 66, 46],
    [47, 62, 44],
    [42, 48, 44],
    [41, 42, 44],
    [19, 68, 71],
    [17, 19, 71],
    [19, 2, 68],
    [43, 50, 48],
    [66, 63, 47],
    [1, 26, 62],
    [74, 75, 57],
    [56, 74, 57],
    [75, 76, 58],
    [57, 75, 58],
    [76, 77, 59],
    [58, 76, 59],
    [77, 78, 60],
    [59, 77, 60],
    [10, 5, 65],
    [2, 63, 68],
    [5, 79, 65],
    [5, 37, 79],
    [67, 80, 72],
    [67, 66, 80],
    [66, 73, 80],
    [66, 47, 46],
    [53, 18, 16],
    [68, 63, 67],
    [52, 16, 15],
    [54, 81, 6],
    [0, 54, 6],
    [7, 82, 27],
    [53, 54, 18],
    [81, 82, 7],
    [82, 38, 27],
    [62, 41, 44],
    [6, 81, 7],
    [36, 83, 84],
    [26, 41, 62],
    [22, 25, 85],
    [32, 34, 84],
    [86, 30, 87],
    [25, 30, 86],
    [30, 32, 87],
    [85, 25, 86],
    [88, 22, 85],
    [89, 90, 75],
    [74, 89, 75],
    [90, 91, 76],
    [75, 90, 76],
    [91, 92, 77],
    [76, 91, 77],
    [77, 92, 78],
    [34, 36, 84],
    [93, 94, 95],
    [94, 23, 95],
    [23, 22, 88],
    [95, 23, 88],
    [8, 28, 42],
    [87, 32, 84],
    [80, 73, 12],
    [46, 3, 9],
    [73, 9, 12],
    [84, 83, 38],
    [86, 87, 82],
    [80, 12, 13],
    [54, 85, 81],
    [88, 85, 54],
    [81, 86, 82],
    [83, 39, 38],
    [87, 84, 38],
    [82, 87, 38],
    [53, 88, 54],
    [85, 86, 81],
    [51, 93, 52],
    [52, 95, 53],
    [95, 88, 53],
    [93, 95, 52],
    [73, 46, 9],
    [72, 80, 13],
    [45, 49, 4],
    [46, 45, 3],
    [45, 4, 3],
    [49, 40, 4],
];

/// The vertex whose line parameter is the blocker's contact.
const CONTACT_VERTEX: [f64; 3] = [-0.092026, 0.132307, 0.013232];

fn cut_scene() -> Scene {
    let v = VERTICES.iter().map(|p| DVec3::from_array(*p)).collect();
    Scene::from_faces(v, FACES.iter().map(|f| f.to_vec()).collect()).expect("the cut scene loads")
}

fn query() -> Query {
    Query {
        kind: QueryKind::Edge,
        line: Line::new(DVec3::from_array(ORIGIN), DVec3::from_array(THROUGH)),
        t_end: T_END,
        own_face: None,
    }
}

/// The exact line parameter of `p` on the query's line.
fn exact_param(p: [f64; 3]) -> oracle::Rational {
    let q = |x: f64| oracle::Rational::from_f64(x).expect("finite");
    let (mut num, mut den) = (oracle::Rational::new(), oracle::Rational::new());
    for k in 0..3 {
        let r = q(THROUGH[k]) - q(ORIGIN[k]);
        num += oracle::Rational::from(&r * &(q(p[k]) - q(ORIGIN[k])));
        den += oracle::Rational::from(&r * &r);
    }
    num / den
}

#[test]
fn the_oracle_blocks_with_the_whole_multiface() {
    let mesh = oracle::Mesh {
        vertices: VERTICES.to_vec(),
        faces: FACES.iter().map(|f| f.to_vec()).collect(),
    };
    let line = oracle::Line::new(ORIGIN, THROUGH);
    let cast = oracle::cast(&mesh, line, &[], EPS).expect("a valid mesh");
    let b = cast.blocker.expect("the multiface blocks");
    assert_eq!(b.element, oracle::Elem::Face(BLOCKER as u32));
    assert_eq!(b.closing, vec![oracle::Elem::Face(BLOCKER as u32)]);
    assert_eq!(b.contact, exact_param(CONTACT_VERTEX));
    assert!(b.contact <= oracle::Rational::from_f64(T_END).expect("finite"));
}

#[test]
fn the_engine_blocks_with_a_multiface_reaching_past_the_target() {
    let scene = cut_scene();
    let k = FilteredKernel::new();
    let q = query();
    let cast = cast_esl(
        &k,
        &scene,
        &GridHits::new(&scene, &k, EPS),
        q.line,
        &[],
        EPS,
        CastMode::Epsilon,
    );
    let b = cast.blocker.expect("the engine blocks");
    assert_eq!(b.element, Element::Face(FaceId(BLOCKER as u32)));
    assert!(b.t <= T_END);
    let past_target = |e: &Element| match e {
        Element::Face(f) => scene
            .face_points(*f)
            .all(|p| (p - q.line.origin).dot(q.line.dir()) / q.line.dir().length_squared() > T_END),
        _ => false,
    };
    assert!(
        b.closing.iter().any(past_target),
        "some multiface face lies past the target"
    );
}

#[test]
fn the_chart_oracle_agrees_with_the_engine() {
    let scene = cut_scene();
    let k = FilteredKernel::new();
    let q = query();
    let engine = engine_answer(&k, &scene, &GridHits::new(&scene, &k, EPS), &q, EPS, CastMode::Epsilon);
    assert_eq!(engine, Answer::Blocked);
    assert_eq!(oracle_answer(&scene, &face_spheres(&scene), &q, EPS), Answer::Blocked);
}
