// Bundle the catalog page into services/api/static (the Python package ships that folder).
// build.json records a hash of the sources so that a test can tell a stale bundle from a fresh one.
import { createHash } from "node:crypto";
import { copyFileSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { dirname, join, relative, sep } from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const outdir = join(here, "..", "services", "api", "static");

// The paper's reference table, drawn under the charts (bundled from the library's package data).
const REFERENCE = "../shared/sandgen/reference/f50_paper_tables.json";

// The files whose content decides the bundle: the sources, this script and the dependency pins.
function sourceFiles() {
  const walk = (dir) => readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? walk(path) : [path];
  });
  const files = ["package.json", "package-lock.json", "build.mjs", REFERENCE].map((f) => join(here, f));
  return [...files, ...walk(join(here, "src"))]
    .map((p) => relative(here, p).split(sep).join("/"))
    .sort();
}

// sha256 over "path\0content\0" of each file in path order (tests/web recomputes it the same way).
export function sourcesDigest() {
  const hash = createHash("sha256");
  for (const rel of sourceFiles()) {
    hash.update(rel + "\0");
    hash.update(readFileSync(join(here, rel)));
    hash.update("\0");
  }
  return hash.digest("hex");
}

async function build() {
  rmSync(outdir, { recursive: true, force: true });
  mkdirSync(outdir, { recursive: true });
  await esbuild.build({
    entryPoints: { app: join(here, "src", "main.js"), style: join(here, "src", "style.css") },
    bundle: true,
    splitting: true,
    format: "esm",
    target: ["es2020"],
    minify: true,
    legalComments: "linked",
    outdir,
    chunkNames: "chunk-[hash]",
    logLevel: "warning",
  });
  for (const page of ["index.html", "favicon.svg"]) copyFileSync(join(here, "src", page), join(outdir, page));
  const files = {};
  for (const name of readdirSync(outdir).sort()) {
    files[name] = createHash("sha256").update(readFileSync(join(outdir, name))).digest("hex");
  }
  const manifest = { sources_sha256: sourcesDigest(), files };
  writeFileSync(join(outdir, "build.json"), JSON.stringify(manifest, null, 2) + "\n");
  console.log(`built ${Object.keys(files).length} files into ${relative(process.cwd(), outdir)}`);
}

await build();
