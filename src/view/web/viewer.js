// The viewer page's script (docs/serve_api.md): draws the mesh, S (thesis 3.1), the curves and
// the strips between them (thesis 3.2-3.4) from a docs/format.md file, and with `serve` lets
// the user set p and v by dragging on the mesh. three.js does all the drawing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const scriptStart = performance.now();  // since navigation: the page's bytes read and parsed, three.js compiled
const data = JSON.parse(document.getElementById('ss-data').textContent);
// The mesh's arrays and the document come deflated and base64-encoded (docs/serve_api.md).
const base64Bytes = (text) => {
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text);
  const binary = atob(text), bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
};
// Streamed from the bytes themselves (a Blob would round-trip through the browser process).
const inflated = (text) => new Response(new Response(base64Bytes(text)).body.pipeThrough(new DecompressionStream('deflate'))).arrayBuffer();
const [positionBytes, faceBytes, documentBytes] = await Promise.all([data.mesh.positions, data.mesh.faces, data.document].map(inflated));
data.document = JSON.parse(new TextDecoder().decode(documentBytes));
const dataParsed = performance.now();
const $ = (id) => document.getElementById(id);

// Colours the browser test counts in screenshots: lines are unlit and drawn without
// antialiasing, so their pixels are exactly these.
const COLOUR = { curve: 0x0000ff, source: 0xff0000, upper: 0x00b000, worst: 0xff00ff, event: 0xff8800,
                 crossing: 0x000000, edges: 0x555555, plain: 0xc8c8c8, arrow: 0x008080 };

// ---------------------------------------------------------------- the mesh and its incidences
// Typed arrays throughout, and no object per face or per corner: a 100K-face mesh is indexed
// in a few tens of milliseconds.
function meshIndex(positions, faces) {
  const nv = positions.length / 3, nf = faces.length / 3;
  // The faces round each vertex (compressed rows), and across each halfedge 3f + k (corner k
  // to corner k + 1) the neighbouring face, −1 on the boundary.
  const start = new Int32Array(nv + 1);
  for (let i = 0; i < faces.length; ++i) ++start[faces[i] + 1];
  for (let v = 0; v < nv; ++v) start[v + 1] += start[v];
  const fill = start.slice(0, nv), around = new Int32Array(faces.length);
  for (let i = 0; i < faces.length; ++i) around[fill[faces[i]]++] = (i / 3) | 0;
  const vertexFaces = (v) => around.subarray(start[v], start[v + 1]);
  // The face other than f with the halfedge b -> a, or −1.
  const faceWith = (b, a, f) => {
    for (let i = start[b]; i < start[b + 1]; ++i) {
      const g = around[i], j = 3 * g;
      if (g === f) continue;
      if ((faces[j] === b && faces[j + 1] === a) || (faces[j + 1] === b && faces[j + 2] === a) || (faces[j + 2] === b && faces[j] === a)) return g;
    }
    return -1;
  };
  const across = new Int32Array(3 * nf);
  for (let f = 0; f < nf; ++f) {
    for (let k = 0; k < 3; ++k) across[3 * f + k] = faceWith(faces[3 * f + (k + 1) % 3], faces[3 * f + k], f);
  }
  const edgeFaces = (a, b) => {
    const out = [];
    for (let i = start[a]; i < start[a + 1]; ++i) {
      const f = around[i];
      if (faces[3 * f] === b || faces[3 * f + 1] === b || faces[3 * f + 2] === b) out.push(f);
    }
    return out;
  };
  const corner = (f, k) => positions.subarray(3 * faces[3 * f + k], 3 * faces[3 * f + k] + 3);
  return { positions, faces, nv, nf, vertexFaces, edgeFaces, across, corner };
}
const M = meshIndex(new Float32Array(positionBytes), new Int32Array(faceBytes));
const meshIndexed = performance.now();

// Faces holding a docs/format.md point record.
function facesOf(p) {
  if (p.vertex !== undefined) return M.vertexFaces(p.vertex);
  if (p.edge !== undefined) return M.edgeFaces(p.edge[0], p.edge[1]);
  if (p.face !== undefined) return [p.face];
  return [];
}

// A point record's position in face f as (b1, b2), its barycentric coordinates of corners 1
// and 2: an affine image of the face, so straight segments stay straight and the corner order
// (counter-clockwise about the face's normal) is kept.
function inFace(p, f) {
  const F = M.faces, j = 3 * f;
  const cornerOf = (v) => (F[j] === v ? 0 : F[j + 1] === v ? 1 : 2);
  if (p.vertex !== undefined) { const k = cornerOf(p.vertex); return [k === 1 ? 1 : 0, k === 2 ? 1 : 0]; }
  if (p.edge !== undefined) {
    const q = [0, 0], a = cornerOf(p.edge[0]), b = cornerOf(p.edge[1]);
    if (a > 0) q[a - 1] += 1 - p.t;
    if (b > 0) q[b - 1] += p.t;
    return q;
  }
  return [p.bary[1], p.bary[2]];
}
function facePoint(f, q) {
  const a = M.corner(f, 0), b = M.corner(f, 1), c = M.corner(f, 2);
  return [0, 1, 2].map((i) => a[i] + q[0] * (b[i] - a[i]) + q[1] * (c[i] - a[i]));
}

// ---------------------------------------------------------------- 2D polygon helpers
const cross2 = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
const signedArea = (poly) => {
  let s = 0;
  for (let i = 0; i < poly.length; ++i) { const a = poly[i], b = poly[(i + 1) % poly.length]; s += a[0] * b[1] - a[1] * b[0]; }
  return s / 2;
};
// A counter-clockwise cycle that turns left or goes straight at every corner.
const convex = (cycle) => cycle.every((q, i) => cross2(cycle[(i + cycle.length - 1) % cycle.length], q, cycle[(i + 1) % cycle.length]) >= 0);
const WHOLE = [[0, 0], [1, 0], [0, 1]];  // a face uncut, in its own coordinates
const WHOLE_FACE = [{ cycle: WHOLE, strip: undefined }], ONE_TRIANGLE = [[0, 1, 2]];
const NEAR = 1e-7;  // in barycentric units: the file's 17 digits agree far closer than this
function distanceToSegment(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}
// Index of p in the cycle, inserting it into the edge it lies on; -1 when it is off the cycle.
function insertOnCycle(cycle, p) {
  let best = -1, bestDistance = NEAR;
  for (let i = 0; i < cycle.length; ++i) {
    if (Math.hypot(cycle[i][0] - p[0], cycle[i][1] - p[1]) < NEAR) return i;
    const d = distanceToSegment(p, cycle[i], cycle[(i + 1) % cycle.length]);
    if (d < bestDistance) { bestDistance = d; best = i; }
  }
  if (best < 0) return -1;
  cycle.splice(best + 1, 0, p);
  return best + 1;
}
function inside(poly, p) {
  let w = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i], b = poly[j];
    if ((a[1] > p[1]) !== (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) w = !w;
  }
  return w;
}

// ---------------------------------------------------------------- strips as pieces of faces
// Each curve's runs through each face (maximal stretches of consecutive points in it), in
// that face's coordinates, with the curve that made them.
function faceRuns(curves) {
  const runs = new Map();  // face -> [{curve, points}]
  for (const c of curves) {
    for (const polyline of c.segments) {
      let open = [], pFaces = polyline.length ? facesOf(polyline[0]) : [];  // open: [face, run] pairs
      for (let i = 0; i + 1 < polyline.length; ++i) {
        const p = polyline[i], q = polyline[i + 1], qFaces = facesOf(q);
        const next = [];
        for (const f of pFaces) {
          if (!qFaces.includes(f)) continue;
          let run = null;
          for (const [g, r] of open) if (g === f) run = r;
          if (!run) {
            run = { curve: c, points: [inFace(p, f)] };
            const list = runs.get(f);
            if (list) list.push(run); else runs.set(f, [run]);
          }
          run.points.push(inFace(q, f));
          next.push([f, run]);
        }
        open = next;
        pFaces = qFaces;
      }
    }
  }
  return runs;
}

// The strip on the left (+1) or right (−1) of curve c, looking along it on the mesh's
// orientation: curves run along S's direction, side +1 is left of S, and a strip lies on the
// far side of its inner curve from S (docs/format.md, curves and strips).
function stripSides(curves, strips) {
  const byInner = new Map(), byOuter = new Map();
  strips.forEach((s, k) => { byInner.set(`${s.inner}/${s.side}`, k); if (s.outer !== null) byOuter.set(`${s.outer}/${s.side}`, k); });
  return (c, hand) => {
    if (c.side === 0) return byInner.get(`${c.id}/${hand}`);
    return hand === c.side ? byInner.get(`${c.id}/${c.side}`) : byOuter.get(`${c.id}/${c.side}`);
  };
}

