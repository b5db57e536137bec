# One image for every mrp process: robot_agent, coordinator and the runner.
FROM debian:bookworm
RUN apt-get update && apt-get install -y --no-install-recommends \
      cmake g++ ninja-build \
      libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless \
      libyaml-cpp-dev libspdlog-dev libgtest-dev libeigen3-dev \
      nlohmann-json3-dev libcli11-dev librsvg2-bin python3 \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /mrp
COPY . .
RUN MRP_BUILD_DIR=/mrp/build scripts/build.sh
ENV PATH=/mrp/build/robot_agent:/mrp/build/coordinator:/mrp/build/runner:$PATH
