# UNTESTED: no image has been built from this file (no Docker daemon where it was written, and
# its base image is not on a reachable registry); CI does not build it.
# ROS Noetic (Ubuntu 20.04, Python 3.8): the legacy robots' platform.
#   docker build -f docker/noetic.Dockerfile -t safe_teleop:noetic .
#   docker run --rm safe_teleop:noetic bash scripts/test.sh
FROM ros:noetic-ros-base-focal
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update && apt-get install -y --no-install-recommends sudo git && rm -rf /var/lib/apt/lists/*
WORKDIR /safe_teleop
COPY . .
RUN bash scripts/setup.sh
CMD ["bash", "scripts/demo.sh"]
