// Calls of the sandgen HTTP API from the page: the same routes and rules as any other client.
// The API key lives in this module's memory only: never in storage, cookies or the URL.

let apiKey = "";

export function setKey(value) {
  apiKey = (value || "").trim();
}

export class ApiError extends Error {
  constructor(status, detail) {
    super(`${status}: ${detail}`);
    this.status = status;
    this.detail = detail;
  }
}

function describe(detail) {
  if (Array.isArray(detail)) {
    return detail.map((d) => `${(d.loc || []).slice(1).join(".") || "request"}: ${d.msg}`).join("; ");
  }
  return typeof detail === "string" ? detail : JSON.stringify(detail);
}

// Query parameters with the empty ones left out.
export function query(params) {
  const q = new URLSearchParams();
  for (const [name, value] of Object.entries(params || {})) {
    if (value !== undefined && value !== null && value !== "") q.set(name, String(value));
  }
  const text = q.toString();
  return text ? `?${text}` : "";
}

async function call(path, { method = "GET", body, accept = "application/json", cache = "no-store" } = {}) {
  const headers = { Accept: accept };
  if (apiKey) headers["X-API-Key"] = apiKey;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(path, {
    method, headers, credentials: "omit", cache,
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  if (!response.ok) {
    let detail = response.statusText;
    try {
      detail = describe((await response.json()).detail);
    } catch {
      /* not JSON: keep the status text */
    }
    throw new ApiError(response.status, detail);
  }
  return response;
}

export const getJson = async (path, params) => (await call(path + query(params))).json();
export const postJson = async (path, body) => (await call(path, { method: "POST", body })).json();
export const getBytes = async (path) => (await call(path, { accept: "*/*" })).arrayBuffer();

// Fetch a file (with the key, when one is given) and hand it to the browser as a download.
export async function download(path, filename) {
  const blob = await (await call(path, { accept: "*/*" })).blob();
  saveBlob(blob, filename);
}

export function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

// Show an image of the API in an <img>: by its URL (the browser caches it by its ETag), or, when a key
// is typed, fetched with the key (keyed reads) and shown from a blob URL, freed once drawn.
export function setImage(img, path) {
  if (!apiKey) {
    img.src = path;
    return;
  }
  call(path, { accept: "image/*", cache: "default" })
    .then((response) => response.blob())
    .then((blob) => {
      const url = URL.createObjectURL(blob);
      img.addEventListener("load", () => URL.revokeObjectURL(url), { once: true });
      img.addEventListener("error", () => URL.revokeObjectURL(url), { once: true });
      img.src = url;
    })
    .catch(() => img.dispatchEvent(new Event("error")));
}
