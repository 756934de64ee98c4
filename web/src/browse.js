// The browse view: the filter panel, the charts of the filtered set and the paged grid of grains.
import paper from "../../shared/sandgen/reference/f50_paper_tables.json";
import { getJson, setImage } from "./api.js";
import { createTernary, drawGradation, gradationPoints } from "./charts.js";
import { modelParams } from "./models.js";

export const PAGE_SIZE = 48;
// Pixels of a grain picture (GET /grains/{id}/picture.png, sandgen.geometry.picture.PICTURE_SIZE).
const PICTURE_SIZE = 112;
// Points on the ternary chart: all grains of a small set, else SAMPLE_BANDS bands of SAMPLE_PER_BAND
// grains each, starting at the set's size deciles (so that nothing downloads the whole catalog).
const SAMPLE_BANDS = 10;
const SAMPLE_PER_BAND = 40;
const CFE_FIELDS = ["c_min", "c_max", "f_min", "f_max", "e_min", "e_max"];

const $ = (id) => document.getElementById(id);
const fmt = (v, digits = 3) => (v === null || v === undefined ? "-" : Number(v).toFixed(digits));

const state = { filter: {}, cursors: [null], page: 0, count: null, countText: "", shown: 0, gridGen: 0, chartGen: 0 };
let ternary = null;
let firstGrid = false;
let firstPictures = false;
let gridShown;
// Settles once the first grid is in (or failed): what waits for it does not compete with it.
export const firstGridDone = new Promise((resolve) => { gridShown = resolve; });

// The filled fields of a form as query parameters (the empty ones are not sent).
export function filledFields(form) {
  const out = {};
  for (const input of form.querySelectorAll("input[name], select[name]")) {
    if (input.value.trim() !== "") out[input.name] = input.value.trim();
  }
  return out;
}

function card(g) {
  const a = document.createElement("a");
  a.className = "card";
  a.href = `#/grain/${encodeURIComponent(g.id)}`;
  Object.assign(a.dataset, { id: g.id, d: g.D_mm, c: g.C, f: g.F, e: g.E });
  const picture = document.createElement("img");
  picture.className = "picture";
  picture.width = picture.height = PICTURE_SIZE;
  picture.alt = `grain ${g.id.slice(0, 8)}`;
  picture.decoding = "async";
  const bar = document.createElement("span");
  bar.className = "cfe-bar";
  for (const axis of ["C", "F", "E"]) {
    const part = document.createElement("i");
    part.className = `part-${axis.toLowerCase()}`;
    part.style.width = `${(100 * g[axis]).toFixed(1)}%`;
    bar.append(part);
  }
  const dl = document.createElement("dl");
  const rows = [["D", `${fmt(g.D_mm, 4)} mm`], ["C", fmt(g.C)], ["F", fmt(g.F)], ["E", fmt(g.E)]];
  if (g.convexity !== undefined && g.convexity !== null) {
    a.dataset.convexity = g.convexity;
    rows.push(["convexity", fmt(g.convexity)]);
  }
  for (const [name, value] of rows) {
    const dt = document.createElement("dt");
    dt.textContent = name;
    const dd = document.createElement("dd");
    dd.textContent = value;
    dd.dataset.field = name;
    dl.append(dt, dd);
  }
  a.append(picture, bar, dl);
  return a;
}

// Load the pictures of a grid's cards (after the cards are in: the grid does not wait for them); the
// grid's data-pictures counts those loaded (or failed), and the first grid's are marked when all are.
function loadPictures(grid, generation) {
  const pictures = [...grid.querySelectorAll("img.picture")];
  let settled = 0;
  grid.dataset.pictures = "0";
  const done = (event) => {
    event.target.dataset.state = event.type === "load" ? "loaded" : "failed";
    if (event.type === "error") event.target.title = "no picture of this grain";
    if (generation !== state.gridGen) return;
    settled += 1;
    grid.dataset.pictures = String(settled);
    if (settled === pictures.length && !firstPictures) {
      firstPictures = true;
      performance.mark("grid-pictures");
    }
  };
  for (const img of pictures) {
    img.addEventListener("load", done, { once: true });
    img.addEventListener("error", done, { once: true });
    setImage(img, `/grains/${encodeURIComponent(img.parentElement.dataset.id)}/picture.png`);
  }
}

function showError(element, error) {
  element.hidden = !error;
  element.textContent = error ? error.message : "";
}

function updateCountLine(shown) {
  const from = state.page * PAGE_SIZE + 1;
  const total = state.count === null ? "" : ` of ${state.countText}`;
  $("grid-count").textContent = shown ? `grains ${from}-${from + shown - 1}${total}` : "no grains";
}

async function loadGrid() {
  const generation = ++state.gridGen;
  const grid = $("grid");
  grid.setAttribute("aria-busy", "true");
  try {
    const page = await getJson("/grains", { ...state.filter, limit: PAGE_SIZE, cursor: state.cursors[state.page] });
    if (generation !== state.gridGen) return;
    grid.replaceChildren(...page.items.map(card));
    loadPictures(grid, generation);
    state.shown = page.items.length;
    if (page.next_cursor) state.cursors[state.page + 1] = page.next_cursor;
    else state.cursors.length = state.page + 1;
    $("page-next").disabled = !page.next_cursor;
    $("page-prev").disabled = state.page === 0;
    $("page-number").textContent = `page ${state.page + 1}`;
    updateCountLine(page.items.length);
    const wantsConvexity = "convexity_min" in state.filter || "convexity_max" in state.filter;
    const note = $("filter-note");
    note.hidden = !(wantsConvexity && page.items.length && !("convexity" in page.items[0]));
    note.textContent = note.hidden ? "" : "This catalog does not report convexity: the convexity bounds do not apply.";
    showError($("grid-error"), null);
    if (!firstGrid) {
      firstGrid = true;
      performance.mark("first-grid");
    }
  } catch (error) {
    if (generation === state.gridGen) {
      grid.replaceChildren();
      showError($("grid-error"), error);
    }
  } finally {
    if (generation === state.gridGen) {  // tests wait for this count to move
      grid.dataset.loaded = String(Number(grid.dataset.loaded || 0) + 1);
      grid.setAttribute("aria-busy", "false");
    }
    gridShown();
  }
}

