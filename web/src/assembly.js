// An assembly: status and progress (polled), then its metrics, cross-sections, 3D view and bundle.
import { getBytes, getJson, saveBlob } from "./api.js";
import { metricsTable } from "./grain.js";

const $ = (id) => document.getElementById(id);
const POLL_MS = 1000;
// Most grains drawn in the 3D view; a larger assembly shows an even subsample.
const MAX_VIEW_GRAINS = 300;
let currentId = null;
let viewer = null;
let bundle = null;
let imageUrls = [];

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const n = (v, digits = 3) => (typeof v === "number" ? v.toFixed(digits) : undefined);

function showError(error) {
  $("assembly-page-error").hidden = !error;
  $("assembly-page-error").textContent = error ? error.message : "";
}

export function closeAssembly() {
  currentId = null;
  bundle = null;
  if (viewer) viewer.dispose();
  viewer = null;
  imageUrls.forEach((u) => URL.revokeObjectURL(u));
  imageUrls = [];
  $("sections").replaceChildren();
  $("assembly-metrics").replaceChildren();
  $("bundle-download").disabled = true;
}

function showMetrics(m) {
  const byTol = m.CN_by_tolerance_median_d || {};
  metricsTable($("assembly-metrics"), [
    ["grains", m.grains === undefined ? undefined : String(m.grains), "grains"],
    ["porosity", n(m.porosity), "porosity"],
    ["porosity (central)", n(m.porosity_central), "porosity_central"],
    ["coordination number CN", n(m.CN, 2), "CN"],
    ["transitivity", n(m.transitivity), "transitivity"],
    ["graph density", n(m.density, 4), "density"],
    ["local efficiency", n(m.local_efficiency), "local_efficiency"],
    ["contact tolerance (mm)", n(m.contact_tolerance_mm, 4)],
    ...Object.entries(byTol).map(([t, cn]) => [`CN at ${(100 * Number(t)).toFixed(0)} % of D`, n(cn, 2)]),
    ["max interpenetration (mm)", n(m.max_interpenetration_mm, 4)],
  ]);
}

async function showBundle(a) {
  const [{ unzipSync }, { Viewer, parseMesh }, bytes] = await Promise.all([
    import("fflate"), import("./viewer.js"), getBytes(`/assemblies/${encodeURIComponent(a.id)}/bundle`)]);
  if (currentId !== a.id) return;
  bundle = new Blob([bytes], { type: "application/zip" });
  $("bundle-download").disabled = false;
  const files = unzipSync(new Uint8Array(bytes), {
    filter: (f) => /^sections\/.*\.png$/.test(f.name) || /^grains\/.*\.(stl|ply)$/.test(f.name),
  });
  const names = Object.keys(files).sort();
  for (const name of names.filter((x) => x.startsWith("sections/"))) {
    const url = URL.createObjectURL(new Blob([files[name]], { type: "image/png" }));
    imageUrls.push(url);
    const figure = document.createElement("figure");
    const img = document.createElement("img");
    img.src = url;
    img.alt = `cross-section ${name}`;
    const caption = document.createElement("figcaption");
    caption.textContent = name.replace("sections/", "");
    figure.append(img, caption);
    $("sections").append(figure);
  }
  const grains = names.filter((x) => x.startsWith("grains/"));
  const step = Math.max(1, Math.ceil(grains.length / MAX_VIEW_GRAINS));
  const shown = grains.filter((_, i) => i % step === 0);
  viewer = new Viewer($("assembly-viewer"));
  viewer.show(shown.map((name) => {
    const data = files[name];
    return parseMesh(data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength), name.endsWith(".ply") ? "ply" : "stl");
  }));
  $("assembly-viewer-note").textContent = shown.length < grains.length
    ? `3D view: ${shown.length} of ${grains.length} grains (every ${step}th).` : `3D view: all ${grains.length} grains.`;
  $("assembly-viewer").dataset.state = "ready";
}

export async function showAssembly(id) {
  closeAssembly();
  currentId = id;
  showError(null);
  $("assembly-title").textContent = `Assembly ${id.slice(0, 8)}`;
  $("assembly-viewer").dataset.state = "loading";
  let a = null;
  while (currentId === id) {
    try {
      a = await getJson(`/assemblies/${encodeURIComponent(id)}`);
    } catch (error) {
      showError(error);
      if (error.status === 404) return;
      await sleep(POLL_MS);
      continue;
    }
    if (currentId !== id) return;
    $("assembly-progress").value = a.progress;
    $("assembly-status").textContent = `${a.status}, ${(100 * a.progress).toFixed(0)} %` + (a.error ? `: ${a.error}` : "");
    $("assembly-status").dataset.status = a.status;
    if (a.status === "done" || a.status === "failed") break;
    await sleep(POLL_MS);
  }
  if (a && a.status === "done" && currentId === id) {
    showMetrics(a.metrics || {});
    try {
      await showBundle(a);
    } catch (error) {
      showError(error);
    }
  }
}

export function initAssembly() {
  $("bundle-download").addEventListener("click", () => {
    if (bundle && currentId) saveBlob(bundle, `assembly-${currentId}.zip`);
  });
}
