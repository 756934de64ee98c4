# sandgen in service mode: PostgreSQL catalog, Redis broker, the API, a generation worker, a
# deposition worker (Blender work never blocks generation), Flower, and the trainer (profile "train").
#   docker compose up -d                 # catalog service on http://localhost:8000
#   docker compose run --rm api sandgen keys create --name me --scopes generate,assemble,read
#   docker compose --profile train run --rm trainer
#     (writes /data/models/f50-cpu on the sandgen-data volume; serve it with
#      SANDGEN_MODEL_DIR=/data/models/f50-cpu, the shipped model stays the default)
x-sandgen: &sandgen
  build: .
  image: sandgen:latest
  environment: &sandgen-env
    DATABASE_URL: postgresql+psycopg://sandgen:sandgen@postgres:5432/sandgen
    CELERY_BROKER_URL: redis://redis:6379/0
    SANDGEN_DATA_DIR: /data
  volumes:
    - sandgen-data:/data
  restart: unless-stopped

services:
  postgres:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: sandgen
      POSTGRES_PASSWORD: sandgen
      POSTGRES_DB: sandgen
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U sandgen -d sandgen"]
      interval: 5s
      timeout: 3s
      retries: 20
    restart: unless-stopped

  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes"]
    volumes:
      - redisdata:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 20
    restart: unless-stopped

  migrate:
    <<: *sandgen
    command: ["sandgen", "migrate"]
    restart: "no"
    depends_on:
      postgres:
        condition: service_healthy

  api:
    <<: *sandgen
    command: ["sandgen", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *sandgen-env
      # Host names clients use (bound off loopback, the API refuses to start without them): add yours.
      SANDGEN_ALLOWED_HOSTS: localhost,127.0.0.1,[::1],api
    ports:
      - "8000:8000"
    depends_on:
      migrate:
        condition: service_completed_successfully
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8000/readyz"]
      interval: 15s
      timeout: 5s
      retries: 5

  worker:
    <<: *sandgen
    command: ["sandgen", "worker", "--queues", "generation", "--concurrency", "2"]
    depends_on:
      migrate:
        condition: service_completed_successfully
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD-SHELL", "celery -A services.worker.celery_app inspect ping -d generation@$$HOSTNAME --timeout 10"]
      interval: 30s
      timeout: 15s
      retries: 3

  deposition-worker:
    <<: *sandgen
    command: ["sandgen", "worker", "--queues", "deposition", "--concurrency", "1"]
    depends_on:
      migrate:
        condition: service_completed_successfully
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD-SHELL", "celery -A services.worker.celery_app inspect ping -d deposition@$$HOSTNAME --timeout 10"]
      interval: 30s
      timeout: 15s
      retries: 3

  flower:
    image: mher/flower:2.0
    command: ["celery", "--broker=redis://redis:6379/0", "flower", "--port=5555"]
    ports:
      - "5555:5555"
    depends_on:
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD-SHELL", "wget -qO- http://127.0.0.1:5555/healthcheck || exit 1"]
      interval: 30s
      timeout: 5s
      retries: 3
    restart: unless-stopped

  trainer:
    <<: *sandgen
    profiles: ["train"]
    restart: "no"
    environment:
      <<: *sandgen-env
      OMP_NUM_THREADS: "2"
    command:
      - sh
      - -c
      - >-
        sandgen synth --n 1542 --seed 0 --out /data/reference &&
        sandgen train autoencoder --data /data/reference --out /data/models/f50-cpu --preset cpu &&
        sandgen train diffusion --data /data/reference --out /data/models/f50-cpu --preset cpu &&
        sandgen export /data/models/f50-cpu
    healthcheck:
      test: ["CMD", "sandgen", "--help"]
      interval: 60s
      timeout: 10s
      retries: 3

volumes:
  pgdata:
  redisdata:
  sandgen-data:
