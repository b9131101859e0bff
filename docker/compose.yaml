# The server, and a one-shot client that tracks the pitching NACA0012 demo
# (61 frames, 0 -> 30 -> 0 degrees) through it and writes out/step_NNNN.vtu
# and out/report.json. From the repository root:
#
#   docker compose -f docker/compose.yaml build
#   docker compose -f docker/compose.yaml up -d server        # waits for nothing
#   docker compose -f docker/compose.yaml run --rm client     # waits for "healthy"
#   docker compose -f docker/compose.yaml down
#
# The steps go to the named volume "out"; RALIGN_OUT=/some/dir (a path, not
# a name) bind-mounts a host folder instead, which must be writable by the
# image's user, uid 10001. The server keeps its sessions in the named volume
# "state" (its --state-dir, /var/lib/ralign): a restarted or recreated server
# container restores them ("down -v" removes it). The server is published on
# the host's loopback only (RALIGN_PORT, default 50051).
name: ralign

services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: ralign:latest
    command: ["--listen", "0.0.0.0:50051", "--log-level", "info"]
    volumes:
      - "state:/var/lib/ralign"
    ports:
      - "127.0.0.1:${RALIGN_PORT:-50051}:50051"
    healthcheck:
      test: ["CMD", "ralign-client", "health", "--server", "127.0.0.1:50051", "--deadline-ms", "3000"]
      interval: 10s
      timeout: 5s
      start_period: 5s
      retries: 3
    restart: unless-stopped

  client:
    image: ralign:latest
    entrypoint: ["ralign-client"]
    # scripts/container-test runs exactly this command (it checks this line).
    command: ["track", "--server", "server:50051", "--mesh", "/data/grid.msh", "--frames", "/data/pitching.jsonl", "--out-dir", "/out", "--report", "/out/report.json"]
    depends_on:
      server:
        condition: service_healthy
    volumes:
      - "${RALIGN_OUT:-out}:/out"
    healthcheck:
      disable: true   # the image's check is the server's
    restart: "no"

volumes:
  out:
  state:
