# One image for the API, the generation and deposition workers and the trainer: the built wheel with
# every extra installed, as a user's `pip install` would (the image holds no checkout).
# Build: docker build -t sandgen .   (the compose file builds it for every sandgen service)

# The sdist and the wheel (the shipped model, migrations and reference data inside), and the list of
# dependencies of every extra.
FROM python:3.11-slim-bookworm AS wheel
WORKDIR /src
ARG PIP_EXTRA_INDEX_URL=""
RUN pip install --no-cache-dir build
COPY . .
RUN python -m build --outdir /dist . \
    && python -c "import tomllib; p = tomllib.load(open('pyproject.toml', 'rb'))['project']; \
deps = p['dependencies'] + [d for e in ('torch', 'service', 'deposition') for d in p['optional-dependencies'][e]]; \
open('/dist/requirements.txt', 'w').write('\n'.join(deps) + '\n')"

FROM python:3.11-slim-bookworm

# PyMeshLab needs OpenGL/GLib; bpy (deposition) needs X11/xkb/SM libraries even headless.
RUN apt-get update && apt-get install -y --no-install-recommends \
        libgl1 libglib2.0-0 libgomp1 libx11-6 libxrender1 libxxf86vm1 libxfixes3 libxi6 libxkbcommon0 \
        libsm6 libice6 curl \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /app
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    SANDGEN_DATA_DIR=/data SANDGEN_HOST=0.0.0.0 SANDGEN_ALLOWED_HOSTS=localhost,127.0.0.1,[::1]

# Dependencies first (this layer is reused while the dependency list stays the same). constraints.txt
# pins the CPU build of torch: pass the index that serves it with --build-arg PIP_EXTRA_INDEX_URL=...
ARG PIP_EXTRA_INDEX_URL=""
COPY constraints.txt ./
COPY --from=wheel /dist/requirements.txt ./
RUN pip install -c constraints.txt -r requirements.txt

# The wheel (its dependencies are in place) and the generated client.
COPY --from=wheel /dist/ /tmp/dist/
COPY clients/python /tmp/client
RUN pip install --no-deps /tmp/dist/sandgen-*.whl && pip install --no-deps /tmp/client \
    && rm -rf /tmp/dist /tmp/client \
    && useradd --create-home --uid 1000 sandgen && mkdir -p /data && chown sandgen /data
USER sandgen

EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s --retries=5 CMD curl -fsS http://127.0.0.1:8000/healthz || exit 1
CMD ["sandgen", "serve", "--host", "0.0.0.0", "--port", "8000"]