// Face f cut along its runs: pieces (counter-clockwise cycles in face coordinates) each with
// the strip it lies in, when a run bounds it.
function cutFace(runs, stripOf) {
  let pieces = [{ cycle: WHOLE, strip: -1 }];
  const onBoundary = (q) => Math.min(q[0], q[1], 1 - q[0] - q[1]) < NEAR;
  const ordered = runs.length === 1 ? runs : [...runs].sort((r, s) => {
    const rb = onBoundary(r.points[0]) && onBoundary(r.points[r.points.length - 1]);
    const sb = onBoundary(s.points[0]) && onBoundary(s.points[s.points.length - 1]);
    return rb === sb ? 0 : rb ? -1 : 1;
  });
  for (const run of ordered) {
    const pts = run.points, a = pts[0], b = pts[pts.length - 1];
    if (Math.hypot(a[0] - b[0], a[1] - b[1]) < NEAR) continue;
    const mid = pts.length > 2 ? pts[1] : [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    const holds = (piece) => piece.cycle.some((q, i) => distanceToSegment(a, q, piece.cycle[(i + 1) % piece.cycle.length]) < NEAR) &&
                             piece.cycle.some((q, i) => distanceToSegment(b, q, piece.cycle[(i + 1) % piece.cycle.length]) < NEAR);
    // The face still whole and the run from its boundary to its boundary (most runs): the face is the piece.
    const candidates = pieces.length === 1 && onBoundary(a) && onBoundary(b) ? pieces : pieces.filter(holds);
    const piece = candidates.length === 1 ? candidates[0] : candidates.find((p) => inside(p.cycle, mid)) || candidates[0];
    if (!piece) continue;
    const cycle = piece.cycle.slice();
    insertOnCycle(cycle, a);
    const ib0 = insertOnCycle(cycle, b), ia = cycle.findIndex((q) => Math.hypot(q[0] - a[0], q[1] - a[1]) < NEAR);
    const ib = ib0;
    const walk = (from, to) => { const out = []; for (let i = from; ; i = (i + 1) % cycle.length) { out.push(cycle[i]); if (i === to) break; } return out; };
    const interior = pts.slice(1, -1);
    // a..b along the old boundary, back along the run: the run reversed, so it lies right of the run.
    const right = { cycle: walk(ia, ib).concat(interior.slice().reverse()), strip: stripOf(run.curve, -1) };
    const left = { cycle: walk(ib, ia).concat(interior), strip: stripOf(run.curve, +1) };
    pieces = pieces.filter((p) => p !== piece);
    for (const p of [right, left]) if (signedArea(p.cycle) > 1e-14) pieces.push(p);
  }
  return pieces;
}

// Every face labelled by strip: the faces curves cut, as pieces from their runs; the others
// whole, with the strip of a neighbour across an edge no curve crosses (breadth first).
// `label[f]`: the strip of uncut face f (−1: none), CUT for a face in `cut`.
const CUT = -3, UNSEEN = -2;
function stripPieces(curves, strips) {
  const stripOf = stripSides(curves, strips);
  const cut = new Map();
  const label = new Int32Array(M.nf).fill(UNSEEN), queue = new Int32Array(M.nf);
  let tail = 0;
  // Each curve's two strips looked up once, not once per face it crosses.
  const sides = new Map(curves.map((c) => [c, [-1, +1].map((hand) => { const k = stripOf(c, hand); return k === undefined ? -1 : k; })]));
  const sideOf = (c, hand) => sides.get(c)[hand > 0 ? 1 : 0];
  for (const [f, list] of faceRuns(curves)) {
    cut.set(f, cutFace(list, sideOf));
    label[f] = CUT;
    queue[tail++] = f;
  }
  const edgeCorners = [[0, 0], [1, 0], [0, 1]];
  for (let head = 0; head < tail; ++head) {
    const g = queue[head];
    for (let k = 0; k < 3; ++k) {
      const f = M.across[3 * g + k];
      if (f < 0 || label[f] !== UNSEEN) continue;
      let strip = label[g];
      if (strip === CUT) {
        const p = edgeCorners[k], q = edgeCorners[(k + 1) % 3];
        const probe = [0.999 * (p[0] + q[0]) / 2 + 0.001 / 3, 0.999 * (p[1] + q[1]) / 2 + 0.001 / 3];
        const pieces = cut.get(g), from = pieces.find((piece) => inside(piece.cycle, probe)) || pieces[0];
        strip = from ? from.strip : -1;
      }
      label[f] = strip;
      queue[tail++] = f;
    }
  }
  for (let f = 0; f < M.nf; ++f) if (label[f] === UNSEEN) label[f] = -1;
  return { cut, label };
}

// ---------------------------------------------------------------- the scene
const container = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(container.clientWidth, container.clientHeight);
renderer.setClearColor(0xffffff);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, container.clientWidth / container.clientHeight, 1e-3, 1e3);
camera.up.set(0, 0, 1);
scene.add(new THREE.AmbientLight(0xffffff, 1.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
scene.add(camera, sun);
sun.position.set(0.4, 0.6, 1);
camera.add(sun);

const layers = {};  // name -> THREE.Object3D (or a group)
const layerGroup = (name) => { if (!layers[name]) { layers[name] = new THREE.Group(); scene.add(layers[name]); } return layers[name]; };
const clearLayer = (name) => { const g = layerGroup(name); for (const o of [...g.children]) { g.remove(o); o.geometry?.dispose(); } return g; };

function fitCamera() {
  const box = new THREE.Box3().setFromArray(M.positions);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  // The sphere fits the narrower of the two fields of view.
  const vertical = THREE.MathUtils.degToRad(camera.fov);
  const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * camera.aspect);
  const d = sphere.radius / Math.sin(Math.min(vertical, horizontal) / 2) * 1.02;
  camera.position.copy(sphere.center).add(new THREE.Vector3(0.35, -1, -0.45).normalize().multiplyScalar(d));
  camera.near = d / 100; camera.far = d * 10; camera.updateProjectionMatrix();
  controls.target.copy(sphere.center);
  controls.update();
  return sphere;
}
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', render);
const meshSphere = fitCamera();

// ---------------------------------------------------------------- colour scales
const labelColour = (k) => new THREE.Color().setHSL((k * 0.618034) % 1, 0.55, 0.7);
const RAMP = [[0, 0x3060c0], [0.5, 0x80c8e0], [0.8, 0xf0f0a0], [0.95, 0xf8a050], [1.0, 0xd02020]];
function rampColour(x) {
  const c = new THREE.Color();
  if (x <= RAMP[0][0]) return c.setHex(RAMP[0][1]);
  for (let i = 1; i < RAMP.length; ++i) {
    if (x <= RAMP[i][0]) return c.setHex(RAMP[i - 1][1]).lerp(new THREE.Color(RAMP[i][1]), (x - RAMP[i - 1][0]) / (RAMP[i][0] - RAMP[i - 1][0]));
  }
  // Past δ: over-wide. The file's widths are doubles; a ratio within OVER_ROUNDING of 1 is δ.
  return x <= 1 + OVER_ROUNDING ? c.setHex(RAMP[RAMP.length - 1][1]) : c.setHex(0x800000);
}
const OVER_ROUNDING = 1e-9;

// Arclength along curve points (from curvePoints) of the point of the polyline nearest q.
function arclengthNearest(pts, q) {
  let best = Infinity, at = 0;
  for (let i = 0; i + 1 < pts.length; ++i) {
    const a = pts[i].xyz, b = pts[i + 1].xyz;
    const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1] + (q[2] - a[2]) * d[2]) / len2)) : 0;
    const e = Math.hypot(a[0] + t * d[0] - q[0], a[1] + t * d[1] - q[1], a[2] + t * d[2] - q[2]);
    if (e < best) { best = e; at = pts[i].s + t * (pts[i + 1].s - pts[i].s); }
  }
  return at;
}

