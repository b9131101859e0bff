# ralign-server, ralign-client and ralign in a small Debian 12 image.
#
#   docker build -f docker/Dockerfile -t ralign:latest .        (from the repo root)
#   podman build --format docker --pull=never -f docker/Dockerfile -t ralign:latest .
#
# Stage 1 builds with Debian's -dev packages (scripts/install-deps) and runs
# the unit tests; stage 2 holds only the runtime libraries, the three
# binaries and the pitching NACA0012 demo's inputs in /data.
# --format docker under podman keeps the HEALTHCHECK (OCI images drop it).
# RUN --mount (the compiler cache) needs podman/buildah or docker's BuildKit
# (docker's default builder since 23.0).

FROM debian:bookworm-slim AS build
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install-deps /src/scripts/install-deps
RUN /src/scripts/install-deps --no-solvers --no-fuzz --no-services && rm -rf /var/lib/apt/lists/*
COPY . /src
# Only what the image ships and the unit tests (core., io.): the service and
# end-to-end suites run in CI on the host, and would double the build time.
# The compiler cache is a build cache mount (podman/buildah and BuildKit keep
# it on the host, not in the image): a rebuild compiles only what changed.
RUN --mount=type=cache,target=/root/.cache/ccache \
    export CCACHE_DIR=/root/.cache/ccache CCACHE_STATSLOG=/tmp/ccache.log \
 && cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DRALIGN_BUILD_BENCH=OFF \
      -DCMAKE_INSTALL_PREFIX=/opt/ralign -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
 && cmake --build /build -j2 --target ralign ralign-server ralign-client \
      ralign_core_tests ralign_io_tests \
 && ccache --show-log-stats --print-stats | awk -F'\t' \
      '/^(direct|preprocessed)_cache_hit/ { h += $2 } /^cache_miss/ { m = $2 } \
       END { printf "image build: ccache %d hits, %d misses\n", h, m }' \
 && ctest --test-dir /build -R '^(core|io)\.' --output-on-failure -j2 \
 && cmake --install /build --strip
# The demo's inputs, made by a downstream program over the installed package.
RUN cmake -S /src/examples/naca0012 -B /build-gen -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH=/opt/ralign \
 && cmake --build /build-gen -j2 \
 && /build-gen/make_inputs /opt/data
# The runtime stage's package list must cover what the binaries link: fail
# here, not at run time, when a library is missing from it.
RUN for b in /opt/ralign/bin/ralign /opt/ralign/bin/ralign-server /opt/ralign/bin/ralign-client; do \
      ldd "$b" | awk '$3 ~ /^\// {print $3}'; \
    done | xargs -n1 realpath | sort -u | while read -r f; do \
      dpkg -S "$f" 2>/dev/null || dpkg -S "${f#/usr}" 2>/dev/null || dpkg -S "/usr$f" 2>/dev/null \
        || echo "UNOWNED:$f"; \
    done | cut -d: -f1 | sort -u > /tmp/linked \
 && missing=$(grep -vxF -f /src/docker/runtime-packages /tmp/linked | grep -vxE 'libc6|libgcc-s1|zlib1g' || true) \
 && if [ -n "$missing" ]; then echo "docker/runtime-packages lacks: $missing" >&2; exit 1; fi

FROM debian:bookworm-slim
ENV DEBIAN_FRONTEND=noninteractive
COPY docker/runtime-packages /tmp/runtime-packages
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends $(cat /tmp/runtime-packages) \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /tmp/runtime-packages
RUN groupadd --system --gid 10001 ralign \
 && useradd --system --uid 10001 --gid ralign --home-dir /nonexistent --no-create-home \
      --shell /usr/sbin/nologin ralign \
 && mkdir /out /var/lib/ralign && chown ralign:ralign /out /var/lib/ralign \
 && chmod 0700 /var/lib/ralign
COPY --from=build /opt/ralign/bin/ralign /opt/ralign/bin/ralign-server /opt/ralign/bin/ralign-client /usr/local/bin/
COPY --from=build /opt/data /data
USER 10001:10001
WORKDIR /out
# The server's sessions (an SQLite database, restored on start): map a
# volume here to keep them across containers.
ENV RALIGN_STATE_DIR=/var/lib/ralign
VOLUME ["/var/lib/ralign"]
EXPOSE 50051
# The check runs inside the container, where the server listens on 0.0.0.0.
# A TLS server adds a plaintext probe port (--health-listen 127.0.0.1:50052)
# and sets RALIGN_HEALTH_ADDRESS to it.
ENV RALIGN_HEALTH_ADDRESS=127.0.0.1:50051
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 \
  CMD ralign-client health --server "$RALIGN_HEALTH_ADDRESS" --deadline-ms 3000 || exit 1
ENTRYPOINT ["ralign-server"]
CMD ["--listen", "0.0.0.0:50051"]
