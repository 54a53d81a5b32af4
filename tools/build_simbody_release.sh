#!/usr/bin/env bash
# Optional: builds Debian's own Simbody 3.7 source as a Release library (NDEBUG, no debug checks)
# into PREFIX (default /opt/simbody-release). Measured 1.7-2.2x faster per step than the Debian
# package (DEPENDENCY_NOTES). Then configure ExoGuard against it:
#   cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release -DEXOGUARD_SIMBODY_NDEBUG_ABI=ON \
#         -DSimbody_DIR=PREFIX/lib/cmake/simbody
# The plain Debian package stays the default everywhere (CI, the README's commands).
set -euo pipefail
PREFIX=${1:-/opt/simbody-release}
WORK=${WORK:-/tmp/simbody-src}
if [ ! -f /etc/apt/sources.list.d/debian-src.sources ]; then
  cat > /etc/apt/sources.list.d/debian-src.sources <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt-get update -qq
fi
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq dpkg-dev cmake liblapack-dev libblas-dev >/dev/null
mkdir -p "$WORK" && cd "$WORK"
[ -d simbody-3.7* ] || apt-get source -qq simbody
SRC_DIR=$(ls -d "$WORK"/simbody-3.7*/ | head -1)
cmake -S "$SRC_DIR" -B "$WORK/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
  -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DBUILD_VISUALIZER=OFF -DBUILD_STATIC_LIBRARIES=OFF \
  -DSIMBODY_VISUALIZER_INSTALL_DIR=libexec/simbody
cmake --build "$WORK/build" -j"$(nproc)"
cmake --install "$WORK/build"
echo "Simbody Release installed in $PREFIX"
