# The scaled set-up (docs/scale-out.md): PostgreSQL, three ralign-server
# replicas sharing it (--state-url), HAProxy in front routing each session
# to one replica by its x-ralign-session header (haproxy.cfg), Prometheus
# scraping the replicas' --metrics-listen, and a one-shot client that
# tracks the pitching NACA0012 demo through the proxy. From the repo root:
#
#   docker compose -f docker/compose.scaled.yaml build
#   docker compose -f docker/compose.scaled.yaml up -d proxy prometheus
#   docker compose -f docker/compose.scaled.yaml run --rm client
#   docker compose -f docker/compose.scaled.yaml stop ralign-2     # scale 3 -> 2: its sessions move
#   docker compose -f docker/compose.scaled.yaml down              # -v also drops the database
#
# Published on the host's loopback: the proxy (RALIGN_PORT, 50051), its
# stats page (8404) and Prometheus (9090). The single-server set-up is
# compose.yaml. PostgreSQL here trusts its network, for trying it: point
# RALIGN_STATE_URL at your own database instead.
name: ralign-scaled

x-replica: &replica
  image: ralign:latest
  environment:
    RALIGN_STATE_URL: "${RALIGN_STATE_URL:-postgresql://postgres@postgres:5432/ralign}"
  command: ["--listen", "0.0.0.0:50051", "--metrics-listen", "0.0.0.0:9464", "--log-level", "info"]
  depends_on:
    postgres:
      condition: service_healthy
  healthcheck:
    test: ["CMD", "ralign-client", "health", "--server", "127.0.0.1:50051", "--deadline-ms", "3000"]
    interval: 10s
    timeout: 5s
    start_period: 5s
    retries: 3
  restart: unless-stopped

services:
  postgres:
    build:
      context: ..
      dockerfile: docker/scaled/infra.Dockerfile
    image: ralign-infra:latest
    user: postgres
    command: ["postgres-start"]
    volumes:
      - "pgdata:/var/lib/postgresql"
    healthcheck:
      test: ["CMD", "pg_isready", "-h", "127.0.0.1", "-U", "postgres", "-d", "ralign"]
      interval: 2s
      timeout: 2s
      retries: 15
    restart: unless-stopped

  ralign-1:
    <<: *replica
    build:
      context: ..
      dockerfile: docker/Dockerfile
  ralign-2: *replica
  ralign-3: *replica

  proxy:
    image: ralign-infra:latest
    command: ["haproxy", "-db", "-f", "/etc/ralign/haproxy.cfg"]
    environment:
      RALIGN_PROXY_BIND: "0.0.0.0:50051"
      RALIGN_PROXY_STATS: "0.0.0.0:8404"
      RALIGN_REPLICA_1: "ralign-1:50051"
      RALIGN_REPLICA_1_HEALTH_PORT: "9464"
      RALIGN_REPLICA_2: "ralign-2:50051"
      RALIGN_REPLICA_2_HEALTH_PORT: "9464"
      RALIGN_REPLICA_3: "ralign-3:50051"
      RALIGN_REPLICA_3_HEALTH_PORT: "9464"
    volumes:
      - "./haproxy.cfg:/etc/ralign/haproxy.cfg:ro"
    ports:
      - "127.0.0.1:${RALIGN_PORT:-50051}:50051"
      - "127.0.0.1:8404:8404"
    depends_on: [ralign-1, ralign-2, ralign-3]
    restart: unless-stopped

  prometheus:
    image: ralign-infra:latest
    command: ["prometheus", "--config.file=/etc/ralign/prometheus.yml", "--storage.tsdb.path=/tmp/prometheus"]
    volumes:
      - "./scaled/prometheus.yml:/etc/ralign/prometheus.yml:ro"
    ports:
      - "127.0.0.1:9090:9090"
    depends_on: [ralign-1, ralign-2, ralign-3]

  client:
    image: ralign:latest
    entrypoint: ["ralign-client"]
    command: ["track", "--server", "proxy:50051", "--mesh", "/data/grid.msh", "--frames", "/data/pitching.jsonl", "--out-dir", "/out", "--report", "/out/report.json"]
    depends_on: [proxy]
    volumes:
      - "${RALIGN_OUT:-out}:/out"
    healthcheck:
      disable: true
    restart: "no"

volumes:
  out:
  pgdata:
