// C/F/E geometry of the ternary chart: C at the bottom left, F at the bottom right, E at the top.

export const H = Math.sqrt(3) / 2;

export const toXY = ({ C, F, E }) => [F + E / 2, E * H];

// The C/F/E point under chart coordinates (x, y), clamped into the triangle.
export function fromXY(x, y) {
  let E = y / H;
  let F = x - E / 2;
  let C = 1 - F - E;
  [C, F, E] = [C, F, E].map((v) => Math.max(0, v));
  const sum = C + F + E || 1;
  return { C: C / sum, F: F / sum, E: E / sum };
}

const round3 = (v) => Math.round(v * 1000) / 1000;

// The region spanned by two C/F/E points: each of C, F, E between the two points' values.
export function regionBetween(a, b) {
  const r = {};
  for (const axis of ["C", "F", "E"]) {
    const lo = Math.min(a[axis], b[axis]);
    const hi = Math.max(a[axis], b[axis]);
    r[`${axis.toLowerCase()}_min`] = round3(lo);
    r[`${axis.toLowerCase()}_max`] = round3(hi);
  }
  return r;
}

// The polygon (C/F/E corners) of the triangle where every set bound of the region holds
// (Sutherland-Hodgman clipping by each bound's half-plane); [] when the region is empty.
export function regionPolygon(region) {
  let poly = [{ C: 1, F: 0, E: 0 }, { C: 0, F: 1, E: 0 }, { C: 0, F: 0, E: 1 }];
  for (const axis of ["C", "F", "E"]) {
    for (const side of ["min", "max"]) {
      const bound = region[`${axis.toLowerCase()}_${side}`];
      if (bound === undefined || bound === null || bound === "") continue;
      const b = Number(bound);
      const inside = (p) => (side === "min" ? p[axis] >= b - 1e-12 : p[axis] <= b + 1e-12);
      const out = [];
      for (let i = 0; i < poly.length; i++) {
        const p = poly[i];
        const q = poly[(i + 1) % poly.length];
        if (inside(p)) out.push(p);
        if (inside(p) !== inside(q)) {
          const t = (b - p[axis]) / (q[axis] - p[axis]);
          out.push({ C: p.C + t * (q.C - p.C), F: p.F + t * (q.F - p.F), E: p.E + t * (q.E - p.E) });
        }
      }
      poly = out;
      if (!poly.length) return [];
    }
  }
  return poly;
}
