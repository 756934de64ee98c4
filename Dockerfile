# One image for the API, the generation and deposition workers and the trainer.
# Build: docker build -t sandgen .   (the compose file builds it for every sandgen service)
FROM python:3.11-slim-bookworm

# PyMeshLab needs OpenGL/GLib; bpy (deposition) needs X11/xkb/SM libraries even headless.
RUN apt-get update && apt-get install -y --no-install-recommends \
        libgl1 libglib2.0-0 libgomp1 libx11-6 libxrender1 libxxf86vm1 libxfixes3 libxi6 libxkbcommon0 \
        libsm6 libice6 curl \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /app
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    SANDGEN_DATA_DIR=/data SANDGEN_MODEL_DIR=/app/artifacts/models/f50-cpu SANDGEN_HOST=0.0.0.0 \
    SANDGEN_ALLOWED_HOSTS=localhost,127.0.0.1,[::1]

# Dependencies first (cached while only the code changes). constraints.txt pins the CPU build of
# torch: pass the index that serves it with --build-arg PIP_EXTRA_INDEX_URL=...
ARG PIP_EXTRA_INDEX_URL=""
COPY pyproject.toml constraints.txt README.md ./
COPY shared/sandgen/__init__.py shared/sandgen/__init__.py
RUN pip install -c constraints.txt -e '.[deposition]'

# The code, migrations, shipped model and the generated client.
COPY . .
RUN pip install --no-deps -e . && pip install --no-deps -e clients/python \
    && useradd --create-home --uid 1000 sandgen && mkdir -p /data && chown sandgen /data
USER sandgen

EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s --retries=5 CMD curl -fsS http://127.0.0.1:8000/healthz || exit 1
CMD ["sandgen", "serve", "--host", "0.0.0.0", "--port", "8000"]
