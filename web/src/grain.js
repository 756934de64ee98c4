// One grain: its 3D view (three.js, loaded on demand), its metrics and its mesh downloads.
import { download, getBytes, getJson } from "./api.js";

const $ = (id) => document.getElementById(id);
let viewer = null;
let currentId = null;

export function metricsTable(table, rows) {
  table.replaceChildren(...rows.filter(([, v]) => v !== undefined && v !== null).map(([name, value, key]) => {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    th.textContent = name;
    const td = document.createElement("td");
    td.textContent = value;
    if (key) td.dataset.key = key;
    tr.append(th, td);
    return tr;
  }));
}

function showError(error) {
  $("grain-error").hidden = !error;
  $("grain-error").textContent = error ? error.message : "";
}

export function closeGrain() {
  currentId = null;
  if (viewer) viewer.dispose();
  viewer = null;
}

export async function showGrain(id) {
  closeGrain();
  currentId = id;
  const box = $("grain-viewer");
  box.dataset.state = "loading";
  showError(null);
  $("grain-title").textContent = `Grain ${id.slice(0, 8)}`;
  $("grain-metrics").replaceChildren();
  try {
    const path = `/grains/${encodeURIComponent(id)}`;
    const [g, bytes, { Viewer, parseMesh }] = await Promise.all([
      getJson(path), getBytes(`${path}/mesh?format=stl`), import("./viewer.js")]);
    if (currentId !== id) return;
    const f3 = (v) => (v === undefined || v === null ? undefined : Number(v).toFixed(3));
    metricsTable($("grain-metrics"), [
      ["D (mm)", Number(g.D_mm).toFixed(4), "D_mm"], ["C", f3(g.C), "C"], ["F", f3(g.F), "F"], ["E", f3(g.E), "E"],
      ["convexity", f3(g.convexity), "convexity"],
      ["volume (mm³)", Number(g.volume).toPrecision(4), "volume"], ["area (mm²)", Number(g.area).toPrecision(4), "area"],
      ["watertight", g.watertight ? "yes" : "no"], ["vertices", String(g.n_vertices)],
      ["model", g.model_version], ["seed", String(g.seed)], ["created", new Date(g.created_at).toISOString()],
    ]);
    box.dataset.d = g.D_mm;
    viewer = new Viewer(box);
    viewer.show([parseMesh(bytes, "stl")]);
    requestAnimationFrame(() => requestAnimationFrame(() => { box.dataset.state = "ready"; }));
  } catch (error) {
    if (currentId === id) {
      box.dataset.state = "error";
      showError(error);
    }
  }
}

export function initGrain() {
  for (const button of document.querySelectorAll("#view-grain .download")) {
    button.addEventListener("click", async () => {
      if (!currentId) return;
      const format = button.dataset.format;
      try {
        await download(`/grains/${encodeURIComponent(currentId)}/mesh?format=${format}`, `${currentId}.${format}`);
      } catch (error) {
        showError(error);
      }
    });
  }
}
