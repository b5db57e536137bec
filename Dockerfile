# One image for every mrp process: robot_agent, coordinator, mrp-run (docs/networking.md).
# Two stages: the build image has the compilers and headers, the runtime image only the shared
# libraries the binaries link and fast-discovery-server; the processes run as user mrp.
FROM debian:bookworm AS build
RUN apt-get update && apt-get install -y --no-install-recommends \
      cmake g++ ninja-build \
      libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless \
      libyaml-cpp-dev libspdlog-dev libgtest-dev libeigen3-dev \
      nlohmann-json3-dev libcli11-dev python3 \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /mrp
COPY . .
RUN MRP_BUILD_DIR=/mrp/build scripts/build.sh \
    && mkdir -p /opt/mrp/bin \
    && cp build/robot_agent/robot_agent build/coordinator/coordinator build/runner/mrp-run \
          build/runner/mrp-plan /opt/mrp/bin/ \
    && cp -r scenarios /opt/mrp/scenarios

FROM debian:bookworm-slim AS runtime
RUN apt-get update && apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 fastdds-tools \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --create-home --uid 1000 mrp \
    && mkdir /logs && chown mrp /logs
COPY --from=build /opt/mrp /opt/mrp
# mrp-run finds robot_agent and coordinator beside it, as in a build tree.
RUN mkdir -p /opt/mrp/robot_agent /opt/mrp/coordinator \
    && ln -s ../bin/robot_agent /opt/mrp/robot_agent/robot_agent \
    && ln -s ../bin/coordinator /opt/mrp/coordinator/coordinator
ENV PATH=/opt/mrp/bin:$PATH
WORKDIR /opt/mrp
USER mrp