// ---------------------------------------------------------------- the document
let doc = null, curves = [], strips = [], delta = null, triangleStrip = null, surface = null;
let colourMode = 'label';
const profileAt = (profile, s) => {  // w at arclength s, linearly between samples
  if (!profile.length) return null;
  let lo = 0, hi = profile.length - 1;
  if (s <= profile[0][0]) return profile[0][1];
  if (s >= profile[hi][0]) return profile[hi][1];
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (profile[m][0] <= s) lo = m; else hi = m; }
  const [s0, w0] = profile[lo], [s1, w1] = profile[hi];
  return s1 > s0 ? w0 + (w1 - w0) * (s - s0) / (s1 - s0) : w0;
};

// A piece's colour: its strip's label or usage, or the local width ratio w/δ across the
// strip where the piece's centre lies along the inner curve (nearest point, by arclength).
function pieceColourer() {
  const colours = strips.map((s, k) => (colourMode === 'usage' ? rampColour(1 - s.usage) : labelColour(k)));
  if (colourMode !== 'width') return (k) => colours[k];
  const inner = strips.map((s) => { const c = curves.find((x) => x.id === s.inner); return c ? curvePoints(c) : []; });
  const plain = new THREE.Color(COLOUR.plain);
  return (k, centre) => {  // centre(): the piece's centre, asked for only here
    const profile = strips[k].width_profile || [];
    if (!profile.length || !inner[k].length) return plain;
    return rampColour(profileAt(profile, arclengthNearest(inner[k], centre())) / delta);
  };
}

// The surface as unindexed triangles, each piece of a face its own, coloured by its strip;
// triangleStrip maps a triangle to its strip (−1: none) for the hover. Flat shading from
// the triangles themselves: no normals to store.
function buildSurface() {
  const g = clearLayer('surface');
  const showStrips = layerOn('strips') && strips.length > 0;
  const tPieces = performance.now();
  const { cut, label } = strips.length > 0 ? stripPieces(curves, strips) : { cut: new Map(), label: null };
  view.secondsPieces = (performance.now() - tPieces) / 1000;
  const colourOf = pieceColourer();
  const plain = new THREE.Color(COLOUR.plain);
  let count = M.nf - cut.size;
  const cutTriangles = new Map();
  for (const [f, pieces] of cut) {
    const list = pieces.map((piece) => {
      const c = piece.cycle;
      if (c.length === 3) return { piece, triangles: ONE_TRIANGLE };
      // A face cut by straight runs falls into convex pieces, fanned from a corner; others go to ShapeUtils.
      if (convex(c)) return { piece, triangles: Array.from({ length: c.length - 2 }, (_, i) => [0, i + 1, i + 2]) };
      const t = THREE.ShapeUtils.triangulateShape(c.map((q) => new THREE.Vector2(q[0], q[1])), []);
      // ShapeUtils may hand triangles back clockwise; the face's orientation decides the winding.
      return { piece, triangles: t.map((u) => (cross2(c[u[0]], c[u[1]], c[u[2]]) < 0 ? [u[0], u[2], u[1]] : u)) };
    });
    for (const { triangles } of list) count += triangles.length;
    cutTriangles.set(f, list);
  }
  const pos = new Float32Array(9 * count), col = new Float32Array(9 * count), tri = new Int32Array(count);
  const stripArea = new Float64Array(strips.length);
  const P = M.positions, F = M.faces;
  // Whole faces first, in a loop of their own: no function calls and nothing allocated.
  const whole = new Float32Array(3 * strips.length + 3);  // strip k's colour at 3k + 3; none at 0
  const plainColour = [plain.r, plain.g, plain.b];
  whole.set(plainColour, 0);
  const byLabel = colourMode !== 'width';
  if (showStrips && byLabel) strips.forEach((s, k) => { const c = colourOf(k); whole.set([c.r, c.g, c.b], 3 * k + 3); });
  let t = 0;
  for (let f = 0; f < M.nf; ++f) {
    if (cutTriangles.has(f)) continue;
    const k = label ? label[f] : -1;
    const j = 3 * f, i0 = 3 * F[j], i1 = 3 * F[j + 1], i2 = 3 * F[j + 2];
    let c = 0;
    if (k >= 0) {
      const ux = P[i1] - P[i0], uy = P[i1 + 1] - P[i0 + 1], uz = P[i1 + 2] - P[i0 + 2];
      const vx = P[i2] - P[i0], vy = P[i2 + 1] - P[i0 + 1], vz = P[i2 + 2] - P[i0 + 2];
      stripArea[k] += Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
      if (showStrips && byLabel) c = 3 * k + 3;
    }
    tri[t] = k;
    const o = 9 * t;
    for (let i = 0; i < 3; ++i) {
      pos[o + i] = P[i0 + i]; pos[o + 3 + i] = P[i1 + i]; pos[o + 6 + i] = P[i2 + i];
      col[o + i] = col[o + 3 + i] = col[o + 6 + i] = whole[c + i];
    }
    if (k >= 0 && showStrips && !byLabel) {  // the width colouring: from the face's centre
      const w = colourOf(k, () => [0, 1, 2].map((i) => (P[i0 + i] + P[i1 + i] + P[i2 + i]) / 3));
      for (let i = 0; i < 3; ++i) col[o + 3 * i] = w.r, col[o + 3 * i + 1] = w.g, col[o + 3 * i + 2] = w.b;
    }
    ++t;
  }
  // Then the pieces of the cut faces, in their faces' coordinates.
  t *= 3;
  let i0 = 0, ux = 0, uy = 0, uz = 0, vx = 0, vy = 0, vz = 0;
  const put = (b1, b2, colour) => {
    pos[3 * t] = P[i0] + b1 * ux + b2 * vx; pos[3 * t + 1] = P[i0 + 1] + b1 * uy + b2 * vy; pos[3 * t + 2] = P[i0 + 2] + b1 * uz + b2 * vz;
    col[3 * t] = colour.r; col[3 * t + 1] = colour.g; col[3 * t + 2] = colour.b;
    ++t;
  };
  for (const [f, list] of cutTriangles) {
    i0 = 3 * F[3 * f];
    const i1 = 3 * F[3 * f + 1], i2 = 3 * F[3 * f + 2];
    ux = P[i1] - P[i0]; uy = P[i1 + 1] - P[i0 + 1]; uz = P[i1 + 2] - P[i0 + 2];
    vx = P[i2] - P[i0]; vy = P[i2 + 1] - P[i0 + 1]; vz = P[i2 + 2] - P[i0 + 2];
    const twiceArea = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    for (const { piece, triangles } of list) {
      const k = piece.strip, cycle = piece.cycle;
      let c1 = 0, c2 = 0;
      for (const q of cycle) { c1 += q[0]; c2 += q[1]; }
      c1 /= cycle.length; c2 /= cycle.length;
      const colour = k < 0 || !showStrips ? plain
        : colourOf(k, () => [P[i0] + c1 * ux + c2 * vx, P[i0 + 1] + c1 * uy + c2 * vy, P[i0 + 2] + c1 * uz + c2 * vz]);
      for (const u of triangles) {
        tri[t / 3 | 0] = k;
        for (const i of u) put(cycle[i][0], cycle[i][1], colour);
      }
      if (k >= 0) stripArea[k] += Math.abs(signedArea(cycle)) * twiceArea;
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(col, 3));
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide, flatShading: true,
                                                   polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
  surface = new THREE.Mesh(geometry, material);
  g.add(surface);
  triangleStrip = tri;
  // The strips' areas from the pieces against the file's: a check of this drawing, not of the tiling.
  let worst = 0;
  strips.forEach((s, k) => { if (s.area > 0) worst = Math.max(worst, Math.abs(stripArea[k] - s.area) / s.area); });
  view.stripAreaError = strips.length ? worst : null;
}

// The curve's points in order, joints once, with arclength; made once per curve object.
const curvePointsMade = new WeakMap();
function curvePoints(c) {
  if (curvePointsMade.has(c)) return curvePointsMade.get(c);
  const out = [];
  let s = 0, last = null;
  for (const polyline of c.segments) {
    for (const p of polyline) {
      if (last && p.xyz[0] === last[0] && p.xyz[1] === last[1] && p.xyz[2] === last[2]) continue;
      if (last) s += Math.hypot(p.xyz[0] - last[0], p.xyz[1] - last[1], p.xyz[2] - last[2]);
      out.push({ xyz: p.xyz, s });
      last = p.xyz;
    }
  }
  curvePointsMade.set(c, out);
  return out;
}

// All the polylines of a layer as one LineSegments geometry.
function lineGeometry(polylines, colourOf) {
  let n = 0;
  for (const { points } of polylines) n += Math.max(0, points.length - 1);
  const pos = new Float32Array(6 * n), col = new Float32Array(6 * n);
  let i = 0;
  const put = (p, c) => { pos.set(p.xyz, 3 * i); col[3 * i] = c.r; col[3 * i + 1] = c.g; col[3 * i + 2] = c.b; ++i; };
  for (const { points, tag } of polylines) {
    for (let j = 0; j + 1 < points.length; ++j) {
      put(points[j], colourOf(tag, points[j]));
      put(points[j + 1], colourOf(tag, points[j + 1]));
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  return g;
}
const lines = (geometry) => new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true, toneMapped: false }));
const points = (xyzs, colour, size) => {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(xyzs.flat(), 3));
  const marks = new THREE.Points(g, new THREE.PointsMaterial({ color: colour, size, sizeAttenuation: false, depthTest: false, toneMapped: false }));
  marks.renderOrder = 1;  // over everything, the surface included
  return marks;
};

// The inner curve's local width ratio w/δ at each of its points (the largest of the strips it
// is the inner curve of: S is the inner curve of two).
function widthRatioAlong(c) {
  const mine = strips.filter((s) => s.inner === c.id && s.width_profile && s.width_profile.length);
  return (p) => {
    let w = null;
    for (const s of mine) { const x = profileAt(s.width_profile, p.s); if (x !== null) w = w === null ? x : Math.max(w, x); }
    return w === null ? null : w / delta;
  };
}

function buildCurves() {
  const others = curves.filter((c) => c.side !== 0), source = curves.filter((c) => c.side === 0);
  const tagged = (list) => list.map((c) => ({ tag: { c, ratio: widthRatioAlong(c) }, points: curvePoints(c) }));
  const fixed = (hex) => { const c = new THREE.Color(hex); return () => c; };
  const byWidth = (hex) => { const base = new THREE.Color(hex); return (tag, p) => { const r = colourMode === 'width' ? tag.ratio(p) : null; return r === null ? base : rampColour(r); }; };
  clearLayer('curves').add(lines(lineGeometry(tagged(others), colourMode === 'width' ? byWidth(COLOUR.curve) : fixed(COLOUR.curve))));
  clearLayer('source').add(lines(lineGeometry(tagged(source), fixed(COLOUR.source))));
}

