//! Scratch.
use finger_ik::kinematics::*;
use std::f64::consts::PI;
fn main() {
    let c = Chain::finger(Finger::Little, Model::Free).unwrap();
    let l = c.lengths().to_vec();
    let h = -18.0;
    let mut rng = SplitMix64::new(9);
    let mut best = (f64::INFINITY, JointAngles::zeros());
    for _ in 0..30_000_000 {
        let m = rng.uniform(-PI/3.0, PI/3.0);
        let p = rng.uniform(-2.0*PI/3.0, 0.0);
        let yd = l[0]*m.sin() + l[1]*(m+p).sin();
        let v = (h - yd)/l[2];
        if v.abs() > 1.0 { continue; }
        for phi in [v.asin(), PI - v.asin(), v.asin() - 2.0*PI, -PI - v.asin()] {
            let d = phi - m - p;
            if d < -2.0*PI/3.0 || d > 0.0 { continue; }
            let q = JointAngles::new(m,p,d);
            let pose = c.pose(&q);
            if pose.points[1].y >= h && pose.points[2].y >= h {
                let x = pose.points[3].x;
                if x < best.0 { best = (x, q); }
            }
        }
    }
    println!("{:?} {:?}", best, c.pose(&best.1));
}
