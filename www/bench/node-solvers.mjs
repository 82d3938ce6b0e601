// The solver workload of `cargo bench --bench solvers`, compiled to wasm and run in Node:
// the same 1000 seeded reachable targets per finger and model, each solved REPEATS times
// under one clock reading (singly when a solve takes over 20 µs), the fastest of PASSES sweeps kept per target; median and p99 per
// solve, the success rate, and the wasm/native ratio of the medians when the native table's
// JSON is given. Also the exact workspace per finger and model.
//
// Usage: node www/bench/node-solvers.mjs PKG_DIR [NATIVE_JSON]
//   PKG_DIR: the output of `wasm-pack build --target nodejs -- --features bench-exports`;
//   NATIVE_JSON: written by `cargo bench --bench solvers -- --json FILE`.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const [pkgDir, nativeJson] = process.argv.slice(2);
if (!pkgDir) {
  console.error('usage: node www/bench/node-solvers.mjs PKG_DIR [NATIVE_JSON]');
  process.exit(2);
}
const wasm = createRequire(import.meta.url)(resolve(pkgDir, 'finger_ik.js'));
const native = nativeJson ? JSON.parse(readFileSync(nativeJson, 'utf8')) : {};

const TARGETS = 1000, SEED = 1n, REPEATS = 8, PASSES = 3;
const SOLVERS = ['report', 'robust', 'closed'];
const FINGERS = ['index', 'middle', 'ring', 'little', 'thumb'];
const at = (sorted, q) => sorted[Math.round((sorted.length - 1) * q)];
const us = (ns) => (ns / 1000).toFixed(3);

console.log(`## wasm in Node ${process.version}: ${TARGETS} seeded targets per finger and model (seed ${SEED})`);
console.log('');
console.log('| chain | solver | success | median µs | p99 µs | native median µs | wasm/native |');
console.log('|---|---|---|---|---|---|---|');
const ratios = {};
for (const finger of FINGERS) {
  for (const model of ['free', 'coupled']) {
    if (!wasm.bench_prepare(finger, model, TARGETS, SEED)) continue;
    const chain = `${finger} ${model}`;
    for (const [code, solver] of SOLVERS.entries()) {
      let ok = 0;
      const best = new Array(TARGETS).fill(Infinity);
      for (let pass = 0; pass < PASSES; pass++) {
        for (let i = 0; i < TARGETS; i++) {
          // As natively: a solve over 20 µs is timed singly, others REPEATS times in a row.
          let t0 = process.hrtime.bigint();
          let success = wasm.bench_solve(code, i, 1);
          let ns = Number(process.hrtime.bigint() - t0);
          if (ns <= 20000) {
            t0 = process.hrtime.bigint();
            success = wasm.bench_solve(code, i, REPEATS);
            ns = Number(process.hrtime.bigint() - t0) / REPEATS;
          }
          if (ns < best[i]) best[i] = ns;
          if (pass === 0 && success) ok++;
        }
      }
      best.sort((a, b) => a - b);
      const median = at(best, 0.5);
      const nat = native[chain]?.[solver]?.median_ns;
      const ratio = nat ? median / nat : NaN;
      (ratios[solver] ??= []).push(ratio);
      console.log(`| ${chain} | ${solver} | ${(100 * ok / TARGETS).toFixed(1)} % | ${us(median)} | ${us(at(best, 0.99))} | ` +
        `${nat ? us(nat) : '–'} | ${Number.isNaN(ratio) ? '–' : ratio.toFixed(2) + '×'} |`);
    }
  }
}
console.log('');
for (const [solver, rs] of Object.entries(ratios)) {
  const finite = rs.filter((r) => !Number.isNaN(r)).sort((a, b) => a - b);
  if (finite.length) console.log(`wasm/native, ${solver}: median over chains ${at(finite, 0.5).toFixed(2)}×, worst ${finite[finite.length - 1].toFixed(2)}×`);
}
console.log('');
console.log('| chain | workspace ms (wasm) |');
console.log('|---|---|');
for (const finger of FINGERS) {
  for (const model of ['free', 'coupled']) {
    const times = [];
    for (let k = 0; k < 5; k++) {
      const t0 = process.hrtime.bigint();
      const area = wasm.bench_workspace(finger, model);
      if (Number.isNaN(area)) break;
      times.push(Number(process.hrtime.bigint() - t0) / 1e6);
    }
    if (times.length) console.log(`| ${finger} ${model} | ${at(times.sort((a, b) => a - b), 0.5).toFixed(2)} |`);
  }
}
