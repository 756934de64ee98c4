// The gradation curve and the ternary C/F/E chart of the filtered set over the paper's reference
// database, drawn as SVG with d3 (attributes and classes only: the page's CSP allows no inline style).
import { axisBottom, axisLeft } from "d3-axis";
import { scaleLinear, scaleLog } from "d3-scale";
import { pointer, select } from "d3-selection";
import { curveMonotoneX, line } from "d3-shape";
import { fromXY, H, regionBetween, regionPolygon, toXY } from "./ternary.js";

// A size table's gradation as (D, percent finer) points: the quantiles the paper's table gives.
export function gradationPoints(size) {
  if (!size) return [];
  return [[size.min, 0], [size.D10, 10], [size.D30, 30], [size.median, 50], [size.D60, 60], [size.max, 100]];
}

export function drawGradation(svgElement, series) {
  const svg = select(svgElement);
  svg.selectAll("*").remove();
  const width = 420, height = 300, m = { top: 14, right: 14, bottom: 40, left: 46 };
  const all = series.flatMap((s) => s.points);
  if (!all.length) return;
  const ds = all.map((p) => p[0]).filter((d) => d > 0);
  const x = scaleLog().domain([Math.min(...ds) * 0.9, Math.max(...ds) * 1.1]).range([m.left, width - m.right]);
  const y = scaleLinear().domain([0, 100]).range([height - m.bottom, m.top]);
  svg.append("g").attr("class", "axis").attr("transform", `translate(0,${height - m.bottom})`)
    .call(axisBottom(x).ticks(5, "~g"));
  svg.append("g").attr("class", "axis").attr("transform", `translate(${m.left},0)`).call(axisLeft(y).ticks(5));
  svg.append("text").attr("class", "axis-label").attr("x", (m.left + width - m.right) / 2).attr("y", height - 6)
    .attr("text-anchor", "middle").text("grain size D (mm)");
  svg.append("text").attr("class", "axis-label").attr("transform", `translate(12,${(height - m.bottom) / 2}) rotate(-90)`)
    .attr("text-anchor", "middle").text("percent finer (%)");
  const path = line().x((p) => x(p[0])).y((p) => y(p[1])).curve(curveMonotoneX);
  series.forEach((s, i) => {
    const points = s.points.filter((p) => p[0] > 0);
    const g = svg.append("g").attr("class", `series ${s.className}`);
    g.append("path").attr("d", path(points));
    g.selectAll("circle").data(points).join("circle").attr("cx", (p) => x(p[0])).attr("cy", (p) => y(p[1])).attr("r", 3);
    const ly = m.top + 8 + 16 * i;
    g.append("line").attr("x1", m.left + 10).attr("x2", m.left + 30).attr("y1", ly).attr("y2", ly);
    g.append("text").attr("class", "legend").attr("x", m.left + 36).attr("y", ly + 4).text(s.label);
  });
}

// The ternary chart. onRegion(region) is called with {c_min, ..., e_max} when a region is dragged.
export function createTernary(svgElement, onRegion) {
  const svg = select(svgElement);
  const width = 360, height = 300, pad = 30;
  const side = Math.min(width - 2 * pad, (height - 2 * pad) / H);
  const x = scaleLinear().domain([0, 1]).range([(width - side) / 2, (width + side) / 2]);
  const y = scaleLinear().domain([0, H]).range([height - pad, height - pad - side * H]);
  const px = (p) => { const [u, v] = toXY(p); return [x(u), y(v)]; };
  const corners = [{ C: 1, F: 0, E: 0 }, { C: 0, F: 1, E: 0 }, { C: 0, F: 0, E: 1 }];
  const polygonPoints = (poly) => poly.map((p) => px(p).join(",")).join(" ");

  svg.selectAll("*").remove();
  const frame = svg.append("g").attr("class", "ternary-frame");
  for (let t = 0.2; t < 0.99; t += 0.2) {  // grid lines of constant C, F, E
    for (const [a, b] of [[{ C: t, F: 1 - t, E: 0 }, { C: t, F: 0, E: 1 - t }],
      [{ F: t, C: 1 - t, E: 0 }, { F: t, C: 0, E: 1 - t }], [{ E: t, C: 1 - t, F: 0 }, { E: t, C: 0, F: 1 - t }]]) {
      const [x1, y1] = px(a), [x2, y2] = px(b);
      frame.append("line").attr("class", "gridline").attr("x1", x1).attr("y1", y1).attr("x2", x2).attr("y2", y2);
    }
  }
  frame.append("polygon").attr("class", "triangle").attr("points", polygonPoints(corners));
  const [cx, cy] = px(corners[0]), [fx, fy] = px(corners[1]), [ex, ey] = px(corners[2]);
  frame.append("text").attr("class", "corner").attr("x", cx - 4).attr("y", cy + 18).attr("text-anchor", "start").text("C compact");
  frame.append("text").attr("class", "corner").attr("x", fx + 4).attr("y", fy + 18).attr("text-anchor", "end").text("F flat");
  frame.append("text").attr("class", "corner").attr("x", ex).attr("y", ey - 8).attr("text-anchor", "middle").text("E elongated");
  const regionLayer = svg.append("polygon").attr("class", "region");
  const pointLayer = svg.append("g").attr("class", "points");
  const referenceLayer = svg.append("g").attr("class", "reference");

  const showRegion = (region) => {
    const poly = regionPolygon(region || {});
    const full = poly.length === 3 && Object.values(region || {}).every((v) => v === "" || v === undefined);
    regionLayer.attr("points", full ? "" : polygonPoints(poly));
  };

  let start = null;
  const cfeAt = (event) => {
    const [mx, my] = pointer(event, svgElement);
    return fromXY(x.invert(mx), y.invert(my));
  };
  svg.on("pointerdown", (event) => {
    start = cfeAt(event);
    svgElement.setPointerCapture(event.pointerId);
    event.preventDefault();
  });
  svg.on("pointermove", (event) => {
    if (start) showRegion(regionBetween(start, cfeAt(event)));
  });
  svg.on("pointerup", (event) => {
    if (!start) return;
    const region = regionBetween(start, cfeAt(event));
    start = null;
    const spread = Math.max(region.c_max - region.c_min, region.f_max - region.f_min, region.e_max - region.e_min);
    if (spread > 0.005) onRegion(region);  // a click is not a region
  });

  return {
    showRegion,
    showPoints(points, references) {
      pointLayer.selectAll("circle").data(points).join("circle").attr("r", 2.2)
        .attr("cx", (p) => px(p)[0]).attr("cy", (p) => px(p)[1]);
      referenceLayer.selectAll("*").remove();
      references.forEach((r, i) => {
        const [rx, ry] = px(r);
        const g = referenceLayer.append("g").attr("class", r.className);
        g.append("path").attr("d", `M${rx - 6},${ry}L${rx + 6},${ry}M${rx},${ry - 6}L${rx},${ry + 6}`);
        g.append("path").attr("d", `M${width - 120},${16 + 16 * i}l10,0m-5,-5l0,10`);
        g.append("text").attr("class", "legend").attr("x", width - 104).attr("y", 20 + 16 * i).text(r.label);
      });
    },
  };
}
