# rosdep rules for the Python dependencies of mp3_stability that have no key in
# ros/rosdistro rosdep/python.yaml (checked 2026: casadi is `casadi-pip`, mcap-ros2-support is
# `mcap-ros2-support` there; mcap, zstandard, lz4, markdown-it-py, foxglove-sdk, SALib,
# import-linter are absent; rosdistro's python3-mypy is the distribution's mypy, not the pinned
# one). Names follow the rosdistro convention for PyPI-only packages: prefix python3-, suffix -pip.
# Use: echo "yaml file://$PWD/rosdep/mp3_stability.yaml" \
#        | sudo tee /etc/ros/rosdep/sources.list.d/50-mp3_stability.list && rosdep update
# Versions: requirements.txt (the one pinned list; `make venv` installs exactly that).
python3-mcap-pip:
  debian:
    pip:
      packages: [mcap]
  fedora:
    pip:
      packages: [mcap]
  ubuntu:
    pip:
      packages: [mcap]
python3-zstandard-pip:
  debian:
    pip:
      packages: [zstandard]
  fedora:
    pip:
      packages: [zstandard]
  ubuntu:
    pip:
      packages: [zstandard]
python3-lz4-pip:
  debian:
    pip:
      packages: [lz4]
  fedora:
    pip:
      packages: [lz4]
  ubuntu:
    pip:
      packages: [lz4]
python3-import-linter-pip:
  debian:
    pip:
      packages: [import-linter]
  fedora:
    pip:
      packages: [import-linter]
  ubuntu:
    pip:
      packages: [import-linter]
python3-markdown-it-py-pip:
  debian:
    pip:
      packages: [markdown-it-py]
  fedora:
    pip:
      packages: [markdown-it-py]
  ubuntu:
    pip:
      packages: [markdown-it-py]
python3-foxglove-sdk-pip:
  debian:
    pip:
      packages: [foxglove-sdk]
  fedora:
    pip:
      packages: [foxglove-sdk]
  ubuntu:
    pip:
      packages: [foxglove-sdk]
python3-salib-pip:
  debian:
    pip:
      packages: [SALib]
  fedora:
    pip:
      packages: [SALib]
  ubuntu:
    pip:
      packages: [SALib]
python3-mypy-pip:
  debian:
    pip:
      packages: [mypy]
  fedora:
    pip:
      packages: [mypy]
  ubuntu:
    pip:
      packages: [mypy]
