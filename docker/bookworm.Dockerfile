# UNTESTED: no image has been built from this file (no Docker daemon where it was written, and
# its base image is not on a reachable registry); CI does not build it.
# Debian 12 (bookworm): ROS 1 from Debian's own packages (ROS lives in /usr, no /opt/ros).
#   docker build -f docker/bookworm.Dockerfile -t safe_teleop:bookworm .
#   docker run --rm safe_teleop:bookworm bash scripts/test.sh
FROM debian:bookworm
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update && apt-get install -y --no-install-recommends ca-certificates git && rm -rf /var/lib/apt/lists/*
WORKDIR /safe_teleop
COPY . .
RUN bash scripts/setup.sh
CMD ["bash", "scripts/demo.sh"]
