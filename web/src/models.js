// The models the service serves: the selector in the header (which model the grid, the statistics and
// the orders are about) and the model page with its report card (GET /models, GET /models/{name}).
import { getJson, setImage } from "./api.js";
import { metricsTable } from "./grain.js";

const $ = (id) => document.getElementById(id);
let current = null;  // the model page's model
let listing = null;  // GET /models, once loaded
let onChange = () => {};

// The selected model's name, or "" for all models.
export function selectedModel() {
  return $("model-select").value;
}

// Query parameters / body fields of the selected model (none for all models).
export function modelParams() {
  const name = selectedModel();
  return name ? { model: name } : {};
}

function fillSelector(list) {
  const select = $("model-select");
  const keep = select.value;
  const options = [new Option("all models", "")];
  for (const m of list.models) {
    const label = `${m.name}${m.sand && m.sand !== m.name ? ` (${m.sand})` : ""}${m.default ? ", default" : ""}`;
    options.push(new Option(label, m.name));
  }
  select.replaceChildren(...options);
  select.value = list.models.some((m) => m.name === keep) ? keep : "";
  select.dataset.models = String(list.models.length);
  updateLink();
}

function updateLink() {
  const link = $("model-link");
  const name = selectedModel() || (listing && listing.default) || "";
  link.hidden = !name;
  link.href = name ? `#/model/${encodeURIComponent(name)}` : "#/";
  link.textContent = "report card";
  link.title = name ? `the report card of ${name}` : "";
}

export async function loadModels() {
  try {
    listing = await getJson("/models");
    fillSelector(listing);
  } catch (error) {
    $("model-select").title = `models unavailable: ${error.message}`;
  }
}

// Select a model (or "" for all) and tell the browse view.
export function selectModel(name) {
  const select = $("model-select");
  if (![...select.options].some((o) => o.value === name)) select.append(new Option(name, name));
  select.value = name;
  updateLink();
  onChange();
}

const pf = (ok) => (ok ? "pass" : "fail");
const f3 = (v) => Number(v).toFixed(3);
const signed = (v) => `${v >= 0 ? "+" : ""}${(100 * v).toFixed(1)}`;  // a fraction in percent, with its sign
const pct = (v) => `${signed(v)} %`;

function cell(tag, text, className) {
  const el = document.createElement(tag);
  el.textContent = text;
  if (className) el.className = className;
  return el;
}

function table(id, head, rows) {
  const t = $(id);
  const thead = document.createElement("thead");
  const tr = document.createElement("tr");
  tr.append(...head.map((h) => cell("th", h)));
  thead.append(tr);
  const tbody = document.createElement("tbody");
  for (const row of rows) {
    const r = document.createElement("tr");
    if (row.key) r.dataset.key = row.key;
    r.append(...row.cells.map(([text, ok], i) => {
      const c = cell(i === 0 ? "th" : "td", text, ok === undefined ? "" : pf(ok));
      return c;
    }));
    tbody.append(r);
  }
  t.replaceChildren(thead, tbody);
}

// The fidelity table of a report (sandgen.model.fidelity.markdown_table): per seed every figure, its
// bound and pass or fail.
function fidelityRows(report) {
  const seeds = report.seeds;
  const first = seeds[0].checks;
  const rows = [];
  for (const k of Object.keys(first.ks)) {
    rows.push({ key: `ks-${k}`, cells: [[`KS ${k}`], [`< ${f3(first.ks[k].bound)}`],
      ...seeds.map((s) => [`${f3(s.checks.ks[k].statistic)}`, s.checks.ks[k].passed])] });
  }
  for (const k of Object.keys(first.size)) {
    const band = first.size[k].band;
    rows.push({ key: `gap-${k}`, cells: [[`${k} gap`], [`${signed(band[0])}..${signed(band[1])} %`],
      ...seeds.map((s) => [pct(s.checks.size[k].gap), s.checks.size[k].passed])] });
  }
  rows.push({ key: "out-of-range", cells: [["out of range"], [`<= ${first.out_of_range.bound}`],
    ...seeds.map((s) => [String(s.checks.out_of_range.count), s.checks.out_of_range.passed])] });
  if (seeds.every((s) => s.checks.c2st)) {
    rows.push({ key: "c2st", cells: [["C2ST accuracy"], [`<= ${f3(first.c2st.bound)}`],
      ...seeds.map((s) => [f3(s.checks.c2st.accuracy), s.checks.c2st.passed])] });
  }
  rows.push({ key: "seed", cells: [["seed passes"], ["all above"], ...seeds.map((s) => [pf(s.checks.passed), s.checks.passed])] });
  return rows;
}

