# The engines of the scaled set-up from Debian 12's own packages, in one
# image for machines without a registry (scripts/container-test builds it
# here): PostgreSQL 15, HAProxy 2.6, Prometheus 2.42. Where a registry is
# at hand the official images of those versions do the same (the
# Kubernetes manifests name them). The container's command picks the
# engine: `postgres-start`, `haproxy -f ...`, `prometheus --config.file=...`.
FROM debian:bookworm-slim
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends postgresql haproxy prometheus \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin
COPY docker/scaled/postgres-start /usr/local/bin/postgres-start
ENV PATH=/usr/lib/postgresql/15/bin:$PATH
