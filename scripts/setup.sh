#!/usr/bin/env bash
# Installs every dependency from Debian's packages (idempotent, non-interactive)
# and extracts the CAD models of libcgal-demo into data/cgal/ (git-ignored).
set -euo pipefail
cd "$(dirname "$0")/.."

# Why each package:
#   libcgal-dev libgmp-dev libmpfr-dev libboost-dev  CGAL (triangulations, AABB trees, exact predicates)
#   libcgal-demo        the data set of CAD models (fandisk, anchor, part, ...) the corpus uses
#   tetgen              the comparison mesher, run as a child process (AGPL: never linked)
#   gmsh                the comparison mesher Gmsh, run as a child process (GPL: never linked); its .msh files in tests
#   libvtk9-dev         .vtu reading/writing and offscreen pictures
#   librapidcheck-dev libgtest-dev  property-based and unit tests
#   nlohmann-json3-dev  JSON files and reports
#   libcli11-dev        the `delpsc` command line (a real parser, not a hand-written one)
#   libphat-dev         persistent homology: Z/2 Betti numbers for the topology checker
#   libgudhi-dev        an independent Betti computation the topology tests compare against
#   libeigen3-dev libtbb-dev  optional CGAL back-ends
#   ccache              fast rebuilds of the CGAL-heavy translation units
#   xvfb                headless rendering for reports (VTK pictures)
#   chromium            the report page is checked in a headless browser
#   libssl-dev          SHA-256 (OpenSSL's libcrypto) for the certificates of delpsc mesh --certify
#   cmake g++ make      the build
#   clang-14 libclang-rt-14-dev llvm-14  the sanitizer tree (ASan, UBSan, libFuzzer runtimes; llvm-symbolizer for traces)
#   slurmctld slurmd slurm-client munge  a single-node Slurm for the sharded report's test (ctest -L slurm)
PACKAGES=(cmake g++ make ccache libcgal-dev libgmp-dev libmpfr-dev libboost-dev libcgal-demo
  tetgen gmsh libvtk9-dev librapidcheck-dev libgtest-dev nlohmann-json3-dev libcli11-dev
  libphat-dev libgudhi-dev libeigen3-dev libtbb-dev libssl-dev xvfb xauth libgl1-mesa-dri chromium
  slurmctld slurmd slurm-client munge clang-14 libclang-rt-14-dev llvm-14)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The CAD models: extract only data/meshes/ from libcgal-demo's data set.
DATA_TAR=/usr/share/doc/libcgal-dev/data.tar.gz
if [ ! -f data/cgal/.extracted ]; then
  mkdir -p data/cgal
  tar -xzf "$DATA_TAR" -C data/cgal --strip-components=2 data/meshes
  touch data/cgal/.extracted
fi
echo "setup: dependencies present; CAD models in data/cgal/ ($(ls data/cgal | wc -l) files)"
