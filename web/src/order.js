// The order forms: a generation job (progress polled until done, then the grid reloads) and an assembly.
import { getJson, postJson } from "./api.js";
import { filledFields, refresh } from "./browse.js";
import { modelParams } from "./models.js";

const $ = (id) => document.getElementById(id);
const POLL_MS = 500;
const int = (v) => (v === undefined ? undefined : Number.parseInt(v, 10));
const num = (v) => (v === undefined ? undefined : Number(v));

function showError(id, error) {
  const el = $(id);
  el.hidden = !error;
  el.textContent = error ? error.message : "";
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function followJob(job) {
  const box = $("job"), bar = $("job-progress"), status = $("job-status");
  box.hidden = false;
  box.dataset.jobId = job.id;
  for (;;) {
    bar.value = job.progress;
    status.textContent = `job ${job.id.slice(0, 8)}: ${job.status}, ${job.n_done} of ${job.n_requested} grains`
      + (job.error ? ` (${job.error})` : "");
    box.dataset.status = job.status;
    if (job.status === "done" || job.status === "failed") break;
    await sleep(POLL_MS);
    try {
      job = await getJson(`/jobs/${encodeURIComponent(job.id)}`);
    } catch (error) {
      status.textContent = `job ${job.id.slice(0, 8)}: status unavailable (${error.message}), retrying`;
    }
  }
  if (job.status === "done") await refresh();
}

function generationBody(form) {
  const f = filledFields(form);
  const body = { n: int(f.n), ...modelParams() };
  if (f.seed !== undefined) body.seed = int(f.seed);
  if (f.steps !== undefined) body.steps = int(f.steps);
  if (f.sampler !== undefined) body.sampler = f.sampler;
  return body;
}

// The POST /assemblies body of the assembly form (a range with one side empty is open on that side).
function assemblyBody(form) {
  const f = filledFields(form);
  const body = { container: {}, source: f.source, ...modelParams(), seed: int(f.seed ?? "0"), format: f.format };
  if (f.d_min !== undefined || f.d_max !== undefined) body.size = { d_min: num(f.d_min), d_max: num(f.d_max) };
  for (const axis of ["C", "F", "E"]) {
    const lo = f[`${axis.toLowerCase()}_min`], hi = f[`${axis.toLowerCase()}_max`];
    if (lo !== undefined || hi !== undefined) {
      body.shape = body.shape || {};
      body.shape[axis] = [num(lo ?? "0"), num(hi ?? "1")];
    }
  }
  if (f.diameter_mm !== undefined) body.container.diameter_mm = num(f.diameter_mm);
  if (f.height_mm !== undefined) body.container.height_mm = num(f.height_mm);
  // DEM decks: only the ticked codes, and the clump accuracy only with them
  const exports = [...form.querySelectorAll("input[name=exports]:checked")].map((box) => box.value);
  if (exports.length) {
    body.exports = exports;
    if (f.clump_accuracy !== undefined) body.clump_accuracy = num(f.clump_accuracy);
  }
  return body;
}

export function initOrders() {
  const gen = $("generate-form");
  gen.addEventListener("submit", async (event) => {
    event.preventDefault();
    showError("generate-error", null);
    const button = $("generate-submit");
    button.disabled = true;
    try {
      const job = await postJson("/grains:generate", generationBody(gen));
      await followJob(job);
    } catch (error) {
      showError("generate-error", error);
    } finally {
      button.disabled = false;
    }
  });

  const asm = $("assembly-form");
  $("assembly-fill").addEventListener("click", () => {
    const filter = filledFields($("filter-form"));  // what the filter panel shows
    for (const name of ["d_min", "d_max", "c_min", "c_max", "f_min", "f_max", "e_min", "e_max"]) {
      asm.elements[name].value = filter[name] ?? "";
    }
  });
  asm.addEventListener("submit", async (event) => {
    event.preventDefault();
    showError("assembly-error", null);
    try {
      const assembly = await postJson("/assemblies", assemblyBody(asm));
      location.hash = `#/assembly/${encodeURIComponent(assembly.id)}`;
    } catch (error) {
      showError("assembly-error", error);
    }
  });
}