// The widest spots (largest w/δ over every strip's profile), and the strip of least usage.
function buildWorst() {
  const g = clearLayer('worst');
  const spots = [];
  strips.forEach((s, k) => {
    const inner = curves.find((c) => c.id === s.inner);
    if (!inner || !s.width_profile) return;
    const pts = curvePoints(inner);
    for (const [sAt, w] of s.width_profile) spots.push({ k, s: sAt, ratio: w / delta, inner: pts });
  });
  spots.sort((x, y) => y.ratio - x.ratio);
  const top = spots.slice(0, 5).map((spot) => {
    const pts = spot.inner;
    let i = 1;
    while (i < pts.length - 1 && pts[i].s < spot.s) ++i;
    const p = pts[i - 1], q = pts[i], t = q.s > p.s ? (spot.s - p.s) / (q.s - p.s) : 0;
    return { ...spot, xyz: [0, 1, 2].map((j) => p.xyz[j] + t * (q.xyz[j] - p.xyz[j])) };
  });
  if (top.length) g.add(points(top.map((s) => s.xyz), COLOUR.worst, 9));
  const least = strips.reduce((best, s, k) => (best === null || s.usage < strips[best].usage ? k : best), null);
  $('worst').innerHTML = top.length
    ? '<b>widest spots</b> (magenta):<br>' + top.map((s) => `w/&delta; ${s.ratio.toFixed(4)} in strip ${s.k} at s ${s.s.toFixed(3)}`).join('<br>') +
      (least === null ? '' : `<br><b>least usage</b>: strip ${least}, ${strips[least].usage.toFixed(4)}`)
    : '';
  view.worstSpots = top.map(({ k, s, ratio, xyz }) => ({ strip: k, s, ratio, xyz }));
}

function vertexXyz(v) { return Array.from(M.positions.subarray(3 * v, 3 * v + 3)); }
function faceCentre(f) { return [0, 1, 2].map((i) => (M.corner(f, 0)[i] + M.corner(f, 1)[i] + M.corner(f, 2)[i]) / 3); }

function buildExtras() {
  const upper = clearLayer('upper');
  if (doc && Array.isArray(doc.upper_bound) && doc.upper_bound.length) {
    const byComponent = new Map();
    for (const p of doc.upper_bound) { if (!byComponent.has(p.component)) byComponent.set(p.component, []); byComponent.get(p.component).push({ xyz: p.xyz }); }
    const c = new THREE.Color(COLOUR.upper);
    upper.add(lines(lineGeometry([...byComponent.values()].map((pts) => ({ tag: null, points: pts })), () => c)));
  }
  const events = clearLayer('degeneracies');
  const at = [];
  for (const e of (doc && doc.degeneracies) || []) {
    for (const v of e.vertices || []) at.push(vertexXyz(v));
    if (!(e.vertices || []).length) for (const f of e.faces || []) at.push(faceCentre(f));
  }
  if (at.length) events.add(points(at, COLOUR.event, 6));
}

// The mesh's edges, each once, made when the layer is first switched on.
function buildEdges() {
  const edges = layerGroup('edges');
  if (edges.children.length) return;
  const pos = [];
  for (let h = 0; h < 3 * M.nf; ++h) {
    const f = (h / 3) | 0;
    if (M.across[h] >= 0 && M.across[h] < f) continue;
    const a = M.faces[h], b = M.faces[3 * f + (h % 3 + 1) % 3];
    for (const v of [a, b]) pos.push(M.positions[3 * v], M.positions[3 * v + 1], M.positions[3 * v + 2]);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  edges.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: COLOUR.edges, toneMapped: false })));
}

function summary() {
  const parts = [`${data.mesh.file}: ${M.nv} vertices, ${M.nf} faces`];
  if (doc) {
    const p = doc.parameters || {};
    parts.push(`${doc.format}, kernel ${p.kernel}` + (delta ? `, width ${delta}` : ''));
    parts.push(`${curves.length} curves, ${strips.length} strips` +
               (typeof doc.material_usage === 'number' ? `, usage ${doc.material_usage.toFixed(4)}` : ''));
  }
  $('summary').innerHTML = parts.join('<br>');
}

function legend() {
  if (colourMode === 'label') { $('legend').innerHTML = ''; return; }
  const canvas = document.createElement('canvas');
  canvas.width = 200; canvas.height = 10;
  const ctx = canvas.getContext('2d');
  for (let x = 0; x < 200; ++x) { ctx.fillStyle = '#' + rampColour(x / 199 * 1.05).getHexString(); ctx.fillRect(x, 0, 1, 10); }
  $('legend').innerHTML = colourMode === 'usage' ? 'usage 1 &larr; &rarr; 0 (colour of 1 &minus; usage)'
    : 'local width w/&delta; 0 &rarr; 1 (dark red: over &delta;)';
  $('legend').prepend(canvas);
}

function setDocument(d) {
  doc = d;
  curves = (d && (d.curves || (d.source ? [d.source] : []))) || [];
  strips = (d && d.strips) || [];
  delta = d && d.parameters && typeof d.parameters.width === 'number' ? d.parameters.width : null;
  const times = {};
  const timed = (name, f) => { const t = performance.now(); f(); times[name] = (performance.now() - t) / 1000; };
  timed('surface', buildSurface); timed('curves', buildCurves); timed('worst', buildWorst); timed('extras', buildExtras);
  summary(); legend();
  timed('render', applyLayers);
  view.seconds = { page: scriptStart / 1000, data: (dataParsed - scriptStart) / 1000, mesh: (meshIndexed - dataParsed) / 1000, ...times,
                   pieces: view.secondsPieces ?? 0 };  // pieces: the part of `surface` that cuts faces along the curves
}

