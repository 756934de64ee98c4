// The sandgen catalog page: a hash router over the browse, grain, assembly and model views.
import { setKey } from "./api.js";
import { closeAssembly, initAssembly, showAssembly } from "./assembly.js";
import { applyFilter, firstGridDone, initBrowse } from "./browse.js";
import { closeGrain, initGrain, showGrain } from "./grain.js";
import { closeModel, initModels, loadModels, showModel } from "./models.js";
import { initOrders } from "./order.js";

const VIEWS = ["browse", "grain", "assembly", "model"];

function route() {
  const [, view, id] = location.hash.match(/^#\/(grain|assembly|model)\/(.+)$/) || [];
  const name = view || "browse";
  for (const v of VIEWS) document.getElementById(`view-${v}`).hidden = v !== name;
  if (name !== "grain") closeGrain();
  if (name !== "assembly") closeAssembly();
  if (name !== "model") closeModel();
  if (name === "grain") showGrain(decodeURIComponent(id));
  if (name === "assembly") showAssembly(decodeURIComponent(id));
  if (name === "model") showModel(decodeURIComponent(id));
}

function start() {
  const key = document.getElementById("api-key");
  key.value = "";
  key.addEventListener("input", () => setKey(key.value));
  document.getElementById("key-form").addEventListener("submit", (event) => {
    event.preventDefault();  // Enter in the key field reloads the catalog with the key (keyed reads)
    applyFilter();
    loadModels();
  });
  initBrowse();  // first: the first grid's request goes out before anything else is set up
  initGrain();
  initAssembly();
  initOrders();
  initModels(applyFilter);  // a model picked in the selector filters the grid and the statistics
  window.addEventListener("hashchange", route);
  route();
  firstGridDone.then(loadModels);  // the selector's models after the first grid, which does not wait for them
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
