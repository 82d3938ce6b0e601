// What the canvas must show, computed here independently of the page: forward kinematics of the
// planar chain written out, and the canvas's world (mm) ↔ device-pixel mapping read from its
// `data-viewport`. Engine-neutral: the in-page functions below go through playwright's
// `page.evaluate(fn, arg)` and engines.js's `tab.eval(fn, arg)` alike.

/** Phalanx lengths in mm, proximal first (Buryanov & Kotiuk, as src/kinematics/chain.rs states them). */
export const LENGTHS = {
  index: [39.8, 22.4, 15.8],
  middle: [44.6, 26.3, 17.4],
  ring: [41.4, 25.7, 17.3],
  little: [32.7, 18.1, 16.0],
  thumb: [31.6, 21.7],
};

/** The phalanges' stroke colours on the canvas, proximal first (Okabe–Ito: blue, vermilion, bluish green). */
export const LINK_COLOURS = [[0, 114, 178], [213, 94, 0], [0, 158, 115]];

/** The joints M (the origin), P, D, E (or M, I, E for the thumb) of joint angles q (rad): each
 * phalanx points along the sum of the joint angles before it, counter-clockwise from +x. */
export function joints(q, lengths) {
  let [x, y, phi] = [0, 0, 0];
  const out = [[0, 0]];
  lengths.forEach((l, i) => { phi += q[i]; x += l * Math.cos(phi); y += l * Math.sin(phi); out.push([x, y]); });
  return out;
}

/** The fingertip E of joint angles q (rad), in mm. */
export const tip = (q, lengths) => joints(q, lengths).at(-1);

/** The midpoint of each phalanx, proximal first. */
export function linkMidpoints(q, lengths) {
  const j = joints(q, lengths);
  return lengths.map((_, i) => [(j[i][0] + j[i + 1][0]) / 2, (j[i][1] + j[i + 1][1]) / 2]);
}

/** In the page: for each point in mm, its device pixel and the RGB of the (2r+1)² pixels around
 * it, from the chain canvas's data-viewport ("x0,x1,y0,y1,left,top,width,height"), the window
 * moved `dy` CSS px down if given. Points outside the plot rectangle get `pixels: null`.
 * Self-contained: it is sent to the page as source text. */
export function canvasPixelsAt({ points, r, dy = 0 }) {
  const c = document.querySelector('[data-testid="canvas"]');
  const [x0, x1, y0, y1, left, top, width, height] = c.dataset.viewport.split(',').map(Number);
  const dpr = c.width / c.clientWidth;
  const ctx = c.getContext('2d');
  return points.map(([x, y]) => {
    const px = Math.round(left + ((x - x0) / (x1 - x0)) * width);
    const py = Math.round(top + ((y1 - y) / (y1 - y0)) * height + dy * dpr);
    if (px - r < left || px + r > left + width || py - r < top || py + r > top + height) return { at: [px, py], pixels: null };
    const data = ctx.getImageData(px - r, py - r, 2 * r + 1, 2 * r + 1).data;
    const pixels = [];
    for (let i = 0; i < data.length; i += 4) pixels.push([data[i], data[i + 1], data[i + 2]]);
    return { at: [px, py], pixels };
  });
}

/** In the page: the client coordinates (CSS px) of [x, y] mm on the chain canvas, from its
 * data-viewport (bringing the canvas into the viewport first). For any driver's evaluate. */
export function canvasPoint([x, y]) {
  const canvas = document.querySelector('[data-testid="canvas"]');
  const [x0, x1, y0, y1, left, top, width, height] = canvas.dataset.viewport.split(',').map(Number);
  const dpr = canvas.width / canvas.clientWidth;
  const before = canvas.getBoundingClientRect();
  if (before.top < 0 || before.bottom > innerHeight) canvas.scrollIntoView({ block: 'nearest' });
  // Pointer offsets are measured from the padding edge: inside the border.
  const r = canvas.getBoundingClientRect();
  return {
    x: r.left + canvas.clientLeft + (left + ((x - x0) / (x1 - x0)) * width) / dpr,
    y: r.top + canvas.clientTop + (top + ((y1 - y) / (y1 - y0)) * height) / dpr,
  };
}

const near = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

/** Distance in px from point p to the segment a–b. */
function toSegment(p, a, b) {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/** Points along each phalanx at the fractions `at` of its length, proximal phalanx first. */
export function linkPoints(q, lengths, at) {
  const j = joints(q, lengths);
  return lengths.map((_, i) => at.map((t) => [j[i][0] + t * (j[i + 1][0] - j[i][0]), j[i][1] + t * (j[i + 1][1] - j[i][1])]));
}

/**
 * Checks that the canvas draws the pose `q` and none of the poses in `others`. Each phalanx of q
 * carries its colour at two or more of three points about its middle (at 35 %, 50 % and 65 % of
 * its length: a label box may cover one). No midpoint of another pose carries any phalanx colour,
 * unless it lies beside a phalanx of q, where the two drawings overlap.
 * `evaluate(fn, arg)` runs fn in the page (playwright's page.evaluate or engines.js's tab.eval).
 * Returns the failures in words: empty when the drawing is right.
 */
export async function checkPoseDrawn(evaluate, q, lengths, others = [], { tol = 12, clearance = 9 } = {}) {
  const along = linkPoints(q, lengths, [0.35, 0.5, 0.65]);
  const rest = others.flatMap((o) => linkMidpoints(o, lengths));
  const all = await evaluate(canvasPixelsAt, { points: [...along.flat(), ...joints(q, lengths), ...rest], r: 2 });
  const n = along.flat().length;
  const jointPx = all.slice(n, n + lengths.length + 1).map((s) => s.at);
  const failures = [];
  along.forEach((points, i) => {
    const samples = all.slice(3 * i, 3 * i + 3);
    const coloured = samples.filter((s) => s.pixels?.some((p) => near(p, LINK_COLOURS[i], tol))).length;
    if (coloured < 2) {
      const mid = points[1].map((v) => v.toFixed(2));
      failures.push(`phalanx ${i + 1} (middle ${mid} mm, px ${samples[1].at}) carries its colour ${LINK_COLOURS[i]} at ${coloured} of 3 points; at its middle: ${JSON.stringify(samples[1].pixels?.[12] ?? 'outside the plot')}`);
    }
  });
  all.slice(n + lengths.length + 1).forEach((s, k) => {
    if (s.pixels === null) return;
    if (jointPx.slice(1).some((b, i) => toSegment(s.at, jointPx[i], b) < clearance)) return;
    // The 3×3 pixels about the point.
    const centre = [6, 7, 8, 11, 12, 13, 16, 17, 18].map((i) => s.pixels[i]);
    const hit = LINK_COLOURS.find((c) => centre.some((p) => near(p, c, tol)));
    if (hit) failures.push(`another pose's midpoint ${rest[k].map((v) => v.toFixed(2))} mm (px ${s.at}) is drawn in a phalanx colour ${hit}`);
  });
  return failures;
}
