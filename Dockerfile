# The ied image: one relay IED or the grid publisher per container (docker-compose.yml).
# BASE is any Debian-like image with Python >= 3.11 and pip; users with Docker keep the
# official one, CI here builds on a debootstrap image (ied/fleet/containers.py).
ARG BASE=python:3.12-slim
FROM ${BASE}
LABEL org.opencontainers.image.title="ied" \
      org.opencontainers.image.description="IEC 61850 GOOSE/SV relay IED emulator"

WORKDIR /opt/ied
# No PYTHONUNBUFFERED: unbuffered, print() writes a line and its newline apart, and the
# container log then splices stdout into stderr lines; ied flushes its own output per line.
ENV PYTHONDONTWRITEBYTECODE=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_ROOT_USER_ACTION=ignore

# Dependencies and the build backend first, read from pyproject.toml: this layer is reused
# until pyproject.toml changes, so editing the code rebuilds in seconds and offline.
COPY pyproject.toml ./
RUN python3 -c 'import tomllib; p = tomllib.load(open("pyproject.toml", "rb")); \
print("\n".join(p["project"]["dependencies"] + p["build-system"]["requires"]))' \
        > /tmp/requirements.txt \
    && python3 -m pip install -r /tmp/requirements.txt \
    && rm /tmp/requirements.txt

# The package itself; the optional C codec builds only where the base has a compiler.
COPY setup.py README.md ./
COPY ied ./ied
RUN python3 -m pip install --no-deps --no-build-isolation . && rm -rf build ./*.egg-info

# The grid description and the SCD; docker-compose.yml mounts the checkout's over these.
COPY configs ./configs
COPY scl ./scl
# The package is installed, not run from a checkout: name its folders (ied/config_paths.py).
ENV IED_CONFIG_DIR=/opt/ied/configs IED_SCL_DIR=/opt/ied/scl

ENTRYPOINT ["ied"]
CMD ["--help"]