function decoderRows(dec) {
  const b = dec.bounds;
  const rows = [
    { key: "D_ratio_median", cells: [["D ratio median"], [`1 ± ${b.D_ratio_median}`],
      [dec.D_ratio_median.toFixed(4), Math.abs(dec.D_ratio_median - 1) <= b.D_ratio_median]] },
    { key: "D_ratio_std", cells: [["D ratio std"], [`<= ${b.D_ratio_std}`], [dec.D_ratio_std.toFixed(4), dec.D_ratio_std <= b.D_ratio_std]] },
  ];
  for (const [k, v] of Object.entries(dec.mean_shift)) {
    rows.push({ key: `shift-${k}`, cells: [[`${k} mean shift`], [`± ${b.mean_shift}`],
      [`${v >= 0 ? "+" : ""}${v.toFixed(4)}`, Math.abs(v) <= b.mean_shift]] });
  }
  rows.push({ key: "V_D3", cells: [["V/D^3 mean"], [`± ${(100 * b.V_D3_mean_rel).toFixed(0)} %`],
    [pct(dec.V_D3_mean_rel), Math.abs(dec.V_D3_mean_rel) <= b.V_D3_mean_rel]] });
  return rows;
}

function c2stRows(report) {
  return report.seeds.filter((s) => s.checks.c2st).map((s) => {
    const c = s.checks.c2st, nul = c.null || {};
    const spread = nul.std !== undefined && nul.std !== null ? `${f3(nul.mean)} (${f3(nul.std)}), ${nul.permutations}` : "-";
    const top = (c.top_features || []).slice(0, 3).map(([name, gap]) => `${name} ${gap.toFixed(2)}`).join(", ");
    return { key: `c2st-${s.seed}`, cells: [[String(s.seed)], [f3(c.accuracy), c.passed], [f3(c.bound)], [spread],
      [c.p_value === undefined ? "-" : c.p_value.toFixed(2)], [top]] };
  });
}

function showError(error) {
  $("model-error").hidden = !error;
  $("model-error").textContent = error ? error.message : "";
}

export function closeModel() {
  current = null;
}

export async function showModel(name) {
  current = name;
  const page = $("view-model");
  page.dataset.state = "loading";
  showError(null);
  $("model-title").textContent = `Model ${name}`;
  for (const id of ["model-summary", "model-fidelity", "model-decoder", "model-c2st"]) $(id).replaceChildren();
  $("model-plots").replaceChildren();
  try {
    const m = await getJson(`/models/${encodeURIComponent(name)}`);
    if (current !== name) return;
    const h = m.headline;
    metricsTable($("model-summary"), [
      ["name", m.name + (m.default ? " (default)" : ""), "name"], ["version", m.version, "version"],
      ["sand", m.sand, "sand"], ["fitted from", m.source, "source"],
      ["training grains", m.grains === null ? undefined : m.grains.toLocaleString("en"), "grains"],
      ["conditional", m.conditional ? "yes: aims at a requested box" : "no", "conditional"],
      ["default sampler", m.default_sampler, "default_sampler"],
      ["acceptance", h ? `${h.passed ? "pass" : "fail"}: ${h.seeds_passed} of ${h.seeds} seeds` : undefined, "acceptance"],
    ]);
    const r = m.report;
    $("model-report").hidden = !r;
    $("model-no-report").hidden = Boolean(r);
    if (r) {
      $("model-fidelity-note").textContent = `${r.n} generated grains per seed (${r.sampler}, ${r.steps} steps, `
        + `${r.backend}) against the ${r.n_reference} training grains; seeds the fit did not use.`;
      table("model-fidelity", ["check", "bound", ...r.seeds.map((s) => `seed ${s.seed}`)], fidelityRows(r));
      if (r.decoder) {
        $("model-decoder-note").textContent = `Decoder, ${r.decoder.grains} validation grains (${r.decoder.split}):`;
        table("model-decoder", ["figure", "bound", "measured"], decoderRows(r.decoder));
      }
      $("model-verdict").textContent = `Acceptance (every seed and the decoder pass): ${pf(r.passed)}`;
      $("model-verdict").className = `verdict ${pf(r.passed)}`;
      table("model-c2st", ["seed", "accuracy", "99.9 % bound", "null mean (sd), permutations", "p", "largest feature gaps (sd)"],
        c2stRows(r));
      $("model-plots-note").textContent = `Generated grains${r.plots_seed ? ` of seed ${r.plots_seed}` : ""} against the training grains.`;
    }
    const figures = Object.entries(m.plots || {}).map(([plot, url]) => {
      const fig = document.createElement("figure");
      fig.dataset.plot = plot;
      const img = document.createElement("img");
      img.alt = `${plot}: generated against training`;
      setImage(img, url);
      fig.append(img, cell("figcaption", plot));
      return fig;
    });
    $("model-plots").replaceChildren(...figures);
    $("model-browse").onclick = () => {
      selectModel(m.name);
      location.hash = "#/";
    };
    page.dataset.state = "ready";
  } catch (error) {
    if (current === name) {
      page.dataset.state = "error";
      showError(error);
    }
  }
}

export function initModels(changed) {
  onChange = changed;
  $("model-select").addEventListener("change", () => {
    updateLink();
    onChange();
  });
  updateLink();
}
