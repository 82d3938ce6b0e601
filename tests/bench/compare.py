"""Side-by-side comparison (run by .ci/bench-compare): other IK libraries on the very same
targets as finger-ik's robust solver, in the same run.

Usage: python compare.py TARGETS.json FINGER_IK_MEDIAN_US FINGER_IK_SUCCESSES
TARGETS.json is [[x, y], ...] in mm (written by `cargo bench --bench solvers -- --targets F`);
TARGETS.json.chain.json beside it holds the chain: lengths, joint limits, the start pose.

The planar finger as each library sees it: three revolute joints about z, each followed by a
translation along its link (Robotics Toolbox: the ETS Rz·tx(L1)·Rz·tx(L2)·Rz·tx(L3)); only the
tip's position x, y is asked for (mask 1,1,0,0,0,0). Every solve starts from finger-ik's start
pose. A success is what finger-ik counts: the tip (by forward kinematics) within 0.01 mm of the
target with every joint inside its limit. Times are per call, median over the targets.
"""

import json
import statistics
import sys
import time

import numpy as np


def main():
    path, ours_us, ours_ok = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
    targets = json.load(open(path))
    chain = json.load(open(path + ".chain.json"))
    lengths, limits, start = chain["lengths"], chain["limits"], np.array(chain["start"])
    tol = chain["tolerance_mm"]
    lo, hi = np.array([l[0] for l in limits]), np.array([l[1] for l in limits])

    def tip(q):
        phi, x, y = 0.0, 0.0, 0.0
        for qi, li in zip(q, lengths):
            phi += qi
            x += li * np.cos(phi)
            y += li * np.sin(phi)
        return np.array([x, y])

    def hit(q, t):
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= lo) and np.all(q <= hi) and np.linalg.norm(tip(q) - t) < tol)

    rows = [("finger-ik robust (Rust, native)", ours_us, ours_ok, len(targets))]

    def run(name, solve, n=len(targets)):
        times, ok = [], 0
        for t in targets[:n]:
            t = np.array(t)
            t0 = time.perf_counter_ns()
            q = solve(t)
            times.append((time.perf_counter_ns() - t0) / 1000.0)
            ok += q is not None and hit(q, t)
        rows.append((name, statistics.median(times), ok, n))

    try:
        import roboticstoolbox as rtb
        from spatialmath import SE3

        ets = rtb.ETS()
        for i, l in enumerate(lengths):
            ets = ets * rtb.ET.Rz(qlim=limits[i]) * rtb.ET.tx(l)
        mask = np.array([1, 1, 0, 0, 0, 0], dtype=float)
        # ik_LM's E = ½ eᵀWe: the tolerance 0.01 mm on |e| is E < ½ · 0.01².
        e_tol = 0.5 * tol * tol

        def rtb_cpp(t):
            sol = ets.ik_LM(SE3(t[0], t[1], 0.0).A, q0=start, mask=mask, tol=e_tol, joint_limits=True)
            return sol.q if sol.success else None

        def rtb_python(t):
            sol = ets.ikine_LM(SE3(t[0], t[1], 0.0), q0=start, mask=mask, tol=e_tol, joint_limits=True)
            return sol.q if sol.success else None

        run("Robotics Toolbox 1.5.0 ik_LM (C++)", rtb_cpp)
        run("Robotics Toolbox 1.5.0 ikine_LM (Python)", rtb_python, 300)
    except Exception as e:  # noqa: BLE001 - report and go on with the other library
        print(f"Robotics Toolbox: not run: {e!r}")

    try:
        import ikpy
        from ikpy.chain import Chain
        from ikpy.link import OriginLink, URDFLink

        links = [OriginLink()]
        offsets = [0.0] + list(lengths)
        for i in range(len(lengths)):
            links.append(URDFLink(name=f"j{i}", origin_translation=[offsets[i], 0, 0], origin_orientation=[0, 0, 0],
                                  rotation=[0, 0, 1], bounds=tuple(limits[i])))
        links.append(URDFLink(name="tip", origin_translation=[lengths[-1], 0, 0], origin_orientation=[0, 0, 0],
                              joint_type="fixed"))
        finger = Chain(links, active_links_mask=[False] + [True] * len(lengths) + [False])
        initial = [0.0, *start[: len(lengths)], 0.0]

        def ikpy_solve(t):
            q = finger.inverse_kinematics([t[0], t[1], 0.0], initial_position=initial)
            return q[1 : 1 + len(lengths)]

        run(f"ikpy {ikpy.__version__}", ikpy_solve, 300)
    except Exception as e:  # noqa: BLE001
        print(f"ikpy: not run: {e!r}")

    print()
    print(f"## the same {len(targets)} targets (free index finger, seed 1), in one run")
    print()
    print("| solver | targets | success | median µs per solve | × finger-ik |")
    print("|---|---|---|---|---|")
    for name, us, ok, n in rows:
        print(f"| {name} | {n} | {100.0 * ok / n:.1f} % | {us:.3f} | {us / ours_us:.0f}× |")
    cpp = [r for r in rows if "ik_LM (C++)" in r[0]]
    if cpp:
        ratio = cpp[0][1] / ours_us
        verdict = "met" if ratio >= 60 else "MISSED"
        print(f"\nfinger-ik robust is {ratio:.0f}× faster than ik_LM (target ≥ 60×: {verdict})")


if __name__ == "__main__":
    main()
