# IANA on Debian 12 with Debian's own ROS 1, set up and tested by the same commands as the README.
#   docker build -f docker/Dockerfile -t iana .
#   docker run --rm iana                      # every test (make test)
#   docker run --rm -p 8080:8080 iana make run ARGS="ui:=true"   # the main job (simulated office)
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
RUN apt-get update && apt-get install -y --no-install-recommends make ca-certificates && rm -rf /var/lib/apt/lists/*
WORKDIR /iana
COPY scripts/ scripts/
# Packages first, so a source change does not redo the apt/pip layer.
RUN scripts/setup.sh --no-build
COPY . .
RUN scripts/setup.sh
CMD ["make", "test"]
