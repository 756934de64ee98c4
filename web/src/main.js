// The sandgen catalog page: a hash router over the browse, grain and assembly views.
import { setKey } from "./api.js";
import { closeAssembly, initAssembly, showAssembly } from "./assembly.js";
import { applyFilter, initBrowse } from "./browse.js";
import { closeGrain, initGrain, showGrain } from "./grain.js";
import { initOrders } from "./order.js";

const VIEWS = ["browse", "grain", "assembly"];

function route() {
  const [, view, id] = location.hash.match(/^#\/(grain|assembly)\/(.+)$/) || [];
  const name = view || "browse";
  for (const v of VIEWS) document.getElementById(`view-${v}`).hidden = v !== name;
  if (name !== "grain") closeGrain();
  if (name !== "assembly") closeAssembly();
  if (name === "grain") showGrain(decodeURIComponent(id));
  if (name === "assembly") showAssembly(decodeURIComponent(id));
}

function start() {
  const key = document.getElementById("api-key");
  key.value = "";
  key.addEventListener("input", () => setKey(key.value));
  document.getElementById("key-form").addEventListener("submit", (event) => {
    event.preventDefault();  // Enter in the key field reloads the catalog with the key (keyed reads)
    applyFilter();
  });
  initGrain();
  initAssembly();
  initOrders();
  window.addEventListener("hashchange", route);
  route();
  initBrowse();
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