// ---------------------------------------------------------------- layers, colours, hover
function layerOn(name) { const box = document.querySelector(`[data-layer="${name}"]`); return !box || box.checked; }
function applyLayers() {
  if (layerOn('edges')) buildEdges();
  for (const [name, group] of Object.entries(layers)) group.visible = name === 'surface' || name === 'edit' || layerOn(name);
  render();
}
for (const box of document.querySelectorAll('[data-layer]')) {
  box.addEventListener('change', () => { if (box.dataset.layer === 'strips') buildSurface(); applyLayers(); });
}
for (const radio of document.querySelectorAll('input[name=colour]')) {
  radio.addEventListener('change', () => { colourMode = radio.value; buildSurface(); buildCurves(); legend(); applyLayers(); });
}

const raycaster = new THREE.Raycaster();
function hitAt(clientX, clientY) {
  if (!surface) return null;
  const r = renderer.domElement.getBoundingClientRect();
  const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  return raycaster.intersectObject(surface, false)[0] || null;
}
function stripLabel(k) {
  const s = strips[k];
  const side = s.side > 0 ? '+1' : '-1';
  return `strip ${k} (side ${side}, between curve ${s.inner} and ${s.outer === null ? 'the boundary' : `curve ${s.outer}`})`;
}
function stripText(k) {
  const s = strips[k];
  const w = s.max_width === null || s.max_width === undefined ? 'none (last strip)' : `${s.max_width.toFixed(4)} (w/\u03b4 ${(s.max_width / delta).toFixed(4)})`;
  return `${stripLabel(k)}\nlength ${s.inner_length.toFixed(4)}\nusage ${s.usage.toFixed(4)}\nmax width ${w}`;
}
const tooltip = $('tooltip');
renderer.domElement.addEventListener('pointermove', (e) => {
  if (drag) return;
  const hit = hitAt(e.clientX, e.clientY);
  const k = hit && triangleStrip ? triangleStrip[hit.faceIndex] : -1;
  if (k < 0 || !layerOn('strips')) { tooltip.style.display = 'none'; return; }
  tooltip.textContent = stripText(k);
  tooltip.style.left = `${e.clientX + 14}px`; tooltip.style.top = `${e.clientY + 14}px`;
  tooltip.style.display = 'block';
});
renderer.domElement.addEventListener('pointerleave', () => { tooltip.style.display = 'none'; });

function render() { renderer.render(scene, camera); }
window.addEventListener('resize', () => {
  renderer.setSize(container.clientWidth, container.clientHeight);
  camera.aspect = container.clientWidth / container.clientHeight; camera.updateProjectionMatrix(); render();
});

// ---------------------------------------------------------------- editing (serve)
let drag = null;  // {p: Vector3, v: Vector3|null} while the user drags out a direction
let walkSeq = 0, walkShown = 0, walkInFlight = false, walkWanted = null;
const editing = data.editing;
const status = (text, error = false) => { $('status').textContent = text; $('status').className = error ? 'error' : ''; };
const toArray = (v) => [v.x, v.y, v.z];
let picked = null;  // {point, direction} of the S shown

async function api(method, path, body) {
  const response = await fetch(path, { method, headers: { 'Content-Type': 'application/json' }, body: body === undefined ? undefined : JSON.stringify(body) });
  let answer = null;
  try { answer = await response.json(); } catch (e) { answer = { error: `HTTP ${response.status}` }; }
  return { ok: response.ok, status: response.status, body: answer };
}

// Marks what a walk's error names (docs/serve_api.md): the point "near (x, y, z)" where S
// crosses itself, a vertex passed twice, and directions the message suggests, drawn from p.
function showWalkError(message, p) {
  const g = clearLayer('edit-error');
  const triples = [...message.matchAll(/\(\s*(-?[\d.]+(?:e[-+]?\d+)?),\s*(-?[\d.]+(?:e[-+]?\d+)?),\s*(-?[\d.]+(?:e[-+]?\d+)?)\s*\)/gi)];
  const marks = [];
  for (const m of triples) {
    const xyz = [Number(m[1]), Number(m[2]), Number(m[3])];
    const before = message.slice(Math.max(0, m.index - 40), m.index);
    if (/direction/i.test(before) && p) {
      const dir = new THREE.Vector3(...xyz).normalize();
      g.add(new THREE.ArrowHelper(dir, p, meshSphere.radius * 0.25, COLOUR.arrow));
    } else marks.push(xyz);
  }
  const vertex = message.match(/vertex (\d+)/);
  if (vertex && Number(vertex[1]) < M.nv) marks.push(vertexXyz(Number(vertex[1])));
  if (marks.length) g.add(points(marks, COLOUR.crossing, 12));
  view.crossingMarks = marks;
  render();
}

async function requestWalk(p, v) {
  if (walkInFlight) { walkWanted = [p, v]; return; }
  walkInFlight = true;
  const seq = ++walkSeq;
  const body = { point: toArray(p), direction: toArray(v), kernel: $('kernel').value };
  const answer = await api('POST', '/api/walk', body);
  walkInFlight = false;
  if (seq > walkShown) {
    walkShown = seq;
    view.lastWalk = { request: body, status: answer.status, response: answer.body };
    if (answer.ok) {
      clearLayer('edit-error'); view.crossingMarks = [];
      picked = { point: body.point, direction: body.direction };
      setDocument(answer.body);
      status(`S: ${answer.body.curves[0].segments[0].length} points, length ${answer.body.curves[0].length.toFixed(4)}`);
      $('tile').disabled = false;
    } else {
      status(answer.body.error || `HTTP ${answer.status}`, true);
      showWalkError(answer.body.error || '', p);
    }
    view.walks = walkShown;
  }
  if (walkWanted) { const [wp, wv] = walkWanted; walkWanted = null; requestWalk(wp, wv); }
}

