//! The statics oracle the tests write out independently of the crate: the joints and the tip
//! by eq. (1), and the moment of a tip force about each joint.

/// The joints and the tip by eq. (1): Pᵢ₊₁ = Pᵢ + Lᵢ·(cos φᵢ, sin φᵢ), φ the running sum of
/// the joint angles `q`, palm first.
pub fn points(lengths: &[f64], q: &[f64]) -> Vec<[f64; 2]> {
    let (mut p, mut phi) = ([0.0f64, 0.0f64], 0.0);
    let mut out = vec![p];
    for (l, a) in lengths.iter().zip(q) {
        phi += a;
        p = [p[0] + l * phi.cos(), p[1] + l * phi.sin()];
        out.push(p);
    }
    out
}

/// τᵢ = (E − Pᵢ) × F (N·mm): the torque at each joint that holds the tip force `f` (N).
pub fn moments(lengths: &[f64], q: &[f64], f: [f64; 2]) -> Vec<f64> {
    let pts = points(lengths, q);
    let e = pts[pts.len() - 1];
    pts[..pts.len() - 1].iter().map(|p| (e[0] - p[0]) * f[1] - (e[1] - p[1]) * f[0]).collect()
}