// Decile starts of D from a size table (piecewise linear between the table's quantiles).
function decileStarts(size) {
  const knots = [[0, size.min], [0.1, size.D10], [0.3, size.D30], [0.5, size.median], [0.6, size.D60], [1, size.max]];
  const at = (p) => {
    for (let i = 1; i < knots.length; i++) {
      const [p0, d0] = knots[i - 1], [p1, d1] = knots[i];
      if (p <= p1) return d0 + ((p - p0) / (p1 - p0)) * (d1 - d0);
    }
    return size.max;
  };
  return Array.from({ length: SAMPLE_BANDS }, (_, i) => at(i / SAMPLE_BANDS));
}

async function samplePoints(stats) {
  if (!stats.count) return [];
  if (stats.count <= SAMPLE_BANDS * SAMPLE_PER_BAND) {
    return (await getJson("/grains", { ...state.filter, limit: stats.count })).items;
  }
  const floor = Number(state.filter.d_min || 0);
  const pages = await Promise.all(decileStarts(stats.size).map((d) =>
    getJson("/grains", { ...state.filter, d_min: Math.max(d, floor), limit: SAMPLE_PER_BAND })));
  const seen = new Map();
  for (const page of pages) for (const g of page.items) seen.set(g.id, g);
  return [...seen.values()];
}

async function loadCharts() {
  const generation = ++state.chartGen;
  try {
    const stats = await getJson("/stats", state.filter);
    if (generation !== state.chartGen) return;
    state.count = stats.count;
    // above 10,000 matching grains /stats estimates from a sample: the count is then about so many
    state.countText = (stats.method === "sampled" ? "about " : "") + stats.count.toLocaleString("en");
    updateCountLine(state.shown || 0);
    const reference = paper.database;
    drawGradation($("gradation"), [
      { label: `filtered set (${state.countText})`, className: "filtered", points: gradationPoints(stats.size) },
      { label: `paper's database (${reference.grains.toLocaleString("en")})`, className: "reference", points: gradationPoints(reference.size) },
    ]);
    const s = stats.size, sh = stats.shape;
    $("stats").textContent = stats.count
      ? `${state.countText} grains · D10 ${fmt(s.D10, 4)} · D30 ${fmt(s.D30, 4)} · D60 ${fmt(s.D60, 4)} mm · `
        + `Cu ${fmt(s.Cu, 2)} · Cc ${fmt(s.Cc, 2)} · mean C/F/E ${fmt(sh.C_mean)} / ${fmt(sh.F_mean)} / ${fmt(sh.E_mean)}`
      : "No grain matches the filter.";
    const points = await samplePoints(stats);
    if (generation !== state.chartGen) return;
    const ref = reference.shape;
    $("ternary").dataset.points = String(points.length);
    ternary.showPoints(points, [
      { C: ref.C_mean, F: ref.F_mean, E: ref.E_mean, className: "ref-mean", label: "paper mean" },
      ...(sh ? [{ C: sh.C_mean, F: sh.F_mean, E: sh.E_mean, className: "set-mean", label: "set mean" }] : []),
    ]);
    $("ternary-caption").textContent =
      `Shape C/F/E of ${points.length.toLocaleString("en")} grains`
      + (points.length < stats.count ? " sampled across the size range" : "") + ": drag to select a region";
  } catch (error) {
    if (generation === state.chartGen) $("stats").textContent = `Statistics unavailable: ${error.message}`;
  }
}

// Read the filter panel and reload everything from the first page.
export function applyFilter() {
  state.filter = { ...filledFields($("filter-form")), ...modelParams() };
  state.cursors = [null];
  state.page = 0;
  const loaded = loadAll();  // the grid's request goes out first; the region is drawn while it is away
  if (ternary) ternary.showRegion(Object.fromEntries(CFE_FIELDS.map((k) => [k, state.filter[k]])));
  return loaded;
}

// The grid first (it is what people wait for), then the statistics and the sample of the charts.
async function loadAll() {
  await loadGrid();
  await loadCharts();
}

// Reload the current filter (after new grains arrived).
export function refresh() {
  state.cursors = state.cursors.slice(0, state.page + 1);
  return loadAll();
}

export function initBrowse() {
  const form = $("filter-form");
  const loaded = applyFilter();  // the first grid's request before the charts are built
  ternary = createTernary($("ternary"), (region) => {
    for (const name of CFE_FIELDS) form.elements[name].value = region[name];
    applyFilter();
  });
  ternary.showRegion(Object.fromEntries(CFE_FIELDS.map((k) => [k, state.filter[k]])));
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    applyFilter();
  });
  $("filter-clear").addEventListener("click", () => {
    form.reset();
    applyFilter();
  });
  $("page-next").addEventListener("click", () => {
    state.page += 1;
    loadGrid();
  });
  $("page-prev").addEventListener("click", () => {
    state.page = Math.max(0, state.page - 1);
    loadGrid();
  });
  return loaded;
}