function showDrag() {
  const g = clearLayer('edit');
  if (!drag) return render();
  g.add(points([toArray(drag.p)], COLOUR.arrow, 10));
  if (drag.v && drag.v.length() > 0) g.add(new THREE.ArrowHelper(drag.v.clone().normalize(), drag.p, drag.v.length(), COLOUR.arrow));
  render();
}

let job = null;
async function pollJob() {
  const answer = await api('GET', `/api/jobs/${job}`);
  const j = answer.body;
  view.job = j;
  if (!answer.ok) { status(j.error, true); return endJob(); }
  if (j.state === 'running') {
    $('progress').max = Math.max(1, j.estimate, j.strips);
    $('progress').value = j.strips;
    status(`tiling: strip ${j.strips} of about ${Math.max(j.estimate, j.strips)}`);
    setTimeout(pollJob, 250);
    return;
  }
  if (j.state === 'done') {
    $('progress').value = $('progress').max;
    setDocument(j.tiling);
    lastTiling = j;
    for (const id of DOWNLOADS) $(id).disabled = false;
    status(`tiling: ${j.tiling.strips.length} strips, usage ${j.tiling.material_usage.toFixed(4)}`);
  } else status(j.state === 'cancelled' ? 'tiling cancelled' : `tiling failed: ${j.error}`, j.state !== 'cancelled');
  endJob();
}
function endJob() { job = null; $('cancel').disabled = true; $('tile').disabled = !picked; }
let lastTiling = null;
const DOWNLOADS = ['download-json', 'download-obj', 'download-sheets'];
function download(name, content, type) {  // content: text or a Blob
  const a = document.createElement('a');
  a.href = URL.createObjectURL(content instanceof Blob ? content : new Blob([content], { type }));
  a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
}

if (editing) {
  $('edit').style.display = 'block';
  status('drag on the mesh to set p and v');
  // Captured before OrbitControls sees the press: a press on the mesh sets p, elsewhere it orbits.
  container.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    const hit = hitAt(e.clientX, e.clientY);
    if (!hit) return;
    e.stopPropagation();
    drag = { p: hit.point.clone(), v: null };
    tooltip.style.display = 'none';
    showDrag();
  }, { capture: true });
  window.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const hit = hitAt(e.clientX, e.clientY);
    if (!hit) return;
    drag.v = hit.point.clone().sub(drag.p);
    showDrag();
    if (drag.v.length() > 0) requestWalk(drag.p, drag.v);
  });
  window.addEventListener('pointerup', () => {
    if (!drag) return;
    const { p, v } = drag;
    drag = null;
    showDrag();
    if (v && v.length() > 0) requestWalk(p, v);
  });
  $('tile').addEventListener('click', async () => {
    if (!picked) return;
    const answer = await api('POST', '/api/tile', { ...picked, kernel: $('kernel').value, width: $('width').value });
    if (!answer.ok) { status(answer.body.error, true); return; }
    job = answer.body.job;
    $('tile').disabled = true; $('cancel').disabled = false;
    for (const id of DOWNLOADS) $(id).disabled = true;
    $('progress').value = 0;
    pollJob();
  });
  $('cancel').addEventListener('click', () => { if (job !== null) api('DELETE', `/api/jobs/${job}`); });
  $('download-json').addEventListener('click', () => lastTiling && download('tiling.json', JSON.stringify(lastTiling.tiling, null, 1) + '\n', 'application/json'));
  $('download-obj').addEventListener('click', () => lastTiling && download('tiling.obj', lastTiling.obj, 'text/plain'));
  // The workshop folder of `sheets` for the finished job, made by the server (docs/serve_api.md).
  $('download-sheets').addEventListener('click', async () => {
    if (!lastTiling) return;
    const response = await fetch(`/api/jobs/${lastTiling.job}/sheets`);
    if (!response.ok) {
      let message = `HTTP ${response.status}`;
      try { message = (await response.json()).error; } catch (e) { /* not JSON */ }
      status(`cut sheets: ${message}`, true);
      return;
    }
    download(`sheets-${lastTiling.job}.tar`, await response.blob());
  });
}

// ---------------------------------------------------------------- hooks for scripts (tests, figures)
// Where strip k shows on screen: the centre of its largest visible piece, in client pixels.
function stripScreenPoint(k) {
  const r = renderer.domElement.getBoundingClientRect();
  const pos = surface.geometry.getAttribute('position');
  const order = [...triangleStrip.keys()].filter((t) => triangleStrip[t] === k);
  for (const t of order) {
    const c = new THREE.Vector3();
    for (let i = 0; i < 3; ++i) c.add(new THREE.Vector3().fromBufferAttribute(pos, 3 * t + i));
    c.divideScalar(3);
    const s = c.clone().project(camera);
    if (Math.abs(s.x) > 0.95 || Math.abs(s.y) > 0.95) continue;
    const x = r.left + (s.x + 1) / 2 * r.width, y = r.top + (1 - s.y) / 2 * r.height;
    const hit = hitAt(x, y);
    if (hit && triangleStrip[hit.faceIndex] === k) return { x, y };
  }
  return null;
}
const view = window.ssView = { ready: false, stripScreenPoint, stripLabel, render,
                               walk: (p, v) => requestWalk(new THREE.Vector3(...p), new THREE.Vector3(...v)),
                               walkIdle: () => !walkInFlight && !walkWanted,
                               setColourMode: (m) => { document.querySelector(`input[name=colour][value=${m}]`).click(); } };

const t0 = performance.now();
setDocument(data.document);
view.seconds_to_draw = (performance.now() - t0) / 1000;
view.ready = true;
